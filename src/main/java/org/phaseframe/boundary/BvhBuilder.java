package org.phaseframe.boundary;

import java.util.Arrays;
import org.phaseframe.geom.Progress;
import org.phaseframe.geom.Tolerances;

/**
 * Builds a {@link Bvh} (and its {@link OccupancyGrid}) by binned SAH: 16 bins, all three axes,
 * leaves of at most 8 faces, median split as fallback and below depth 48; also sums the enclosed
 * volume. Build-time allocation only; one use per instance. Package-private: see {@link Boundary#build}.
 */
final class BvhBuilder {

    private static final int BINS = 16;
    /** Largest leaf the SAH may choose, and the largest leaf a degenerate range may form (4 bits). */
    private static final int MAX_LEAF = 8;
    private static final int MAX_LEAF_FORCED = 15;
    /** Below this depth the SAH chooses splits; deeper ranges are split at the median (bounds depth). */
    private static final int SAH_DEPTH_LIMIT = 48;
    /** SAH costs: traversal step relative to one triangle test. */
    private static final double SAH_TRAVERSAL = 4.0;
    /** Enclosed volume (m^3), set by {@link #build}. */
    double volume;
    final double[] xyz;
    final int[] tri;
    final Tolerances tol;
    final int nf;
    final double[] pmin, pmax, pc; // per face bounds and centroid, 3 each
    final int[] idx;
    double[] bb = new double[12 * 64];
    int[] link = new int[2 * 64];
    int nodes = 0;
    int maxDepth = 0;
    final double pad;
    // bin scratch
    final int[] binCount = new int[BINS];
    final double[] binBox = new double[6 * BINS];
    final double[] rightArea = new double[BINS];
    final int[] rightCount = new int[BINS];

    BvhBuilder(double[] xyz, int[] tri, Tolerances tol) {
        this.xyz = xyz;
        this.tri = tri;
        this.tol = tol;
        this.nf = tri.length / 3;
        pmin = new double[3 * nf];
        pmax = new double[3 * nf];
        pc = new double[3 * nf];
        idx = new int[nf];
        pad = tol.weld();
        for (int f = 0; f < nf; f++) {
            idx[f] = f;
            for (int a = 0; a < 3; a++) {
                double v0 = xyz[3 * tri[3 * f] + a], v1 = xyz[3 * tri[3 * f + 1] + a], v2 = xyz[3 * tri[3 * f + 2] + a];
                pmin[3 * f + a] = Math.min(v0, Math.min(v1, v2));
                pmax[3 * f + a] = Math.max(v0, Math.max(v1, v2));
                pc[3 * f + a] = (v0 + v1 + v2) / 3;
            }
        }
    }

    /** The build's progress (cancellation point every 1,024 nodes). */
    private Progress progress = Progress.NONE;

