package org.phaseframe.boundary;

import java.util.Arrays;
import java.util.concurrent.atomic.AtomicLong;
import org.phaseframe.geom.Tolerances;

/**
 * The closed boundary of a fillable volume as a collision and containment surface: a triangle
 * bounding-volume hierarchy with one-sided first-hit segment queries, point-in-volume, the
 * generalised winding number, closest point, and the recursive bounce of the thesis ("Boundary
 * collisions", Figure 15; "Import of volumes": one bounce direction per face).
 *
 * <h2>Input and orientation</h2>
 * Coordinates are metres (any consistent length unit works; every tolerance comes from the
 * {@link Tolerances} passed to {@link #build}). The right-hand-rule normal of each face (a, b, c)
 * points <em>away</em> from the fillable region: outward on the outer shell, into the void on a
 * void shell. Several shells are allowed. The boundary is assumed closed (watertight); an open
 * mesh gives undefined containment answers but no exceptions. Zero-area faces (area below
 * {@link Tolerances#area()}) are kept for indexing, get a zero normal and are never hit.
 *
 * <h2>Data layout and speed</h2>
 * Triangles are copied into one {@code double[]} (9 per face) in BVH leaf order, with unit normals,
 * plane offsets and centroids alongside; the original face index is kept for every query result.
 * The BVH is built by binned SAH (16 bins, all three axes, median split as fallback). Each node
 * stores the boxes of both its children (12 doubles, padded outward by {@link Tolerances#weld()}
 * and one ulp, so they are conservative) and two links (child node or leaf range). Traversal is
 * iterative with a per-thread stack sized from the measured tree depth; no query allocates after
 * the first call on a thread.
 *
 * <h2>Robustness</h2>
 * The segment-triangle test is the watertight test of Woop, Benthin and Wald (2013, JCGT 2(1)):
 * vertices are translated to the segment start and sheared so the segment runs along +z; the three
 * 2D edge functions are then computed from per-vertex values that are identical for every face
 * sharing the vertex, and are exactly antisymmetric for a shared edge. Each edge function goes
 * through a floating-point filter and, when the filter cannot decide its sign, is recomputed with
 * Kahan's FMA 2x2 determinant, whose sign is exact. So a segment through a shared edge or vertex
 * hits at least one of the faces there: there are no cracks to leak through. Segment-box tests use
 * the padded boxes and NaN-ignoring comparisons (a 0/0 slab counts as a hit), so they are
 * conservative. {@link #contains} counts signed crossings along a fixed ray and re-casts along
 * another fixed direction whenever the ray meets an edge, vertex or face plane ambiguously; after
 * three ambiguous directions (the point is on the surface to within round-off) it falls back to
 * the winding number. {@link #bounce} tests segments extended by {@link Tolerances#nudge()} at both
 * ends, keeps every reflected end point at least {@code nudge} behind the face it hit, and moves
 * each restart point {@code nudge} toward the centre of the hit face and into the volume, so the
 * recursion progresses; it is bounded by {@value #MAX_BOUNCES} bounces.
 *
 * <h2>Mutability and threads</h2>
 * Immutable after {@link #build}. All queries are safe to call concurrently from several threads
 * (each thread gets its own traversal scratch through a {@link ThreadLocal}, created on its first
 * query). The only shared mutable state is the {@link #bounceLimitHits()} statistics counter.
 *
 * <h2>Complexity</h2>
 * Build O(F log F). {@link #firstHit}, {@link #contains}, {@link #closestPoint} and
 * {@link #bounce} are O(log F) on typical meshes; {@link #windingNumber} and {@link #volume} are
 * O(F) by design (they are the independent reference).
 */
public final class Boundary {

    /** Bound on the bounces of one {@link #bounce} call. */
    public static final int MAX_BOUNCES = 32;

    private static final int BINS = 16;
    /** Largest leaf the SAH may choose, and the largest leaf a degenerate range may form (4 bits). */
    private static final int MAX_LEAF = 8;
    private static final int MAX_LEAF_FORCED = 15;
    /** Below this depth the SAH chooses splits; deeper ranges are split at the median (bounds depth). */
    private static final int SAH_DEPTH_LIMIT = 48;
    /** SAH costs: traversal step relative to one triangle test. */
    private static final double SAH_TRAVERSAL = 1.0;

