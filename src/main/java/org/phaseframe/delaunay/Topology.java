package org.phaseframe.delaunay;

import java.util.Arrays;

/**
 * The edge graph of a tetrahedralisation: unique edges, each point's edge neighbours in CSR form,
 * hidden-edge flags, and k-step neighbourhoods (thesis, "Inter particle connectivity").
 *
 * <p><b>Layout.</b> Edges are pairs (i, j) with i &lt; j at {@code edges()[2e], [2e+1]}, sorted by
 * (i, j) — a deterministic order. The neighbours of point p are
 * {@code adjacency()[offsets()[p] .. offsets()[p+1])}, ascending, and {@code adjacencyEdge()} gives
 * the edge index of each entry. Merged (and otherwise unused) points have no neighbours.
 *
 * <p><b>Hidden edges.</b> The adapted Delaunay tetrahedralisation (thesis, "Adapted Delaunay
 * tetrahedralisation") hides the edges that pass through the boundary instead of deleting them:
 * {@link #setHidden} flags an edge, {@link #neighbourhood} can skip hidden edges. Flags are
 * cleared by {@link #build}.
 *
 * <p><b>Cost and reuse.</b> {@link #build} is O(n + T) time; it reuses its arrays (no allocation
 * when rebuilt for the same or a smaller mesh). {@link #neighbourhood} is O(size of the
 * neighbourhood's edges) with a stamped visited array (the thesis's Boolean array, without the
 * clearing cost) and allocates nothing. Not thread-safe (shared scratch); one instance per thread.
 */
public final class Topology {

    private int n;
    private int edgeCount;
    private int[] edges = new int[0];
    private int[] offsets = new int[1];
    private int[] adjacency = new int[0];
    private int[] adjacencyEdge = new int[0];
    private boolean[] hidden = new boolean[0];

    // scratch
    private int[] incStart = new int[0];
    private int[] incidence = new int[0];
    private int[] visited = new int[0];
    private int visitStamp;

    /** An empty topology; {@link #build} fills it. */
    public Topology() {}

    /** Builds the edge graph of the last build of {@code d}. */
    public void build(Delaunay d) {
        build(d.tetrahedra(), d.tetrahedronCount(), d.pointCount());
    }

    /**
     * Builds the edge graph of {@code tetCount} tetrahedra (4 point indices each, in
     * {@code tets}) over {@code n} points.
     */
    public void build(int[] tets, int tetCount, int n) {
        this.n = n;
        if (incStart.length < n + 1) {
            incStart = new int[n + 1];
            offsets = new int[n + 1];
            visited = new int[n];
        }
        if (incidence.length < 4 * tetCount) incidence = new int[4 * tetCount + (tetCount >> 2)];
        // vertex -> tetrahedra incidence (CSR)
        Arrays.fill(incStart, 0, n + 1, 0);
        for (int k = 0; k < 4 * tetCount; k++) incStart[tets[k] + 1]++;
        for (int v = 0; v < n; v++) incStart[v + 1] += incStart[v];
        // fill using offsets[] as cursors
        System.arraycopy(incStart, 0, offsets, 0, n);
        for (int k = 0; k < 4 * tetCount; k++) incidence[offsets[tets[k]]++] = k >> 2;
        // count neighbours per vertex
        Arrays.fill(visited, 0, n, -1);
        offsets[0] = 0;
        for (int v = 0; v < n; v++) {
            int deg = 0;
            for (int s = incStart[v]; s < incStart[v + 1]; s++) {
                int o = 4 * incidence[s];
                for (int i = 0; i < 4; i++) {
                    int w = tets[o + i];
                    if (w != v && visited[w] != v) { visited[w] = v; deg++; }
                }
            }
            offsets[v + 1] = offsets[v] + deg;
        }
        int total = offsets[n];
        if (adjacency.length < total) {
            adjacency = new int[total + (total >> 3)];
            adjacencyEdge = new int[adjacency.length];
        }
        Arrays.fill(visited, 0, n, -1);
        for (int v = 0; v < n; v++) {
            int at = offsets[v];
            for (int s = incStart[v]; s < incStart[v + 1]; s++) {
                int o = 4 * incidence[s];
                for (int i = 0; i < 4; i++) {
                    int w = tets[o + i];
                    if (w != v && visited[w] != v) { visited[w] = v; adjacency[at++] = w; }
                }
            }
            Arrays.sort(adjacency, offsets[v], at);
        }
        // edges (i < j) in (i, j) order, and the edge index of every adjacency entry
        edgeCount = total / 2;
        if (edges.length < 2 * edgeCount) {
            edges = new int[2 * edgeCount + (edgeCount >> 2)];
            hidden = new boolean[edgeCount + (edgeCount >> 3)];
        }
        int e = 0;
        for (int v = 0; v < n; v++) {
            for (int s = offsets[v]; s < offsets[v + 1]; s++) {
                int w = adjacency[s];
                if (w > v) {
                    edges[2 * e] = v;
                    edges[2 * e + 1] = w;
                    adjacencyEdge[s] = e++;
                }
            }
        }
        for (int v = 0; v < n; v++) {
            for (int s = offsets[v]; s < offsets[v + 1]; s++) {
                int w = adjacency[s];
                if (w < v) adjacencyEdge[s] = edgeIndexAbove(w, v);
            }
        }
        Arrays.fill(hidden, 0, edgeCount, false);
        Arrays.fill(visited, 0, n, 0);
        visitStamp = 0;
    }

