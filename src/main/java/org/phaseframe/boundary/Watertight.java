package org.phaseframe.boundary;

/**
 * Arithmetic shared by the watertight segment-triangle tests of the BVH leaves, the grid walk
 * and the containment ray cast (Woop, Benthin and Wald 2013, JCGT 2(1)): the floating-point
 * filter of a 2x2 determinant and its exact-sign fallback. Stateless.
 */
final class Watertight {

    static final double U = 0x1p-53;
    /** Filter for a*b - c*d: the float result has the exact sign when |r| > ERR_DET2 (|ab|+|cd|). */
    static final double ERR_DET2 = 4 * U;
    /** Relative bound under which the along-ray depth of a crossing counts as "on the face plane". */
    static final double ERR_DEPTH = 64 * U;

    private Watertight() {}

    /** a*b - c*d with an exactly correct sign (Kahan's algorithm; relative error <= 2u). */
    static double det2(double a, double b, double c, double d) {
        double w = c * d;
        double e = Math.fma(-c, d, w);
        double f = Math.fma(a, b, -w);
        return f + e;
    }

    static double clamp01(double t) {
        return t < 0 ? 0 : (t > 1 ? 1 : t);
    }
}