    private static final double U = 0x1p-53;
    /** Filter for a*b - c*d: the float result has the exact sign when |r| > ERR_DET2 (|ab|+|cd|). */
    private static final double ERR_DET2 = 4 * U;
    /** Relative bound under which the along-ray depth of a crossing counts as "on the face plane". */
    private static final double ERR_DEPTH = 64 * U;
    /** Fixed ray directions of {@link #contains}: +x first (the classic degenerate case), then two generic ones. */
    private static final double[] RAY_DIRS = {
        1, 0, 0,
        0.5773502691896258, 0.6123724356957945, 0.5400617248673217,
        -0.4472135954999579, 0.7071067811865476, -0.5477225575051661};
    private static final int AMBIGUOUS = Integer.MIN_VALUE;

    private final Tolerances tol;
    private final int faceCount;
    /** Triangle vertices in BVH order, 9 per slot. */
    private final double[] tv;
    /** Unit normals (zero for degenerate faces), 3 per slot. */
    private final double[] nrm;
    /** Plane offsets n . a, 1 per slot. */
    private final double[] off;
    /** Centroids, 3 per slot. */
    private final double[] cen;
    /** Slot -> original face index. */
    private final int[] faceOf;
    /** Per node: box of child 0 (min xyz, max xyz) then box of child 1. */
    private final double[] bb;
    /** Per node: 2 links; >= 0 a node index, < 0 a leaf ~(start << 4 | count). */
    private final int[] link;
    private final int nodeCount;
    private final int depth;
    private final double rMinX, rMinY, rMinZ, rMaxX, rMaxY, rMaxZ;
    private final double volume;
    private final ThreadLocal<Scratch> scratch;
    private final AtomicLong bounceLimitHits = new AtomicLong();
    private final AtomicLong containsRecasts = new AtomicLong();

    /** Per-thread traversal scratch. */
    private static final class Scratch {
        final int[] stack;
        final double[] tstack;
        final double[] hit = new double[4];

        Scratch(int size) {
            stack = new int[size];
            tstack = new double[size];
        }
    }

    private Boundary(Tolerances tol, int faceCount, double[] tv, double[] nrm, double[] off, double[] cen,
                     int[] faceOf, double[] bb, int[] link, int nodeCount, int depth, double[] root, double volume) {
        this.tol = tol;
        this.faceCount = faceCount;
        this.tv = tv;
        this.nrm = nrm;
        this.off = off;
        this.cen = cen;
        this.faceOf = faceOf;
        this.bb = bb;
        this.link = link;
        this.nodeCount = nodeCount;
        this.depth = depth;
        this.rMinX = root[0];
        this.rMinY = root[1];
        this.rMinZ = root[2];
        this.rMaxX = root[3];
        this.rMaxY = root[4];
        this.rMaxZ = root[5];
        this.volume = volume;
        final int stackSize = 2 * depth + 8;
        this.scratch = ThreadLocal.withInitial(() -> new Scratch(stackSize));
    }

    /**
     * Builds the boundary.
     *
     * @param xyz vertex coordinates, (x, y, z) triples (m); not retained
     * @param tri three vertex indices per face, each face (a, b, c) with its right-hand-rule normal
     *            pointing away from the fillable region; not retained
     * @param tol the scene's tolerances (normally {@code Tolerances.forScale(bbox diagonal)})
     * @throws IllegalArgumentException when an array is null, has a length that is not a multiple of
     *         3, holds a NaN or infinite coordinate, or an index outside the vertex range; or when
     *         there are no faces
     */
    public static Boundary build(double[] xyz, int[] tri, Tolerances tol) {
        if (xyz == null || tri == null || tol == null) throw new IllegalArgumentException("null argument");
        if (xyz.length % 3 != 0) throw new IllegalArgumentException("xyz length " + xyz.length + " is not a multiple of 3");
        if (tri.length % 3 != 0) throw new IllegalArgumentException("tri length " + tri.length + " is not a multiple of 3");
        if (tri.length == 0) throw new IllegalArgumentException("no faces");
        for (int i = 0; i < xyz.length; i++) {
            if (!Double.isFinite(xyz[i])) {
                throw new IllegalArgumentException("vertex " + i / 3 + " coordinate " + i % 3 + " is " + xyz[i]);
            }
        }
        int nv = xyz.length / 3;
        for (int i = 0; i < tri.length; i++) {
            if (tri[i] < 0 || tri[i] >= nv) {
                throw new IllegalArgumentException("face " + i / 3 + " vertex index " + tri[i] + " outside [0, " + nv + ")");
            }
        }
        return new Builder(xyz, tri, tol).build();
    }

    /** Number of faces (including degenerate ones). */
    public int faceCount() { return faceCount; }

