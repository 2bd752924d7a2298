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
 * Triangles are copied into one {@code double[]} in BVH leaf order (13 per face: unit normal,
 * plane offset, vertices a, b, c) with centroids alongside; the original face index is kept for
 * every query result. The BVH is binary, built by binned SAH (16 bins, all three axes, leaves of at
 * most 8 faces, median split as fallback and below depth 48). Each node is one 64-byte block of
 * an {@code int[]}: the boxes of both children as float bits, padded outward by
 * {@link Tolerances#weld()} and rounded outward to float, and two links (child node or leaf range).
 * Traversal is iterative (near child first, the far one on a per-thread stack sized from the tree
 * depth). In front of the BVH sits an occupancy grid (about 32 cells per face, at most 2^21 cells,
 * one bit each): a cell is marked when a face comes within weld of it. A segment whose box
 * covers only unmarked cells crosses no face (answered without the BVH), and {@link #contains} of
 * a point in an unmarked cell is a table look-up (each face-free component of cells is classified
 * once at build by a robust ray cast). Every marked cell also lists the faces that marked it (a
 * CSR array over the marked cells, found by rank in the bit array, with a copy of each listed
 * face's float plane and vertices in list order). A short segment (its box spans at most
 * {@value #WALK_CELLS} cells, summed over the axes) does not use the BVH: it walks the cells it
 * passes through in order (3D DDA) and tests the listed faces of each marked cell whose plane it
 * crosses within that cell, stopping after the first cell that ends at or beyond a hit. Inside the leaves, a plane test (the thesis's test 1, with a
 * margin of weld) rejects faces whose plane the segment does not cross before the exact test.
 * No query allocates after the first call on a thread.
 *
 * <h2>Robustness</h2>
 * The segment-triangle test is the watertight test of Woop, Benthin and Wald (2013, JCGT 2(1)):
 * vertices are translated to the segment start and sheared so the segment runs along +z; the three
 * 2D edge functions are then computed from per-vertex values that are identical for every face
 * sharing the vertex, and are exactly antisymmetric for a shared edge. Each edge function goes
 * through a floating-point filter and, when the filter cannot decide its sign, is recomputed with
 * Kahan's FMA 2x2 determinant, whose sign is exact. So a segment through a shared edge or vertex
 * hits at least one of the faces there: there are no cracks to leak through. Segment-box tests use
 * the padded boxes, and a zero direction component gets a huge finite inverse (or, in the ray
 * cast, NaN-ignoring comparisons), so they are conservative; the grid, the cell walk and the plane prefilter only
 * ever reject faces that are farther than weld from the segment (the walk's round-off is checked
 * at build to be far below weld; otherwise short segments use the BVH too), so they never change an answer
 * (the differential tests check the BVH path against an all-faces loop that uses neither).
 * {@link #contains} counts signed crossings along a fixed ray and re-casts along another fixed
 * direction whenever the ray meets an edge, vertex or face plane ambiguously; after
 * three ambiguous directions (the point is on the surface to within round-off) it falls back to
 * the winding number. {@link #bounce} tests segments extended by {@link Tolerances#nudge()} at both
 * ends, keeps every reflected end point at least {@code nudge} behind the face it hit, and moves
 * each restart point {@code nudge} toward the centre of the hit face and into the volume, so the
 * recursion progresses; it is bounded by {@value #MAX_BOUNCES} bounces.
 *
 * <h2>Mutability and threads</h2>
 * Immutable after {@link #build}. All queries are safe to call concurrently from several threads
 * (each thread gets its own traversal scratch through a {@link ThreadLocal}, created on its first
 * query). The only shared mutable state is two statistics counters ({@link #bounceLimitHits()},
 * {@link #containsRecasts()}), updated atomically and only on rare paths.
 *
 * <h2>Complexity</h2>
 * Build O(F log F) plus O(grid cells). Memory about 110 bytes per face plus 64 bytes per node
 * plus the grid (at most 512 KB of bits and ranks) plus about 96 bytes per cell-list entry (about
 * 7 entries per face: 40 MB for the 60,160-face hammer). {@link #firstHit}, {@link #contains}, {@link #closestPoint} and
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
    private static final double SAH_TRAVERSAL = 4.0;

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
    /** Stride of {@link #td}; the vertices start at offset {@value #TV}. */
    private static final int TS = 13, TV = 4;
    /** Stride of {@link #bb}. */
    private static final int NS = 16;

    private final Tolerances tol;
    private final int faceCount;
    /** Per slot (BVH leaf order), {@value #TS} doubles: unit normal (zero for a degenerate face),
     *  plane offset n . a, then the vertices a, b, c. */
    private final double[] td;
    /** Centroids, 3 per slot. */
    private final double[] cen;
    /** Slot -> original face index. */
    private final int[] faceOf;
    /** Per node, {@value #NS} ints: box of child 0 (min xyz, max xyz) then box of child 1 as float
     *  bits (rounded outward), then the two links; one node is one 64-byte block. */
    private final int[] bb;
    /** Link values: >= 0 a node index, < 0 a leaf ~(start << 4 | count). */
    private final int nodeCount;
    private final int depth;
    private final double rMinX, rMinY, rMinZ, rMaxX, rMaxY, rMaxZ;
    private final double volume;
    /** Margin of the plane prefilter of the segment-triangle test: far above its round-off. */
    private final double planeSlack;
    /** Per slot, 4 floats: the face plane (unit normal, offset) rounded to float, for the prefilter. */
    private final float[] pl;
    /** Largest coordinate magnitude of the mesh (for the float prefilter's error bound). */
    private final double maxAbs;
    private final ThreadLocal<Scratch> scratch;
    /** Occupancy grid in front of the BVH: cell size, origin, dimensions, words per x-row. */
    private final double gh, gih, gx, gy, gz;
    private final int gnx, gny, gnz, gwords;
    /** Bit per cell: some face comes within {@link Tolerances#weld()} of the cell. */
    private final long[] surf;
    /** Bit per cell: the (face-free) cell lies inside the fillable region. */
    private final long[] inside;
    /** Per word of {@link #surf}: the number of marked cells before it (the rank of its first bit). */
    private final int[] cellRank;
    /** Cell -> face lists (CSR over the marked cells in rank order): the slots of the faces that
     *  marked cell r are {@code cellFace[cellStart[r] .. cellStart[r + 1])}, ascending. */
    private final int[] cellStart, cellFace;
    /** Per cell-list entry, copies of its face's float plane (4) and vertices (9), so that the
     *  walk reads each cell's faces from consecutive memory. */
    private final float[] cellPl;
    private final double[] cellTv;
    /** Whether short segments may walk the grid (the weld pad dwarfs the walk's round-off). */
    private final boolean gridWalk;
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

    private Boundary(Tolerances tol, int faceCount, double[] td, double[] cen, int[] faceOf, int[] bb,
                     int nodeCount, int depth, double[] root, double volume, double planeSlack, Grid g) {
        this.gh = g.h;
        this.gih = 1 / g.h;
        this.gx = g.x;
        this.gy = g.y;
        this.gz = g.z;
        this.gnx = g.nx;
        this.gny = g.ny;
        this.gnz = g.nz;
        this.gwords = g.words;
        this.surf = g.surf;
        this.inside = new long[g.surf.length];
        this.cellRank = g.rank;
        this.cellStart = g.cellStart;
        this.cellFace = g.cellFace;
        this.tol = tol;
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
        // The walk's cell and crossing-parameter round-off is a few ulps of the coordinates
        // involved (the mesh's plus a short segment's extent); the face lists are padded by weld.
        this.gridWalk = tol.weld() >= 0x1p-36 * (m + (g.nx + g.ny + g.nz) * g.h);
        int entries = gridWalk ? cellFace.length : 0;
        this.cellPl = new float[4 * entries];
        this.cellTv = new double[9 * entries];
        for (int e = 0; e < entries; e++) {
            int slot = cellFace[e];
            System.arraycopy(pl, 4 * slot, cellPl, 4 * e, 4);
            System.arraycopy(td, TS * slot + TV, cellTv, 9 * e, 9);
        }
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
        this.volume = volume;
        final int stackSize = 2 * depth + 8;
        this.scratch = ThreadLocal.withInitial(() -> new Scratch(stackSize));
        classifyClearCells();
    }

    /** Grid geometry handed from the builder. */
    private record Grid(double h, double x, double y, double z, int nx, int ny, int nz, int words, long[] surf,
                        int[] rank, int[] cellStart, int[] cellFace) {}

    /** For sizing the grid only: an extent below this fraction of the largest counts as this fraction. */
    private static final double GRID_FLAT_FLOOR = 1e-3;

    /** Segments whose box is longer than this many grid cells (summed over the axes) also get the slab test. */
    private static final double SLAB_CELLS = 12;

    /** Segments whose box spans at most this many grid cells (summed over the axes) walk the grid instead of the BVH. */
    private static final double WALK_CELLS = 16;

    /** Largest number of grid rows a segment's box may span for the grid filter to be tried. */
    private static final int GRID_MAX_ROWS = 64;

    private int cellBit(int i, int j, int k) { return ((k * gny + j) * gwords << 6) + i; }

    private static boolean bit(long[] a, int b) { return (a[b >>> 6] & (1L << b)) != 0; }

    private int cellIndex(double v, double origin, int n) {
        double c = (v - origin) * gih;
        return c <= 0 ? 0 : (c >= n - 1 ? n - 1 : (int) c);
    }

    /**
     * Labels the face-free cells: every 6-connected component of them lies on one side of the
     * surface (no face comes within weld of any of its cells), so one robust {@link #contains}
     * ray cast from one cell centre per component classifies all of it. Build time only.
     */
    private void classifyClearCells() {
        int cells = gnx * gny * gnz;
        boolean[] seen = new boolean[cells];
        int[] queue = new int[cells];
        for (int c0 = 0; c0 < cells; c0++) {
            int i0 = c0 % gnx, j0 = (c0 / gnx) % gny, k0 = c0 / (gnx * gny);
            if (seen[c0] || bit(surf, cellBit(i0, j0, k0))) continue;
            boolean in = containsByRay(gx + (i0 + 0.5) * gh, gy + (j0 + 0.5) * gh, gz + (k0 + 0.5) * gh);
            int head = 0, tail = 0;
            queue[tail++] = c0;
            seen[c0] = true;
            while (head < tail) {
                int c = queue[head++];
                int i = c % gnx, j = (c / gnx) % gny, k = c / (gnx * gny);
                if (in) {
                    int b = cellBit(i, j, k);
                    inside[b >>> 6] |= 1L << b;
                }
                for (int d = 0; d < 6; d++) {
                    int ii = i + (d == 0 ? 1 : d == 1 ? -1 : 0), jj = j + (d == 2 ? 1 : d == 3 ? -1 : 0);
                    int kk = k + (d == 4 ? 1 : d == 5 ? -1 : 0);
                    if (ii < 0 || jj < 0 || kk < 0 || ii >= gnx || jj >= gny || kk >= gnz) continue;
                    int cc = (kk * gny + jj) * gnx + ii;
                    if (seen[cc] || bit(surf, cellBit(ii, jj, kk))) continue;
                    seen[cc] = true;
                    queue[tail++] = cc;
                }
            }
        }
    }

    /** True when no face comes near the box [lo, hi] (decided by the occupancy grid); false when unsure. */
    private boolean gridClear(double lox, double loy, double loz, double hix, double hiy, double hiz) {
        int i0 = cellIndex(lox, gx, gnx), i1 = cellIndex(hix, gx, gnx);
        int j0 = cellIndex(loy, gy, gny), j1 = cellIndex(hiy, gy, gny);
        int k0 = cellIndex(loz, gz, gnz), k1 = cellIndex(hiz, gz, gnz);
        if ((j1 - j0 + 1) * (k1 - k0 + 1) > GRID_MAX_ROWS) return false;
        int w0 = i0 >>> 6, w1 = i1 >>> 6;
        long m0 = -1L << i0, m1 = -1L >>> (63 - (i1 & 63));
        final long[] surf = this.surf;
        for (int k = k0; k <= k1; k++) {
            for (int j = j0; j <= j1; j++) {
                int row = (k * gny + j) * gwords;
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
            out[3 * f] = td[TS * s];
            out[3 * f + 1] = td[TS * s + 1];
            out[3 * f + 2] = td[TS * s + 2];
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
        // the grid answers most short segments before the thread's scratch is even looked up
        double ex = px + dx, ey = py + dy, ez = pz + dz; // the end as hitCore computes it
        if (gridClear(Math.min(px, ex), Math.min(py, ey), Math.min(pz, ez), Math.max(px, ex), Math.max(py, ey), Math.max(pz, ez))) {
            return -1;
        }
        Scratch s = scratch.get();
        int slot = hitCore(px, py, pz, dx, dy, dz, 0, 1, true, s);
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
                        double tmin, double tmax, boolean gridChecked, Scratch s) {
        // the segment's bounding box over [tmin, tmax] (for the grid and for box overlap)
        double sx0 = px + tmin * dx, sx1 = px + tmax * dx, sy0 = py + tmin * dy, sy1 = py + tmax * dy;
        double sz0 = pz + tmin * dz, sz1 = pz + tmax * dz;
        double lox = Math.min(sx0, sx1), hix = Math.max(sx0, sx1);
        double loy = Math.min(sy0, sy1), hiy = Math.max(sy0, sy1);
        double loz = Math.min(sz0, sz1), hiz = Math.max(sz0, sz1);
        if (!gridChecked && gridClear(lox, loy, loz, hix, hiy, hiz)) {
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
        if (gridWalk && hix - lox + (hiy - loy) + (hiz - loz) <= WALK_CELLS * gh) {
            return walk(px, py, pz, dx, dy, dz, tmin, tmax, x0, x1, x2, y0, y1, y2, z0, z1, z2, slack, s);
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
        boolean slab = hix - lox + (hiy - loy) + (hiz - loz) > SLAB_CELLS * gh;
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
                        if (Math.abs(uu) <= ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) uu = det2(Cx, By, Cy, Bx);
                        if (uu > 0) continue;
                        p1 = Ax * Cy;
                        p2 = Ay * Cx;
                        double vv = p1 - p2;
                        if (Math.abs(vv) <= ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) vv = det2(Ax, Cy, Ay, Cx);
                        if (vv > 0) continue;
                        p1 = Bx * Ay;
                        p2 = By * Ax;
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

    /**
     * {@link #hitCore} for short segments: a 3D DDA (Amanatides and Woo 1987) through the grid
     * cells along o + t d, t in [tmin, tmax], testing the faces listed for each marked cell with
     * the same plane prefilter and the same watertight test as the BVH leaves. The walk stops after
     * the first cell whose exit parameter is at or beyond the best hit so far. Every face comes
     * within weld of each cell it is listed in, and every cell within weld of a face lists it, so
     * the walk's round-off (far below weld, see {@link #gridWalk}) never drops a face that the
     * segment crosses. Cells outside the grid hold no face: the walk ends when it leaves the grid.
     */
    private int walk(double px, double py, double pz, double dx, double dy, double dz, double tmin, double tmax,
                     double x0, double x1, double x2, double y0, double y1, double y2,
                     double z0, double z1, double z2, double slack, Scratch s) {
        final float[] pl = this.cellPl;
        final double[] tv = this.cellTv;
        final long[] surf = this.surf;
        final int[] rank = this.cellRank, cellStart = this.cellStart, cellFace = this.cellFace;
        final double h = gh;
        int i = cellIndex(px + tmin * dx, gx, gnx), j = cellIndex(py + tmin * dy, gy, gny);
        int k = cellIndex(pz + tmin * dz, gz, gnz);
        int si = dx > 0 ? 1 : -1, sj = dy > 0 ? 1 : -1, sk = dz > 0 ? 1 : -1;
        double ix = 1.0 / dx, iy = 1.0 / dy, iz = 1.0 / dz;
        // parameter of the next cell wall on each axis (+inf on an axis the segment runs parallel to)
        double tx = dx == 0 ? Double.POSITIVE_INFINITY : (gx + (dx > 0 ? i + 1 : i) * h - px) * ix;
        double ty = dy == 0 ? Double.POSITIVE_INFINITY : (gy + (dy > 0 ? j + 1 : j) * h - py) * iy;
        double tz = dz == 0 ? Double.POSITIVE_INFINITY : (gz + (dz > 0 ? k + 1 : k) * h - pz) * iz;
        int best = -1;
        double bestT = tmax;
        double tEnter = tmin;
        while (true) {
            double tExit = min(tx, min(ty, tz));
            int b = ((k * gny + j) * gwords << 6) + i;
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
                    if (Math.abs(uu) <= ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) uu = det2(Cx, By, Cy, Bx);
                    if (uu > 0) continue;
                    p1 = Ax * Cy;
                    p2 = Ay * Cx;
                    double vv = p1 - p2;
                    if (Math.abs(vv) <= ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) vv = det2(Ax, Cy, Ay, Cx);
                    if (vv > 0) continue;
                    p1 = Bx * Ay;
                    p2 = By * Ax;
                    double ww = p1 - p2;
                    if (Math.abs(ww) <= ERR_DET2 * (Math.abs(p1) + Math.abs(p2))) ww = det2(Bx, Ay, By, Ax);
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
                if (i < 0 || i >= gnx) break;
                tx = (gx + (si > 0 ? i + 1 : i) * h - px) * ix;
            } else if (ty <= tz) {
                j += sj;
                if (j < 0 || j >= gny) break;
                ty = (gy + (sj > 0 ? j + 1 : j) * h - py) * iy;
            } else {
                k += sk;
                if (k < 0 || k >= gnz) break;
                tz = (gz + (sk > 0 ? k + 1 : k) * h - pz) * iz;
            }
        }
        s.hit[0] = bestT;
        return best;
    }

    private static float fl(int bits) { return Float.intBitsToFloat(bits); }

    private static double max(double a, double b) { return a >= b ? a : b; }

    private static double min(double a, double b) { return a <= b ? a : b; }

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
            double[] r = {td[TS * slot + TV + 3 * v] - p[0], td[TS * slot + TV + 3 * v + 1] - p[1], td[TS * slot + TV + 3 * v + 2] - p[2]};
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
        int b = cellBit(cellIndex(x, gx, gnx), cellIndex(y, gy, gny), cellIndex(z, gz, gnz));
        if (!bit(surf, b)) return bit(inside, b);
        return containsByRay(x, y, z);
    }

    /** {@link #contains} without the grid: the robust ray cast. */
    boolean containsByRay(double x, double y, double z) {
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
                    double uu = det2(Cx, By, Cy, Bx);
                    double vv = det2(Ax, Cy, Ay, Cx);
                    double ww = det2(Bx, Ay, By, Ax);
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

    /**
     * Generalised winding number (Jacobson et al. 2013): the sum over faces of the signed solid
     * angle subtended at the point (Van Oosterom and Strackee 1983), divided by 4 pi. About 1
     * inside the fillable region, 0 outside and 0 inside a void; about 0.5 on the surface. O(F),
     * independent of the BVH and of {@link #contains}. Allocation-free and thread-safe.
     */
    public double windingNumber(double x, double y, double z) {
        double sum = 0;
        for (int slot = 0; slot < faceCount; slot++) {
            int o = TS * slot + TV;
            double ax = td[o] - x, ay = td[o + 1] - y, az = td[o + 2] - z;
            double bx = td[o + 3] - x, by = td[o + 4] - y, bz = td[o + 5] - z;
            double cx = td[o + 6] - x, cy = td[o + 7] - y, cz = td[o + 8] - z;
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
        final int[] bb = this.bb;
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
            double d0 = boxDist2(bb, node * NS, x, y, z), d1 = boxDist2(bb, node * NS + 6, x, y, z);
            int l0 = bb[NS * node + 12], l1 = bb[NS * node + 13];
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

    private static double boxDist2(int[] bb, int b, double x, double y, double z) {
        double dx = Math.max(Math.max(fl(bb[b]) - x, x - fl(bb[b + 3])), 0);
        double dy = Math.max(Math.max(fl(bb[b + 1]) - y, y - fl(bb[b + 4])), 0);
        double dz = Math.max(Math.max(fl(bb[b + 2]) - z, z - fl(bb[b + 5])), 0);
        return dx * dx + dy * dy + dz * dz; // an empty box gives +inf
    }

    /** Closest point of slot's triangle to p (Ericson, Real-Time Collision Detection, 5.1.5). */
    private void closestOnTriangle(int slot, double px, double py, double pz, double[] out) {
        int o = TS * slot + TV;
        double ax = td[o], ay = td[o + 1], az = td[o + 2];
        double abx = td[o + 3] - ax, aby = td[o + 4] - ay, abz = td[o + 5] - az;
        double acx = td[o + 6] - ax, acy = td[o + 7] - ay, acz = td[o + 8] - az;
        double apx = px - ax, apy = py - ay, apz = pz - az;
        double d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
        if (d1 <= 0 && d2 <= 0) { set(out, ax, ay, az); return; }
        double bpx = px - td[o + 3], bpy = py - td[o + 4], bpz = pz - td[o + 5];
        double d3 = abx * bpx + aby * bpy + abz * bpz, d4 = acx * bpx + acy * bpy + acz * bpz;
        if (d3 >= 0 && d4 <= d3) { set(out, td[o + 3], td[o + 4], td[o + 5]); return; }
        double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) {
            double v = d1 / (d1 - d3);
            set(out, ax + v * abx, ay + v * aby, az + v * abz);
            return;
        }
        double cpx = px - td[o + 6], cpy = py - td[o + 7], cpz = pz - td[o + 8];
        double d5 = abx * cpx + aby * cpy + abz * cpz, d6 = acx * cpx + acy * cpy + acz * cpz;
        if (d6 >= 0 && d5 <= d6) { set(out, td[o + 6], td[o + 7], td[o + 8]); return; }
        double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            double w = d2 / (d2 - d6);
            set(out, ax + w * acx, ay + w * acy, az + w * acz);
            return;
        }
        double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
            double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            double bx = td[o + 3], by = td[o + 4], bz = td[o + 5];
            set(out, bx + w * (td[o + 6] - bx), by + w * (td[o + 7] - by), bz + w * (td[o + 8] - bz));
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
            int slot = hitCore(sx, sy, sz, dx, dy, dz, -et, 1 + et, false, s);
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
            double nx = td[TS * slot], ny = td[TS * slot + 1], nz = td[TS * slot + 2];
            double d = td[TS * slot + 3];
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
            double[] td = new double[TS * nf], cen = new double[3 * nf];
            double maxAbs = 0;
            for (double c : xyz) maxAbs = Math.max(maxAbs, Math.abs(c));
            double vol = 0;
            for (int s = 0; s < nf; s++) {
                int f = idx[s];
                int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], c = 3 * tri[3 * f + 2];
                for (int k = 0; k < 3; k++) {
                    td[TS * s + TV + k] = xyz[a + k];
                    td[TS * s + TV + 3 + k] = xyz[b + k];
                    td[TS * s + TV + 6 + k] = xyz[c + k];
                    cen[3 * s + k] = pc[3 * f + k];
                }
                double ux = xyz[b] - xyz[a], uy = xyz[b + 1] - xyz[a + 1], uz = xyz[b + 2] - xyz[a + 2];
                double wx = xyz[c] - xyz[a], wy = xyz[c + 1] - xyz[a + 1], wz = xyz[c + 2] - xyz[a + 2];
                double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
                double l = Math.sqrt(nx * nx + ny * ny + nz * nz);
                if (0.5 * l > tol.area()) {
                    td[TS * s] = nx / l;
                    td[TS * s + 1] = ny / l;
                    td[TS * s + 2] = nz / l;
                    td[TS * s + 3] = (nx * xyz[a] + ny * xyz[a + 1] + nz * xyz[a + 2]) / l;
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
            int[] fb = new int[NS * nodes];
            for (int n = 0; n < nodes; n++) {
                for (int i = 0; i < 12; i++) {
                    double v = bb[12 * n + i];
                    fb[NS * n + i] = Float.floatToRawIntBits(i % 6 < 3 ? floorFloat(v) : ceilFloat(v));
                }
                fb[NS * n + 12] = link[2 * n];
                fb[NS * n + 13] = link[2 * n + 1];
            }
            // The plane prefilter compares distances computed with round-off of a few ulps of the
            // largest coordinate; the weld length (or 64 ulps of it, if larger) is far beyond that.
            double slack = Math.max(tol.weld(), 64 * U * maxAbs);
            Grid grid = grid(root6, td);
            return new Boundary(tol, nf, td, cen, idx, fb, nodes, maxDepth, root6, vol, slack, grid);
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

        /**
         * The occupancy grid over the root box: about 32 cells per face (between 2^12 and 2^21
         * cells), cubic cells. A cell is marked when a face's box, padded by {@code pad}, overlaps it
         * and the face's plane passes within pad of it (a conservative triangle-cell test).
         */
        Grid grid(double[] root, double[] td) {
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
                    int o = TS * s + TV;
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
                    double nnx = td[TS * s], nny = td[TS * s + 1], nnz = td[TS * s + 2], off = td[TS * s + 3];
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
            return new Grid(h, gx, gy, gz, nx, ny, nz, words, surf, rank, cellStart, cellFace);
        }

        /** Cell of a coordinate already divided by the cell size (round-off is covered by the pad). */
        static int clampCell(double c, int n) {
            return (int) Math.max(0, Math.min(n - 1, Math.floor(c)));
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
}
