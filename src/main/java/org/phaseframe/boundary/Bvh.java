package org.phaseframe.boundary;

import java.util.concurrent.atomic.AtomicLong;

/**
 * The triangle store and bounding-volume hierarchy of a {@link Boundary}, with its traversals:
 * the one-sided first-hit segment query (handing short segments to the {@link OccupancyGrid}'s
 * walk) and the signed-crossing ray cast of containment. Triangles are kept in BVH leaf order,
 * {@value #TS} doubles per slot (unit normal, plane offset, vertices a, b, c), with float planes
 * for the prefilter, centroids and the slot-to-face map. Each node is one 64-byte block of
 * {@value #NS} ints: both children's boxes as float bits (padded by weld, rounded outward) and two
 * links (>= 0 a node, < 0 a leaf {@code ~(start << 4 | count)}). Built by {@link BvhBuilder};
 * immutable afterwards, thread-safe (traversal stacks come from the boundary's per-thread
 * {@link Scratch}). Package-private: {@link Boundary} documents the contract.
 */
final class Bvh {

    /** Stride of {@link #td}; the vertices start at offset {@value #TV}. */
    static final int TS = 13, TV = 4;
    /** Stride of {@link #bb}. */
    static final int NS = 16;
    /** Segments whose box is longer than this many grid cells (summed over the axes) also get the slab test. */
    private static final double SLAB_CELLS = 12;
    /** Fixed ray directions of containment: +x first (the classic degenerate case), then two generic ones. */
    private static final double[] RAY_DIRS = {
        1, 0, 0,
        0.5773502691896258, 0.6123724356957945, 0.5400617248673217,
        -0.4472135954999579, 0.7071067811865476, -0.5477225575051661};
    private static final int AMBIGUOUS = Integer.MIN_VALUE;

    final int faceCount;
    /** Per slot (BVH leaf order), {@value #TS} doubles: unit normal (zero for a degenerate face),
     *  plane offset n . a, then the vertices a, b, c. */
    final double[] td;
    /** Centroids, 3 per slot. */
    final double[] cen;
    /** Slot -> original face index. */
    final int[] faceOf;
    /** Per node, {@value #NS} ints: box of child 0 (min xyz, max xyz) then box of child 1 as float
     *  bits (rounded outward), then the two links; one node is one 64-byte block. */
    final int[] bb;
    final int nodeCount;
    final int depth;
    final double rMinX, rMinY, rMinZ, rMaxX, rMaxY, rMaxZ;
    /** Margin of the plane prefilter of the segment-triangle test: far above its round-off. */
    private final double planeSlack;
    /** Per slot, 4 floats: the face plane (unit normal, offset) rounded to float, for the prefilter. */
    private final float[] pl;
    /** Largest coordinate magnitude of the faces' vertices (for the float prefilter's error bound). */
    final double maxAbs;
    /** The grid in front of the tree (set once, right after construction). */
    private OccupancyGrid grid;
    final ThreadLocal<Scratch> scratch;
    /** Ray casts of containment re-cast after an ambiguous one (statistics, all threads). */
    final AtomicLong recasts = new AtomicLong();

    Bvh(int faceCount, double[] td, double[] cen, int[] faceOf, int[] bb, int nodeCount, int depth,
        double[] root, double planeSlack) {
        this.faceCount = faceCount;
        this.td = td;
        this.planeSlack = planeSlack;
        this.pl = new float[4 * faceCount];
        double m = 0;
        for (int i = 0; i < faceCount; i++) {
            for (int k = 0; k < 4; k++) pl[4 * i + k] = (float) td[TS * i + k];
            for (int k = 0; k < 9; k++) m = Math.max(m, Math.abs(td[TS * i + TV + k]));
        }
        this.maxAbs = m;
        this.cen = cen;
        this.faceOf = faceOf;
        this.bb = bb;
        this.nodeCount = nodeCount;
        this.depth = depth;
        this.rMinX = root[0];
        this.rMinY = root[1];
        this.rMinZ = root[2];
        this.rMaxX = root[3];
        this.rMaxY = root[4];
        this.rMaxZ = root[5];
        final int stackSize = 2 * depth + 8;
        this.scratch = ThreadLocal.withInitial(() -> new Scratch(stackSize));
    }