    Bvh build(Progress progress) {
        this.progress = progress;
        progress.check(0, Boundary.BUILD_STAGES);
        int root = newNode();
        int m = chooseSplit(0, nf, 1);
        if (m < 0) {
            setChild(root, 0, 0, nf, 2);
            // empty second child: an empty box is never entered
            int b = root * 12 + 6;
            for (int a = 0; a < 3; a++) {
                bb[b + a] = Double.POSITIVE_INFINITY;
                bb[b + 3 + a] = Double.NEGATIVE_INFINITY;
            }
            link[2 * root + 1] = ~0;
            maxDepth = 2;
        } else {
            fill(root, 0, m, nf, 1);
        }
        // slot data in leaf order
        double[] td = new double[Bvh.TS * nf], cen = new double[3 * nf];
        double maxAbs = 0;
        for (double c : xyz) maxAbs = Math.max(maxAbs, Math.abs(c));
        double vol = 0;
        for (int s = 0; s < nf; s++) {
            int f = idx[s];
            int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], c = 3 * tri[3 * f + 2];
            for (int k = 0; k < 3; k++) {
                td[Bvh.TS * s + Bvh.TV + k] = xyz[a + k];
                td[Bvh.TS * s + Bvh.TV + 3 + k] = xyz[b + k];
                td[Bvh.TS * s + Bvh.TV + 6 + k] = xyz[c + k];
                cen[3 * s + k] = pc[3 * f + k];
            }
            double ux = xyz[b] - xyz[a], uy = xyz[b + 1] - xyz[a + 1], uz = xyz[b + 2] - xyz[a + 2];
            double wx = xyz[c] - xyz[a], wy = xyz[c + 1] - xyz[a + 1], wz = xyz[c + 2] - xyz[a + 2];
            double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
            double l = Math.sqrt(nx * nx + ny * ny + nz * nz);
            if (0.5 * l > tol.area()) {
                td[Bvh.TS * s] = nx / l;
                td[Bvh.TS * s + 1] = ny / l;
                td[Bvh.TS * s + 2] = nz / l;
                td[Bvh.TS * s + 3] = (nx * xyz[a] + ny * xyz[a + 1] + nz * xyz[a + 2]) / l;
            }
            vol += (xyz[a] * (xyz[b + 1] * xyz[c + 2] - xyz[b + 2] * xyz[c + 1])
                    - xyz[a + 1] * (xyz[b] * xyz[c + 2] - xyz[b + 2] * xyz[c])
                    + xyz[a + 2] * (xyz[b] * xyz[c + 1] - xyz[b + 1] * xyz[c])) / 6;
        }
        double[] root6 = new double[6];
        for (int a = 0; a < 3; a++) {
            root6[a] = Math.min(bb[a], bb[6 + a]);
            root6[3 + a] = Math.max(bb[3 + a], bb[9 + a]);
        }
        int[] fb = new int[Bvh.NS * nodes];
        for (int n = 0; n < nodes; n++) {
            for (int i = 0; i < 12; i++) {
                double v = bb[12 * n + i];
                fb[Bvh.NS * n + i] = Float.floatToRawIntBits(i % 6 < 3 ? floorFloat(v) : ceilFloat(v));
            }
            fb[Bvh.NS * n + 12] = link[2 * n];
            fb[Bvh.NS * n + 13] = link[2 * n + 1];
        }
        // The plane prefilter compares distances computed with round-off of a few ulps of the
        // largest coordinate; the weld length (or 64 ulps of it, if larger) is far beyond that.
        double slack = Math.max(tol.weld(), 64 * Watertight.U * maxAbs);
        volume = vol;
        Bvh tree = new Bvh(nf, td, cen, idx, fb, nodes, maxDepth, root6, slack);
        progress.check(1, Boundary.BUILD_STAGES);
        OccupancyGrid grid = OccupancyGrid.build(root6, td, nf, pad, tree.maxAbs, tol, progress.within(1, 2, Boundary.BUILD_STAGES));
        progress.check(2, Boundary.BUILD_STAGES);
        tree.attach(grid, progress.within(2, 3, Boundary.BUILD_STAGES));
        progress.check(3, Boundary.BUILD_STAGES);
        return tree;
    }

    int newNode() {
        if ((nodes & 1023) == 1023) progress.check(0, Boundary.BUILD_STAGES);
        if (12 * (nodes + 1) > bb.length) {
            bb = Arrays.copyOf(bb, 2 * bb.length);
            link = Arrays.copyOf(link, 2 * link.length);
        }
        return nodes++;
    }

    /** Fills node with children [lo, mid) and [mid, hi). */
    void fill(int node, int lo, int mid, int hi, int depth) {
        maxDepth = Math.max(maxDepth, depth + 1);
        for (int c = 0; c < 2; c++) {
            int clo = c == 0 ? lo : mid, chi = c == 0 ? mid : hi;
            int m = chooseSplit(clo, chi, depth + 1);
            if (m < 0) {
                setChild(node, c, clo, chi, depth + 1);
            } else {
                int child = newNode();
                setBox(node, c, clo, chi);
                link[2 * node + c] = child;
                fill(child, clo, m, chi, depth + 1);
            }
        }
    }

    void setChild(int node, int c, int lo, int hi, int depth) {
        setBox(node, c, lo, hi);
        link[2 * node + c] = ~(lo << 4 | (hi - lo));
    }

    void setBox(int node, int c, int lo, int hi) {
        int b = node * 12 + 6 * c;
        for (int a = 0; a < 3; a++) {
            double mn = Double.POSITIVE_INFINITY, mx = Double.NEGATIVE_INFINITY;
            for (int i = lo; i < hi; i++) {
                mn = Math.min(mn, pmin[3 * idx[i] + a]);
                mx = Math.max(mx, pmax[3 * idx[i] + a]);
            }
            bb[b + a] = Math.nextDown(mn - pad);
            bb[b + 3 + a] = Math.nextUp(mx + pad);
        }
    }

    /** Returns the split position for [lo, hi) (partitioning idx), or -1 to make a leaf. */
    int chooseSplit(int lo, int hi, int depth) {
        int n = hi - lo;
        if (n <= 1) return -1;
        double[] cmin = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        double[] cmax = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        double[] bmin = cmin.clone(), bmax = cmax.clone();
        for (int i = lo; i < hi; i++) {
            int f = idx[i];
            for (int a = 0; a < 3; a++) {
                cmin[a] = Math.min(cmin[a], pc[3 * f + a]);
                cmax[a] = Math.max(cmax[a], pc[3 * f + a]);
                bmin[a] = Math.min(bmin[a], pmin[3 * f + a]);
                bmax[a] = Math.max(bmax[a], pmax[3 * f + a]);
            }
        }
        int bestAxis = -1, bestBin = -1;
        double bestCost = Double.POSITIVE_INFINITY;
        if (depth < SAH_DEPTH_LIMIT) {
            for (int a = 0; a < 3; a++) {
                double ext = cmax[a] - cmin[a];
                if (!(ext > 0)) continue;
                double scale = BINS / ext;
                Arrays.fill(binCount, 0);
                for (int k = 0; k < BINS; k++) {
                    for (int j = 0; j < 3; j++) {
                        binBox[6 * k + j] = Double.POSITIVE_INFINITY;
                        binBox[6 * k + 3 + j] = Double.NEGATIVE_INFINITY;
                    }
                }
                for (int i = lo; i < hi; i++) {
                    int f = idx[i];
                    int k = bin(pc[3 * f + a], cmin[a], scale);
                    binCount[k]++;
                    for (int j = 0; j < 3; j++) {
                        binBox[6 * k + j] = Math.min(binBox[6 * k + j], pmin[3 * f + j]);
                        binBox[6 * k + 3 + j] = Math.max(binBox[6 * k + 3 + j], pmax[3 * f + j]);
                    }
                }
                // sweep from the right
                double[] r = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
                    Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
                int rc = 0;
                for (int k = BINS - 1; k > 0; k--) {
                    rc += binCount[k];
                    grow(r, binBox, 6 * k);
                    rightCount[k] = rc;
                    rightArea[k] = area(r);
                }
                double[] l = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
                    Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
                int lc = 0;
                for (int k = 0; k < BINS - 1; k++) {
                    lc += binCount[k];
                    grow(l, binBox, 6 * k);
                    int rcount = rightCount[k + 1];
                    if (lc == 0 || rcount == 0) continue;
                    double cost = area(l) * lc + rightArea[k + 1] * rcount;
                    if (cost < bestCost) {
                        bestCost = cost;
                        bestAxis = a;
                        bestBin = k;
                    }
                }
            }
        }
        double parentArea = area(new double[] {bmin[0], bmin[1], bmin[2], bmax[0], bmax[1], bmax[2]});
        if (bestAxis >= 0) {
            double splitCost = SAH_TRAVERSAL + (parentArea > 0 ? bestCost / parentArea : n);
            if (n <= MAX_LEAF && n <= splitCost) return -1;
            // partition by bin
            double scale = BINS / (cmax[bestAxis] - cmin[bestAxis]);
            int i = lo, j = hi - 1;
            while (i <= j) {
                if (bin(pc[3 * idx[i] + bestAxis], cmin[bestAxis], scale) <= bestBin) {
                    i++;
                } else {
                    int t = idx[i]; idx[i] = idx[j]; idx[j] = t;
                    j--;
                }
            }
            if (i > lo && i < hi) return i;
        }
        if (n <= MAX_LEAF_FORCED && (bestAxis < 0 || n <= MAX_LEAF)) return -1;
        // median split along the widest centroid axis
        int axis = 0;
        for (int a = 1; a < 3; a++) if (cmax[a] - cmin[a] > cmax[axis] - cmin[axis]) axis = a;
        final int ax = axis;
        Integer[] boxed = new Integer[n];
        for (int k = 0; k < n; k++) boxed[k] = idx[lo + k];
        Arrays.sort(boxed, (p, q) -> Double.compare(pc[3 * p + ax], pc[3 * q + ax]));
        for (int k = 0; k < n; k++) idx[lo + k] = boxed[k];
        return lo + n / 2;
    }

    /** The largest float <= v (infinities kept). */
    static float floorFloat(double v) {
        float f = (float) v;
        return f > v ? Math.nextDown(f) : f;
    }

    /** The smallest float >= v (infinities kept). */
    static float ceilFloat(double v) {
        float f = (float) v;
        return f < v ? Math.nextUp(f) : f;
    }

    static int bin(double c, double mn, double scale) {
        int k = (int) ((c - mn) * scale);
        return k < 0 ? 0 : (k >= BINS ? BINS - 1 : k);
    }

    static void grow(double[] box, double[] src, int o) {
        for (int j = 0; j < 3; j++) {
            box[j] = Math.min(box[j], src[o + j]);
            box[3 + j] = Math.max(box[3 + j], src[o + 3 + j]);
        }
    }

    static double area(double[] b) {
        double x = b[3] - b[0], y = b[4] - b[1], z = b[5] - b[2];
        if (!(x >= 0 && y >= 0 && z >= 0)) return 0;
        return 2 * (x * y + y * z + z * x);
    }
}
