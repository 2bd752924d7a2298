/**
 * Incremental 3D Delaunay tetrahedralisation, its topology and neighbourhoods, the adapted filter
 * of the thesis ("Adapted Delaunay tetrahedralisation") and frame-quality metrics (Equation 1).
 * Uses geom and boundary.
 */
package org.phaseframe.delaunay;
