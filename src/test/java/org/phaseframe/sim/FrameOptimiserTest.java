package org.phaseframe.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.delaunay.AdaptedFrame;
import org.phaseframe.delaunay.Delaunay;
import org.phaseframe.delaunay.FrameQuality;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.mesh.Primitives;

/**
 * The frame optimiser on constructed particle sets in a unit cube: a regular body-centred cubic
 * (BCC) lattice, whose Delaunay tetrahedra are all congruent and round (ρ ≈ 0.84), is left alone; a
 * sliver built into it is perturbed away; a jittered lattice is smoothed and stays inside.
 */
class FrameOptimiserTest {

    /** Cube lattice constant of the BCC sets (m), in a cube of side 1 m centred on the origin. */
    private static final double A = 0.14;

    /** Lattice cube corners per axis: the corners span [−0.42, 0.42] m. */
    private static final int CORNERS = 7;

    /** Round-off allowed for a vertex whose star is symmetric (m). */
    private static final double SYMMETRIC_TOL = 1e-12;

    private static Simulation cube(double[] points, boolean[] fixed) throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.judge(Primitives.cube(1), null, false);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Particles p = new Particles(points.length / 3);
        for (int i = 0; i < points.length / 3; i++) p.add(points[3 * i], points[3 * i + 1], points[3 * i + 2], fixed != null && fixed[i]);
        Simulation sim = new Simulation(b, p, GasParameters.defaults(v.report().volume()), new Rng(1), v.report().volume());
        sim.setFilter(0, 0.02);
        sim.setState(State.LIQUID);
        return sim;
    }

    /** BCC points: cube corners at multiples of A in [−0.42, 0.42]³ and the cube centres. */
    private static double[] bcc() {
        int c = CORNERS, b = CORNERS - 1;
        double[] out = new double[3 * (c * c * c + b * b * b)];
        int k = 0;
        double h = (c - 1) / 2.0;
        for (int i = 0; i < c; i++) for (int j = 0; j < c; j++) for (int l = 0; l < c; l++) {
            out[k++] = (i - h) * A;
            out[k++] = (j - h) * A;
            out[k++] = (l - h) * A;
        }
        for (int i = 0; i < b; i++) for (int j = 0; j < b; j++) for (int l = 0; l < b; l++) {
            out[k++] = (i + 0.5 - h) * A;
            out[k++] = (j + 0.5 - h) * A;
            out[k++] = (l + 0.5 - h) * A;
        }
        return out;
    }

    private static double minFrameRho(Simulation sim) {
        assertTrue(sim.updateFrame());
        Delaunay d = sim.delaunay();
        AdaptedFrame f = sim.frame();
        double[] p = d.points();
        int[] t = d.tetrahedra();
        double min = Double.POSITIVE_INFINITY;
        for (int s = 0; s < d.tetrahedronCount(); s++) {
            if (f.kept(s)) min = Math.min(min, FrameQuality.radiusRatio(p, t[4 * s], t[4 * s + 1], t[4 * s + 2], t[4 * s + 3]));
        }
        return min;
    }

    private static void assertInside(Simulation sim) {
        Particles p = sim.particles();
        for (int i = 0; i < p.size(); i++) assertTrue(sim.boundary().contains(p.x[i], p.y[i], p.z[i]), "particle " + i + " left the cube");
    }

    @Test
    void regularLatticeIsLeftAloneByThePerturbation() throws Exception {
        double[] pts = bcc();
        Simulation sim = cube(pts, null);
        assertTrue(minFrameRho(sim) >= FrameOptimiser.DEFAULT_SLIVER_RADIUS_RATIO, "the lattice must have no sliver to start with: " + minFrameRho(sim));
        FrameOptimiser.Result r = new FrameOptimiser(FrameOptimiser.Parameters.defaults().withSmoothingPasses(0)).run(sim, null);
        assertEquals(0, r.movesKept());
        assertEquals(0, r.movesUndone());
        Particles p = sim.particles();
        for (int i = 0; i < p.size(); i++) {
            assertEquals(pts[3 * i], p.x[i]);
            assertEquals(pts[3 * i + 1], p.y[i]);
            assertEquals(pts[3 * i + 2], p.z[i]);
        }
    }

    @Test
    void smoothingKeepsLatticePointsWithSymmetricStars() throws Exception {
        double[] pts = bcc();
        Simulation sim = cube(pts, null);
        new FrameOptimiser(FrameOptimiser.Parameters.defaults()).smoothingPass(sim);
        Particles p = sim.particles();
        int checked = 0;
        for (int i = 0; i < p.size(); i++) {
            double depth = Math.max(Math.abs(pts[3 * i]), Math.max(Math.abs(pts[3 * i + 1]), Math.abs(pts[3 * i + 2])));
            if (depth > (CORNERS - 1) / 2.0 * A - 1.5 * A + 1e-9) continue; // stars near the lattice's hull are not symmetric
            checked++;
            assertEquals(pts[3 * i], p.x[i], SYMMETRIC_TOL);
            assertEquals(pts[3 * i + 1], p.y[i], SYMMETRIC_TOL);
            assertEquals(pts[3 * i + 2], p.z[i], SYMMETRIC_TOL);
        }
        assertTrue(checked >= 27 + 64, "checked " + checked);
    }

    @Test
    void constructedSliverIsPerturbedAway() throws Exception {
        // Replace the lattice point at the origin and its four neighbours in the x–y plane by a sliver:
        // four points near the circle of radius s in that plane, alternately above and below it.
        double s = 0.8 * A, delta = 0.001;
        double[] lattice = bcc();
        double[] pts = new double[lattice.length];
        int k = 0;
        for (int i = 0; i < lattice.length / 3; i++) {
            double x = lattice[3 * i], y = lattice[3 * i + 1], z = lattice[3 * i + 2];
            boolean removed = Math.abs(z) < 1e-9 && (Math.abs(x) < 1e-9 && Math.abs(y) < A + 1e-9 || Math.abs(y) < 1e-9 && Math.abs(x) < A + 1e-9);
            if (removed) continue;
            pts[k++] = x;
            pts[k++] = y;
            pts[k++] = z;
        }
        int first = k / 3;
        double[] sliver = {s, 0, delta, -s, 0, delta, 0, s, -delta, 0, -s, -delta};
        System.arraycopy(sliver, 0, pts, k, 12);
        k += 12;
        double[] all = java.util.Arrays.copyOf(pts, k);
        Simulation sim = cube(all, null);
        double sliverRho = constructedRho(sim, first);
        assertTrue(sliverRho >= 0 && sliverRho < 0.05, "the constructed sliver must be a frame tetrahedron: rho " + sliverRho);
        double before = minFrameRho(sim);
        FrameOptimiser.Result r = new FrameOptimiser(FrameOptimiser.Parameters.defaults().withSmoothingPasses(0)).run(sim, null);
        assertTrue(r.movesKept() > 0);
        double now = constructedRho(sim, first);
        assertTrue(now < 0 || now >= FrameQuality.SLIVER_RADIUS_RATIO, "the sliver is still there: rho " + now);
        double after = minFrameRho(sim);
        assertTrue(after >= FrameQuality.SLIVER_RADIUS_RATIO, "min rho after " + after + " (before " + before + ")");
        assertInside(sim);
    }

    /** ρ of the frame tetrahedron of particles first..first+3, or −1 when there is none. */
    private static double constructedRho(Simulation sim, int first) {
        assertTrue(sim.updateFrame());
        Delaunay d = sim.delaunay();
        int[] t = d.tetrahedra();
        for (int s = 0; s < d.tetrahedronCount(); s++) {
            if (!sim.frame().kept(s)) continue;
            boolean all = true;
            for (int v = 0; v < 4; v++) all &= t[4 * s + v] >= first && t[4 * s + v] < first + 4;
            if (all) return FrameQuality.radiusRatio(d.points(), t[4 * s], t[4 * s + 1], t[4 * s + 2], t[4 * s + 3]);
        }
        return -1;
    }

    @Test
    void smoothingEvensOutAJitteredLatticeAndKeepsItInside() throws Exception {
        double[] pts = bcc();
        Rng rng = new Rng(7);
        double[] kick = new double[3];
        for (int i = 0; i < pts.length / 3; i++) {
            rng.inUnitBall(kick);
            for (int c = 0; c < 3; c++) pts[3 * i + c] += 0.25 * A * kick[c];
        }
        boolean[] fixed = new boolean[pts.length / 3];
        fixed[0] = fixed[17] = true;
        Simulation sim = cube(pts, fixed);
        FrameQuality q = new FrameQuality();
        sim.updateFrame();
        double egBefore = q.measure(sim.delaunay().points(), sim.frame().keptTetrahedra(sim.delaunay()), sim.frame().keptCount(), null).equilateralFitness();
        FrameOptimiser.Result r = new FrameOptimiser(FrameOptimiser.Parameters.defaults()).run(sim, null);
        sim.updateFrame();
        double egAfter = q.measure(sim.delaunay().points(), sim.frame().keptTetrahedra(sim.delaunay()), sim.frame().keptCount(), null).equilateralFitness();
        assertTrue(r.smoothingPasses() > 1);
        assertTrue(r.lastMeanMove() < FrameOptimiser.Parameters.defaults().smoothingTolerance() * sim.spacing(), "smoothing converged: " + r);
        // a substantial gain: at least a fifth of the error gone
        assertTrue(egAfter < 0.8 * egBefore, "eg " + egBefore + " -> " + egAfter);
        assertTrue(minFrameRho(sim) >= FrameQuality.SLIVER_RADIUS_RATIO, "min rho " + minFrameRho(sim));
        assertInside(sim);
        Particles p = sim.particles();
        for (int i : new int[] {0, 17}) {
            assertEquals(pts[3 * i], p.x[i]);
            assertEquals(pts[3 * i + 1], p.y[i]);
            assertEquals(pts[3 * i + 2], p.z[i]);
        }
    }
}