    /** The tolerances this boundary was built with. */
    public Tolerances tolerances() { return tol; }

    /** Depth of the BVH (root = 1), for diagnostics. */
    public int bvhDepth() { return depth; }

    /** Number of BVH nodes (each holding two children), for diagnostics. */
    public int bvhNodeCount() { return nodeCount; }

    /** How many {@link #bounce} calls have hit {@link #MAX_BOUNCES} since build (all threads). */
    public long bounceLimitHits() { return bounceLimitHits.get(); }

    /** How many times {@link #contains} has re-cast a ray after an ambiguous one since build (all threads). */
    public long containsRecasts() { return containsRecasts.get(); }

    /**
     * Enclosed volume (m³): the sum over faces of the signed tetrahedron volumes a.(b x c)/6. Void
     * shells (normals into the void) subtract their volume. Computed once at build.
     */
    public double volume() { return volume; }

    /**
     * Unit face normals, 3 per face in the original face order; a new array each call. Degenerate
     * faces have the zero vector.
     */
    public double[] faceNormals() {
        double[] out = new double[3 * faceCount];
        for (int s = 0; s < faceCount; s++) {
            int f = faceOf[s];
            out[3 * f] = nrm[3 * s];
            out[3 * f + 1] = nrm[3 * s + 1];
            out[3 * f + 2] = nrm[3 * s + 2];
        }
        return out;
    }

    // ------------------------------------------------------------------------------------------
    // First hit

    /**
     * The first face crossed by the segment p -> q from its inner (back) side, i.e. while moving
     * along the face normal (one-sided faces: crossings from the front are ignored). Watertight: a
     * segment through a shared edge or vertex hits at least one face there.
     *
     * @param out length >= 4; on a hit receives t in [0, 1] (fraction along p -> q) then the hit point
     * @return the face index, or -1 when no face is crossed (out untouched); -1 also for p == q
     */
    public int firstHit(double px, double py, double pz, double qx, double qy, double qz, double[] out) {
        double dx = qx - px, dy = qy - py, dz = qz - pz;
        if (dx == 0 && dy == 0 && dz == 0) return -1;
        Scratch s = scratch.get();
        int slot = hitCore(px, py, pz, dx, dy, dz, 0, 1, s);
        if (slot < 0) return -1;
        double t = clamp01(s.hit[0]);
        out[0] = t;
        out[1] = px + t * dx;
        out[2] = py + t * dy;
        out[3] = pz + t * dz;
        return faceOf[slot];
    }

