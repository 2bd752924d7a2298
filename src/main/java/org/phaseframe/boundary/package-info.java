/**
 * The volume's boundary as a collision and containment surface: a triangle BVH with first-hit
 * segment queries, point-in-volume, closest point, and the thesis's recursive bounce
 * ("Boundary collisions", Figure 15). Uses geom and mesh.
 */
package org.phaseframe.boundary;