    /** Attaches the occupancy grid (build time, once) and classifies its face-free cells. */
    void attach(OccupancyGrid g, org.phaseframe.geom.Progress progress) {
        if (grid != null) throw new IllegalStateException("grid already attached");
        grid = g;
        g.classifyClearCells(this, progress);
    }

    OccupancyGrid grid() { return grid; }

    /**
     * Closest back-side crossing of o + t d for t in [tmin, tmax]; returns the slot and writes the
     * unclamped t into s.hit[0].
     */
    int hit(double px, double py, double pz, double dx, double dy, double dz,
            double tmin, double tmax, boolean gridChecked, Scratch s) {
        return hit(px, py, pz, dx, dy, dz, tmin, tmax, gridChecked, OccupancyGrid.WALK_CELLS, s);
    }

    /**
     * {@link #hit(double, double, double, double, double, double, double, double, boolean, Scratch)}
     * with the walk's length limit given: segments whose box spans at most {@code walkCells} grid
     * cells (summed over the axes) walk the grid. Both paths give the same t (the same arithmetic
     * on the same faces); where two faces tie at the first crossing they may report different ones.
     */
    int hit(double px, double py, double pz, double dx, double dy, double dz,
            double tmin, double tmax, boolean gridChecked, double walkCells, Scratch s) {
        // the segment's bounding box over [tmin, tmax] (for the grid and for box overlap)
        double sx0 = px + tmin * dx, sx1 = px + tmax * dx, sy0 = py + tmin * dy, sy1 = py + tmax * dy;
        double sz0 = pz + tmin * dz, sz1 = pz + tmax * dz;
        double lox = Math.min(sx0, sx1), hix = Math.max(sx0, sx1);
        double loy = Math.min(sy0, sy1), hiy = Math.max(sy0, sy1);
        double loz = Math.min(sz0, sz1), hiz = Math.max(sz0, sz1);
        if (!gridChecked && grid.clear(lox, loy, loz, hix, hiy, hiz)) {
            s.hit[0] = tmax;
            return -1;
        }
        // Watertight shear (Woop et al. 2013): kz = dominant axis, kx/ky swapped to keep handedness.
        double adx = Math.abs(dx), ady = Math.abs(dy), adz = Math.abs(dz);
        int kz = adx >= ady ? (adx >= adz ? 0 : 2) : (ady >= adz ? 1 : 2);
        double dk = kz == 0 ? dx : kz == 1 ? dy : dz;
        double sz = 1.0 / dk;
        // rows of the shear: X = r[kx] - Sx r[kz], Y = r[ky] - Sy r[kz], Z = Sz r[kz]
        double x0, x1, x2, y0, y1, y2, z0 = 0, z1 = 0, z2 = 0;
        if (kz == 0) {
            z0 = sz;
            if (dk >= 0) { x0 = -dy * sz; x1 = 1; x2 = 0; y0 = -dz * sz; y1 = 0; y2 = 1; }
            else { x0 = -dz * sz; x1 = 0; x2 = 1; y0 = -dy * sz; y1 = 1; y2 = 0; }
        } else if (kz == 1) {
            z1 = sz;
            if (dk >= 0) { x0 = 0; x1 = -dz * sz; x2 = 1; y0 = 1; y1 = -dx * sz; y2 = 0; }
            else { x0 = 1; x1 = -dx * sz; x2 = 0; y0 = 0; y1 = -dz * sz; y2 = 1; }
        } else {
            z2 = sz;
            if (dk >= 0) { x0 = 1; x1 = 0; x2 = -dx * sz; y0 = 0; y1 = 1; y2 = -dy * sz; }
            else { x0 = 0; x1 = 1; x2 = -dy * sz; y0 = 1; y1 = 0; y2 = -dx * sz; }
        }
        // Prefilter margin: the weld margin plus the error of using float planes, at most 2^-24
        // relative per component, times the magnitudes involved (point, offset, direction), doubled.
        final double slack = planeSlack + 0x1p-22 * (Math.abs(px) + Math.abs(py) + Math.abs(pz) + maxAbs
                + (Math.abs(tmin) + Math.abs(tmax)) * (Math.abs(dx) + Math.abs(dy) + Math.abs(dz)));
        // Short segments walk the grid cells they pass through and test those cells' faces.
        if (grid.walkable(hix - lox + (hiy - loy) + (hiz - loz), walkCells)) {
            return grid.walk(px, py, pz, dx, dy, dz, tmin, tmax, x0, x1, x2, y0, y1, y2, z0, z1, z2, slack, s);
        }
        // Slab inverses; a zero component gets a huge finite inverse so that no 0 * inf = NaN arises.
        double ix = dx == 0 ? Double.MAX_VALUE : 1.0 / dx;
        double iy = dy == 0 ? Double.MAX_VALUE : 1.0 / dy;
        double iz = dz == 0 ? Double.MAX_VALUE : 1.0 / dz;
        int nx = ix >= 0 ? 0 : 3, ny = iy >= 0 ? 1 : 4, nz = iz >= 0 ? 2 : 5;
        int fx = 3 - nx, fy = 5 - ny, fz = 7 - nz;
        // the same slabs, relative to the box corner order: pre-multiplied origin
        double ox = px * ix, oy = py * iy, oz = pz * iz;
        final float[] pl = this.pl;

        final int[] bb = this.bb;
        final double[] td = this.td;
        int[] stack = s.stack;
        double[] tstack = s.tstack;
        int best = -1;
        double bestT = tmax;
        // Short segments (box within a few grid cells, i.e. a few triangle sizes): the box overlap
        // test alone is nearly as tight as the slab test and has no unpredictable branches.
        boolean slab = hix - lox + (hiy - loy) + (hiz - loz) > SLAB_CELLS * grid.h;
        int sp = 0;
        int node = 0;
        double nodeT = tmin;
        while (true) {
            if (nodeT <= bestT) {
                int b = node * NS;
                // Overlap of the segment's box with each child box: branch-free, rejects most
                // children of short segments; the slab test runs only on overlapping children.
                boolean h0 = fl(bb[b]) <= hix & fl(bb[b + 3]) >= lox & fl(bb[b + 1]) <= hiy & fl(bb[b + 4]) >= loy
                        & fl(bb[b + 2]) <= hiz & fl(bb[b + 5]) >= loz;
                boolean h1 = fl(bb[b + 6]) <= hix & fl(bb[b + 9]) >= lox & fl(bb[b + 7]) <= hiy & fl(bb[b + 10]) >= loy
                        & fl(bb[b + 8]) <= hiz & fl(bb[b + 11]) >= loz;
                double tn0 = 0, tn1 = 0;
                if (h0 && slab) {
                    tn0 = max(max(fl(bb[b + nx]) * ix - ox, fl(bb[b + ny]) * iy - oy), max(fl(bb[b + nz]) * iz - oz, tmin));
                    double tf0 = min(min(fl(bb[b + fx]) * ix - ox, fl(bb[b + fy]) * iy - oy), min(fl(bb[b + fz]) * iz - oz, bestT));
                    h0 = tn0 <= tf0;
                }
                if (h1 && slab) {
                    b += 6;
                    tn1 = max(max(fl(bb[b + nx]) * ix - ox, fl(bb[b + ny]) * iy - oy), max(fl(bb[b + nz]) * iz - oz, tmin));
                    double tf1 = min(min(fl(bb[b + fx]) * ix - ox, fl(bb[b + fy]) * iy - oy), min(fl(bb[b + fz]) * iz - oz, bestT));
                    h1 = tn1 <= tf1;
                }
                int l0 = bb[NS * node + 12], l1 = bb[NS * node + 13];
                if (h0 && h1 && tn1 < tn0) { // child 1 first
                    int tl = l0; l0 = l1; l1 = tl;
                    double tt = tn0; tn0 = tn1; tn1 = tt;
                } else if (!h0) {
                    l0 = l1; tn0 = tn1; h0 = h1; h1 = false;
                }
                // leaves now, nearer first
                for (int c = 0; c < 2; c++) {
                    int l = c == 0 ? l0 : l1;
                    if (!(c == 0 ? h0 : h1) || l >= 0) continue;
                    int code = ~l;
                    int start = code >>> 4, end = start + (code & 15);
                    for (int slot = start; slot < end; slot++) {
                        // Plane prefilter (thesis test 1): the segment must go from behind the plane to in front.
                        int q = 4 * slot;
                        double qn = pl[q] * px + pl[q + 1] * py + pl[q + 2] * pz - pl[q + 3];
                        double dn = pl[q] * dx + pl[q + 1] * dy + pl[q + 2] * dz;
                        if (qn + tmin * dn > slack || qn + bestT * dn < -slack) continue;
                        int o = TS * slot + TV;
                        double ax = td[o] - px, ay = td[o + 1] - py, az = td[o + 2] - pz;
                        double bx = td[o + 3] - px, by = td[o + 4] - py, bz = td[o + 5] - pz;
                        double cx = td[o + 6] - px, cy = td[o + 7] - py, cz = td[o + 8] - pz;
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
                        if (det == 0) continue; // segment in the face plane, or degenerate face
                        double Az = ax * z0 + ay * z1 + az * z2;
                        double Bz = bx * z0 + by * z1 + bz * z2;
                        double Cz = cx * z0 + cy * z1 + cz * z2;
                        double T = uu * Az + vv * Bz + ww * Cz;
                        // det < 0: t = T / det in [tmin, bestT]
                        if (T > tmin * det || T < bestT * det) continue;
                        double t = T / det;
                        if (t < bestT || best < 0) {
                            bestT = t;
                            best = slot;
                        }
                    }
                }
                // descend into the nearer internal child, push the farther one
                boolean i0 = h0 && l0 >= 0, i1 = h1 && l1 >= 0;
                if (i0 && i1) {
                    stack[sp] = l1;
                    tstack[sp] = tn1;
                    sp++;
                    node = l0;
                    nodeT = tn0;
                    continue;
                } else if (i0) {
                    node = l0;
                    nodeT = tn0;
                    continue;
                } else if (i1) {
                    node = l1;
                    nodeT = tn1;
                    continue;
                }
            }
            if (sp == 0) break;
            sp--;
            node = stack[sp];
            nodeT = tstack[sp];
        }
        s.hit[0] = bestT;
        return best;
    }

