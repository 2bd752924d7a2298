package org.phaseframe.boundary;

import java.util.Arrays;
import org.phaseframe.geom.Progress;
import org.phaseframe.geom.Tolerances;

/**
 * The occupancy grid in front of a {@link Boundary}'s BVH: cubic cells over the root box (about
 * 32 cells per face, between 2^12 and 2^21 cells), one bit each, set when a face comes within
 * {@link Tolerances#weld()} of the cell. A box covering only clear cells crosses no face
 * ({@link #clear}); each face-free 6-connected component of cells is classified inside or outside
 * once at build ({@link #inside(double, double, double)}). Every marked cell lists the faces that
 * marked it (CSR over the marked cells, found by rank in the bit array) with copies of their float
 * planes and vertices in list order, and short segments {@link #walk} those lists cell by cell
 * (3D DDA). Immutable after build apart from the one-time classification; thread-safe reads.
 * Package-private: {@link Boundary} documents the contract.
 */
final class OccupancyGrid {

    /** For sizing the grid only: an extent below this fraction of the largest counts as this fraction. */
    private static final double GRID_FLAT_FLOOR = 1e-3;

    /** Segments whose box spans at most this many grid cells (summed over the axes) walk the grid instead of the BVH. */
    static final double WALK_CELLS = 16;

    /** Largest number of grid rows a segment's box may span for the grid filter to be tried. */
    private static final int GRID_MAX_ROWS = 64;

    /** Cell size (m), its inverse, and the grid origin (m). */
    final double h, ih, x0g, y0g, z0g;
    /** Cells per axis and 64-bit words per x-row. */
    final int nx, ny, nz, words;
    /** Bit per cell: some face comes within {@link Tolerances#weld()} of the cell. */
    private final long[] surf;
    /** Bit per cell: the (face-free) cell lies inside the fillable region. */
    private final long[] inside;
    /** Per word of {@link #surf}: the number of marked cells before it (the rank of its first bit). */
    private final int[] rank;
    /** Cell -> face lists (CSR over the marked cells in rank order): the slots of the faces that
     *  marked cell r are {@code cellFace[cellStart[r] .. cellStart[r + 1])}, ascending. */
    private final int[] cellStart, cellFace;
    /** Per cell-list entry, copies of its face's float plane (4) and vertices (9), so that the
     *  walk reads each cell's faces from consecutive memory. */
    private final float[] cellPl;
    private final double[] cellTv;
    /** Whether short segments may walk the grid (the weld pad dwarfs the walk's round-off). */
    private final boolean gridWalk;

    private OccupancyGrid(double h, double x, double y, double z, int nx, int ny, int nz, int words, long[] surf,
                          int[] rank, int[] cellStart, int[] cellFace, double[] td, double maxAbs, Tolerances tol) {
        this.h = h;
        this.ih = 1 / h;
        this.x0g = x;
        this.y0g = y;
        this.z0g = z;
        this.nx = nx;
        this.ny = ny;
        this.nz = nz;
        this.words = words;
        this.surf = surf;
        this.inside = new long[surf.length];
        this.rank = rank;
        this.cellStart = cellStart;
        this.cellFace = cellFace;
        // The walk's cell and crossing-parameter round-off is a few ulps of the coordinates
        // involved (the mesh's plus a short segment's extent); the face lists are padded by weld.
        this.gridWalk = tol.weld() >= 0x1p-36 * (maxAbs + (nx + ny + nz) * h);
        int entries = gridWalk ? cellFace.length : 0;
        this.cellPl = new float[4 * entries];
        this.cellTv = new double[9 * entries];
        for (int e = 0; e < entries; e++) {
            int slot = cellFace[e];
            for (int k = 0; k < 4; k++) cellPl[4 * e + k] = (float) td[Bvh.TS * slot + k];
            System.arraycopy(td, Bvh.TS * slot + Bvh.TV, cellTv, 9 * e, 9);
        }
    }

