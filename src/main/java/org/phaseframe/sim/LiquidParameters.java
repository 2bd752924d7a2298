package org.phaseframe.sim;

import org.phaseframe.sim.force.ForceLaw;

/**
 * Parameters of the liquid state (thesis "Inter particle connectivity", "Boundary force
 * reduction", "Inter-particle forces – liquid"), checked when set. All are scale-free: distances
 * are measured in units of the scene's particle spacing ℓ (see {@link Simulation#spacing()}).
 *
 * @param forceLaw          one of the six repulsion laws of Figure 27
 * @param forceFactor       force factor (dimensionless, > 0): the repulsive acceleration between two
 *                          particles is {@code forceFactor · ℓ/dt² · law(d_eff/ℓ) · (f_i + f_j)/2},
 *                          f being each particle's relative force factor
 * @param influenceSteps    k: particles within k steps through the Delaunay edges repel (1..4)
 * @param boundaryReduction reduction factor for connections through the boundary (≥ 1): the part of a
 *                          connection outside the volume counts this many times, giving a longer
 *                          effective distance d_eff and a gentler force (Figure 24); 1 ignores the boundary
 * @param cutoff            distances below {@code cutoff·ℓ} count as {@code cutoff·ℓ} (> 0)
 * @param temperature       residual Brownian temperature at the start of the liquid (m/s²), ≥ 0
 * @param cooling           factor applied to the residual temperature every step, in [0, 1]
 * @param damping           fraction of velocity lost per step, in [0, 1)
 * @param settle            settling criterion: the liquid is settled when the mean particle displacement
 *                          per step falls below {@code settle·ℓ} (> 0)
 */
public record LiquidParameters(ForceLaw forceLaw, double forceFactor, int influenceSteps, double boundaryReduction,
                               double cutoff, double temperature, double cooling, double damping, double settle) {

    public LiquidParameters {
        if (forceLaw == null) throw new IllegalArgumentException("force law is required");
        if (!(forceFactor > 0) || !Double.isFinite(forceFactor)) throw new IllegalArgumentException("force factor must be positive, got " + forceFactor);
        if (influenceSteps < 1 || influenceSteps > 4) throw new IllegalArgumentException("influence steps must be 1 to 4, got " + influenceSteps);
        if (!(boundaryReduction >= 1) || !Double.isFinite(boundaryReduction)) throw new IllegalArgumentException("boundary force reduction must be ≥ 1, got " + boundaryReduction);
        if (!(cutoff > 0 && cutoff < 1)) throw new IllegalArgumentException("cut-off must be in (0, 1), got " + cutoff);
        if (!(temperature >= 0) || !Double.isFinite(temperature)) throw new IllegalArgumentException("temperature must be ≥ 0, got " + temperature);
        if (!(cooling >= 0 && cooling <= 1)) throw new IllegalArgumentException("cooling must be in [0, 1], got " + cooling);
        if (!(damping >= 0 && damping < 1)) throw new IllegalArgumentException("damping must be in [0, 1), got " + damping);
        if (!(settle > 0) || !Double.isFinite(settle)) throw new IllegalArgumentException("settling criterion must be positive, got " + settle);
    }

    /** Defaults: force 5 (1/x⁴, the thesis's best), two steps of influence. */
    public static LiquidParameters defaults() {
        return new LiquidParameters(ForceLaw.INVERSE_FOURTH, 0.002, 2, 2.0, 0.2, 0, 0.99, 0.2, 2e-3);
    }

    public LiquidParameters withForceLaw(ForceLaw l) { return new LiquidParameters(l, forceFactor, influenceSteps, boundaryReduction, cutoff, temperature, cooling, damping, settle); }

    public LiquidParameters withForceFactor(double f) { return new LiquidParameters(forceLaw, f, influenceSteps, boundaryReduction, cutoff, temperature, cooling, damping, settle); }

    public LiquidParameters withInfluenceSteps(int k) { return new LiquidParameters(forceLaw, forceFactor, k, boundaryReduction, cutoff, temperature, cooling, damping, settle); }

    public LiquidParameters withBoundaryReduction(double r) { return new LiquidParameters(forceLaw, forceFactor, influenceSteps, r, cutoff, temperature, cooling, damping, settle); }

    public LiquidParameters withTemperature(double t) { return new LiquidParameters(forceLaw, forceFactor, influenceSteps, boundaryReduction, cutoff, t, cooling, damping, settle); }

    public LiquidParameters withDamping(double d) { return new LiquidParameters(forceLaw, forceFactor, influenceSteps, boundaryReduction, cutoff, temperature, cooling, d, settle); }

    public LiquidParameters withCutoff(double c) { return new LiquidParameters(forceLaw, forceFactor, influenceSteps, boundaryReduction, c, temperature, cooling, damping, settle); }

    public LiquidParameters withCooling(double c) { return new LiquidParameters(forceLaw, forceFactor, influenceSteps, boundaryReduction, cutoff, temperature, c, damping, settle); }

    public LiquidParameters withSettle(double s) { return new LiquidParameters(forceLaw, forceFactor, influenceSteps, boundaryReduction, cutoff, temperature, cooling, damping, s); }
}
