package org.phaseframe.delaunay;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import org.phaseframe.geom.Predicates;

/**
 * Integrity checker of a Delaunay tetrahedralisation (Tinfour's {@code IIntegrityCheck} idea):
 * run it after every randomised build in tests, and on demand from the CLI.
 *
 * <p>Checks, all with exact predicates: vertex indices valid, distinct and not merged; every
 * tetrahedron positively oriented; neighbour symmetry (each neighbour points back and shares the
 * face's three vertices; hull faces referenced exactly once, by the tetrahedron behind them, and
 * oriented outwards); every non-merged input point is a vertex; the hull is closed (each directed
 * hull edge has exactly one reverse) and locally convex; Euler characteristic V − E + F − T = 1
 * (a triangulated ball); the empty-circumsphere property, either <em>locally</em> (for every
 * internal face the opposite vertex of the neighbour is not strictly inside the circumsphere —
 * with the other checks, equivalent to global Delaunay, O(T)) or by <em>brute force</em> (every
 * point against every circumsphere, O(n·T), for tests).
 *
 * <p>Allocates its own working arrays (O(n + T)); stateless and thread-safe. Reports at most
 * {@link #MAX_PROBLEMS} problems, each one line naming the tetrahedron, face or point.
 */
public final class DelaunayChecker {

    /** How many problem lines a report keeps. */
    public static final int MAX_PROBLEMS = 20;

    private DelaunayChecker() {}

    /** How thoroughly the empty-circumsphere property is checked. */
    public enum Mode { LOCAL, BRUTE_FORCE }

    /**
     * The outcome of a check.
     *
     * @param problems      at most {@link #MAX_PROBLEMS} lines; empty when valid
     * @param problemCount  all problems found
     * @param euler         V − E + F − T (1 when valid)
     */
    public record Report(List<String> problems, long problemCount, int vertices, int edges, long faces,
                         int tetrahedra, int hullFaces, long euler) {
        public boolean valid() { return problemCount == 0; }

        @Override
        public String toString() {
            return (valid() ? "valid" : problemCount + " problems: " + problems) + " V=" + vertices + " E=" + edges
                    + " F=" + faces + " T=" + tetrahedra + " H=" + hullFaces + " euler=" + euler;
        }
    }

    /** Checks the last build of {@code d}. */
    public static Report check(Delaunay d, Mode mode) {
        return check(d.points(), d.pointCount(), d.tetrahedra(), d.tetrahedronCount(), d.neighbours(),
                d.hullFaces(), d.hullFaceCount(), d.hullFaceTetrahedra(), d.mergedInto(), mode);
    }

