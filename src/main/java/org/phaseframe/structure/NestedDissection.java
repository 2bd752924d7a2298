package org.phaseframe.structure;

import java.util.Arrays;

/**
 * Fill-reducing ordering of a graph whose vertices have coordinates: nested dissection by
 * coordinate bisection (George 1973; the geometric variant of Miller, Teng, Thurston and Vavasis).
 *
 * <p>A vertex set is split at the median coordinate of its longest bounding-box extent; the
 * vertices on the smaller side of the cut that have a neighbour across it form the separator,
 * which is numbered after both halves; the halves are ordered recursively until they hold at most
 * {@link #LEAF_SIZE} vertices. Splitting at a coordinate value (not a rank) keeps a lattice layer
 * whole, so an octet or tetrahedral lattice is separated by single planes of nodes. For 3D
 * lattices this gives fill O(n^{4/3}) and work O(n²) in the Cholesky factor, against O(n^{5/3})
 * fill for a banded ordering.
 *
 * <p>Stateless; {@link #order} is O(n log² n) time and O(n + edges) memory (scratch arrays per
 * level of the recursion, never per vertex), and is deterministic (ties broken by vertex index).
 * Recursion depth is bounded (60 levels; deeper parts are numbered as they are).
 */
public final class NestedDissection {

    /** Parts at most this large are not split further (numbered in their current order). */
    public static final int LEAF_SIZE = 32;

    private NestedDissection() {}

    /**
     * Orders the vertices of an undirected graph.
     *
     * @param n      vertex count
     * @param xyz    coordinates, {@code 3n} values (any length unit)
     * @param adjPtr CSR row pointers of the symmetric adjacency ({@code n + 1} values)
     * @param adj    neighbour indices (each edge listed from both ends; self-loops ignored)
     * @return {@code order[k]} = the vertex eliminated k-th (a permutation of 0..n-1)
     */
    public static int[] order(int n, double[] xyz, int[] adjPtr, int[] adj) {
        if (xyz.length < 3 * n || adjPtr.length < n + 1) throw new IllegalArgumentException("arrays too short for " + n + " vertices");
        int[] verts = new int[n];
        for (int i = 0; i < n; i++) verts[i] = i;
        int[] out = new int[n];
        int[] side = new int[n];          // per vertex: label of its current part side
        int[] tmp = new int[n];
        State s = new State(xyz, adjPtr, adj, verts, out, side, tmp);
        s.dissect(0, n, 0);
        if (s.written != n) throw new IllegalStateException("nested dissection numbered " + s.written + " of " + n + " vertices");
        return out;
    }

    private static final class State {
        final double[] xyz;
        final int[] adjPtr, adj, verts, out, side, tmp;
        int written;
        int label = 1;

        State(double[] xyz, int[] adjPtr, int[] adj, int[] verts, int[] out, int[] side, int[] tmp) {
            this.xyz = xyz; this.adjPtr = adjPtr; this.adj = adj; this.verts = verts; this.out = out;
            this.side = side; this.tmp = tmp;
        }

