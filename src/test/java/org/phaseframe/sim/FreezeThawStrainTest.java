package org.phaseframe.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.geom.Progress;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.mesh.Primitives;

/** Equation 2 and 3 fed by a strain source other than the springs (the analysis-driven freeze-thaw). */
class FreezeThawStrainTest {

    /** Factors are products of a few sums and a power: equal to round-off. */
    private static final double TOL = 1e-12;

    private static Simulation liquid(int n, long seed) throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.judge(Primitives.box(0, 0, 0, 4, 1, 1), null, false);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Rng rng = new Rng(seed);
        double vol = v.report().volume();
        Particles p = new Particles(n);
        Emitter.defaultFor(b, v.mesh().bounds(), vol, rng).emit(n, p, b, rng);
        Simulation sim = new Simulation(b, p, GasParameters.defaults(vol), rng, vol);
        sim.run(600, Progress.NONE);
        sim.setState(State.LIQUID);
        sim.run(100, Progress.NONE);
        return sim;
    }

    /** Equations 2, 3 and the power by hand, over the springs of the current solid. */
    private static double[] expected(Simulation sim, double[] s, double power) {
        int n = sim.particles().size();
        int[] sp = sim.springs();
        int[] degree = new int[n];
        for (int k = 0; k < sim.springCount(); k++) {
            degree[sp[2 * k]]++;
            degree[sp[2 * k + 1]]++;
        }
        double min = Double.POSITIVE_INFINITY, max = -Double.MAX_VALUE;
        for (int i = 0; i < n; i++) if (degree[i] > 0) {
            min = Math.min(min, s[i]);
            max = Math.max(max, s[i]);
        }
        double[] eq2 = new double[n];
        for (int i = 0; i < n; i++) eq2[i] = degree[i] == 0 ? 1 : 2 * (1 - (s[i] - min) / (max - min));
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            double sum = eq2[i];
            for (int k = 0; k < sim.springCount(); k++) {
                if (sp[2 * k] == i) sum += eq2[sp[2 * k + 1]];
                if (sp[2 * k + 1] == i) sum += eq2[sp[2 * k]];
            }
            out[i] = Math.pow(sum / (degree[i] + 1), power);
        }
        return out;
    }

    @Test
    void aKnownStrainFieldGivesTheFactorsOfEquations2And3() throws Exception {
        Simulation sim = liquid(120, 5);
        sim.freeze();
        int n = sim.particles().size();
        // Strain rising along x: the particle at the largest x is the most strained (Eq. 2 factor 0).
        double[] s = new double[n];
        for (int i = 0; i < n; i++) s[i] = 1e-4 * sim.particles().x[i] * sim.particles().x[i];
        FreezeThaw.updateForceFactors(sim, s, 3);
        double[] want = expected(sim, s, 3);
        double lowX = 0, highX = 0;
        int nl = 0, nh = 0;
        for (int i = 0; i < n; i++) {
            assertEquals(want[i], sim.particles().forceFactor[i], TOL, "particle " + i);
            if (sim.particles().x[i] < 1) { lowX += sim.particles().forceFactor[i]; nl++; }
            if (sim.particles().x[i] > 3) { highX += sim.particles().forceFactor[i]; nh++; }
        }
        assertTrue(highX / nh < lowX / nl, "strained end repels less: " + highX / nh + " vs " + lowX / nl);
        assertThrows(IllegalArgumentException.class, () -> FreezeThaw.updateForceFactors(sim, new double[n - 1], 3));
    }

    @Test
    void runAsksTheSourceOnceAnIterationAndUsesItsStrains() throws Exception {
        Simulation sim = liquid(100, 7);
        List<Integer> asked = new ArrayList<>();
        FreezeThaw.SupportSelector ends = ps -> {
            for (int i = 0; i < ps.size(); i++) ps.support[i] = ps.x[i] < 0.3;
        };
        // The source runs in the solid (zero spring steps) and writes a strain field of its own.
        FreezeThaw.StrainSource source = (s, iteration, dest) -> {
            assertEquals(State.SOLID, s.state());
            asked.add(iteration);
            for (int i = 0; i < s.particles().size(); i++) dest[i] = Math.abs(s.particles().y[i] - 0.5) * iteration;
        };
        List<FreezeThaw.Iteration> its = FreezeThaw.run(sim, 3, 50, 0, 4, ends, source, Progress.NONE);
        assertEquals(3, its.size());
        assertEquals(List.of(1, 2, 3), asked);
        for (FreezeThaw.Iteration it : its) assertEquals(0, it.solidSteps());
        // After the run the simulation is in the third solid; the factors in force are those of iteration 2's
        // strains over iteration 2's springs, which we cannot re-read now; check instead that they are not
        // all 1 (the source changed them) and lie in [0, 2^4].
        boolean changed = false;
        for (int i = 0; i < sim.particles().size(); i++) {
            double f = sim.particles().forceFactor[i];
            assertTrue(f >= 0 && f <= 16, "factor " + f);
            changed |= Math.abs(f - 1) > 1e-6;
        }
        assertTrue(changed);
        // The spring source is the simulation's own particleStrains.
        double[] d = new double[sim.particles().size()];
        FreezeThaw.StrainSource.SPRINGS.particleStrains(sim, 1, d);
        assertEquals(java.util.Arrays.toString(java.util.Arrays.copyOf(sim.particleStrains(), d.length)), java.util.Arrays.toString(d));
    }
}
