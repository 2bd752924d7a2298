package org.phaseframe.structure;

/**
 * A linear-elastic material of truss members. Immutable.
 *
 * @param name          e.g. "S355"
 * @param youngsModulus E (Pa, or the consistent unit of the analysis); positive, finite
 * @param density       ρ (kg/m³); non-negative, finite; used for self-weight (ρ·g·A·L) and mass
 * @param yieldStrength f_y (Pa); positive, finite; used by the member checks
 */
public record Material(String name, double youngsModulus, double density, double yieldStrength) {

    /** Structural steel S355 (EN 1993-1-1 Table 3.1, t ≤ 40 mm): E = 210 GPa, ρ = 7850 kg/m³, f_y = 355 MPa. */
    public static final Material S355 = new Material("S355", 2.1e11, 7850.0, 3.55e8);

    public Material {
        if (name == null || name.isBlank()) throw new IllegalArgumentException("material name is required");
        if (!(youngsModulus > 0) || !Double.isFinite(youngsModulus)) throw new IllegalArgumentException("youngsModulus must be positive and finite, got " + youngsModulus);
        if (!(density >= 0) || !Double.isFinite(density)) throw new IllegalArgumentException("density must be non-negative and finite, got " + density);
        if (!(yieldStrength > 0) || !Double.isFinite(yieldStrength)) throw new IllegalArgumentException("yieldStrength must be positive and finite, got " + yieldStrength);
    }
}
