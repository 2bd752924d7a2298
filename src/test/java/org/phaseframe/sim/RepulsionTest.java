package org.phaseframe.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.delaunay.Delaunay;
import org.phaseframe.geom.Progress;
import org.phaseframe.io.VolumeLoader;

/**
 * The liquid's repulsion (pair list, distance filter, crossing cache, grid-walk outside lengths)
 * against a plain reference: every pair within k steps of the tetrahedralisation found by its own
 * breadth-first search over the tetrahedra, the outside length of every pair from two uncached
 * {@link Boundary#firstHit} queries (no distance filter), and the forces summed pair by pair.
 */
class RepulsionTest {

    /**
     * Agreement per force component, relative to the sum of the magnitudes of its terms. The two
     * computations differ only in summation order (about 80 terms per particle): reordering n
     * terms moves a sum by at most about n·2^-53 of the sum of their magnitudes (≈ 1e-14 here),
     * so 1e-12 leaves a wide margin yet catches any pair missed, doubled or given a wrong length
     * (one pair is at least about 1e-3 of the sum).
     */
    private static final double REL = 1e-12;

    @ParameterizedTest
    @ValueSource(ints = {1, 2, 3})
    void matchesPlainReferenceOnFixedSeedLiquid(int k) throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.load(Path.of("resources/meshes/bunny.obj"), false);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Rng rng = new Rng(77);
        int n = 1500;
        Particles p = new Particles(n);
        Emitter.defaultFor(b, v.mesh().bounds(), v.report().volume(), rng).emit(n, p, b, rng);
        Simulation sim = new Simulation(b, p, GasParameters.defaults(v.report().volume()), rng, v.report().volume());
        sim.setLiquid(sim.liquid().withInfluenceSteps(k));
        sim.run(1000, Progress.NONE);
        sim.setState(State.LIQUID);
        sim.run(30, Progress.NONE); // particles pressed against the surface, many connections through it
        sim.particlesChanged(); // empty crossing cache, fresh surface distances: every length exact
        assertTrue(sim.updateTopology());
        for (int i = 0; i < n; i++) p.fx[i] = p.fy[i] = p.fz[i] = 0;
        sim.repulsion();

