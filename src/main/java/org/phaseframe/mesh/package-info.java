/**
 * Closed triangle meshes: a welded, indexed half-edge (winged-edge) {@code Mesh}, the mesh doctor
 * ({@code MeshValidator}: closed, manifold, orientation, shells, degenerate faces), repairs, and
 * generated volumes ({@code Primitives}; {@code RoofVolume}, the case study of thesis chapter 6).
 * Thesis: "Development of the physics simulation sandbox", "Import of volumes". Uses geom.
 */
package org.phaseframe.mesh;
