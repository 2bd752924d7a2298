package org.phaseframe.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class RngTest {

    @Test
    void sameSeedSameSequenceAndStateRestores() {
        Rng a = new Rng(42), b = new Rng(42);
        for (int i = 0; i < 1000; i++) assertEquals(a.nextLong(), b.nextLong());
        long[] s = a.state();
        long next = a.nextLong();
        Rng c = new Rng(0);
        c.setState(s);
        assertEquals(next, c.nextLong());
        assertNotEquals(new Rng(1).nextLong(), new Rng(2).nextLong());
    }

    @Test
    void distributions() {
        Rng r = new Rng(7);
        double[] v = new double[3];
        double sum = 0;
        for (int i = 0; i < 100_000; i++) {
            r.inUnitBall(v);
            double m = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            assertTrue(m < 1);
            sum += v[0];
        }
        assertEquals(0, sum / 100_000, 0.01, "unit-ball vectors have zero mean");
        int[] counts = new int[7];
        for (int i = 0; i < 70_000; i++) counts[r.nextInt(7)]++;
        for (int c : counts) assertEquals(10_000, c, 400);
        for (int i = 0; i < 10_000; i++) {
            double d = r.nextDouble();
            assertTrue(d >= 0 && d < 1);
        }
    }
}
