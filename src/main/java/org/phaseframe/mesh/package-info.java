/**
 * Closed triangle meshes: a welded, indexed half-edge (winged-edge) {@code Mesh}, the mesh doctor
 * ({@code MeshValidator}: closed, manifold, orientation, shells, degenerate faces) and repairs.
 * Thesis: "Development of the physics simulation sandbox", "Import of volumes". Uses geom.
 */
package org.phaseframe.mesh;
