package org.phaseframe.boundary;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.phaseframe.geom.Aabb;

/**
 * The recursive bounce: no particle ever escapes (hot gas, 1e6+ particle-steps per mesh), particles
 * slide along faces, and a Brownian gas hits every face.
 */
class BoundaryBounceTest {

    /** Agreement for positions computed two ways, relative to the bbox diagonal. */
    private static final double TOL = 1e-9;

    @Test
    void hotGasNeverEscapesTorus() { hotGasNeverEscapes(TestMeshes.obj("torus"), 101L); }

    @Test
    void hotGasNeverEscapesBunny() { hotGasNeverEscapes(TestMeshes.obj("bunny"), 102L); }

    @Test
    void hotGasNeverEscapesCubeWithVoid() { hotGasNeverEscapes(TestMeshes.obj("cube_with_spherical_void"), 103L); }

    @Test
    void hotGasNeverEscapesDumbbell() { hotGasNeverEscapes(TestMeshes.dumbbell(), 104L); }

    /**
     * 1000 particles, 1000 Verlet-like steps each (1e6 particle-steps): every step keeps half the
     * previous displacement and adds a random kick of 5-20 % of the bbox diagonal.
     */
    private static void hotGasNeverEscapes(TestMeshes.Flat m, long seed) {
        Boundary b = m.boundary();
        Aabb box = Aabb.of(m.xyz());
        double diag = box.diagonal();
        SplittableRandom rnd = new SplittableRandom(seed);
        int n = 1000, steps = 1000;
        double[] x = new double[n], y = new double[n], z = new double[n];
        double[] px = new double[n], py = new double[n], pz = new double[n];
        for (int i = 0; i < n; i++) {
            double[] p;
            do {
                p = BoundaryQueryTest.randomIn(box, 0, rnd);
            } while (!(b.contains(p[0], p[1], p[2]) && b.windingNumber(p[0], p[1], p[2]) > 0.5));
            x[i] = px[i] = p[0];
            y[i] = py[i] = p[1];
            z[i] = pz[i] = p[2];
        }
        double[] p1 = new double[3], p2 = new double[3];
        boolean[] hit = new boolean[b.faceCount()];
        long bounces = 0;
        int maxBounces = 0;
        for (int s = 0; s < steps; s++) {
            for (int i = 0; i < n; i++) {
                double[] k = BoundaryQueryTest.randomUnit(rnd);
                double l = diag * (0.05 + 0.15 * rnd.nextDouble());
                p1[0] = x[i];
                p1[1] = y[i];
                p1[2] = z[i];
                p2[0] = x[i] + 0.5 * (x[i] - px[i]) + l * k[0];
                p2[1] = y[i] + 0.5 * (y[i] - py[i]) + l * k[1];
                p2[2] = z[i] + 0.5 * (z[i] - pz[i]) + l * k[2];
                int nb = b.bounce(p1, p2, hit);
                bounces += nb;
                maxBounces = Math.max(maxBounces, nb);
                if (!b.contains(p2[0], p2[1], p2[2])) {
                    fail("particle " + i + " escaped at step " + s + ": (" + x[i] + "," + y[i] + "," + z[i] + ") -> ("
                            + p2[0] + "," + p2[1] + "," + p2[2] + ") after " + nb + " bounces");
                }
                px[i] = p1[0];
                py[i] = p1[1];
                pz[i] = p1[2];
                x[i] = p2[0];
                y[i] = p2[1];
                z[i] = p2[2];
            }
        }
        for (int i = 0; i < n; i++) {
            double w = b.windingNumber(x[i], y[i], z[i]);
            assertTrue(w > 0.5, "particle " + i + " has winding number " + w);
        }
        assertTrue(bounces > (long) n * steps / 20, "the gas must actually bounce: " + bounces);
        System.out.printf("hot gas: %d faces, %d particle-steps, %d bounces, max %d per step, %d at the bound%n",
                b.faceCount(), (long) n * steps, bounces, maxBounces, b.bounceLimitHits());
    }

