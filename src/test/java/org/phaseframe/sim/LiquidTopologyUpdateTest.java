package org.phaseframe.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.delaunay.Delaunay;
import org.phaseframe.delaunay.DelaunayChecker;
import org.phaseframe.geom.Progress;
import org.phaseframe.io.VolumeLoader;

/**
 * The liquid's tetrahedralisation, repaired every step by {@link Delaunay#update}, is on real
 * liquid trajectories exactly the fresh build of the moved particles (same tetrahedra and hull
 * faces), valid by the exact checker, and mostly obtained without a rebuild.
 */
class LiquidTopologyUpdateTest {

    private static Set<String> tetSet(Delaunay d) {
        Set<String> s = new HashSet<>();
        int[] t = d.tetrahedra();
        for (int k = 0; k < d.tetrahedronCount(); k++) {
            int[] q = Arrays.copyOfRange(t, 4 * k, 4 * k + 4);
            Arrays.sort(q);
            s.add(Arrays.toString(q));
        }
        return s;
    }

    private static Set<String> hullSet(Delaunay d) {
        Set<String> s = new HashSet<>();
        int[] h = d.hullFaces();
        for (int f = 0; f < d.hullFaceCount(); f++) {
            int[] q = {h[3 * f], h[3 * f + 1], h[3 * f + 2]};
            Arrays.sort(q);
            s.add(Arrays.toString(q));
        }
        return s;
    }

    @ParameterizedTest
    @CsvSource({"sphere, 1500, 11", "bunny, 2500, 5"})
    void everyLiquidStepEqualsAFreshBuild(String mesh, int n, long seed) throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.load(Path.of("resources/meshes/" + mesh + ".obj"), false);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Rng rng = new Rng(seed);
        Particles p = new Particles(n);
        Emitter.defaultFor(b, v.mesh().bounds(), v.report().volume(), rng).emit(n, p, b, rng);
        Simulation sim = new Simulation(b, p, GasParameters.defaults(v.report().volume()), rng, v.report().volume());
        sim.run(1500, Progress.NONE);
        sim.setState(State.LIQUID);
        int spreading = 30, steps = 70;
        long repairedBefore = 0;
        Delaunay fresh = new Delaunay();
        for (int s = 0; s < steps; s++) {
            if (s == spreading) repairedBefore = sim.delaunay().updateStats().repaired();
            sim.step();
            assertTrue(sim.updateTopology());
            Delaunay d = sim.delaunay();
            fresh.build(Arrays.copyOf(d.points(), 3 * n), n);
            assertEquals(fresh.tetrahedronCount(), d.tetrahedronCount(), "step " + s);
            assertEquals(tetSet(fresh), tetSet(d), "step " + s);
            assertEquals(hullSet(fresh), hullSet(d), "step " + s);
            if (s % 10 == 0) {
                DelaunayChecker.Report r = DelaunayChecker.check(d, DelaunayChecker.Mode.LOCAL);
                assertTrue(r.valid(), r.toString());
            }
        }
        Delaunay.UpdateStats st = sim.delaunay().updateStats();
        // the first liquid steps spread the gas violently (many cells invert: rebuilds are
        // expected); after them the update must repair nearly every step
        long settled = st.repaired() - repairedBefore;
        System.out.println("[LiquidTopologyUpdateTest " + mesh + "] repaired after spreading " + settled + " of " + (steps - spreading));
        assertTrue(settled >= (steps - spreading) * 9 / 10, st.toString());
        System.out.println("[LiquidTopologyUpdateTest " + mesh + " n=" + n + "] " + st);
    }
}