        double[] rx = new double[n], ry = new double[n], rz = new double[n];
        double[] ax = new double[n], ay = new double[n], az = new double[n]; // sums of |terms|
        List<TreeSet<Integer>> adj = adjacency(sim.delaunay(), n);
        LiquidParameters lq = sim.liquid();
        double ell = sim.spacing(), dt0 = sim.gas().timeStep();
        double scale = lq.forceFactor() * ell / (dt0 * dt0), extra = lq.boundaryReduction() - 1;
        double[] h1 = new double[4], h2 = new double[4];
        int crossing = 0, pairs = 0;
        for (int i = 0; i < n; i++) {
            for (int j : within(adj, i, k)) {
                if (j <= i) continue;
                pairs++;
                double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
                double d = Math.sqrt(dx * dx + dy * dy + dz * dz);
                double out = 0;
                if (b.firstHit(p.x[i], p.y[i], p.z[i], p.x[j], p.y[j], p.z[j], h1) >= 0) {
                    double tEnter = b.firstHit(p.x[j], p.y[j], p.z[j], p.x[i], p.y[i], p.z[i], h2) >= 0 ? h2[0] : 0;
                    out = Math.max(0, 1 - h1[0] - tEnter) * d;
                }
                if (out > 0) crossing++;
                double eff = d + extra * out;
                double s = scale * lq.forceLaw().magnitude(eff / ell, lq.cutoff()) * 0.5 * (p.forceFactor[i] + p.forceFactor[j]) / d;
                rx[i] += s * dx; rx[j] -= s * dx; ax[i] += Math.abs(s * dx); ax[j] += Math.abs(s * dx);
                ry[i] += s * dy; ry[j] -= s * dy; ay[i] += Math.abs(s * dy); ay[j] += Math.abs(s * dy);
                rz[i] += s * dz; rz[j] -= s * dz; az[i] += Math.abs(s * dz); az[j] += Math.abs(s * dz);
            }
        }
        assertTrue(crossing > pairs / 100, "too few connections through the boundary to be a test: " + crossing + " of " + pairs);
        assertTrue(sim.crossingTests() > 0);
        for (int i = 0; i < n; i++) {
            assertEquals(rx[i], p.fx[i], REL * ax[i] + Double.MIN_VALUE, "fx of particle " + i);
            assertEquals(ry[i], p.fy[i], REL * ay[i] + Double.MIN_VALUE, "fy of particle " + i);
            assertEquals(rz[i], p.fz[i], REL * az[i] + Double.MIN_VALUE, "fz of particle " + i);
        }
    }

    /**
     * Two identical liquids in the bunny (1,200 particles, seed {@code seed}, 800 gas steps), the
     * first reading the crossing cache's carried copies, the second probing the table for every pair.
     */
    private static Simulation[] twinLiquids(long seed) throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.load(Path.of("resources/meshes/bunny.obj"), false);
        Simulation[] sims = new Simulation[2];
        for (int r = 0; r < 2; r++) {
            Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
            Rng rng = new Rng(seed);
            Particles p = new Particles(1200);
            Emitter.defaultFor(b, v.mesh().bounds(), v.report().volume(), rng).emit(1200, p, b, rng);
            sims[r] = new Simulation(b, p, GasParameters.defaults(v.report().volume()), rng, v.report().volume());
            sims[r].pairMemo = r == 0;
            sims[r].run(800, Progress.NONE);
            sims[r].setState(State.LIQUID);
        }
        return sims;
    }

    /**
     * The copies of the crossing cache's entries carried along the pair list give exactly the
     * table's answers: two runs from one seed, one probing the table for every pair, stay equal
     * bit for bit, with the same exact tests and cache hits, across steps, a cache clear and
     * deleted particles.
     */
    @Test
    void carriedCacheEntriesChangeNothing() throws Exception {
        Simulation[] sims = twinLiquids(91);
        for (int s = 0; s < 60; s++) {
            if (s == 25) for (Simulation sim : sims) sim.particlesChanged();
            if (s == 40) for (Simulation sim : sims) sim.deleteRandom(30);
            for (Simulation sim : sims) sim.step();
            SimulationState a = sims[0].exportState(), c = sims[1].exportState();
            assertEquals(c.crossingTests, a.crossingTests, "exact tests after step " + s);
            assertEquals(c.cacheHits, a.cacheHits, "cache hits after step " + s);
            assertEquals(c.cacheMisses, a.cacheMisses, "cache misses after step " + s);
            Particles p = sims[0].particles(), q = sims[1].particles();
            for (int i = 0; i < p.size(); i++) {
                assertEquals(q.x[i], p.x[i], 0.0, "x of particle " + i + " after step " + s);
                assertEquals(q.y[i], p.y[i], 0.0);
                assertEquals(q.z[i], p.z[i], 0.0);
            }
        }
        SimulationState a = sims[0].exportState();
        assertTrue(a.cacheHits > 100_000 && a.crossingTests > 10_000, "the cache must be exercised: " + a.cacheHits + " hits, " + a.crossingTests + " exact tests");
    }

    /**
     * The dirty copies (stale entries recomputed and kept in the copies only, written back to the
     * table when the pair leaves the copies) change nothing: without exporting between steps (an
     * export writes every dirty copy back), a run with the copies and one probing the table for
     * every pair stay equal bit for bit across steps, a cache clear, deleted particles and two
     * steps without the boundary force reduction; at the end their exported tables (slots, keys,
     * values, odometer sums, hits and misses) are identical.
     */
    @Test
    void writtenBackCopiesChangeNothing() throws Exception {
        Simulation[] sims = twinLiquids(93);
        LiquidParameters defaults = sims[0].liquid();
        long writeBacksBeforeOff = 0;
        for (int s = 0; s < 70; s++) {
            if (s == 20) for (Simulation sim : sims) sim.particlesChanged();
            if (s == 35) for (Simulation sim : sims) sim.deleteRandom(25);
            if (s == 50) writeBacksBeforeOff = sims[0].writeBacks;
            if (s == 50) for (Simulation sim : sims) sim.setLiquid(defaults.withBoundaryReduction(1));
            if (s == 52) for (Simulation sim : sims) sim.setLiquid(defaults);
            for (Simulation sim : sims) sim.step();
            Particles p = sims[0].particles(), q = sims[1].particles();
            assertEquals(q.size(), p.size());
            for (int i = 0; i < p.size(); i++) {
                assertEquals(q.x[i], p.x[i], 0.0, "x of particle " + i + " after step " + s);
                assertEquals(q.y[i], p.y[i], 0.0, "y of particle " + i + " after step " + s);
                assertEquals(q.z[i], p.z[i], 0.0, "z of particle " + i + " after step " + s);
            }
            assertEquals(sims[1].crossingTests(), sims[0].crossingTests(), "exact tests after step " + s);
        }
        assertTrue(writeBacksBeforeOff > 1000, "dirty copies must be written back as pairs leave the copies: " + writeBacksBeforeOff);
        assertTrue(sims[0].writeBacks > writeBacksBeforeOff, "the step without the reduction writes the dirty copies back");
        assertEquals(0, sims[1].writeBacks, "the reference keeps no copies");
        SimulationState a = sims[0].exportState(), c = sims[1].exportState();
        assertEquals(c.cacheHits, a.cacheHits);
        assertEquals(c.cacheMisses, a.cacheMisses);
        assertEquals(c.cacheCapacity, a.cacheCapacity);
        assertTrue(a.cacheSlots.length > 10_000, "the table must be exercised: " + a.cacheSlots.length + " entries");
        assertArrayEquals(c.cacheSlots, a.cacheSlots);
        assertArrayEquals(c.cacheKeys, a.cacheKeys);
        assertArrayEquals(c.cacheValues, a.cacheValues);
        assertArrayEquals(c.cacheOdometers, a.cacheOdometers);
    }

    /** Edge neighbours from the tetrahedra. */
    private static List<TreeSet<Integer>> adjacency(Delaunay d, int n) {
        List<TreeSet<Integer>> adj = new ArrayList<>();
        for (int i = 0; i < n; i++) adj.add(new TreeSet<>());
        int[] t = d.tetrahedra();
        for (int s = 0; s < d.tetrahedronCount(); s++) {
            for (int a = 0; a < 4; a++) {
                for (int c = 0; c < 4; c++) if (a != c) adj.get(t[4 * s + a]).add(t[4 * s + c]);
            }
        }
        return adj;
    }

    /** Points within k edges of i (excluding i), by breadth-first search. */
    private static TreeSet<Integer> within(List<TreeSet<Integer>> adj, int i, int k) {
        TreeSet<Integer> seen = new TreeSet<>(), ring = new TreeSet<>();
        seen.add(i);
        ring.add(i);
        for (int step = 0; step < k; step++) {
            TreeSet<Integer> next = new TreeSet<>();
            for (int u : ring) for (int w : adj.get(u)) if (seen.add(w)) next.add(w);
            ring = next;
        }
        seen.remove(i);
        return seen;
    }
}