    /**
     * Checks a tetrahedralisation given as arrays in {@link Delaunay}'s layout.
     *
     * @param mergedInto per point −1 or the index it was merged into; null when none was merged
     */
    public static Report check(double[] xyz, int n, int[] tets, int tetCount, int[] nbrs, int[] hull, int hullCount,
                               int[] hullTet, int[] mergedInto, Mode mode) {
        Problems p = new Problems();
        boolean[] used = new boolean[n];
        // vertices, orientation
        for (int t = 0; t < tetCount; t++) {
            int o = 4 * t;
            boolean ok = true;
            for (int i = 0; i < 4; i++) {
                int v = tets[o + i];
                if (v < 0 || v >= n) { p.add("tetrahedron " + t + " has vertex index " + v + " out of range"); ok = false; continue; }
                if (mergedInto != null && mergedInto[v] >= 0) p.add("tetrahedron " + t + " uses merged point " + v);
                for (int j = 0; j < i; j++) if (tets[o + j] == v) { p.add("tetrahedron " + t + " repeats vertex " + v); ok = false; }
                used[v] = true;
            }
            if (ok && Predicates.orient(xyz, tets[o], tets[o + 1], tets[o + 2], tets[o + 3]) <= 0) {
                p.add("tetrahedron " + t + " " + Arrays.toString(Arrays.copyOfRange(tets, o, o + 4)) + " is not positively oriented");
            }
        }
        int vertices = 0;
        for (int v = 0; v < n; v++) {
            boolean merged = mergedInto != null && mergedInto[v] >= 0;
            if (used[v]) vertices++;
            else if (!merged) p.add("point " + v + " is neither a vertex nor merged");
            if (merged && (mergedInto[v] >= n || !used[mergedInto[v]])) p.add("point " + v + " merged into " + mergedInto[v] + ", which is no vertex");
        }
        if (p.count > 0) return p.report(vertices, 0, 0, tetCount, hullCount, 0);

        // neighbours and hull references
        int[] hullRefs = new int[hullCount];
        for (int t = 0; t < tetCount; t++) {
            for (int i = 0; i < 4; i++) {
                int nb = nbrs[4 * t + i];
                if (nb >= 0) {
                    if (nb >= tetCount) { p.add("tetrahedron " + t + " face " + i + ": neighbour " + nb + " out of range"); continue; }
                    int back = -1;
                    for (int j = 0; j < 4; j++) if (nbrs[4 * nb + j] == t) back = j;
                    if (back < 0) { p.add("tetrahedron " + t + " face " + i + ": neighbour " + nb + " does not point back"); continue; }
                    if (!sameFace(tets, t, i, nb, back)) p.add("tetrahedron " + t + " face " + i + " and neighbour " + nb + " do not share the face");
                } else {
                    int h = -1 - nb;
                    if (h >= hullCount) { p.add("tetrahedron " + t + " face " + i + ": hull face " + h + " out of range"); continue; }
                    hullRefs[h]++;
                    if (hullTet[h] != t) p.add("hull face " + h + " names tetrahedron " + hullTet[h] + " but is face " + i + " of " + t);
                    int a = hull[3 * h], b = hull[3 * h + 1], c = hull[3 * h + 2];
                    int[] f = Delaunay.FACE[i];
                    int fa = tets[4 * t + f[0]], fb = tets[4 * t + f[1]], fc = tets[4 * t + f[2]];
                    boolean same = (a == fa && b == fb && c == fc) || (a == fb && b == fc && c == fa) || (a == fc && b == fa && c == fb);
                    if (!same) p.add("hull face " + h + " is not face " + i + " of tetrahedron " + t + " in outward order");
                }
            }
        }
        for (int h = 0; h < hullCount; h++) if (hullRefs[h] != 1) p.add("hull face " + h + " is referenced " + hullRefs[h] + " times");

        // hull closed and convex: every directed hull edge once, with exactly one reverse
        HashMap<Long, Integer> edgeAt = new HashMap<>(4 * hullCount + 16);
        for (int h = 0; h < hullCount; h++) {
            for (int k = 0; k < 3; k++) {
                long key = ((long) hull[3 * h + k] << 32) | hull[3 * h + (k + 1) % 3];
                if (edgeAt.put(key, 3 * h + k) != null) {
                    p.add("hull edge " + hull[3 * h + k] + "->" + hull[3 * h + (k + 1) % 3] + " appears twice");
                }
            }
        }
        for (int h = 0; h < hullCount; h++) {
            for (int k = 0; k < 3; k++) {
                int a = hull[3 * h + k], b = hull[3 * h + (k + 1) % 3];
                Integer at = edgeAt.get(((long) b << 32) | a);
                if (at == null) { p.add("hull edge " + a + "->" + b + " of face " + h + " has no reverse: the hull is open"); continue; }
                int g = at / 3;
                int opp = hull[3 * g + (at % 3 + 2) % 3];
                if (Predicates.orient(xyz, hull[3 * h], hull[3 * h + 1], hull[3 * h + 2], opp) < 0) {
                    p.add("hull faces " + h + " and " + g + " form a reflex edge: the hull is not convex");
                }
            }
        }

        // empty circumspheres
        if (mode == Mode.BRUTE_FORCE) {
            for (int t = 0; t < tetCount; t++) {
                int o = 4 * t;
                for (int v = 0; v < n; v++) {
                    if (!used[v] || v == tets[o] || v == tets[o + 1] || v == tets[o + 2] || v == tets[o + 3]) continue;
                    if (insphere(xyz, tets[o], tets[o + 1], tets[o + 2], tets[o + 3], v) > 0) {
                        p.add("point " + v + " is inside the circumsphere of tetrahedron " + t);
                    }
                }
            }
        } else {
            for (int t = 0; t < tetCount; t++) {
                int o = 4 * t;
                for (int i = 0; i < 4; i++) {
                    int nb = nbrs[o + i];
                    if (nb <= t || nb >= tetCount) continue; // each internal face once (hull faces are negative)
                    int w = -1;
                    for (int j = 0; j < 4; j++) if (nbrs[4 * nb + j] == t) w = tets[4 * nb + j];
                    if (w < 0) continue; // reported above
                    if (insphere(xyz, tets[o], tets[o + 1], tets[o + 2], tets[o + 3], w) > 0) {
                        p.add("vertex " + w + " of tetrahedron " + nb + " is inside the circumsphere of its neighbour " + t);
                    }
                }
            }
        }

        // Euler characteristic of the ball
        int edges = countEdges(tets, tetCount, n);
        long twiceFaces = 4L * tetCount + hullCount;
        if (twiceFaces % 2 != 0) p.add("4T + H = " + twiceFaces + " is odd");
        long faces = twiceFaces / 2;
        long euler = (long) vertices - edges + faces - tetCount;
        if (euler != 1) p.add("Euler characteristic V - E + F - T = " + euler + ", expected 1");
        return p.report(vertices, edges, faces, tetCount, hullCount, euler);
    }