    /**
     * The occupancy grid over the root box: about 32 cells per face (between 2^12 and 2^21
     * cells), cubic cells. A cell is marked when a face's box, padded by {@code pad}, overlaps it
     * and the face's plane passes within pad of it (a conservative triangle-cell test).
     */
    static OccupancyGrid build(double[] root, double[] td, int nf, double pad, double maxAbs, Tolerances tol, Progress progress) {
        double ex = root[3] - root[0], ey = root[4] - root[1], ez = root[5] - root[2];
        double floor = GRID_FLAT_FLOOR * Math.max(ex, Math.max(ey, ez)); // sizing only: flat boxes still get cells
        double vol = Math.max(ex, floor) * Math.max(ey, floor) * Math.max(ez, floor);
        double target = Math.min(1 << 21, Math.max(1 << 12, 32.0 * nf));
        double h = Math.cbrt(vol / target);
        int nx = Math.max(1, (int) Math.ceil(ex / h)), ny = Math.max(1, (int) Math.ceil(ey / h));
        int nz = Math.max(1, (int) Math.ceil(ez / h));
        int words = (nx + 63) >>> 6;
        long[] surf = new long[words * ny * nz];
        double gx = root[0], gy = root[1], gz = root[2];
        // pass 0 marks the cells, pass 1 counts the faces per occupied cell, pass 2 lists them
        int[] rank = new int[surf.length + 1];
        int[] cellStart = null, cellFace = null, fillPos = null;
        for (int pass = 0; pass < 3; pass++) {
            if (pass == 1) {
                for (int w = 0; w < surf.length; w++) rank[w + 1] = rank[w] + Long.bitCount(surf[w]);
                cellStart = new int[rank[surf.length] + 1];
            } else if (pass == 2) {
                for (int c = 0; c < cellStart.length - 1; c++) cellStart[c + 1] += cellStart[c];
                cellFace = new int[cellStart[cellStart.length - 1]];
                fillPos = Arrays.copyOf(cellStart, cellStart.length - 1);
            }
            for (int s = 0; s < nf; s++) {
                if ((s & 4095) == 0) progress.check(pass * (long) nf + s, 3L * nf);
                int o = Bvh.TS * s + Bvh.TV;
                double mnx = Double.POSITIVE_INFINITY, mny = mnx, mnz = mnx, mxx = Double.NEGATIVE_INFINITY, mxy = mxx, mxz = mxx;
                for (int v = 0; v < 3; v++) {
                    mnx = Math.min(mnx, td[o + 3 * v]);
                    mxx = Math.max(mxx, td[o + 3 * v]);
                    mny = Math.min(mny, td[o + 3 * v + 1]);
                    mxy = Math.max(mxy, td[o + 3 * v + 1]);
                    mnz = Math.min(mnz, td[o + 3 * v + 2]);
                    mxz = Math.max(mxz, td[o + 3 * v + 2]);
                }
                int i0 = clampCell((mnx - pad - gx) / h, nx), i1 = clampCell((mxx + pad - gx) / h, nx);
                int j0 = clampCell((mny - pad - gy) / h, ny), j1 = clampCell((mxy + pad - gy) / h, ny);
                int k0 = clampCell((mnz - pad - gz) / h, nz), k1 = clampCell((mxz + pad - gz) / h, nz);
                double nnx = td[Bvh.TS * s], nny = td[Bvh.TS * s + 1], nnz = td[Bvh.TS * s + 2], off = td[Bvh.TS * s + 3];
                double r = 0.5 * h * (Math.abs(nnx) + Math.abs(nny) + Math.abs(nnz)) + 2 * pad;
                boolean degenerate = nnx == 0 && nny == 0 && nnz == 0;
                for (int k = k0; k <= k1; k++) {
                    for (int j = j0; j <= j1; j++) {
                        for (int i = i0; i <= i1; i++) {
                            if (!degenerate) {
                                double cx = gx + (i + 0.5) * h, cy = gy + (j + 0.5) * h, cz = gz + (k + 0.5) * h;
                                if (Math.abs(nnx * cx + nny * cy + nnz * cz - off) > r) continue;
                            }
                            int b = ((k * ny + j) * words << 6) + i;
                            if (pass == 0) {
                                surf[b >>> 6] |= 1L << b;
                            } else {
                                int c = rank[b >>> 6] + Long.bitCount(surf[b >>> 6] & ((1L << b) - 1));
                                if (pass == 1) cellStart[c + 1]++;
                                else cellFace[fillPos[c]++] = s;
                            }
                        }
                    }
                }
            }
        }
        return new OccupancyGrid(h, gx, gy, gz, nx, ny, nz, words, surf, rank, cellStart, cellFace, td, maxAbs, tol);
    }

