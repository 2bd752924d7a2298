package org.phaseframe.boundary;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.phaseframe.geom.Aabb;

/**
 * {@link Boundary#outsideLength} (every segment walks the grid) against the same formula over
 * {@link Boundary#firstHit} (BVH for long segments) and over the all-faces brute force, on the
 * liquid's hard case: connections between points resting just inside the surface, of all lengths.
 */
class BoundaryOutsideLengthTest {

    /** Relative (to the bbox diagonal) agreement with the brute force, whose edge functions skip the float filter. */
    private static final double TOL = 1e-9;

    @ParameterizedTest
    @ValueSource(strings = {"bunny", "torus"})
    void matchesFirstHitAndBruteForceOnNearSurfaceConnections(String name) {
        TestMeshes.Flat m = TestMeshes.obj(name);
        Boundary b = m.boundary();
        Aabb box = Aabb.of(m.xyz());
        double diag = box.diagonal();
        SplittableRandom rnd = new SplittableRandom(name.hashCode());
        double[] c = new double[3];
        int n = 3000, outside = 0, longOnes = 0;
        double[] pts = new double[3 * 2 * n];
        int made = 0;
        while (made < 2 * n) {
            double x = box.minX() + rnd.nextDouble() * (box.maxX() - box.minX());
            double y = box.minY() + rnd.nextDouble() * (box.maxY() - box.minY());
            double z = box.minZ() + rnd.nextDouble() * (box.maxZ() - box.minZ());
            if (!b.contains(x, y, z)) continue;
            // a point between the closest surface point and the interior point, near the surface:
            // the ball around (x, y, z) through the closest point holds no surface
            b.closestPoint(x, y, z, c);
            double dx = x - c[0], dy = y - c[1], dz = z - c[2];
            double dist = Math.sqrt(dx * dx + dy * dy + dz * dz);
            double f = Math.min(1, diag * 1e-3 * rnd.nextDouble() / dist);
            pts[3 * made] = c[0] + f * dx;
            pts[3 * made + 1] = c[1] + f * dy;
            pts[3 * made + 2] = c[2] + f * dz;
            made++;
        }
        double[] h1 = new double[4], h2 = new double[4];
        for (int k = 0; k < n; k++) {
            int i = 2 * k, j = 2 * k + 1;
            double ax = pts[3 * i], ay = pts[3 * i + 1], az = pts[3 * i + 2];
            double bx = pts[3 * j], by = pts[3 * j + 1], bz = pts[3 * j + 2];
            if (k % 3 != 0) { // shorten two in three to connection lengths (up to 10 % of the diagonal)
                double s = 0.1 * diag * rnd.nextDouble() / Math.sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay) + (bz - az) * (bz - az));
                if (s < 1) {
                    bx = ax + s * (bx - ax);
                    by = ay + s * (by - ay);
                    bz = az + s * (bz - az);
                }
            }
            double len = Math.sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay) + (bz - az) * (bz - az));
            if (len > 0.2 * diag) longOnes++;
            double got = b.outsideLength(ax, ay, az, bx, by, bz);
            // the same formula over firstHit: identical arithmetic, so identical values
            double viaFirstHit = 0;
            if (b.firstHit(ax, ay, az, bx, by, bz, h1) >= 0) {
                double tEnter = b.firstHit(bx, by, bz, ax, ay, az, h2) >= 0 ? h2[0] : 0;
                viaFirstHit = Math.max(0, 1 - h1[0] - tEnter) * len;
            }
            assertEquals(viaFirstHit, got, 0.0, "connection " + k + " against firstHit");
            double brute = 0;
            if (b.firstHitBruteForce(ax, ay, az, bx, by, bz, h1) >= 0) {
                double tEnter = b.firstHitBruteForce(bx, by, bz, ax, ay, az, h2) >= 0 ? h2[0] : 0;
                brute = Math.max(0, 1 - h1[0] - tEnter) * len;
            }
            assertEquals(brute, got, TOL * diag, "connection " + k + " against brute force");
            if (got > 0) outside++;
        }
        assertTrue(outside > n / 20, name + ": too few connections leave the volume to be a test: " + outside);
        assertTrue(outside < n - n / 20, name + ": too few stay inside to be a test: " + outside);
        assertTrue(longOnes > n / 20, name + ": too few long connections: " + longOnes);
        assertEquals(0, b.outsideLength(pts[0], pts[1], pts[2], pts[0], pts[1], pts[2]), 0.0, "a point has no outside length");
    }

    /**
     * Short segments anywhere in the bounding box (deep inside, outside, across the surface), most of
     * them over cells the occupancy grid marks clear: {@link Boundary#outsideLength}, which walks
     * without the clear-box pre-check, gives exactly the {@link Boundary#firstHit} formula (which
     * has it) and the brute force.
     */
    @ParameterizedTest
    @ValueSource(strings = {"bunny", "torus"})
    void matchesFirstHitOnShortSegmentsOverClearCells(String name) {
        TestMeshes.Flat m = TestMeshes.obj(name);
        Boundary b = m.boundary();
        Aabb box = Aabb.of(m.xyz());
        double diag = box.diagonal(), h = b.grid().h;
        SplittableRandom rnd = new SplittableRandom(31 * name.hashCode() + 7);
        double[] h1 = new double[4], h2 = new double[4];
        int n = 20_000, clear = 0, outside = 0;
        for (int k = 0; k < n; k++) {
            double ax = box.minX() + rnd.nextDouble() * (box.maxX() - box.minX());
            double ay = box.minY() + rnd.nextDouble() * (box.maxY() - box.minY());
            double az = box.minZ() + rnd.nextDouble() * (box.maxZ() - box.minZ());
            double r = 4 * h * rnd.nextDouble(); // up to a few cells, the liquid's connection lengths
            double bx = ax + r * (2 * rnd.nextDouble() - 1), by = ay + r * (2 * rnd.nextDouble() - 1), bz = az + r * (2 * rnd.nextDouble() - 1);
            if (b.grid().clear(Math.min(ax, bx), Math.min(ay, by), Math.min(az, bz), Math.max(ax, bx), Math.max(ay, by), Math.max(az, bz))) clear++;
            double len = Math.sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay) + (bz - az) * (bz - az));
            double got = b.outsideLength(ax, ay, az, bx, by, bz);
            double viaFirstHit = 0;
            if (b.firstHit(ax, ay, az, bx, by, bz, h1) >= 0) {
                double tEnter = b.firstHit(bx, by, bz, ax, ay, az, h2) >= 0 ? h2[0] : 0;
                viaFirstHit = Math.max(0, 1 - h1[0] - tEnter) * len;
            }
            assertEquals(viaFirstHit, got, 0.0, "segment " + k + " against firstHit");
            double brute = 0;
            if (b.firstHitBruteForce(ax, ay, az, bx, by, bz, h1) >= 0) {
                double tEnter = b.firstHitBruteForce(bx, by, bz, ax, ay, az, h2) >= 0 ? h2[0] : 0;
                brute = Math.max(0, 1 - h1[0] - tEnter) * len;
            }
            assertEquals(brute, got, TOL * diag, "segment " + k + " against brute force");
            if (got > 0) outside++;
        }
        assertTrue(clear > n / 2, name + ": too few segments over clear cells to be a test: " + clear);
        assertTrue(clear < n - n / 20, name + ": too few segments near the surface to be a test: " + clear);
        assertTrue(outside > 0, name + ": no segment left the volume");
    }
}
