package org.phaseframe.sim;

import java.util.ArrayList;
import java.util.List;
import org.phaseframe.geom.Progress;

/**
 * Freeze-thaw optimisation (thesis chapter 5): iterations of liquid → solid → liquid that move
 * particle density towards highly strained zones.
 *
 * <p>After each solid, every particle's summed absolute member strain s_i becomes a relative force
 * factor (Equation 2) {@code f_i = 2(1 − (s_i − s_min)/(s_max − s_min))}, in [0, 2]; it is averaged
 * with the factors of its connected particles (Equation 3) {@code (f_i + Σ f_j)/(n + 1)}, and raised to
 * the forceFactorPower. In the following liquid, each pair's force is scaled by the mean of the two
 * factors, so strained zones repel less and grow denser. Positions are stored at the freeze and
 * restored at the thaw (the solid deflects out of the volume). Supports may be re-selected before
 * every freeze by a {@link SupportSelector}, as in the thesis's cantilever tests.
 */
public final class FreezeThaw {

    /** Chooses which particles are supports before a freeze (e.g. those near a support plane). */
    @FunctionalInterface
    public interface SupportSelector {
        /** Sets {@code particles.support} (and {@code fixed} for liquid-only fixing) as wanted. */
        void select(Particles particles);
    }

    /**
     * Where the strains of Equation 2 come from. Called once per iteration in the solid state, after
     * the solid has run, with the springs of the freeze; writes each particle's summed absolute
     * member strain (dimensionless) into {@code dest} (length ≥ the particle count). Particles
     * without members are ignored by Equation 2 whatever is written for them.
     */
    @FunctionalInterface
    public interface StrainSource {
        void particleStrains(Simulation sim, int iteration, double[] dest);

        /** The spring model's strains (thesis): {@link Simulation#particleStrains()}. */
        StrainSource SPRINGS = (sim, iteration, dest) -> System.arraycopy(sim.particleStrains(), 0, dest, 0, sim.particles().size());
    }

    /** Per-iteration record: the solid's maximum and summed node deflection (m). */
    public record Iteration(int iteration, double maxDeflection, double sumDeflection, long liquidSteps, long solidSteps) {}

    private FreezeThaw() {}

    /**
     * Applies Equations 2 and 3 and the power to the particles' force factors, from the strains of
     * the current solid of {@code sim}. Particles without members keep factor 1.
     */
    public static void updateForceFactors(Simulation sim, double forceFactorPower) {
        updateForceFactors(sim, sim.particleStrains(), forceFactorPower);
    }

    /**
     * Applies Equations 2 and 3 and the power to the particles' force factors from the given
     * per-particle summed absolute strains {@code s} (length ≥ particle count), with the
     * connectivity of the current solid's springs. Particles without springs keep factor 1.
     */
    public static void updateForceFactors(Simulation sim, double[] s, double forceFactorPower) {
        if (!(forceFactorPower > 0) || !Double.isFinite(forceFactorPower)) throw new IllegalArgumentException("forceFactorPower must be positive, got " + forceFactorPower);
        if (sim.state() != State.SOLID) throw new IllegalStateException("force factors come from a solid");
        Particles p = sim.particles();
        int n = p.size();
        if (s.length < n) throw new IllegalArgumentException("need a strain per particle: " + s.length + " < " + n);
        int[] springs = sim.springs();
        int sc = sim.springCount();
        int[] degree = new int[n];
        for (int k = 0; k < sc; k++) {
            degree[springs[2 * k]]++;
            degree[springs[2 * k + 1]]++;
        }
        double min = Double.POSITIVE_INFINITY, max = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < n; i++) {
            if (degree[i] == 0) continue;
            min = Math.min(min, s[i]);
            max = Math.max(max, s[i]);
        }
        double[] rel = new double[n];
        for (int i = 0; i < n; i++) {
            if (degree[i] == 0 || !(max > min)) rel[i] = 1;
            else rel[i] = 2 * (1 - (s[i] - min) / (max - min));
        }
        double[] sum = rel.clone();
        for (int k = 0; k < sc; k++) {
            int i = springs[2 * k], j = springs[2 * k + 1];
            sum[i] += rel[j];
            sum[j] += rel[i];
        }
        for (int i = 0; i < n; i++) {
            double avg = sum[i] / (degree[i] + 1);
            p.forceFactor[i] = Math.pow(avg, forceFactorPower);
        }
    }

    /**
     * Runs {@code iterations} freeze-thaw iterations from the current liquid: each settles the liquid
     * (at most {@code liquidSteps}), re-selects supports, freezes, settles the solid (at most
     * {@code solidSteps}), records its deflections, updates the force factors and thaws. Ends in the
     * solid of the last iteration. Returns one record per iteration.
     */
    public static List<Iteration> run(Simulation sim, int iterations, long liquidSteps, long solidSteps, double forceFactorPower,
                                      SupportSelector supports, Progress progress) {
        return run(sim, iterations, liquidSteps, solidSteps, forceFactorPower, supports, StrainSource.SPRINGS, null, progress);
    }

    /**
     * As {@link #run(Simulation, int, long, long, double, SupportSelector, Progress)} with the strains
     * of Equation 2 from {@code strains}, asked once per iteration after the solid (which may run
     * zero steps when the strains do not come from the springs). The last iteration's strains are
     * asked for too (its record is complete), though no liquid follows.
     */
    public static List<Iteration> run(Simulation sim, int iterations, long liquidSteps, long solidSteps, double forceFactorPower,
                                      SupportSelector supports, StrainSource strains, Progress progress) {
        return run(sim, iterations, liquidSteps, solidSteps, forceFactorPower, supports, strains, null, progress);
    }

    /**
     * As {@link #run(Simulation, int, long, long, double, SupportSelector, StrainSource, Progress)},
     * with {@code optimiser} (may be null) run on every settled liquid before the supports are
     * selected and the liquid freezes, so every frozen frame is free of its slivers.
     */
    public static List<Iteration> run(Simulation sim, int iterations, long liquidSteps, long solidSteps, double forceFactorPower,
                                      SupportSelector supports, StrainSource strains, FrameOptimiser optimiser, Progress progress) {
        if (!(forceFactorPower > 0) || !Double.isFinite(forceFactorPower)) throw new IllegalArgumentException("forceFactorPower must be positive, got " + forceFactorPower);
        List<Iteration> out = new ArrayList<>();
        for (int it = 1; it <= iterations; it++) {
            if (sim.state() != State.LIQUID) sim.setState(State.LIQUID);
            long ls = sim.runUntilSettled(liquidSteps, Progress.NONE);
            if (optimiser != null) optimiser.run(sim, Progress.NONE);
            if (supports != null) supports.select(sim.particles());
            sim.freeze();
            long ss = sim.runUntilSettled(solidSteps, Progress.NONE);
            out.add(new Iteration(it, sim.maxDeflection(), sim.sumDeflection(), ls, ss));
            double[] s = new double[sim.particles().size()];
            strains.particleStrains(sim, it, s);
            if (!progress.update(it, iterations)) break;
            if (it < iterations) {
                updateForceFactors(sim, s, forceFactorPower);
                sim.thaw();
            }
        }
        return out;
    }
}