    /** Cell of a coordinate already divided by the cell size (round-off is covered by the pad). */
    private static int clampCell(double c, int n) {
        return (int) Math.max(0, Math.min(n - 1, Math.floor(c)));
    }

    int cellBit(int i, int j, int k) { return ((k * ny + j) * words << 6) + i; }

    static boolean bit(long[] a, int b) { return (a[b >>> 6] & (1L << b)) != 0; }

    int cellIndex(double v, double origin, int n) {
        double c = (v - origin) * ih;
        return c <= 0 ? 0 : (c >= n - 1 ? n - 1 : (int) c);
    }

    /** Whether a segment whose box has this extent (summed over the axes, m) may walk the grid, given a limit in cells. */
    boolean walkable(double boxExtentSum, double maxCells) {
        return gridWalk && boxExtentSum <= maxCells * h;
    }

    /**
     * For {@link Boundary#contains}: 1 when the point's cell is clear of faces and inside the
     * fillable region, 0 when clear and outside, -1 when a face comes near the cell (ask the BVH).
     * The point must lie in the root box.
     */
    int inside(double x, double y, double z) {
        int b = cellBit(cellIndex(x, x0g, nx), cellIndex(y, y0g, ny), cellIndex(z, z0g, nz));
        if (bit(surf, b)) return -1;
        return bit(inside, b) ? 1 : 0;
    }

    /**
     * Labels the face-free cells: every 6-connected component of them lies on one side of the
     * surface (no face comes within weld of any of its cells), so one robust {@link Boundary#contains}
     * ray cast from one cell centre per component classifies all of it. Build time only.
     */
    void classifyClearCells(Bvh bvh, Progress progress) {
        int cells = nx * ny * nz;
        boolean[] seen = new boolean[cells];
        int[] queue = new int[cells];
        long visited = 0;
        for (int c0 = 0; c0 < cells; c0++) {
            if ((c0 & 0xFFFF) == 0) progress.check(visited, cells);
            int i0 = c0 % nx, j0 = (c0 / nx) % ny, k0 = c0 / (nx * ny);
            if (seen[c0] || bit(surf, cellBit(i0, j0, k0))) continue;
            boolean in = bvh.containsByRay(x0g + (i0 + 0.5) * h, y0g + (j0 + 0.5) * h, z0g + (k0 + 0.5) * h);
            int head = 0, tail = 0;
            queue[tail++] = c0;
            seen[c0] = true;
            while (head < tail) {
                int c = queue[head++];
                if ((++visited & 0xFFFF) == 0) progress.check(visited, cells);
                int i = c % nx, j = (c / nx) % ny, k = c / (nx * ny);
                if (in) {
                    int b = cellBit(i, j, k);
                    inside[b >>> 6] |= 1L << b;
                }
                for (int d = 0; d < 6; d++) {
                    int ii = i + (d == 0 ? 1 : d == 1 ? -1 : 0), jj = j + (d == 2 ? 1 : d == 3 ? -1 : 0);
                    int kk = k + (d == 4 ? 1 : d == 5 ? -1 : 0);
                    if (ii < 0 || jj < 0 || kk < 0 || ii >= nx || jj >= ny || kk >= nz) continue;
                    int cc = (kk * ny + jj) * nx + ii;
                    if (seen[cc] || bit(surf, cellBit(ii, jj, kk))) continue;
                    seen[cc] = true;
                    queue[tail++] = cc;
                }
            }
        }
    }

