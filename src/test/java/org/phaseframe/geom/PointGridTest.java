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
}
