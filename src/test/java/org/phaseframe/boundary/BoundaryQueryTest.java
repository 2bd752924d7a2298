package org.phaseframe.boundary;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.phaseframe.geom.Aabb;
import org.phaseframe.geom.Tolerances;

/** Differential tests of the BVH queries against brute force, and the classic degenerate cases. */
class BoundaryQueryTest {

    /** Relative (to the bbox diagonal) agreement required between two computations of one hit parameter or point. */
    private static final double TOL = 1e-9;

    // ---------------------------------------------------------------------------------- firstHit

    @Test
    void firstHitMatchesBruteForceOnBunny() { firstHitMatchesBruteForce("bunny", 11L); }

    @Test
    void firstHitMatchesBruteForceOnTorus() { firstHitMatchesBruteForce("torus", 12L); }

    private static void firstHitMatchesBruteForce(String name, long seed) {
        TestMeshes.Flat m = TestMeshes.obj(name);
        Boundary b = m.boundary();
        Aabb box = Aabb.of(m.xyz());
        double diag = box.diagonal();
        SplittableRandom rnd = new SplittableRandom(seed);
        double[] o1 = new double[4], o2 = new double[4], o3 = new double[4];
        int hits = 0, n = 4000;
        for (int i = 0; i < n; i++) {
            double[] p = randomIn(box, 0.2, rnd);
            double[] q;
            if (i % 2 == 0) {
                q = randomIn(box, 0.2, rnd); // long segments
            } else { // short, gas-step-like
                double[] d = randomUnit(rnd);
                double l = diag * (0.005 + 0.05 * rnd.nextDouble());
                q = new double[] {p[0] + l * d[0], p[1] + l * d[1], p[2] + l * d[2]};
            }
            int f = b.firstHit(p[0], p[1], p[2], q[0], q[1], q[2], o1);
            int g = b.firstHitBruteForce(p[0], p[1], p[2], q[0], q[1], q[2], o2);
            int h = mollerTrumbore(m, p, q, o3);
            assertEquals(g >= 0, f >= 0, "segment " + i + " hit disagrees with brute force");
            if (f >= 0) {
                hits++;
                assertEquals(o2[0], o1[0], TOL, "t of segment " + i);
                if (f != g) assertEquals(o2[0], o1[0], 0.0, "different faces only on an exact tie");
                for (int k = 1; k <= 3; k++) assertEquals(o2[k], o1[k], TOL * diag);
            }
            // Independent Moller-Trumbore reference (not watertight): agree up to near-edge round-off.
            if ((h >= 0) != (f >= 0)) fail("segment " + i + ": MT " + h + " vs BVH " + f);
            if (h >= 0) assertEquals(o3[0], o1[0], TOL, "t vs Moller-Trumbore, segment " + i);
        }
        assertTrue(hits > n / 10, "too few hits to be a test: " + hits);
    }