    /** True when no face comes near the box [lo, hi] (decided by the occupancy grid); false when unsure. */
    boolean clear(double lox, double loy, double loz, double hix, double hiy, double hiz) {
        int i0 = cellIndex(lox, x0g, nx), i1 = cellIndex(hix, x0g, nx);
        int j0 = cellIndex(loy, y0g, ny), j1 = cellIndex(hiy, y0g, ny);
        int k0 = cellIndex(loz, z0g, nz), k1 = cellIndex(hiz, z0g, nz);
        if ((j1 - j0 + 1) * (k1 - k0 + 1) > GRID_MAX_ROWS) return false;
        int w0 = i0 >>> 6, w1 = i1 >>> 6;
        long m0 = -1L << i0, m1 = -1L >>> (63 - (i1 & 63));
        final long[] surf = this.surf;
        for (int k = k0; k <= k1; k++) {
            for (int j = j0; j <= j1; j++) {
                int row = (k * ny + j) * words;
                if (w0 == w1) {
                    if ((surf[row + w0] & m0 & m1) != 0) return false;
                } else {
                    if ((surf[row + w0] & m0) != 0 || (surf[row + w1] & m1) != 0) return false;
                    for (int w = w0 + 1; w < w1; w++) if (surf[row + w] != 0) return false;
                }
            }
        }
        return true;
    }

