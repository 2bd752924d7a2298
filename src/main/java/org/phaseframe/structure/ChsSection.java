package org.phaseframe.structure;

/**
 * A hot-finished circular hollow section (EN 10210-2), in SI units. Immutable.
 *
 * @param designation        e.g. "CHS 88.9x5" (outer diameter × wall thickness in mm)
 * @param outerDiameter      D (m)
 * @param thickness          t (m)
 * @param area               A (m²)
 * @param secondMoment       I (m⁴)
 * @param radiusOfGyration   i = √(I/A) (m)
 * @param massPerMetre       (kg/m), as tabulated (7850 kg/m³ × A)
 * @param compressionClass   cross-section class in compression for S355 (EN 1993-1-1 Table 5.2);
 *                           class 4 sections are not handled by {@link MemberChecks}
 */
public record ChsSection(String designation, double outerDiameter, double thickness, double area,
                         double secondMoment, double radiusOfGyration, double massPerMetre,
                         int compressionClass) {

    public ChsSection {
        if (designation == null || designation.isBlank()) throw new IllegalArgumentException("designation is required");
        for (double v : new double[] {outerDiameter, thickness, area, secondMoment, radiusOfGyration, massPerMetre}) {
            if (!(v > 0) || !Double.isFinite(v)) throw new IllegalArgumentException(designation + ": section properties must be positive and finite");
        }
        if (2 * thickness >= outerDiameter) throw new IllegalArgumentException(designation + ": wall thickness must be below half the diameter");
        if (compressionClass < 1 || compressionClass > 4) throw new IllegalArgumentException(designation + ": class must be 1..4");
    }

    /** A section from its nominal dimensions by the EN 10210-2 Annex A formulae (A = πt(D−t), I = π(D⁴−(D−2t)⁴)/64). */
    public static ChsSection fromDimensions(String designation, double outerDiameter, double thickness, double density, int compressionClass) {
        double a = Math.PI * thickness * (outerDiameter - thickness);
        double din = outerDiameter - 2 * thickness;
        double i = Math.PI * (Math.pow(outerDiameter, 4) - Math.pow(din, 4)) / 64.0;
        return new ChsSection(designation, outerDiameter, thickness, a, i, Math.sqrt(i / a), density * a, compressionClass);
    }
}