    /**
     * Closest back-side crossing of o + t d for t in [tmin, tmax]; returns the slot and writes the
     * unclamped t into s.hit[0].
     */
    private int hitCore(double px, double py, double pz, double dx, double dy, double dz,
                        double tmin, double tmax, Scratch s) {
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
        double ix = 1.0 / dx, iy = 1.0 / dy, iz = 1.0 / dz;
        int nx = ix >= 0 ? 0 : 3, ny = iy >= 0 ? 1 : 4, nz = iz >= 0 ? 2 : 5;
        int fx = 3 - nx, fy = 5 - ny, fz = 7 - nz;

        final double[] bb = this.bb, tv = this.tv;
        final int[] link = this.link;
        int[] stack = s.stack;
        double[] tstack = s.tstack;
        int best = -1;
        double bestT = tmax;
        int sp = 0;
        stack[sp] = 0;
        tstack[sp] = tmin;
        sp++;
        while (sp > 0) {
            sp--;
            if (tstack[sp] > bestT) continue;
            int node = stack[sp];
            int b = node * 12;
            // child 0
            double tn0 = tmin, tf0 = bestT, a;
            a = (bb[b + nx] - px) * ix; if (a > tn0) tn0 = a;
            a = (bb[b + fx] - px) * ix; if (a < tf0) tf0 = a;
            a = (bb[b + ny] - py) * iy; if (a > tn0) tn0 = a;
            a = (bb[b + fy] - py) * iy; if (a < tf0) tf0 = a;
            a = (bb[b + nz] - pz) * iz; if (a > tn0) tn0 = a;
            a = (bb[b + fz] - pz) * iz; if (a < tf0) tf0 = a;
            b += 6;
            double tn1 = tmin, tf1 = bestT;
            a = (bb[b + nx] - px) * ix; if (a > tn1) tn1 = a;
            a = (bb[b + fx] - px) * ix; if (a < tf1) tf1 = a;
            a = (bb[b + ny] - py) * iy; if (a > tn1) tn1 = a;
            a = (bb[b + fy] - py) * iy; if (a < tf1) tf1 = a;
            a = (bb[b + nz] - pz) * iz; if (a > tn1) tn1 = a;
            a = (bb[b + fz] - pz) * iz; if (a < tf1) tf1 = a;
            boolean h0 = tn0 <= tf0, h1 = tn1 <= tf1;
            int l0 = link[2 * node], l1 = link[2 * node + 1];
            if (h0 && h1 && tn1 < tn0) { // visit child 1 first
                int tl = l0; l0 = l1; l1 = tl;
                double tt = tn0; tn0 = tn1; tn1 = tt;
            } else if (!h0) {
                if (!h1) continue;
                l0 = l1; tn0 = tn1; h1 = false;
            }
            // now l0 (entry tn0) is hit and nearer; l1 (tn1) is hit iff h1
            for (int c = 0; c < 2; c++) {
                int l = c == 0 ? l0 : l1;
                if (c == 1 && !h1) break;
                if (l >= 0) continue; // internal nodes pushed below
                int code = ~l;
                int start = code >>> 4, end = start + (code & 15);
                for (int slot = start; slot < end; slot++) {
                    int o = 9 * slot;
                    double ax = tv[o] - px, ay = tv[o + 1] - py, az = tv[o + 2] - pz;
                    double bx = tv[o + 3] - px, by = tv[o + 4] - py, bz = tv[o + 5] - pz;
                    double cx = tv[o + 6] - px, cy = tv[o + 7] - py, cz = tv[o + 8] - pz;
                    double Ax = ax * x0 + ay * x1 + az * x2, Ay = ax * y0 + ay * y1 + az * y2;
                    double Bx = bx * x0 + by * x1 + bz * x2, By = bx * y0 + by * y1 + bz * y2;
                    double Cx = cx * x0 + cy * x1 + cz * x2, Cy = cx * y0 + cy * y1 + cz * y2;
                    double p1 = Cx * By, p2 = Cy * Bx;
                    double uu = p1 - p2;
                    if (Math.abs(uu) <= ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) uu = det2(Cx, By, Cy, Bx);
                    if (uu > 0) continue;
                    p1 = Ax * Cy; p2 = Ay * Cx;
                    double vv = p1 - p2;
                    if (Math.abs(vv) <= ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) vv = det2(Ax, Cy, Ay, Cx);
                    if (vv > 0) continue;
                    p1 = Bx * Ay; p2 = By * Ax;
                    double ww = p1 - p2;
                    if (Math.abs(ww) <= ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) ww = det2(Bx, Ay, By, Ax);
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
            // push internal children, far first so the near one pops first
            if (h1 && l1 >= 0 && tn1 <= bestT) {
                stack[sp] = l1;
                tstack[sp] = tn1;
                sp++;
            }
            if (l0 >= 0 && tn0 <= bestT) {
                stack[sp] = l0;
                tstack[sp] = tn0;
                sp++;
            }
        }
        s.hit[0] = bestT;
        return best;
    }

    /** a*b - c*d with an exactly correct sign (Kahan's algorithm; relative error <= 2u). */
    static double det2(double a, double b, double c, double d) {
        double w = c * d;
        double e = Math.fma(-c, d, w);
        double f = Math.fma(a, b, -w);
        return f + e;
    }

    private static double clamp01(double t) {
        return t < 0 ? 0 : (t > 1 ? 1 : t);
    }

    /** Reference for tests: {@link #firstHit} over every face without the BVH (O(F)). Same triangle test. */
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
        double t = clamp01(bestT);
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
            double[] r = {tv[9 * slot + 3 * v] - p[0], tv[9 * slot + 3 * v + 1] - p[1], tv[9 * slot + 3 * v + 2] - p[2]};
            X[v] = r[kx] - sx * r[kz];
            Y[v] = r[ky] - sy * r[kz];
            Z[v] = sz * r[kz];
        }
        double uu = det2(X[2], Y[1], Y[2], X[1]);
        double vv = det2(X[0], Y[2], Y[0], X[2]);
        double ww = det2(X[1], Y[0], Y[1], X[0]);
        if (uu > 0 || vv > 0 || ww > 0) return Double.NaN;
        double det = uu + vv + ww;
        if (det == 0) return Double.NaN;
        double T = uu * Z[0] + vv * Z[1] + ww * Z[2];
        if (T > 0 || T < det) return Double.NaN;
        return T / det;
    }

    // ------------------------------------------------------------------------------------------
    // Containment