    /**
     * The degenerate case: particles on a lattice of exact binary fractions in a grid-triangulated
     * cube, moving by lattice steps, so segments run exactly through mesh vertices and edges, along
     * faces, and end exactly on faces, edges and corners.
     */
    @Test
    void latticeGasNeverEscapesGridCube() {
        Boundary b = TestMeshes.cube(4).boundary();
        SplittableRandom rnd = new SplittableRandom(105L);
        int n = 1000, steps = 500;
        double[] x = new double[3 * n], prev = new double[3 * n];
        for (int i = 0; i < 3 * n; i++) x[i] = prev[i] = -0.875 + 0.125 * rnd.nextInt(15);
        double[] p1 = new double[3], p2 = new double[3];
        for (int s = 0; s < steps; s++) {
            for (int i = 0; i < n; i++) {
                for (int k = 0; k < 3; k++) {
                    p1[k] = x[3 * i + k];
                    p2[k] = x[3 * i + k] + 0.25 * (rnd.nextInt(9) - 4) + (s % 2 == 0 ? x[3 * i + k] - prev[3 * i + k] : 0);
                }
                b.bounce(p1, p2, null);
                for (int k = 0; k < 3; k++) {
                    if (!(Math.abs(p2[k]) < 1)) fail("lattice particle " + i + " escaped at step " + s + ": " + p2[k]);
                }
                if (!b.contains(p2[0], p2[1], p2[2])) fail("contains disagrees at step " + s);
                System.arraycopy(p1, 0, prev, 3 * i, 3);
                System.arraycopy(p2, 0, x, 3 * i, 3);
            }
        }
    }

    @Test
    void bounceReflectsDisplacementAndMomentum() {
        Boundary b = TestMeshes.cube(1).boundary();
        double[] p1 = {0, 0, 0.5}, p2 = {0.2, 0, 1.5};
        boolean[] hit = new boolean[b.faceCount()];
        assertEquals(1, b.bounce(p1, p2, hit));
        assertEquals(0.2, p2[0], TOL);
        assertEquals(0.5, p2[2], TOL, "reflected in z = 1");
        assertEquals(0.0, p1[0], TOL, "effective previous position p2' - v'");
        assertEquals(1.5, p1[2], TOL);
        int marked = 0;
        for (boolean h : hit) if (h) marked++;
        assertEquals(1, marked);
        // no hit: nothing changes
        double[] q1 = {0, 0, 0}, q2 = {0.1, 0.2, 0.3};
        assertEquals(0, b.bounce(q1, q2, null));
        assertEquals(0.3, q2[2], 0.0);
        assertEquals(0.0, q1[2], 0.0);
        // into a corner: reflected in three planes, momentum reversed
        double[] c1 = {0.5, 0.5, 0.5}, c2 = {1.5, 1.5, 1.5};
        int nb = b.bounce(c1, c2, null);
        assertTrue(nb >= 3, "corner bounces " + nb);
        for (int k = 0; k < 3; k++) {
            assertEquals(0.5, c2[k], 1e-6, "corner: back where it started");
            assertEquals(1.5, c1[k], 1e-6, "corner: velocity reversed (p1 = p2' - v', v' = -v)");
        }
    }

