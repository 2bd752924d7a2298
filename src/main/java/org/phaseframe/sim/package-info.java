/**
 * The particle simulation: structure-of-arrays {@code Particles}, the Verlet step with recursive
 * bounce, Brownian motion, emitters and fixed particles. Thesis chapter 3. Uses geom, mesh,
 * boundary, delaunay. Never imports a UI toolkit.
 */
package org.phaseframe.sim;