    /**
     * True when the point is inside the fillable region (inside the outer shell, outside every
     * void). Counts signed crossings (exit +1, entry -1) along a fixed ray and answers "inside" for
     * a non-zero count; re-casts along another fixed direction when the ray meets an edge, a vertex
     * or passes within round-off of the point's own face plane; if three directions are ambiguous
     * (the point lies on the surface to within round-off) the answer is {@code windingNumber >= 0.5}.
     * Points outside the padded bounding box are outside.
     */
    public boolean contains(double x, double y, double z) {
        if (!(x >= rMinX && x <= rMaxX && y >= rMinY && y <= rMaxY && z >= rMinZ && z <= rMaxZ)) return false;
        Scratch s = scratch.get();
        // Ray length: from inside the box, this reaches past the box in any direction.
        double len = 2 * ((rMaxX - rMinX) + (rMaxY - rMinY) + (rMaxZ - rMinZ));
        for (int r = 0; r < RAY_DIRS.length; r += 3) {
            int w = crossings(x, y, z, RAY_DIRS[r] * len, RAY_DIRS[r + 1] * len, RAY_DIRS[r + 2] * len, s);
            if (w != AMBIGUOUS) return w != 0;
            containsRecasts.incrementAndGet();
        }
        return windingNumber(x, y, z) >= 0.5;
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
        final double[] bb = this.bb, tv = this.tv;
        final int[] link = this.link;
        int[] stack = s.stack;
        int count = 0;
        int sp = 0;
        stack[sp++] = 0;
        while (sp > 0) {
            int node = stack[--sp];
            for (int c = 0; c < 2; c++) {
                int b = node * 12 + 6 * c;
                if (!segmentBox(bb, b, px, py, pz, ix, iy, iz, 0, 1)) continue;
                int l = link[2 * node + c];
                if (l >= 0) {
                    stack[sp++] = l;
                    continue;
                }
                int code = ~l;
                int start = code >>> 4, end = start + (code & 15);
                for (int slot = start; slot < end; slot++) {
                    int o = 9 * slot;
                    double ax = tv[o] - px, ay = tv[o + 1] - py, az = tv[o + 2] - pz;
                    double bx = tv[o + 3] - px, by = tv[o + 4] - py, bz = tv[o + 5] - pz;
                    double cx = tv[o + 6] - px, cy = tv[o + 7] - py, cz = tv[o + 8] - pz;
                    double Ax = ax * x0 + ay * x1 + az * x2, Ay = ax * y0 + ay * y1 + az * y2;
                    double Bx = bx * x0 + by * x1 + bz * x2, By = bx * y0 + by * y1 + bz * y2;
                    double Cx = cx * x0 + cy * x1 + cz * x2, Cy = cx * y0 + cy * y1 + cz * y2;
                    double uu = det2(Cx, By, Cy, Bx);
                    double vv = det2(Ax, Cy, Ay, Cx);
                    double ww = det2(Bx, Ay, By, Ax);
                    boolean neg = uu < 0 || vv < 0 || ww < 0, pos = uu > 0 || vv > 0 || ww > 0;
                    if (neg && pos) continue; // exact: the ray misses this triangle
                    if (uu == 0 || vv == 0 || ww == 0) {
                        // The ray meets an edge or vertex (or the triangle is degenerate / edge-on).
                        // Degenerate faces never matter: skip them when their normal is zero.
                        if (nrm[3 * slot] == 0 && nrm[3 * slot + 1] == 0 && nrm[3 * slot + 2] == 0) continue;
                        return AMBIGUOUS;
                    }
                    double det = uu + vv + ww;
                    double Az = ax * z0 + ay * z1 + az * z2;
                    double Bz = bx * z0 + by * z1 + bz * z2;
                    double Cz = cx * z0 + cy * z1 + cz * z2;
                    double T = uu * Az + vv * Bz + ww * Cz;
                    double bound = ERR_DEPTH * (Math.abs(uu * Az) + Math.abs(vv * Bz) + Math.abs(ww * Cz));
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
    private static boolean segmentBox(double[] bb, int b, double px, double py, double pz,
                                      double ix, double iy, double iz, double t0, double t1) {
        double tn = t0, tf = t1, a, c;
        a = (bb[b] - px) * ix; c = (bb[b + 3] - px) * ix;
        if (ix < 0) { double t = a; a = c; c = t; }
        if (a > tn) tn = a;
        if (c < tf) tf = c;
        a = (bb[b + 1] - py) * iy; c = (bb[b + 4] - py) * iy;
        if (iy < 0) { double t = a; a = c; c = t; }
        if (a > tn) tn = a;
        if (c < tf) tf = c;
        a = (bb[b + 2] - pz) * iz; c = (bb[b + 5] - pz) * iz;
        if (iz < 0) { double t = a; a = c; c = t; }
        if (a > tn) tn = a;
        if (c < tf) tf = c;
        return tn <= tf;
    }

    /**
     * Generalised winding number (Jacobson et al. 2013): the sum over faces of the signed solid
     * angle subtended at the point (Van Oosterom and Strackee 1983), divided by 4 pi. About 1
     * inside the fillable region, 0 outside and 0 inside a void; about 0.5 on the surface. O(F),
     * independent of the BVH and of {@link #contains}. Allocation-free and thread-safe.
     */
    public double windingNumber(double x, double y, double z) {
        double sum = 0;
        for (int slot = 0; slot < faceCount; slot++) {
            int o = 9 * slot;
            double ax = tv[o] - x, ay = tv[o + 1] - y, az = tv[o + 2] - z;
            double bx = tv[o + 3] - x, by = tv[o + 4] - y, bz = tv[o + 5] - z;
            double cx = tv[o + 6] - x, cy = tv[o + 7] - y, cz = tv[o + 8] - z;
            double la = Math.sqrt(ax * ax + ay * ay + az * az);
            double lb = Math.sqrt(bx * bx + by * by + bz * bz);
            double lc = Math.sqrt(cx * cx + cy * cy + cz * cz);
            double det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
            double den = la * lb * lc + (ax * bx + ay * by + az * bz) * lc
                    + (ax * cx + ay * cy + az * cz) * lb + (bx * cx + by * cy + bz * cz) * la;
            sum += Math.atan2(det, den);
        }
        return sum / (2 * Math.PI);
    }

    // ------------------------------------------------------------------------------------------
    // Closest point

    /**
     * The closest point of the surface to (x, y, z).
     *
     * @param out length >= 3; receives the closest point
     * @return the index of a face containing that point (ties broken arbitrarily)
     */
    public int closestPoint(double x, double y, double z, double[] out) {
        Scratch s = scratch.get();
        int[] stack = s.stack;
        double[] tstack = s.tstack;
        final double[] bb = this.bb;
        final int[] link = this.link;
        double bestD2 = Double.POSITIVE_INFINITY;
        int best = -1;
        double bx = 0, by = 0, bz = 0;
        double[] cp = s.hit;
        int sp = 0;
        stack[sp] = 0;
        tstack[sp] = 0;
        sp++;
        while (sp > 0) {
            sp--;
            if (tstack[sp] > bestD2) continue;
            int node = stack[sp];
            double d0 = boxDist2(bb, node * 12, x, y, z), d1 = boxDist2(bb, node * 12 + 6, x, y, z);
            int l0 = link[2 * node], l1 = link[2 * node + 1];
            if (d1 < d0) {
                int tl = l0; l0 = l1; l1 = tl;
                double td = d0; d0 = d1; d1 = td;
            }
            // leaves now (near first), internal nodes pushed far first
            for (int c = 0; c < 2; c++) {
                int l = c == 0 ? l0 : l1;
                double dd = c == 0 ? d0 : d1;
                if (l >= 0 || dd > bestD2) continue;
                int code = ~l;
                int start = code >>> 4, end = start + (code & 15);
                for (int slot = start; slot < end; slot++) {
                    closestOnTriangle(slot, x, y, z, cp);
                    double ex = cp[0] - x, ey = cp[1] - y, ez = cp[2] - z;
                    double d2 = ex * ex + ey * ey + ez * ez;
                    if (d2 < bestD2) {
                        bestD2 = d2;
                        best = slot;
                        bx = cp[0];
                        by = cp[1];
                        bz = cp[2];
                    }
                }
            }
            if (l1 >= 0 && d1 <= bestD2) {
                stack[sp] = l1;
                tstack[sp] = d1;
                sp++;
            }
            if (l0 >= 0 && d0 <= bestD2) {
                stack[sp] = l0;
                tstack[sp] = d0;
                sp++;
            }
        }
        out[0] = bx;
        out[1] = by;
        out[2] = bz;
        return faceOf[best];
    }

    private static double boxDist2(double[] bb, int b, double x, double y, double z) {
        double dx = Math.max(Math.max(bb[b] - x, x - bb[b + 3]), 0);
        double dy = Math.max(Math.max(bb[b + 1] - y, y - bb[b + 4]), 0);
        double dz = Math.max(Math.max(bb[b + 2] - z, z - bb[b + 5]), 0);
        return dx * dx + dy * dy + dz * dz; // an empty box gives +inf
    }

    /** Closest point of slot's triangle to p (Ericson, Real-Time Collision Detection, 5.1.5). */
    private void closestOnTriangle(int slot, double px, double py, double pz, double[] out) {
        int o = 9 * slot;
        double ax = tv[o], ay = tv[o + 1], az = tv[o + 2];
        double abx = tv[o + 3] - ax, aby = tv[o + 4] - ay, abz = tv[o + 5] - az;
        double acx = tv[o + 6] - ax, acy = tv[o + 7] - ay, acz = tv[o + 8] - az;
        double apx = px - ax, apy = py - ay, apz = pz - az;
        double d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
        if (d1 <= 0 && d2 <= 0) { set(out, ax, ay, az); return; }
        double bpx = px - tv[o + 3], bpy = py - tv[o + 4], bpz = pz - tv[o + 5];
        double d3 = abx * bpx + aby * bpy + abz * bpz, d4 = acx * bpx + acy * bpy + acz * bpz;
        if (d3 >= 0 && d4 <= d3) { set(out, tv[o + 3], tv[o + 4], tv[o + 5]); return; }
        double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) {
            double v = d1 / (d1 - d3);
            set(out, ax + v * abx, ay + v * aby, az + v * abz);
            return;
        }
        double cpx = px - tv[o + 6], cpy = py - tv[o + 7], cpz = pz - tv[o + 8];
        double d5 = abx * cpx + aby * cpy + abz * cpz, d6 = acx * cpx + acy * cpy + acz * cpz;
        if (d6 >= 0 && d5 <= d6) { set(out, tv[o + 6], tv[o + 7], tv[o + 8]); return; }
        double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            double w = d2 / (d2 - d6);
            set(out, ax + w * acx, ay + w * acy, az + w * acz);
            return;
        }
        double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
            double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            double bx = tv[o + 3], by = tv[o + 4], bz = tv[o + 5];
            set(out, bx + w * (tv[o + 6] - bx), by + w * (tv[o + 7] - by), bz + w * (tv[o + 8] - bz));
            return;
        }
        double sum = va + vb + vc;
        if (!(sum > 0)) { set(out, ax, ay, az); return; } // degenerate triangle: any vertex
        double denom = 1.0 / sum;
        double v = vb * denom, w = vc * denom;
        set(out, ax + abx * v + acx * w, ay + aby * v + acy * w, az + abz * v + acz * w);
    }

    private static void set(double[] out, double x, double y, double z) {
        out[0] = x;
        out[1] = y;
        out[2] = z;
    }

    // ------------------------------------------------------------------------------------------
    // Recursive bounce

    /**
     * The recursive bounce of the thesis (Figure 15). The segment p1 -> p2 is tested; at the first
     * face crossed from inside, p2 is reflected in the face plane and the bounce vector (hit point
     * -> reflected p2) is tested again, until a bounce vector crosses nothing. The displacement
     * p2 - p1 is reflected in every hit face plane as well, so that on return p1 = p2' - v' carries
     * the reflected Verlet momentum; in-plane motion is kept, so particles slide along faces.
     *
     * <p>Robustness: segments are tested extended by {@code tol.nudge()} at both ends (so an end
     * point within nudge of a face is treated as a hit); each reflected end point is kept at least
     * nudge behind the hit face; each restart point is moved nudge toward the hit face's centroid
     * and nudge into the volume (the thesis's nudge off shared edges and vertices). After
     * {@value #MAX_BOUNCES} bounces the particle is put back at its start p1 with zero velocity
     * (p1 = p2 = start) and {@link #bounceLimitHits()} is incremented.
     *
     * @param p1      in: start position, which must be inside; out: effective previous position
     * @param p2      in: proposed end position; out: corrected end position, inside
     * @param faceHit if not null, {@code faceHit[f]} is set true for every face hit (length >= faceCount)
     * @return the number of bounces (0: the segment crossed nothing and p1, p2 are unchanged)
     */
    public int bounce(double[] p1, double[] p2, boolean[] faceHit) {
        double sx = p1[0], sy = p1[1], sz = p1[2];
        double ex = p2[0], ey = p2[1], ez = p2[2];
        double dx = ex - sx, dy = ey - sy, dz = ez - sz;
        double len2 = dx * dx + dy * dy + dz * dz;
        if (len2 == 0) return 0;
        double vx = dx, vy = dy, vz = dz;
        final double nudge = tol.nudge();
        Scratch s = scratch.get();
        int n = 0;
        while (true) {
            double len = Math.sqrt(len2);
            double et = nudge / len;
            int slot = hitCore(sx, sy, sz, dx, dy, dz, -et, 1 + et, s);
            if (slot < 0) break;
            if (n == MAX_BOUNCES) {
                bounceLimitHits.incrementAndGet();
                double ox = p1[0], oy = p1[1], oz = p1[2];
                p2[0] = ox;
                p2[1] = oy;
                p2[2] = oz;
                return n;
            }
            n++;
            if (faceHit != null) faceHit[faceOf[slot]] = true;
            double t = clamp01(s.hit[0]);
            double hx = sx + t * dx, hy = sy + t * dy, hz = sz + t * dz;
            double nx = nrm[3 * slot], ny = nrm[3 * slot + 1], nz = nrm[3 * slot + 2];
            double d = off[slot];
            // reflect the end point in the face plane, then keep it at least nudge behind the face
            double dist = nx * ex + ny * ey + nz * ez - d;
            ex -= 2 * dist * nx;
            ey -= 2 * dist * ny;
            ez -= 2 * dist * nz;
            double de = nx * ex + ny * ey + nz * ez - d;
            if (de > -nudge) {
                double k = de + nudge;
                ex -= k * nx;
                ey -= k * ny;
                ez -= k * nz;
            }
            double vn = vx * nx + vy * ny + vz * nz;
            vx -= 2 * vn * nx;
            vy -= 2 * vn * ny;
            vz -= 2 * vn * nz;
            // restart point: nudge toward the face centroid (off shared edges/vertices) and into the volume
            double gx = cen[3 * slot] - hx, gy = cen[3 * slot + 1] - hy, gz = cen[3 * slot + 2] - hz;
            double gl = Math.sqrt(gx * gx + gy * gy + gz * gz);
            if (gl > 0) {
                double k = gl > nudge ? nudge / gl : 1;
                hx += k * gx;
                hy += k * gy;
                hz += k * gz;
            }
            sx = hx - nudge * nx;
            sy = hy - nudge * ny;
            sz = hz - nudge * nz;
            dx = ex - sx;
            dy = ey - sy;
            dz = ez - sz;
            len2 = dx * dx + dy * dy + dz * dz;
            if (len2 == 0) break;
        }
        if (n == 0) return 0;
        p2[0] = ex;
        p2[1] = ey;
        p2[2] = ez;
        p1[0] = ex - vx;
        p1[1] = ey - vy;
        p1[2] = ez - vz;
        return n;
    }

    // ------------------------------------------------------------------------------------------
    // Build

    /** Binned-SAH BVH builder; build-time allocation only. */
    private static final class Builder {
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

        Builder(double[] xyz, int[] tri, Tolerances tol) {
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

        Boundary build() {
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
            double[] tv = new double[9 * nf], nrm = new double[3 * nf], off = new double[nf], cen = new double[3 * nf];
            double vol = 0;
            for (int s = 0; s < nf; s++) {
                int f = idx[s];
                int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], c = 3 * tri[3 * f + 2];
                for (int k = 0; k < 3; k++) {
                    tv[9 * s + k] = xyz[a + k];
                    tv[9 * s + 3 + k] = xyz[b + k];
                    tv[9 * s + 6 + k] = xyz[c + k];
                    cen[3 * s + k] = pc[3 * f + k];
                }
                double ux = xyz[b] - xyz[a], uy = xyz[b + 1] - xyz[a + 1], uz = xyz[b + 2] - xyz[a + 2];
                double wx = xyz[c] - xyz[a], wy = xyz[c + 1] - xyz[a + 1], wz = xyz[c + 2] - xyz[a + 2];
                double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
                double l = Math.sqrt(nx * nx + ny * ny + nz * nz);
                if (0.5 * l > tol.area()) {
                    nrm[3 * s] = nx / l;
                    nrm[3 * s + 1] = ny / l;
                    nrm[3 * s + 2] = nz / l;
                    off[s] = (nx * xyz[a] + ny * xyz[a + 1] + nz * xyz[a + 2]) / l;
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
            return new Boundary(tol, nf, tv, nrm, off, cen, idx, Arrays.copyOf(bb, 12 * nodes),
                    Arrays.copyOf(link, 2 * nodes), nodes, maxDepth, root6, vol);
        }

        int newNode() {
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
}
