package org.phaseframe.sim.force;

/**
 * The six repulsive force–distance laws of the thesis (Figure 27, "Inter-particle forces –
 * liquid"). Each maps a dimensionless distance x (the distance between two particles over the
 * scene's particle spacing) to a dimensionless force magnitude; none attracts.
 *
 * <p>Force 1 is linear and vanishes beyond x = 1; the power laws never vanish. Below the cut-off
 * the distance is clamped (the thesis's cut-off for very small distances), so magnitudes stay finite.
 */
public enum ForceLaw {
    /** Force 1: y = 1 − x (zero for x ≥ 1). */
    LINEAR(1, "1-x"),
    /** Force 2: y = 1/x. */
    INVERSE(2, "1/x"),
    /** Force 3: y = 1/x². */
    INVERSE_SQUARE(3, "1/x^2"),
    /** Force 4: y = 1/x³. */
    INVERSE_CUBE(4, "1/x^3"),
    /** Force 5: y = 1/x⁴. */
    INVERSE_FOURTH(5, "1/x^4"),
    /** Force 6: y = 1/x⁶. */
    INVERSE_SIXTH(6, "1/x^6");

    /** The thesis's number for the law (1..6). */
    public final int number;
    /** The law as written in the thesis. */
    public final String formula;

    ForceLaw(int number, String formula) {
        this.number = number;
        this.formula = formula;
    }

    /** Magnitude at dimensionless distance {@code x}, with x clamped below at {@code cutoff} (> 0). */
    public double magnitude(double x, double cutoff) {
        double u = Math.max(x, cutoff);
        switch (this) {
            case LINEAR: return u >= 1 ? 0 : 1 - u;
            case INVERSE: return 1 / u;
            case INVERSE_SQUARE: return 1 / (u * u);
            case INVERSE_CUBE: return 1 / (u * u * u);
            case INVERSE_FOURTH: { double u2 = u * u; return 1 / (u2 * u2); }
            default: { double u3 = u * u * u; return 1 / (u3 * u3); }
        }
    }

    /** The law with thesis number {@code n} (1..6); IllegalArgumentException otherwise. */
    public static ForceLaw byNumber(int n) {
        for (ForceLaw f : values()) if (f.number == n) return f;
        throw new IllegalArgumentException("force law must be 1 to 6, got " + n);
    }
}