    /** Edge index of (lo, hi), lo &lt; hi, from lo's adjacency entry. */
    private int edgeIndexAbove(int lo, int hi) {
        int s = Arrays.binarySearch(adjacency, offsets[lo], offsets[lo + 1], hi);
        return adjacencyEdge[s];
    }

    /** Number of points the topology was built over. */
    public int pointCount() { return n; }

    /** Number of unique edges. */
    public int edgeCount() { return edgeCount; }

    /** Edge endpoints, 2 per edge, i &lt; j, sorted (live array). */
    public int[] edges() { return edges; }

    /** CSR offsets, n + 1 entries (live array). */
    public int[] offsets() { return offsets; }

    /** CSR neighbour indices, ascending per point (live array). */
    public int[] adjacency() { return adjacency; }

    /** Edge index of every CSR entry (live array). */
    public int[] adjacencyEdge() { return adjacencyEdge; }

    /** Number of edge neighbours (valence) of point p. */
    public int valence(int p) { return offsets[p + 1] - offsets[p]; }

    /** The index of edge (i, j) in either order, or −1 when it is not an edge. O(log valence). */
    public int edgeIndex(int i, int j) {
        if (i == j || i < 0 || j < 0 || i >= n || j >= n) return -1;
        int s = Arrays.binarySearch(adjacency, offsets[i], offsets[i + 1], j);
        return s < 0 ? -1 : adjacencyEdge[s];
    }

    /** Flags edge e as hidden (the adapted DT's boundary-crossing edges) or visible. */
    public void setHidden(int e, boolean isHidden) {
        if (e < 0 || e >= edgeCount) throw new IndexOutOfBoundsException("edge " + e + " of " + edgeCount);
        hidden[e] = isHidden;
    }

    /** Whether edge e is hidden. */
    public boolean isHidden(int e) { return hidden[e]; }

    /** Number of hidden edges. */
    public int hiddenCount() {
        int h = 0;
        for (int e = 0; e < edgeCount; e++) if (hidden[e]) h++;
        return h;
    }

    /**
     * The k-step neighbourhood of point p: every point reachable from p over at most k edges,
     * excluding p itself, written to {@code dest} in breadth-first order (ring by ring; within a
     * ring, in CSR order of the points of the previous ring). k = 1 gives the edge neighbours.
     *
     * @param skipHidden when true, hidden edges are not followed
     * @param dest       receives the points; must have room for all of them (at most n − 1)
     * @return the number of points written
     * @throws IllegalArgumentException when k &lt; 0 or dest is too small (naming the size needed)
     */
    public int neighbourhood(int p, int k, boolean skipHidden, int[] dest) {
        if (k < 0) throw new IllegalArgumentException("k must be >= 0, got " + k);
        if (++visitStamp == Integer.MAX_VALUE) {
            Arrays.fill(visited, 0, n, 0);
            visitStamp = 1;
        }
        int stamp = visitStamp;
        visited[p] = stamp;
        int count = 0, ringStart = 0;
        // ring 0 is p itself, kept out of dest: expand it first
        int ringEnd;
        for (int step = 1; step <= k; step++) {
            ringEnd = count;
            int from = step == 1 ? -1 : ringStart;
            int to = step == 1 ? 0 : ringEnd;
            ringStart = count;
            for (int q = from; q < to; q++) {
                int u = q < 0 ? p : dest[q];
                for (int s = offsets[u]; s < offsets[u + 1]; s++) {
                    if (skipHidden && hidden[adjacencyEdge[s]]) continue;
                    int w = adjacency[s];
                    if (visited[w] == stamp) continue;
                    visited[w] = stamp;
                    if (count == dest.length) {
                        throw new IllegalArgumentException("dest holds " + dest.length + " points; the neighbourhood has more (at most " + (n - 1) + ")");
                    }
                    dest[count++] = w;
                }
            }
            if (count == ringStart) break; // nothing new: the component is exhausted
        }
        return count;
    }
}