    @Test
    void particlePushedAgainstAFaceSlides() {
        Boundary b = TestMeshes.cube(3).boundary();
        // Verlet-like: tangential velocity 0.01 along x, constant push of 0.01 per step into z = 1.
        double[] x = {-0.9, 0.1, 0.95}, prev = {-0.91, 0.1, 0.95};
        double[] p1 = new double[3], p2 = new double[3];
        int steps = 150, hits = 0;
        for (int s = 0; s < steps; s++) {
            for (int k = 0; k < 3; k++) {
                p1[k] = x[k];
                p2[k] = 2 * x[k] - prev[k] + (k == 2 ? 0.01 : 0);
            }
            hits += b.bounce(p1, p2, null) > 0 ? 1 : 0;
            assertTrue(b.contains(p2[0], p2[1], p2[2]));
            System.arraycopy(p1, 0, prev, 0, 3);
            System.arraycopy(p2, 0, x, 0, 3);
        }
        assertTrue(hits > 10, "the particle is pressed against the face: " + hits + " hits");
        assertTrue(x[0] - (-0.9) > 0.8 * steps * 0.01, "slid only " + (x[0] + 0.9));
        assertTrue(x[2] > 0.9, "stays near the face: z = " + x[2]);
        // Pure push every step (no momentum): in-plane displacement is kept in full.
        double[] q = {-0.9, -0.2, 0.99};
        for (int s = 0; s < 100; s++) {
            double[] a = q.clone(), c = {q[0] + 0.01, q[1], q[2] + 0.05};
            b.bounce(a, c, null);
            q = c;
        }
        assertEquals(0.1, q[0], 1e-6, "100 steps of 0.01 along x");
    }

    @Test
    void brownianGasHitsEveryFaceOfTheDumbbell() {
        TestMeshes.Flat m = TestMeshes.dumbbell();
        int steps = brownianCoverage(m, new double[] {0.5, 0.5, 0.5}, 0.02, 0.05, 2000, 3000, 201L);
        System.out.println("dumbbell: every face hit after " + steps + " steps");
    }

    @Test
    void brownianGasHitsEveryFaceOfTheBunny() {
        TestMeshes.Flat m = TestMeshes.obj("bunny");
        Boundary b = m.boundary();
        double[] c = {0, 0, 0};
        assertTrue(b.contains(c[0], c[1], c[2]), "start cube centre inside the bunny");
        int steps = brownianCoverage(m, c, 0.02, 0.05, 3000, 3000, 202L);
        System.out.println("bunny: every face hit after " + steps + " steps");
    }

    /**
     * Brownian walk (no momentum, Gaussian kicks of sigma * diagonal per axis) of n points released
     * from a cube of side cube * diagonal around c; returns the step at which every face has been
     * hit, failing after maxSteps.
     */
    private static int brownianCoverage(TestMeshes.Flat m, double[] c, double cube, double sigma, int n,
                                        int maxSteps, long seed) {
        Boundary b = m.boundary();
        double diag = m.diagonal();
        SplittableRandom rnd = new SplittableRandom(seed);
        double[] x = new double[3 * n];
        for (int i = 0; i < 3 * n; i++) x[i] = c[i % 3] + (rnd.nextDouble() - 0.5) * cube * diag;
        for (int i = 0; i < n; i++) assertTrue(b.contains(x[3 * i], x[3 * i + 1], x[3 * i + 2]));
        boolean[] hit = new boolean[b.faceCount()];
        double[] p1 = new double[3], p2 = new double[3];
        int remaining = b.faceCount();
        for (int s = 1; s <= maxSteps; s++) {
            for (int i = 0; i < n; i++) {
                for (int k = 0; k < 3; k++) {
                    p1[k] = x[3 * i + k];
                    p2[k] = x[3 * i + k] + sigma * diag * gaussian(rnd);
                }
                b.bounce(p1, p2, hit);
                if (!b.contains(p2[0], p2[1], p2[2])) fail("escape at step " + s);
                System.arraycopy(p2, 0, x, 3 * i, 3);
            }
            if (s % 10 == 0 || s == maxSteps) {
                remaining = 0;
                for (boolean h : hit) if (!h) remaining++;
                if (remaining == 0) return s;
            }
        }
        fail(remaining + " of " + b.faceCount() + " faces never hit in " + maxSteps + " steps");
        return -1;
    }

    private static double gaussian(SplittableRandom rnd) {
        // Box-Muller, one value (test code; allocation-free)
        double u = 1 - rnd.nextDouble(), v = rnd.nextDouble();
        return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
    }
}
