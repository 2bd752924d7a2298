package org.phaseframe.geom;

import java.util.Arrays;

/**
 * Nearest-point queries over a fixed set of points through a uniform grid (about two points per
 * cell), searched ring by ring outward until no closer point can exist. Build O(n), query O(1)
 * expected for evenly spread points. Immutable after construction; thread-safe for queries.
 */
public final class PointGrid {

    private final double[] p;
    private final double minX, minY, minZ, cell;
    private final int nx, ny, nz;
    private final int[] start;
    private final int[] items;

    /** A grid over the first {@code n} points of {@code xyz} (x, y, z triples, copied), n ≥ 1. */
    public PointGrid(double[] xyz, int n) {
        if (n < 1) throw new IllegalArgumentException("a point grid needs at least one point");
        p = Arrays.copyOf(xyz, 3 * n);
        Aabb box = Aabb.of(p);
        double ext = Math.max(box.maxX() - box.minX(), Math.max(box.maxY() - box.minY(), box.maxZ() - box.minZ()));
        double vol = Math.max(box.volume(), ext * ext * ext * 1e-9);
        double c = Math.cbrt(2 * vol / n);
        if (!(c > 0)) c = Math.max(ext, 1);
        cell = c;
        minX = box.minX();
        minY = box.minY();
        minZ = box.minZ();
        nx = Math.max(1, (int) ((box.maxX() - minX) / c) + 1);
        ny = Math.max(1, (int) ((box.maxY() - minY) / c) + 1);
        nz = Math.max(1, (int) ((box.maxZ() - minZ) / c) + 1);
        start = new int[nx * ny * nz + 1];
        int[] cellOf = new int[n];
        for (int i = 0; i < n; i++) {
            cellOf[i] = index(ix(p[3 * i]), iy(p[3 * i + 1]), iz(p[3 * i + 2]));
            start[cellOf[i] + 1]++;
        }
        for (int k = 0; k < nx * ny * nz; k++) start[k + 1] += start[k];
        items = new int[n];
        int[] fill = Arrays.copyOf(start, start.length);
        for (int i = 0; i < n; i++) items[fill[cellOf[i]]++] = i;
    }

    private int ix(double x) { return Math.min(nx - 1, Math.max(0, (int) ((x - minX) / cell))); }

    private int iy(double y) { return Math.min(ny - 1, Math.max(0, (int) ((y - minY) / cell))); }

    private int iz(double z) { return Math.min(nz - 1, Math.max(0, (int) ((z - minZ) / cell))); }

    private int index(int i, int j, int k) { return (k * ny + j) * nx + i; }

    /**
     * Calls {@code visit} with the index of every point within {@code radius} (inclusive) of
     * (x, y, z), in a fixed order (cell by cell, then by index within a cell). O(points in the cells
     * the ball touches).
     */
    public void forEachWithin(double x, double y, double z, double radius, java.util.function.IntConsumer visit) {
        double r2 = radius * radius;
        int i0 = ix(x - radius), i1 = ix(x + radius), j0 = iy(y - radius), j1 = iy(y + radius), k0 = iz(z - radius), k1 = iz(z + radius);
        for (int k = k0; k <= k1; k++) {
            for (int j = j0; j <= j1; j++) {
                for (int i = i0; i <= i1; i++) {
                    int c = index(i, j, k);
                    for (int s = start[c]; s < start[c + 1]; s++) {
                        int q = items[s];
                        double dx = p[3 * q] - x, dy = p[3 * q + 1] - y, dz = p[3 * q + 2] - z;
                        if (dx * dx + dy * dy + dz * dz <= r2) visit.accept(q);
                    }
                }
            }
        }
    }

    /** Distance from (x, y, z) to the nearest point. */
    public double nearestDistance(double x, double y, double z) {
        return Math.sqrt(nearestDistance2(x, y, z));
    }

    private double nearestDistance2(double x, double y, double z) {
        int cx = ix(x), cy = iy(y), cz = iz(z);
        double best = Double.POSITIVE_INFINITY;
        int maxRing = Math.max(nx, Math.max(ny, nz));
        for (int r = 0; r <= maxRing; r++) {
            // Every point not yet searched lies in ring r or beyond: at least (r − 1)·cell away, also
            // for a query outside the grid (its cell indices are clamped, which only adds distance).
            double reach = (r - 1) * cell;
            if (reach > 0 && reach * reach > best) break;
            for (int k = cz - r; k <= cz + r; k++) {
                if (k < 0 || k >= nz) continue;
                for (int j = cy - r; j <= cy + r; j++) {
                    if (j < 0 || j >= ny) continue;
                    for (int i = cx - r; i <= cx + r; i++) {
                        if (i < 0 || i >= nx) continue;
                        if (Math.max(Math.abs(i - cx), Math.max(Math.abs(j - cy), Math.abs(k - cz))) != r) continue;
                        int c = index(i, j, k);
                        for (int s = start[c]; s < start[c + 1]; s++) {
                            int q = items[s];
                            double dx = p[3 * q] - x, dy = p[3 * q + 1] - y, dz = p[3 * q + 2] - z;
                            best = Math.min(best, dx * dx + dy * dy + dz * dz);
                        }
                    }
                }
            }
        }
        return best;
    }
}
