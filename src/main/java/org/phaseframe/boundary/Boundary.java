package org.phaseframe.boundary;

import java.util.concurrent.atomic.AtomicLong;
import org.phaseframe.geom.Progress;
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
 * 16 cells, summed over the axes) does not use the BVH: it walks the cells it
 * passes through in order (3D DDA) and tests the listed faces of each marked cell whose plane it
 * crosses within that cell, stopping after the first cell that ends at or beyond a hit. Inside the leaves, a plane test (the thesis's test 1, with a
 * margin of weld) rejects faces whose plane the segment does not cross before the exact test.
 * No query allocates after the first call on a thread.
 *
 * <h2>Implementation classes</h2>
 * This class is the public facade; the work is done by package-private classes: {@link BvhBuilder}
 * (binned SAH build), {@link Bvh} (slot data, first-hit traversal, containment ray cast),
 * {@link OccupancyGrid} (grid build, clear-box filter, cell classification, DDA walk),
 * {@link ClosestPoint} (closest point, winding number), {@link Bounce} (recursive bounce),
 * {@link Watertight} (the shared exact-sign arithmetic) and {@link Scratch} (per-thread stacks).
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

    private final Tolerances tol;
    private final Bvh tree;
    private final OccupancyGrid grid;
    private final double volume;
    private final AtomicLong bounceLimitHits = new AtomicLong();

    private Boundary(Tolerances tol, Bvh tree, double volume) {
        this.tol = tol;
        this.tree = tree;
        this.grid = tree.grid();
        this.volume = volume;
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
    public static Boundary build(double[] xyz, int[] tri, Tolerances tol) { return build(xyz, tri, tol, Progress.NONE); }

    /** Stages {@link #build(double[], int[], Tolerances, Progress)} reports: the BVH, the grid, the grid's cells classified. */
    public static final int BUILD_STAGES = 3;

    /**
     * As {@link #build(double[], int[], Tolerances)}, reporting the stages done of {@link
     * #BUILD_STAGES} and asking {@code progress} whether to go on at a cheap granularity inside
     * each (every 1,024 BVH nodes, 4,096 faces of a grid pass, 65,536 grid cells classified).
     *
     * @throws java.util.concurrent.CancellationException when {@code progress} returns false
     *         (nothing is kept)
     */
    public static Boundary build(double[] xyz, int[] tri, Tolerances tol, Progress progress) {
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
        BvhBuilder builder = new BvhBuilder(xyz, tri, tol);
        Bvh tree = builder.build(progress);
        return new Boundary(tol, tree, builder.volume);
    }


    /** Number of faces (including degenerate ones). */
    public int faceCount() { return tree.faceCount; }

    /** The tolerances this boundary was built with. */
    public Tolerances tolerances() { return tol; }

    /** Depth of the BVH (root = 1), for diagnostics. */
    public int bvhDepth() { return tree.depth; }

    /** Number of BVH nodes (each holding two children), for diagnostics. */
    public int bvhNodeCount() { return tree.nodeCount; }

    /** How many {@link #bounce} calls have hit {@link #MAX_BOUNCES} since build (all threads). */
    public long bounceLimitHits() { return bounceLimitHits.get(); }

    /** How many times {@link #contains} has re-cast a ray after an ambiguous one since build (all threads). */
    public long containsRecasts() { return tree.recasts.get(); }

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
        double[] out = new double[3 * tree.faceCount];
        for (int s = 0; s < tree.faceCount; s++) {
            int f = tree.faceOf[s];
            out[3 * f] = tree.td[Bvh.TS * s];
            out[3 * f + 1] = tree.td[Bvh.TS * s + 1];
            out[3 * f + 2] = tree.td[Bvh.TS * s + 2];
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
        if (grid.clear(Math.min(px, ex), Math.min(py, ey), Math.min(pz, ez), Math.max(px, ex), Math.max(py, ey), Math.max(pz, ez))) {
            return -1;
        }
        Scratch s = tree.scratch.get();
        int slot = tree.hit(px, py, pz, dx, dy, dz, 0, 1, true, s);
        if (slot < 0) return -1;
        double t = Watertight.clamp01(s.hit[0]);
        out[0] = t;
        out[1] = px + t * dx;
        out[2] = py + t * dy;
        out[3] = pz + t * dz;
        return tree.faceOf[slot];
    }

    /**
     * Length (m) of the segment a–b outside the fillable region: {@code (1 − tExit − tEnter)·|ab|},
     * clamped at 0, where tExit is the {@link #firstHit} parameter of a → b and tEnter that of
     * b → a (0 when b → a crosses nothing); 0 when a → b crosses no face from inside. So it is exact
     * for a segment from inside that leaves the volume once (the adapted filter's and the boundary
     * force reduction's connections), and 0 for a segment that stays inside. The same values as two
     * {@link #firstHit} calls, but every segment walks the occupancy grid (the walk is linear in the
     * cells crossed, at most the grid's dimensions, and on the liquid's near-surface connections
     * cheaper than the BVH). No allocation after the thread's first query; thread-safe.
     */
    public double outsideLength(double ax, double ay, double az, double bx, double by, double bz) {
        Scratch s = tree.scratch.get();
        double tExit = walkFirstHit(ax, ay, az, bx, by, bz, s);
        if (Double.isNaN(tExit)) return 0;
        double tEnter = walkFirstHit(bx, by, bz, ax, ay, az, s);
        if (Double.isNaN(tEnter)) tEnter = 0;
        double len = Math.sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay) + (bz - az) * (bz - az));
        return Math.max(0, 1 - tExit - tEnter) * len;
    }

    /**
     * The t in [0, 1] of {@link #firstHit}(p, q), or NaN when it returns -1; walks the grid at any
     * length. Without the grid's clear-box pre-check of {@link #firstHit}, which the liquid's
     * near-surface connections almost never pass: over clear cells the walk tests no face, and
     * any face it does test is then farther than weld from the segment and not crossed, so the
     * answer is the same.
     */
    private double walkFirstHit(double px, double py, double pz, double qx, double qy, double qz, Scratch s) {
        double dx = qx - px, dy = qy - py, dz = qz - pz;
        if (dx == 0 && dy == 0 && dz == 0) return Double.NaN;
        int slot = tree.hit(px, py, pz, dx, dy, dz, 0, 1, true, Double.POSITIVE_INFINITY, s);
        return slot < 0 ? Double.NaN : Watertight.clamp01(s.hit[0]);
    }

    /** For tests: the occupancy grid in front of the BVH. */
    OccupancyGrid grid() { return grid; }

    /** Reference for tests: {@link #firstHit} over every face without the BVH or the grid (O(F)). Same triangle test. */
    int firstHitBruteForce(double px, double py, double pz, double qx, double qy, double qz, double[] out) {
        return tree.firstHitBruteForce(px, py, pz, qx, qy, qz, out);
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
        if (!(x >= tree.rMinX && x <= tree.rMaxX && y >= tree.rMinY && y <= tree.rMaxY && z >= tree.rMinZ && z <= tree.rMaxZ)) return false;
        int g = grid.inside(x, y, z);
        if (g >= 0) return g == 1;
        return tree.containsByRay(x, y, z);
    }

    /** {@link #contains} without the grid: the robust ray cast. */
    boolean containsByRay(double x, double y, double z) {
        return tree.containsByRay(x, y, z);
    }

    /**
     * Generalised winding number (Jacobson et al. 2013): the sum over faces of the signed solid
     * angle subtended at the point (Van Oosterom and Strackee 1983), divided by 4 pi. About 1
     * inside the fillable region, 0 outside and 0 inside a void; about 0.5 on the surface. O(F),
     * independent of the BVH and of {@link #contains}. Allocation-free and thread-safe.
     */
    public double windingNumber(double x, double y, double z) {
        return ClosestPoint.windingNumber(tree, x, y, z);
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
        return ClosestPoint.closestPoint(tree, x, y, z, out);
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
        return Bounce.bounce(tree, tol.nudge(), bounceLimitHits, p1, p2, faceHit);
    }
}