    private static float fl(int bits) { return Float.intBitsToFloat(bits); }

    private static double max(double a, double b) { return a >= b ? a : b; }

    private static double min(double a, double b) { return a <= b ? a : b; }

    /** Reference for tests: {@link Boundary#firstHit} over every face without the BVH (O(F)). Same triangle test. */
    int firstHitBruteForce(double px, double py, double pz, double qx, double qy, double qz, double[] out) {
        // A one-leaf walk over all slots with the same arithmetic: build a flat traversal by hand.
        double dx = qx - px, dy = qy - py, dz = qz - pz;
        if (dx == 0 && dy == 0 && dz == 0) return -1;
        int best = -1;
        double bestT = 1;
        for (int slot = 0; slot < faceCount; slot++) {
            double t = segmentTriangle(slot, px, py, pz, dx, dy, dz);
            if (!Double.isNaN(t) && t <= bestT && (best < 0 || t < bestT)) {
                best = slot;
                bestT = t;
            }
        }
        if (best < 0) return -1;
        double t = Watertight.clamp01(bestT);
        out[0] = t;
        out[1] = px + t * dx;
        out[2] = py + t * dy;
        out[3] = pz + t * dz;
        return faceOf[best];
    }

    /** Back-side watertight test of one slot against o + t d, t in [0,1]; NaN on a miss. */
    private double segmentTriangle(int slot, double px, double py, double pz, double dx, double dy, double dz) {
        // The same formulas as hitCore, written plainly (allocates; test reference only).
        double adx = Math.abs(dx), ady = Math.abs(dy), adz = Math.abs(dz);
        int kz = adx >= ady ? (adx >= adz ? 0 : 2) : (ady >= adz ? 1 : 2);
        int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
        double[] d = {dx, dy, dz};
        if (d[kz] < 0) { int t = kx; kx = ky; ky = t; }
        double sz = 1.0 / d[kz], sx = d[kx] * sz, sy = d[ky] * sz;
        double[] p = {px, py, pz};
        double[] X = new double[3], Y = new double[3], Z = new double[3];
        for (int v = 0; v < 3; v++) {
            double[] r = {td[TS * slot + TV + 3 * v] - p[0], td[TS * slot + TV + 3 * v + 1] - p[1], td[TS * slot + TV + 3 * v + 2] - p[2]};
            X[v] = r[kx] - sx * r[kz];
            Y[v] = r[ky] - sy * r[kz];
            Z[v] = sz * r[kz];
        }
        double uu = Watertight.det2(X[2], Y[1], Y[2], X[1]);
        double vv = Watertight.det2(X[0], Y[2], Y[0], X[2]);
        double ww = Watertight.det2(X[1], Y[0], Y[1], X[0]);
        if (uu > 0 || vv > 0 || ww > 0) return Double.NaN;
        double det = uu + vv + ww;
        if (det == 0) return Double.NaN;
        double T = uu * Z[0] + vv * Z[1] + ww * Z[2];
        if (T > 0 || T < det) return Double.NaN;
        return T / det;
    }

