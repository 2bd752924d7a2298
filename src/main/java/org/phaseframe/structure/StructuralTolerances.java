package org.phaseframe.structure;

import org.phaseframe.geom.Tolerances;

/**
 * The tolerances of structural analysis, derived from the one scene-scale {@link Tolerances}
 * policy. Every epsilon the structure package uses lives here. Immutable, thread-safe.
 *
 * @param geometry       the scene tolerances; a member shorter than {@code geometry.weld()} is
 *                       zero-length (in the frame's length unit)
 * @param pivotRelative  a Cholesky pivot {@code d_jj} with {@code d_jj <= pivotRelative * K_jj}
 *                       (the pivot against the original diagonal entry of the same unknown) marks
 *                       a mechanism or rigid-body mode at that unknown. Round-off leaves pivots of
 *                       a true mechanism near 1e-16·K_jj; stiff-but-stable frames with member
 *                       stiffness ratios up to 1e6 keep pivots above 1e-7·K_jj.
 * @param coplanarRelative a node whose active members (with its supported axes) span less than
 *                       three dimensions is free to move; the test is {@code det(M) <=
 *                       coplanarRelative * (tr M / 3)^3} with {@code M = Σ d dᵀ} over unit member
 *                       directions and supported axes (1 for three orthogonal members)
 * @param residualRelative largest accepted backward error ‖K u − f‖∞ / (‖K‖∞‖u‖∞ + ‖f‖∞) of a
 *                       solve (after one step of iterative refinement)
 */
public record StructuralTolerances(Tolerances geometry, double pivotRelative, double coplanarRelative,
                                   double residualRelative) {

    /** Default relative pivot threshold (see the record doc). */
    public static final double PIVOT_RELATIVE = 1e-10;
    /** Default coplanarity threshold: about a 0.06° out-of-plane angle between members. */
    public static final double COPLANAR_RELATIVE = 1e-6;
    /**
     * A node takes part in a mechanism mode (a null vector of K from the factor, scaled to a largest
     * component of 1) when its displacement there exceeds this: far above the factor's round-off
     * (about {@link #PIVOT_RELATIVE}), far below any real motion of the mode.
     */
    public static final double MODE_NODE_RELATIVE = 1e-6;
    /** Default accepted backward error of a solve. */
    public static final double RESIDUAL_RELATIVE = 1e-9;

    public StructuralTolerances {
        if (geometry == null) throw new IllegalArgumentException("geometry tolerances are required");
        if (!(pivotRelative > 0 && pivotRelative < 1)) throw new IllegalArgumentException("pivotRelative must be in (0,1), got " + pivotRelative);
        if (!(coplanarRelative > 0 && coplanarRelative < 1)) throw new IllegalArgumentException("coplanarRelative must be in (0,1), got " + coplanarRelative);
        if (!(residualRelative > 0 && residualRelative < 1)) throw new IllegalArgumentException("residualRelative must be in (0,1), got " + residualRelative);
    }

    /** The defaults for a frame whose bounding-box diagonal is {@code diagonal} (its length unit). */
    public static StructuralTolerances forScale(double diagonal) {
        return new StructuralTolerances(Tolerances.forScale(diagonal), PIVOT_RELATIVE, COPLANAR_RELATIVE, RESIDUAL_RELATIVE);
    }
}
