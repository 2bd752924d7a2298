package org.phaseframe.structure;

/**
 * EN 1993-1-1 resistance checks of pin-jointed steel members under axial force. SI units (N, m,
 * Pa). Stateless, thread-safe.
 *
 * <ul>
 * <li>Tension (6.2.3): {@code N_t,Rd = A f_y / γ_M0}.
 * <li>Compression with flexural buckling (6.3.1): {@code N_cr = π² E I / L_cr²},
 *     {@code λ̄ = √(A f_y / N_cr)}, {@code Φ = ½[1 + α(λ̄ − 0.2) + λ̄²]},
 *     {@code χ = min(1, 1/(Φ + √(Φ² − λ̄²)))}, {@code N_b,Rd = χ A f_y / γ_M1}; hot-finished hollow
 *     sections use curve a ({@code α = 0.21}, Table 6.2); the buckling length of a truss member is
 *     its node-to-node length.
 * <li>Utilisation: {@code N/N_t,Rd} in tension, {@code |N|/N_b,Rd} in compression; at most 1 passes.
 * </ul>
 * Cross-section classes 1–3 only (the bundled S355 list has no class 4 section; class 4 would need
 * effective areas, EN 1993-1-6, and is reported by the analysis as a warning). Area-only members
 * (no section, so no second moment of area) are checked for yield ({@code A f_y / γ_M0}) in both
 * tension and compression, without buckling.
 */
public final class MemberChecks {

    /** Partial factor for cross-section resistance (EN 1993-1-1 6.1, recommended value). */
    public static final double GAMMA_M0 = 1.0;
    /** Partial factor for member buckling resistance (EN 1993-1-1 6.1, recommended value). */
    public static final double GAMMA_M1 = 1.0;
    /** Imperfection factor of buckling curve a (EN 1993-1-1 Table 6.1). */
    public static final double ALPHA_CURVE_A = 0.21;

    private MemberChecks() {}

    /** {@code N_t,Rd = A f_y / γ_M0} (N). */
    public static double tensionResistance(double area, double yieldStrength) {
        return area * yieldStrength / GAMMA_M0;
    }

    /** Non-dimensional slenderness {@code λ̄ = √(A f_y / N_cr)}, {@code N_cr = π² E I / L²}. */
    public static double relativeSlenderness(ChsSection s, double bucklingLength, Material m) {
        double ncr = Math.PI * Math.PI * m.youngsModulus() * s.secondMoment() / (bucklingLength * bucklingLength);
        return Math.sqrt(s.area() * m.yieldStrength() / ncr);
    }

    /** The flexural buckling reduction factor χ for imperfection factor {@code alpha}. */
    public static double bucklingReduction(ChsSection s, double bucklingLength, Material m, double alpha) {
        double lambda = relativeSlenderness(s, bucklingLength, m);
        double phi = 0.5 * (1 + alpha * (lambda - 0.2) + lambda * lambda);
        double chi = 1.0 / (phi + Math.sqrt(phi * phi - lambda * lambda));
        return Math.min(1.0, chi);
    }

    /** {@code N_b,Rd = χ A f_y / γ_M1} (N) on curve a. */
    public static double compressionResistance(ChsSection s, double bucklingLength, Material m) {
        return bucklingReduction(s, bucklingLength, m, ALPHA_CURVE_A) * s.area() * m.yieldStrength() / GAMMA_M1;
    }

    /**
     * Per-member resistances of a frame: {@code dest[2e]} = tension, {@code dest[2e+1]} =
     * compression resistance (both positive, N). Sections where given, else the analysis area
     * (yield only). Hidden members get infinite resistance (they carry nothing).
     */
    public static void resistances(Frame frame, double[] dest) {
        Material m = frame.material();
        for (int e = 0; e < frame.memberCount(); e++) {
            if (frame.hidden(e)) {
                dest[2 * e] = Double.POSITIVE_INFINITY;
                dest[2 * e + 1] = Double.POSITIVE_INFINITY;
                continue;
            }
            ChsSection s = frame.section(e);
            if (s != null) {
                dest[2 * e] = tensionResistance(s.area(), m.yieldStrength());
                dest[2 * e + 1] = compressionResistance(s, frame.length(e), m);
            } else {
                dest[2 * e] = tensionResistance(frame.area(e), m.yieldStrength());
                dest[2 * e + 1] = dest[2 * e];
            }
        }
    }

    /** Utilisation of each member from axial forces and {@link #resistances}; returns the largest (0 if none). */
    public static double utilisation(double[] axial, double[] resistances, double[] dest) {
        double max = 0;
        for (int e = 0; e < axial.length; e++) {
            double n = axial[e];
            double u = n >= 0 ? n / resistances[2 * e] : -n / resistances[2 * e + 1];
            dest[e] = u;
            if (u > max) max = u;
        }
        return max;
    }
}