    /** {@link Boundary#contains} without the grid: the robust ray cast. */
    boolean containsByRay(double x, double y, double z) {
        if (!(x >= rMinX && x <= rMaxX && y >= rMinY && y <= rMaxY && z >= rMinZ && z <= rMaxZ)) return false;
        Scratch s = scratch.get();
        // Ray length: from inside the box, this reaches past the box in any direction.
        double len = 2 * ((rMaxX - rMinX) + (rMaxY - rMinY) + (rMaxZ - rMinZ));
        for (int r = 0; r < RAY_DIRS.length; r += 3) {
            int w = crossings(x, y, z, RAY_DIRS[r] * len, RAY_DIRS[r + 1] * len, RAY_DIRS[r + 2] * len, s);
            if (w != AMBIGUOUS) return w != 0;
            recasts.incrementAndGet();
        }
        return ClosestPoint.windingNumber(this, x, y, z) >= 0.5;
    }

    /** Signed crossing count along o + t d, t in (0, 1]; {@link #AMBIGUOUS} when any crossing is uncertain. */
    private int crossings(double px, double py, double pz, double dx, double dy, double dz, Scratch s) {
        double adx = Math.abs(dx), ady = Math.abs(dy), adz = Math.abs(dz);
        int kz = adx >= ady ? (adx >= adz ? 0 : 2) : (ady >= adz ? 1 : 2);
        double dk = kz == 0 ? dx : kz == 1 ? dy : dz;
        double sz = 1.0 / dk;
        double x0, x1, x2, y0, y1, y2, z0 = 0, z1 = 0, z2 = 0;
        if (kz == 0) {
            z0 = sz;
            if (dk >= 0) { x0 = -dy * sz; x1 = 1; x2 = 0; y0 = -dz * sz; y1 = 0; y2 = 1; }
            else { x0 = -dz * sz; x1 = 0; x2 = 1; y0 = -dy * sz; y1 = 1; y2 = 0; }
        } else if (kz == 1) {
            z1 = sz;
            if (dk >= 0) { x0 = 0; x1 = -dz * sz; x2 = 1; y0 = 1; y1 = -dx * sz; y2 = 0; }
            else { x0 = 1; x1 = -dx * sz; x2 = 0; y0 = 0; y1 = -dz * sz; y2 = 1; }
        } else {
            z2 = sz;
            if (dk >= 0) { x0 = 1; x1 = 0; x2 = -dx * sz; y0 = 0; y1 = 1; y2 = -dy * sz; }
            else { x0 = 0; x1 = 1; x2 = -dy * sz; y0 = 1; y1 = 0; y2 = -dx * sz; }
        }
        double ix = 1.0 / dx, iy = 1.0 / dy, iz = 1.0 / dz;
        final int[] bb = this.bb;
        final double[] td = this.td;
        int[] stack = s.stack;
        int count = 0;
        int sp = 0;
        stack[sp++] = 0;
        while (sp > 0) {
            int node = stack[--sp];
            for (int c = 0; c < 2; c++) {
                int b = node * NS + 6 * c;
                if (!segmentBox(bb, b, px, py, pz, ix, iy, iz, 0, 1)) continue;
                int l = bb[NS * node + 12 + c];
                if (l >= 0) {
                    stack[sp++] = l;
                    continue;
                }
                int code = ~l;
                int start = code >>> 4, end = start + (code & 15);
                for (int slot = start; slot < end; slot++) {
                    int o = TS * slot + TV;
                    double ax = td[o] - px, ay = td[o + 1] - py, az = td[o + 2] - pz;
                    double bx = td[o + 3] - px, by = td[o + 4] - py, bz = td[o + 5] - pz;
                    double cx = td[o + 6] - px, cy = td[o + 7] - py, cz = td[o + 8] - pz;
                    double Ax = ax * x0 + ay * x1 + az * x2, Ay = ax * y0 + ay * y1 + az * y2;
                    double Bx = bx * x0 + by * x1 + bz * x2, By = bx * y0 + by * y1 + bz * y2;
                    double Cx = cx * x0 + cy * x1 + cz * x2, Cy = cx * y0 + cy * y1 + cz * y2;
                    double uu = Watertight.det2(Cx, By, Cy, Bx);
                    double vv = Watertight.det2(Ax, Cy, Ay, Cx);
                    double ww = Watertight.det2(Bx, Ay, By, Ax);
                    boolean neg = uu < 0 || vv < 0 || ww < 0, pos = uu > 0 || vv > 0 || ww > 0;
                    if (neg && pos) continue; // exact: the ray misses this triangle
                    if (uu == 0 || vv == 0 || ww == 0) {
                        // The ray meets an edge or vertex (or the triangle is degenerate / edge-on).
                        // Degenerate faces never matter: skip them when their normal is zero.
                        if (td[TS * slot] == 0 && td[TS * slot + 1] == 0 && td[TS * slot + 2] == 0) continue;
                        return AMBIGUOUS;
                    }
                    double det = uu + vv + ww;
                    double Az = ax * z0 + ay * z1 + az * z2;
                    double Bz = bx * z0 + by * z1 + bz * z2;
                    double Cz = cx * z0 + cy * z1 + cz * z2;
                    double T = uu * Az + vv * Bz + ww * Cz;
                    double bound = Watertight.ERR_DEPTH * (Math.abs(uu * Az) + Math.abs(vv * Bz) + Math.abs(ww * Cz));
                    if (Math.abs(T) <= bound) return AMBIGUOUS; // the point is on this face's plane
                    boolean ahead = det < 0 ? T < 0 : T > 0;
                    if (!ahead) continue;
                    if (det < 0 ? T < det : T > det) continue; // beyond the ray end (cannot happen inside the box)
                    count += det < 0 ? 1 : -1;
                }
            }
        }
        return count;
    }

    /** Conservative segment-box overlap for o + t d, t in [t0, t1]; a 0/0 slab counts as overlapping. */
    private static boolean segmentBox(int[] bb, int b, double px, double py, double pz,
                                      double ix, double iy, double iz, double t0, double t1) {
        double tn = t0, tf = t1, a, c;
        a = (fl(bb[b]) - px) * ix; c = (fl(bb[b + 3]) - px) * ix;
        if (ix < 0) { double t = a; a = c; c = t; }
        if (a > tn) tn = a;
        if (c < tf) tf = c;
        a = (fl(bb[b + 1]) - py) * iy; c = (fl(bb[b + 4]) - py) * iy;
        if (iy < 0) { double t = a; a = c; c = t; }
        if (a > tn) tn = a;
        if (c < tf) tf = c;
        a = (fl(bb[b + 2]) - pz) * iz; c = (fl(bb[b + 5]) - pz) * iz;
        if (iz < 0) { double t = a; a = c; c = t; }
        if (a > tn) tn = a;
        if (c < tf) tf = c;
        return tn <= tf;
    }
}
