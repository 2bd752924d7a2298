package org.phaseframe.geom;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class PointGridTest {

    @Test
    void nearestMatchesBruteForceInsideAndOutsideTheGrid() {
        SplittableRandom r = new SplittableRandom(5);
        int n = 2000;
        double[] p = new double[3 * n];
        for (int i = 0; i < 3 * n; i++) p[i] = r.nextDouble() * (i % 3 == 2 ? 0.1 : 1); // a flat slab
        PointGrid g = new PointGrid(p, n);
        for (int q = 0; q < 3000; q++) {
            double x = r.nextDouble() * 3 - 1, y = r.nextDouble() * 3 - 1, z = r.nextDouble() * 3 - 1;
            double best = Double.POSITIVE_INFINITY;
            for (int i = 0; i < n; i++) {
                double dx = p[3 * i] - x, dy = p[3 * i + 1] - y, dz = p[3 * i + 2] - z;
                best = Math.min(best, dx * dx + dy * dy + dz * dz);
            }
            assertEquals(Math.sqrt(best), g.nearestDistance(x, y, z), 0.0);
        }
        assertEquals(0.0, new PointGrid(new double[] {1, 2, 3}, 1).nearestDistance(1, 2, 3));
    }

    @Test
    void withinMatchesBruteForceInsideAndOutsideTheGrid() {
        SplittableRandom r = new SplittableRandom(7);
        int n = 1500;
        double[] p = new double[3 * n];
        for (int i = 0; i < 3 * n; i++) p[i] = r.nextDouble() * (i % 3 == 1 ? 0.2 : 1);
        PointGrid g = new PointGrid(p, n);
        for (int q = 0; q < 500; q++) {
            double x = r.nextDouble() * 1.6 - 0.3, y = r.nextDouble() * 0.6 - 0.2, z = r.nextDouble() * 1.6 - 0.3;
            // Every third query's radius is the distance to point q: a point on the sphere, decided as brute force does.
            double rad = q % 3 == 0 ? Math.sqrt((p[3 * q] - x) * (p[3 * q] - x) + (p[3 * q + 1] - y) * (p[3 * q + 1] - y) + (p[3 * q + 2] - z) * (p[3 * q + 2] - z))
                    : r.nextDouble() * 0.3;
            java.util.Set<Integer> expected = new java.util.TreeSet<>();
            for (int i = 0; i < n; i++) {
                double dx = p[3 * i] - x, dy = p[3 * i + 1] - y, dz = p[3 * i + 2] - z;
                if (dx * dx + dy * dy + dz * dz <= rad * rad) expected.add(i);
            }
            java.util.List<Integer> found = new java.util.ArrayList<>();
            g.forEachWithin(x, y, z, rad, found::add);
            assertEquals(expected, new java.util.TreeSet<>(found), "query " + q);
            assertEquals(expected.size(), found.size(), "each point once");
        }
    }
}