    /** One-sided Moller-Trumbore over all faces of the original arrays (crossing along the normal). */
    private static int mollerTrumbore(TestMeshes.Flat m, double[] p, double[] q, double[] out) {
        double[] xyz = m.xyz();
        int[] tri = m.tri();
        double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
        int best = -1;
        double bestT = Double.POSITIVE_INFINITY;
        for (int f = 0; f < m.faces(); f++) {
            int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], c = 3 * tri[3 * f + 2];
            double e1x = xyz[b] - xyz[a], e1y = xyz[b + 1] - xyz[a + 1], e1z = xyz[b + 2] - xyz[a + 2];
            double e2x = xyz[c] - xyz[a], e2y = xyz[c + 1] - xyz[a + 1], e2z = xyz[c + 2] - xyz[a + 2];
            double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
            if (nx * dx + ny * dy + nz * dz <= 0) continue; // one-sided: moving along the normal only
            double px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
            double det = e1x * px + e1y * py + e1z * pz;
            double inv = 1 / det;
            double sx = p[0] - xyz[a], sy = p[1] - xyz[a + 1], sz = p[2] - xyz[a + 2];
            double u = (sx * px + sy * py + sz * pz) * inv;
            if (u < 0 || u > 1) continue;
            double qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
            double v = (dx * qx + dy * qy + dz * qz) * inv;
            if (v < 0 || u + v > 1) continue;
            double t = (e2x * qx + e2y * qy + e2z * qz) * inv;
            if (t < 0 || t > 1 || t >= bestT) continue;
            bestT = t;
            best = f;
        }
        if (best >= 0) out[0] = bestT;
        return best;
    }

    @Test
    void firstHitIsOneSided() {
        Boundary b = TestMeshes.cube(1).boundary();
        double[] out = new double[4];
        assertTrue(b.firstHit(0, 0, 0, 0, 0, 2, out) >= 0, "leaving the cube through z = 1 is a hit");
        assertEquals(0.5, out[0], TOL);
        assertEquals(1.0, out[3], TOL);
        assertEquals(-1, b.firstHit(0, 0, 2, 0, 0, 0, out), "entering from outside is not a hit");
        assertEquals(-1, b.firstHit(0, 0, 0, 0, 0, 0, out), "a zero-length segment hits nothing");
        // Through a shared edge (the diagonal of the z = 1 face) and through a vertex: never leaks.
        assertTrue(b.firstHit(0, 0, 0, 0, 0, 3, out) >= 0);
        assertTrue(b.firstHit(0, 0, 0, 2, 2, 2, out) >= 0, "through the corner vertex (1,1,1)");
        assertTrue(b.firstHit(0, 0, 0, 2, 2, 0, out) >= 0, "through the vertical edge x = y = 1");
        assertTrue(b.firstHit(0, 0, 0.5, 2, 0, 0.5, out) >= 0, "through the face centre on the diagonal");
    }

    @Test
    void segmentsThroughEveryEdgeAndVertexOfAGridCubeHit() {
        Boundary b = TestMeshes.cube(4).boundary();
        double[] out = new double[4];
        // From the centre to 2x every surface grid point: each passes exactly through a vertex or
        // an edge of the triangulation (grid points are vertices; half-steps lie on edges).
        int tested = 0;
        for (int i = 0; i <= 8; i++) {
            for (int j = 0; j <= 8; j++) {
                double s = -1 + 0.25 * i, t = -1 + 0.25 * j;
                double[][] targets = {{1, s, t}, {-1, s, t}, {s, 1, t}, {s, -1, t}, {s, t, 1}, {s, t, -1}};
                for (double[] q : targets) {
                    int f = b.firstHit(0, 0, 0, 2 * q[0], 2 * q[1], 2 * q[2], out);
                    assertTrue(f >= 0, "leak through (" + q[0] + "," + q[1] + "," + q[2] + ")");
                    assertEquals(0.5, out[0], TOL);
                    tested++;
                }
            }
        }
        assertEquals(6 * 81, tested);
    }

    // ---------------------------------------------------------------------------------- contains

    @Test
    void containsMatchesWindingNumberOnRandomPoints() {
        for (String name : new String[] {"bunny", "torus", "cube_with_spherical_void"}) {
            TestMeshes.Flat m = TestMeshes.obj(name);
            Boundary b = m.boundary();
            Aabb box = Aabb.of(m.xyz());
            SplittableRandom rnd = new SplittableRandom(21L);
            int inside = 0;
            for (int i = 0; i < 3000; i++) {
                double[] p = randomIn(box, 0.1, rnd);
                double w = b.windingNumber(p[0], p[1], p[2]);
                if (Math.abs(w - 0.5) < 0.3) fail(name + ": winding number " + w + " far from 0 or 1 at a random point");
                boolean c = b.contains(p[0], p[1], p[2]);
                assertEquals(w > 0.5, c, name + " point " + i);
                if (c) inside++;
            }
            assertTrue(inside > 100, name + ": too few inside points " + inside);
        }
    }

    @Test
    void gridFastPathOfContainsAgreesWithTheRayCast() {
        for (String name : new String[] {"hammer", "bunny", "cube_with_spherical_void"}) {
            TestMeshes.Flat m = TestMeshes.obj(name);
            Boundary b = m.boundary();
            Aabb box = Aabb.of(m.xyz());
            SplittableRandom rnd = new SplittableRandom(22L);
            for (int i = 0; i < 20000; i++) {
                double[] p = randomIn(box, 0.05, rnd);
                assertEquals(b.containsByRay(p[0], p[1], p[2]), b.contains(p[0], p[1], p[2]), name + " point " + i);
            }
        }
    }

    @Test
    void containsNearVerticesAndEdgeMidpoints() {
        for (String name : new String[] {"bunny", "torus"}) {
            TestMeshes.Flat m = TestMeshes.obj(name);
            Boundary b = m.boundary();
            double[] xyz = m.xyz();
            int[] tri = m.tri();
            double[] fn = b.faceNormals();
            double eps = 1e-6 * m.diagonal();
            for (int f = 0; f < m.faces(); f += 3) {
                double nx = fn[3 * f], ny = fn[3 * f + 1], nz = fn[3 * f + 2];
                for (int k = 0; k < 3; k++) {
                    int a = 3 * tri[3 * f + k], c = 3 * tri[3 * f + (k + 1) % 3];
                    // vertex moved along the face normal, and edge midpoint moved along the normal
                    double[][] base = {{xyz[a], xyz[a + 1], xyz[a + 2]},
                        {0.5 * (xyz[a] + xyz[c]), 0.5 * (xyz[a + 1] + xyz[c + 1]), 0.5 * (xyz[a + 2] + xyz[c + 2])}};
                    for (double[] p : base) {
                        for (int sgn = -1; sgn <= 1; sgn += 2) {
                            double x = p[0] + sgn * eps * nx, y = p[1] + sgn * eps * ny, z = p[2] + sgn * eps * nz;
                            double w = b.windingNumber(x, y, z);
                            if (Math.abs(w - 0.5) < 0.25) continue; // a sharp feature: no clear reference
                            assertEquals(w > 0.5, b.contains(x, y, z), name + " face " + f + " offset " + sgn);
                        }
                    }
                }
            }
        }
    }

    @Test
    void containsWithAxisAlignedRaysThroughVerticesAndEdges() {
        // +x is the first ray direction of contains, so these rays run exactly through grid
        // vertices and triangle edges of the x = +-1 faces (and along the diagonals).
        Boundary b = TestMeshes.cube(4).boundary();
        double[] vals = {-0.75, -0.5, -0.25, 0, 0.25, 0.5, 0.75, 0.125, -0.375};
        double[] xs = {-1.75, -1.5, -1.25, -0.999, -0.75, -0.5, -0.25, 0, 0.25, 0.5, 0.75, 0.999, 1.25, 1.5};
        for (double y : vals) {
            for (double z : vals) {
                for (double x : xs) {
                    boolean expect = Math.abs(x) < 1;
                    assertEquals(expect, b.contains(x, y, z), "(" + x + "," + y + "," + z + ")");
                    assertEquals(expect, b.contains(y, x, z), "(" + y + "," + x + "," + z + ")");
                    assertEquals(expect, b.contains(y, z, x), "(" + y + "," + z + "," + x + ")");
                }
            }
        }
        assertTrue(b.containsRecasts() > 100, "the degenerate path ran: " + b.containsRecasts());
        // points whose +x ray grazes along a face or an edge of the cube
        assertTrue(!b.contains(-2, 1, 0) && !b.contains(-2, 1, 1) && !b.contains(-2, -1, -1));
        assertTrue(!b.contains(0, 1 + 1e-12, 0) && b.contains(0, 1 - 1e-6, 0));
    }

    @Test
    void windingNumberAndContainsSeeTheVoid() {
        Boundary b = TestMeshes.obj("cube_with_spherical_void").boundary();
        assertEquals(0.0, b.windingNumber(0, 0, 0), 1e-6, "centre of the void");
        assertEquals(0.0, b.windingNumber(0.2, -0.1, 0.3), 1e-6, "inside the void");
        assertEquals(1.0, b.windingNumber(0.75, 0.75, 0.75), 1e-6, "between void and cube");
        assertEquals(1.0, b.windingNumber(-0.9, 0.1, 0.0), 1e-6);
        assertEquals(0.0, b.windingNumber(1.5, 0, 0), 1e-6, "outside");
        assertEquals(0.0, b.windingNumber(5, 5, -5), 1e-6, "far outside");
        assertTrue(!b.contains(0, 0, 0) && !b.contains(0.2, -0.1, 0.3));
        assertTrue(b.contains(0.75, 0.75, 0.75) && b.contains(-0.9, 0.1, 0.0));
        assertTrue(!b.contains(1.5, 0, 0));
        assertEquals(8.0 - 0.519086, b.volume(), 1e-5);
    }

    @Test
    void volumesMatchTheMeshCatalogue() {
        assertEquals(0.749334, TestMeshes.obj("bunny").boundary().volume(), 1e-6);
        assertEquals(1.21878, TestMeshes.obj("torus").boundary().volume(), 1e-5);
        assertEquals(8.0, TestMeshes.cube(3).boundary().volume(), 1e-12);
        assertEquals(2 + 0.01, TestMeshes.dumbbell().boundary().volume(), 1e-12);
    }

    // ---------------------------------------------------------------------------------- closestPoint

    @Test
    void closestPointMatchesBruteForce() {
        for (String name : new String[] {"bunny", "torus"}) {
            TestMeshes.Flat m = TestMeshes.obj(name);
            Boundary b = m.boundary();
            Aabb box = Aabb.of(m.xyz());
            double diag = box.diagonal();
            SplittableRandom rnd = new SplittableRandom(31L);
            double[] out = new double[3];
            for (int i = 0; i < 1000; i++) {
                double[] p = randomIn(box, 0.3, rnd);
                int f = b.closestPoint(p[0], p[1], p[2], out);
                double d = dist(p, out);
                double best = Double.POSITIVE_INFINITY;
                for (int g = 0; g < m.faces(); g++) best = Math.min(best, pointTriangleDistance(m, g, p));
                assertEquals(best, d, TOL * diag, name + " point " + i);
                assertEquals(d, pointTriangleDistance(m, f, p), TOL * diag, "returned face holds the point");
            }
        }
    }

    /** Point-triangle distance by projection and the three edges (an independent formulation). */
    private static double pointTriangleDistance(TestMeshes.Flat m, int f, double[] p) {
        double[] xyz = m.xyz();
        int[] tri = m.tri();
        double[][] v = new double[3][];
        for (int k = 0; k < 3; k++) {
            int a = 3 * tri[3 * f + k];
            v[k] = new double[] {xyz[a], xyz[a + 1], xyz[a + 2]};
        }
        double[] e1 = sub(v[1], v[0]), e2 = sub(v[2], v[0]);
        double[] n = cross(e1, e2);
        double nl = Math.sqrt(dot(n, n));
        double best = Double.POSITIVE_INFINITY;
        if (nl > 0) {
            double[] un = {n[0] / nl, n[1] / nl, n[2] / nl};
            double h = dot(sub(p, v[0]), un);
            double[] pr = {p[0] - h * un[0], p[1] - h * un[1], p[2] - h * un[2]};
            boolean in = true;
            for (int k = 0; k < 3; k++) {
                double[] c = cross(sub(v[(k + 1) % 3], v[k]), sub(pr, v[k]));
                if (dot(c, un) < 0) in = false;
            }
            if (in) best = Math.abs(h);
        }
        for (int k = 0; k < 3; k++) {
            double[] a = v[k], e = sub(v[(k + 1) % 3], a);
            double t = Math.max(0, Math.min(1, dot(sub(p, a), e) / dot(e, e)));
            best = Math.min(best, dist(p, new double[] {a[0] + t * e[0], a[1] + t * e[1], a[2] + t * e[2]}));
        }
        return best;
    }

    @Test
    void concurrentQueriesGiveTheSingleThreadedAnswers() throws Exception {
        TestMeshes.Flat m = TestMeshes.obj("torus");
        Boundary b = m.boundary();
        Aabb box = Aabb.of(m.xyz());
        SplittableRandom rnd = new SplittableRandom(41L);
        int n = 20000;
        double[] seg = new double[6 * n];
        for (int i = 0; i < n; i++) {
            System.arraycopy(randomIn(box, 0.1, rnd), 0, seg, 6 * i, 3);
            System.arraycopy(randomIn(box, 0.1, rnd), 0, seg, 6 * i + 3, 3);
        }
        int[] expect = new int[2 * n];
        double[] out = new double[4];
        for (int i = 0; i < n; i++) {
            expect[2 * i] = b.firstHit(seg[6 * i], seg[6 * i + 1], seg[6 * i + 2], seg[6 * i + 3], seg[6 * i + 4], seg[6 * i + 5], out);
            expect[2 * i + 1] = b.contains(seg[6 * i], seg[6 * i + 1], seg[6 * i + 2]) ? 1 : 0;
        }
        int[] errors = new int[4];
        Thread[] threads = new Thread[4];
        for (int t = 0; t < threads.length; t++) {
            final int id = t;
            threads[t] = new Thread(() -> {
                double[] o = new double[4];
                for (int rep = 0; rep < 5; rep++) {
                    for (int i = 0; i < n; i++) {
                        int f = b.firstHit(seg[6 * i], seg[6 * i + 1], seg[6 * i + 2], seg[6 * i + 3], seg[6 * i + 4], seg[6 * i + 5], o);
                        int c = b.contains(seg[6 * i], seg[6 * i + 1], seg[6 * i + 2]) ? 1 : 0;
                        if (f != expect[2 * i] || c != expect[2 * i + 1]) errors[id]++;
                    }
                }
            });
            threads[t].start();
        }
        for (Thread t : threads) t.join();
        for (int e : errors) assertEquals(0, e);
    }

    // ---------------------------------------------------------------------------------- validation

    @Test
    void buildRejectsBadInput() {
        Tolerances tol = Tolerances.forScale(1);
        double[] xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        assertThrows(IllegalArgumentException.class, () -> Boundary.build(new double[] {0, 0, Double.NaN, 1, 0, 0, 0, 1, 0}, new int[] {0, 1, 2}, tol));
        assertThrows(IllegalArgumentException.class, () -> Boundary.build(xyz, new int[] {0, 1, 3}, tol));
        assertThrows(IllegalArgumentException.class, () -> Boundary.build(xyz, new int[] {0, -1, 2}, tol));
        assertThrows(IllegalArgumentException.class, () -> Boundary.build(xyz, new int[] {0, 1}, tol));
        assertThrows(IllegalArgumentException.class, () -> Boundary.build(new double[] {0, 0}, new int[] {0, 0, 0}, tol));
        assertThrows(IllegalArgumentException.class, () -> Boundary.build(xyz, new int[0], tol));
        Boundary one = Boundary.build(xyz, new int[] {0, 1, 2}, tol);
        assertEquals(1, one.faceCount());
        double[] out = new double[4];
        assertEquals(0, one.firstHit(0.2, 0.2, -1, 0.2, 0.2, 1, out));
        assertEquals(0.5, out[0], TOL);
    }

    @Test
    void faceNormalsAreUnitAndOutward() {
        TestMeshes.Flat m = TestMeshes.cube(2);
        Boundary b = m.boundary();
        double[] n = b.faceNormals();
        for (int f = 0; f < b.faceCount(); f++) {
            assertEquals(1.0, Math.sqrt(n[3 * f] * n[3 * f] + n[3 * f + 1] * n[3 * f + 1] + n[3 * f + 2] * n[3 * f + 2]), 1e-12);
            int a = 3 * m.tri()[3 * f];
            double[] v = {m.xyz()[a], m.xyz()[a + 1], m.xyz()[a + 2]};
            // outward: the normal points along the face's constant coordinate
            double s = n[3 * f] * v[0] + n[3 * f + 1] * v[1] + n[3 * f + 2] * v[2];
            assertEquals(1.0, s, 1e-12);
        }
    }

    // ---------------------------------------------------------------------------------- helpers

    static double[] randomIn(Aabb box, double margin, SplittableRandom rnd) {
        double mx = margin * (box.maxX() - box.minX()), my = margin * (box.maxY() - box.minY()), mz = margin * (box.maxZ() - box.minZ());
        return new double[] {
            box.minX() - mx + rnd.nextDouble() * (box.maxX() - box.minX() + 2 * mx),
            box.minY() - my + rnd.nextDouble() * (box.maxY() - box.minY() + 2 * my),
            box.minZ() - mz + rnd.nextDouble() * (box.maxZ() - box.minZ() + 2 * mz)};
    }

    static double[] randomUnit(SplittableRandom rnd) {
        while (true) {
            double x = 2 * rnd.nextDouble() - 1, y = 2 * rnd.nextDouble() - 1, z = 2 * rnd.nextDouble() - 1;
            double l = x * x + y * y + z * z;
            if (l > 1e-4 && l <= 1) {
                l = Math.sqrt(l);
                return new double[] {x / l, y / l, z / l};
            }
        }
    }

    private static double[] sub(double[] a, double[] b) { return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    private static double dot(double[] a, double[] b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

    private static double dist(double[] a, double[] b) { return Math.sqrt(dot(sub(a, b), sub(a, b))); }
}