    private static double insphere(double[] xyz, int a, int b, int c, int d, int e) {
        int a3 = 3 * a, b3 = 3 * b, c3 = 3 * c, d3 = 3 * d, e3 = 3 * e;
        return Predicates.insphere(xyz[a3], xyz[a3 + 1], xyz[a3 + 2], xyz[b3], xyz[b3 + 1], xyz[b3 + 2],
                xyz[c3], xyz[c3 + 1], xyz[c3 + 2], xyz[d3], xyz[d3 + 1], xyz[d3 + 2], xyz[e3], xyz[e3 + 1], xyz[e3 + 2]);
    }

    private static boolean sameFace(int[] tets, int t, int i, int u, int j) {
        int found = 0;
        for (int a = 0; a < 4; a++) {
            if (a == i) continue;
            for (int b = 0; b < 4; b++) if (b != j && tets[4 * u + b] == tets[4 * t + a]) { found++; break; }
        }
        return found == 3;
    }

    /** Number of distinct edges of the tetrahedra (vertex-incidence sweep, O(n + T)). */
    static int countEdges(int[] tets, int tetCount, int n) {
        int[] start = new int[n + 1];
        for (int k = 0; k < 4 * tetCount; k++) start[tets[k] + 1]++;
        for (int v = 0; v < n; v++) start[v + 1] += start[v];
        int[] inc = new int[4 * tetCount];
        int[] fill = Arrays.copyOf(start, n);
        for (int k = 0; k < 4 * tetCount; k++) inc[fill[tets[k]]++] = k >> 2;
        int[] seen = new int[n];
        Arrays.fill(seen, -1);
        long e = 0;
        for (int v = 0; v < n; v++) {
            for (int s = start[v]; s < start[v + 1]; s++) {
                int o = 4 * inc[s];
                for (int i = 0; i < 4; i++) {
                    int w = tets[o + i];
                    if (w > v && seen[w] != v) { seen[w] = v; e++; }
                }
            }
        }
        return (int) e;
    }

    private static final class Problems {
        final List<String> lines = new ArrayList<>();
        long count;

        void add(String line) {
            if (lines.size() < MAX_PROBLEMS) lines.add(line);
            count++;
        }

        Report report(int v, int e, long f, int t, int h, long euler) {
            return new Report(List.copyOf(lines), count, v, e, f, t, h, euler);
        }
    }
}