    /**
     * {@link Bvh#hit} for short segments: a 3D DDA (Amanatides and Woo 1987) through the grid
     * cells along o + t d, t in [tmin, tmax], testing the faces listed for each marked cell with
     * the same plane prefilter and the same watertight test as the BVH leaves. The walk stops after
     * the first cell whose exit parameter is at or beyond the best hit so far. Every face comes
     * within weld of each cell it is listed in, and every cell within weld of a face lists it, so
     * the walk's round-off (far below weld, see {@link #walkable}) never drops a face that the
     * segment crosses. Cells outside the grid hold no face: the walk ends when it leaves the grid.
     */
    int walk(double px, double py, double pz, double dx, double dy, double dz, double tmin, double tmax,
                     double x0, double x1, double x2, double y0, double y1, double y2,
                     double z0, double z1, double z2, double slack, Scratch s) {
        final float[] pl = this.cellPl;
        final double[] tv = this.cellTv;
        final long[] surf = this.surf;
        final int[] rank = this.rank, cellStart = this.cellStart, cellFace = this.cellFace;
        final double h = this.h;
        int i = cellIndex(px + tmin * dx, x0g, nx), j = cellIndex(py + tmin * dy, y0g, ny);
        int k = cellIndex(pz + tmin * dz, z0g, nz);
        int si = dx > 0 ? 1 : -1, sj = dy > 0 ? 1 : -1, sk = dz > 0 ? 1 : -1;
        double ix = 1.0 / dx, iy = 1.0 / dy, iz = 1.0 / dz;
        // parameter of the next cell wall on each axis (+inf on an axis the segment runs parallel to)
        double tx = dx == 0 ? Double.POSITIVE_INFINITY : (x0g + (dx > 0 ? i + 1 : i) * h - px) * ix;
        double ty = dy == 0 ? Double.POSITIVE_INFINITY : (y0g + (dy > 0 ? j + 1 : j) * h - py) * iy;
        double tz = dz == 0 ? Double.POSITIVE_INFINITY : (z0g + (dz > 0 ? k + 1 : k) * h - pz) * iz;
        int best = -1;
        double bestT = tmax;
        double tEnter = tmin;
        while (true) {
            double tExit = min(tx, min(ty, tz));
            int b = ((k * ny + j) * words << 6) + i;
            long word = surf[b >>> 6];
            if ((word & (1L << b)) != 0) {
                int c = rank[b >>> 6] + Long.bitCount(word & ((1L << b) - 1));
                // Only planes crossed within this cell's parameter range [tEnter, tExit] (with the
                // prefilter's slack) matter here: a face crossed elsewhere is listed in the cell
                // where it is crossed, and is tested there.
                double tHi = min(tExit, bestT);
                for (int e = cellStart[c], end = cellStart[c + 1]; e < end; e++) {
                    int q = 4 * e;
                    double qn = pl[q] * px + pl[q + 1] * py + pl[q + 2] * pz - pl[q + 3];
                    double dn = pl[q] * dx + pl[q + 1] * dy + pl[q + 2] * dz;
                    if (qn + tEnter * dn > slack || qn + tHi * dn < -slack) continue;
                    // From here on the same test as in the BVH leaves of hitCore.
                    int o = 9 * e;
                    double ax = tv[o] - px, ay = tv[o + 1] - py, az = tv[o + 2] - pz;
                    double bx = tv[o + 3] - px, by = tv[o + 4] - py, bz = tv[o + 5] - pz;
                    double cx = tv[o + 6] - px, cy = tv[o + 7] - py, cz = tv[o + 8] - pz;
                    double Ax = ax * x0 + ay * x1 + az * x2, Ay = ax * y0 + ay * y1 + az * y2;
                    double Bx = bx * x0 + by * x1 + bz * x2, By = bx * y0 + by * y1 + bz * y2;
                    double Cx = cx * x0 + cy * x1 + cz * x2, Cy = cx * y0 + cy * y1 + cz * y2;
                    double p1 = Cx * By, p2 = Cy * Bx;
                    double uu = p1 - p2;
                    if (Math.abs(uu) <= Watertight.ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) uu = Watertight.det2(Cx, By, Cy, Bx);
                    if (uu > 0) continue;
                    p1 = Ax * Cy;
                    p2 = Ay * Cx;
                    double vv = p1 - p2;
                    if (Math.abs(vv) <= Watertight.ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) vv = Watertight.det2(Ax, Cy, Ay, Cx);
                    if (vv > 0) continue;
                    p1 = Bx * Ay;
                    p2 = By * Ax;
                    double ww = p1 - p2;
                    if (Math.abs(ww) <= Watertight.ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) ww = Watertight.det2(Bx, Ay, By, Ax);
                    if (ww > 0) continue;
                    double det = uu + vv + ww;
                    if (det == 0) continue;
                    double Az = ax * z0 + ay * z1 + az * z2;
                    double Bz = bx * z0 + by * z1 + bz * z2;
                    double Cz = cx * z0 + cy * z1 + cz * z2;
                    double T = uu * Az + vv * Bz + ww * Cz;
                    if (T > tmin * det || T < bestT * det) continue;
                    double t = T / det;
                    if (t < bestT || best < 0) {
                        bestT = t;
                        best = cellFace[e];
                        tHi = min(tExit, bestT);
                    }
                }
            }
            // no crossing beyond this cell can come before bestT (which is tmax while nothing is hit)
            if (bestT <= tExit) break;
            tEnter = tExit;
            if (tx <= ty && tx <= tz) {
                i += si;
                if (i < 0 || i >= nx) break;
                tx = (x0g + (si > 0 ? i + 1 : i) * h - px) * ix;
            } else if (ty <= tz) {
                j += sj;
                if (j < 0 || j >= ny) break;
                ty = (y0g + (sj > 0 ? j + 1 : j) * h - py) * iy;
            } else {
                k += sk;
                if (k < 0 || k >= nz) break;
                tz = (z0g + (sk > 0 ? k + 1 : k) * h - pz) * iz;
            }
        }
        s.hit[0] = bestT;
        return best;
    }


    private static double min(double a, double b) { return a <= b ? a : b; }
}
