package org.phaseframe.sim;

/**
 * The simulation's one random generator: xoshiro256** (Blackman and Vigna 2018), seeded through
 * SplitMix64, with its whole state readable and settable so that a saved session continues the
 * exact sequence. Every random choice of a run comes from one instance, in a fixed order, so the same
 * seed gives the same run bit for bit. Not thread-safe; no allocation.
 */
public final class Rng {

    private long s0, s1, s2, s3;

    public Rng(long seed) {
        long x = seed;
        s0 = splitmix(x += 0x9E3779B97F4A7C15L);
        s1 = splitmix(x += 0x9E3779B97F4A7C15L);
        s2 = splitmix(x += 0x9E3779B97F4A7C15L);
        s3 = splitmix(x + 0x9E3779B97F4A7C15L);
    }

    private static long splitmix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    /** The next 64 random bits. */
    public long nextLong() {
        long result = Long.rotateLeft(s1 * 5, 7) * 9;
        long t = s1 << 17;
        s2 ^= s0;
        s3 ^= s1;
        s1 ^= s2;
        s0 ^= s3;
        s2 ^= t;
        s3 = Long.rotateLeft(s3, 45);
        return result;
    }

    /** Uniform in [0, 1), 53 random bits. */
    public double nextDouble() {
        return (nextLong() >>> 11) * 0x1.0p-53;
    }

    /** Uniform in [-1, 1). */
    public double nextSigned() {
        return 2 * nextDouble() - 1;
    }

    /** Uniform integer in [0, bound), bound positive (Lemire's unbiased method). */
    public int nextInt(int bound) {
        if (bound <= 0) throw new IllegalArgumentException("bound must be positive: " + bound);
        long m = (nextLong() >>> 32) * bound;
        long l = m & 0xFFFFFFFFL;
        if (l < bound) {
            long t = (0x100000000L - bound) % bound;
            while (l < t) {
                m = (nextLong() >>> 32) * bound;
                l = m & 0xFFFFFFFFL;
            }
        }
        return (int) (m >>> 32);
    }

    /**
     * Writes a vector uniformly distributed in the unit ball (magnitude below 1) into
     * {@code out[0..2]} — the thesis's {@code randomVectorMagnitudeLessThan1()} — by rejection.
     */
    public void inUnitBall(double[] out) {
        double x, y, z;
        do {
            x = nextSigned();
            y = nextSigned();
            z = nextSigned();
        } while (x * x + y * y + z * z >= 1);
        out[0] = x;
        out[1] = y;
        out[2] = z;
    }

    /** The generator's state, four words. */
    public long[] state() { return new long[] {s0, s1, s2, s3}; }

    /** Restores a state from {@link #state()}. */
    public void setState(long[] s) {
        if (s.length != 4 || (s[0] | s[1] | s[2] | s[3]) == 0) throw new IllegalArgumentException("invalid generator state");
        s0 = s[0];
        s1 = s[1];
        s2 = s[2];
        s3 = s[3];
    }
}
