package org.phaseframe.sim;

import java.util.Arrays;

/**
 * Remembers, per pair of particles, the length of their connection outside the volume, so that the
 * liquid does not repeat a segment query every step for pairs that hardly moved.
 *
 * <p>An entry is reused while the two particles together have travelled less than the staleness
 * bound since it was computed (measured by each particle's odometer, the total distance it has
 * moved). The outside length changes by about the endpoints' travel, so the effective distance of
 * the boundary force reduction is off by at most about that bound. Open addressing with linear
 * probing over {@code long} keys; cleared when it fills up. No allocation after construction.
 */
final class CrossingCache {

    private static final long EMPTY = -1L;
    private long[] keys;
    private double[] value;
    private double[] odometerSum;
    private int size;
    private int mask;
    private long hits, misses;

    CrossingCache(int capacityPow2) {
        int cap = Integer.highestOneBit(Math.max(1024, capacityPow2));
        keys = new long[cap];
        value = new double[cap];
        odometerSum = new double[cap];
        mask = cap - 1;
        Arrays.fill(keys, EMPTY);
    }

    /** Forgets everything (particles were added, removed or renumbered). */
    void clear() {
        Arrays.fill(keys, EMPTY);
        size = 0;
    }

    /**
     * The slot of pair (i, j), i < j: its index if present, else the complement of the free slot
     * where it would go.
     */
    int find(int i, int j) {
        long key = ((long) i << 32) | (j & 0xFFFFFFFFL);
        int h = (int) (mix(key) & mask);
        while (true) {
            long k = keys[h];
            if (k == key) return h;
            if (k == EMPTY) return ~h;
            h = (h + 1) & mask;
        }
    }

    /** The cached outside length in slot {@code slot} if still fresh for odometer sum {@code od}, else NaN. */
    double get(int slot, double od, double staleness) {
        if (slot < 0) {
            misses++;
            return Double.NaN;
        }
        if (od - odometerSum[slot] >= staleness) {
            misses++;
            return Double.NaN;
        }
        hits++;
        return value[slot];
    }

    /** Stores a freshly computed outside length for pair (i, j). */
    void put(int slot, int i, int j, double outside, double od) {
        if (slot < 0) {
            if (size >= (mask + 1) * 3 / 4) {
                clear();
                slot = find(i, j);
            }
            slot = ~slot;
            keys[slot] = ((long) i << 32) | (j & 0xFFFFFFFFL);
            size++;
        }
        value[slot] = outside;
        odometerSum[slot] = od;
    }

    long hits() { return hits; }

    long misses() { return misses; }

    private static long mix(long z) {
        z = (z ^ (z >>> 33)) * 0xff51afd7ed558ccdL;
        z = (z ^ (z >>> 33)) * 0xc4ceb9fe1a85ec53L;
        return z ^ (z >>> 33);
    }
}