        /** Orders verts[lo, hi) and appends them to out; depth bounds the recursion. */
        void dissect(int lo, int hi, int depth) {
            int size = hi - lo;
            if (size <= LEAF_SIZE || depth > 60) {
                for (int i = lo; i < hi; i++) out[written++] = verts[i];
                return;
            }
            // Longest extent of the bounding box.
            double[] mn = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
            double[] mx = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
            for (int i = lo; i < hi; i++) {
                int v = verts[i];
                for (int a = 0; a < 3; a++) {
                    double c = xyz[3 * v + a];
                    if (c < mn[a]) mn[a] = c;
                    if (c > mx[a]) mx[a] = c;
                }
            }
            int[] axes = {0, 1, 2};
            // Sort axes by decreasing extent (three elements).
            for (int i = 0; i < 2; i++) for (int j = i + 1; j < 3; j++) {
                if (mx[axes[j]] - mn[axes[j]] > mx[axes[i]] - mn[axes[i]]) { int t = axes[i]; axes[i] = axes[j]; axes[j] = t; }
            }
            int mid = -1;
            for (int attempt = 0; attempt < 3 && mid < 0; attempt++) {
                mid = splitAt(lo, hi, axes[attempt]);
            }
            if (mid < 0) mid = lo + size / 2;   // all coordinates equal: split by rank
            int leftLabel = label++, rightLabel = label++, sepLabel = label++;
            for (int i = lo; i < mid; i++) side[verts[i]] = leftLabel;
            for (int i = mid; i < hi; i++) side[verts[i]] = rightLabel;
            // Boundary sizes on each side.
            int leftBoundary = 0, rightBoundary = 0;
            for (int i = lo; i < hi; i++) {
                int v = verts[i];
                int other = side[v] == leftLabel ? rightLabel : leftLabel;
                if (touches(v, other)) {
                    if (side[v] == leftLabel) leftBoundary++; else rightBoundary++;
                }
            }
            int sepFrom = leftBoundary <= rightBoundary ? leftLabel : rightLabel;
            int across = sepFrom == leftLabel ? rightLabel : leftLabel;
            for (int i = lo; i < hi; i++) {
                int v = verts[i];
                if (side[v] == sepFrom && touches(v, across)) tmp[v] = 1; else tmp[v] = 0;
            }
            for (int i = lo; i < hi; i++) if (tmp[verts[i]] == 1) side[verts[i]] = sepLabel;
            // Stable partition of verts[lo, hi) into left | right | separator.
            int[] buf = new int[size];
            int k = 0;
            for (int i = lo; i < hi; i++) if (side[verts[i]] == leftLabel) buf[k++] = verts[i];
            int nLeft = k;
            for (int i = lo; i < hi; i++) if (side[verts[i]] == rightLabel) buf[k++] = verts[i];
            int nRight = k - nLeft;
            for (int i = lo; i < hi; i++) if (side[verts[i]] == sepLabel) buf[k++] = verts[i];
            System.arraycopy(buf, 0, verts, lo, size);
            if (nLeft == size || nRight == size) {   // no progress possible (should not happen)
                for (int i = lo; i < hi; i++) out[written++] = verts[i];
                return;
            }
            dissect(lo, lo + nLeft, depth + 1);
            dissect(lo + nLeft, lo + nLeft + nRight, depth + 1);
            for (int i = lo + nLeft + nRight; i < hi; i++) out[written++] = verts[i];
        }

        private boolean touches(int v, int otherLabel) {
            for (int p = adjPtr[v]; p < adjPtr[v + 1]; p++) if (side[adj[p]] == otherLabel) return true;
            return false;
        }

        /**
         * Reorders verts[lo,hi) so that those with coordinate below a split value come first and
         * returns the first index of the upper part, or -1 when the axis cannot split the set.
         * The split value is the median coordinate; vertices equal to it go to the upper part
         * (or, if that leaves the lower part empty, to the lower part).
         */
        private int splitAt(int lo, int hi, int axis) {
            int size = hi - lo;
            double[] c = new double[size];
            for (int i = 0; i < size; i++) c[i] = xyz[3 * verts[lo + i] + axis];
            double[] sorted = c.clone();
            Arrays.sort(sorted);
            if (sorted[0] == sorted[size - 1]) return -1;
            double m = sorted[size / 2];
            boolean strictBelow = true;
            if (m == sorted[0]) strictBelow = false;   // lower part would be empty: put ties below
            int[] buf = new int[size];
            int k = 0;
            for (int i = 0; i < size; i++) if (strictBelow ? c[i] < m : c[i] <= m) buf[k++] = verts[lo + i];
            int mid = k;
            for (int i = 0; i < size; i++) if (!(strictBelow ? c[i] < m : c[i] <= m)) buf[k++] = verts[lo + i];
            if (mid == 0 || mid == size) return -1;
            System.arraycopy(buf, 0, verts, lo, size);
            return lo + mid;
        }
    }
}
