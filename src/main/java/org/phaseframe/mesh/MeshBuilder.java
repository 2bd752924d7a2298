package org.phaseframe.mesh;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;

/**
 * Builds a {@link Mesh} from polygons: welds vertices with identical coordinates, drops vertices no
 * face uses, and triangulates polygons (ear clipping, vertex order kept so every triangle keeps its
 * polygon's bounce side). O(V + F) expected. Stateless.
 */
public final class MeshBuilder {

    private MeshBuilder() {}

    /** What building did besides triangulating: lossless clean-ups reported to the user. */
    public record Stats(int weldedVertices, int unusedVertices, int polygons, int triangles) {}

    /** The mesh of {@code soup}. */
    public static Mesh build(PolygonSoup soup) {
        return buildWithStats(soup).mesh();
    }

    /** The mesh of {@code soup}, and what was welded and dropped. */
    public static Built buildWithStats(PolygonSoup soup) {
        int nv = soup.vertexCount();
        double[] xyz = soup.xyz();
        // Exact weld: identical coordinate bits are one vertex (-0.0 and 0.0 count as equal).
        int[] canon = new int[nv];
        Map<Key, Integer> seen = new HashMap<>(2 * nv);
        int welded = 0;
        for (int v = 0; v < nv; v++) {
            Key k = new Key(xyz[3 * v] + 0.0, xyz[3 * v + 1] + 0.0, xyz[3 * v + 2] + 0.0);
            Integer prev = seen.putIfAbsent(k, v);
            canon[v] = prev == null ? v : prev;
            if (prev != null) welded++;
        }
        int triCount = 0;
        for (int p = 0; p < soup.polygonCount(); p++) triCount += soup.size(p) - 2;
        int[] tri = new int[3 * triCount];
        int[] faceLine = new int[triCount];
        int[] poly = new int[16];
        int at = 0;
        for (int p = 0; p < soup.polygonCount(); p++) {
            int n = soup.size(p);
            if (poly.length < n) poly = new int[n];
            for (int k = 0; k < n; k++) poly[k] = canon[soup.index(p, k)];
            int from = at;
            at = Triangulator.triangulate(xyz, poly, n, tri, at);
            Arrays.fill(faceLine, from / 3, at / 3, soup.polygonLine()[p]);
        }
        // Compact: keep only vertices that faces use, in first-use order of their original index.
        int[] newIndex = new int[nv];
        Arrays.fill(newIndex, -1);
        for (int c : tri) newIndex[c] = 0;
        int used = 0;
        for (int v = 0; v < nv; v++) if (newIndex[v] == 0) newIndex[v] = used++;
        double[] outXyz = new double[3 * used];
        int[] outLine = new int[used];
        for (int v = 0; v < nv; v++) {
            int w = newIndex[v];
            if (w < 0) continue;
            System.arraycopy(xyz, 3 * v, outXyz, 3 * w, 3);
            outLine[w] = soup.vertexLine()[v];
        }
        for (int i = 0; i < tri.length; i++) tri[i] = newIndex[tri[i]];
        int unused = nv - welded - used;
        Mesh mesh = new Mesh(soup.source(), outXyz, outLine, tri, faceLine);
        return new Built(mesh, new Stats(welded, unused, soup.polygonCount(), triCount));
    }

    /** A mesh from triangles given directly (generated primitives, repairs); lines are 0. */
    public static Mesh fromTriangles(String source, double[] xyz, int[] tri) {
        return new Mesh(source, xyz.clone(), new int[xyz.length / 3], tri.clone(), new int[tri.length / 3]);
    }

    /** A mesh with its source lines kept (repairs). */
    static Mesh fromTriangles(String source, double[] xyz, int[] vertexLine, int[] tri, int[] faceLine) {
        return new Mesh(source, xyz, vertexLine, tri, faceLine);
    }

    /** A built mesh and its stats. */
    public record Built(Mesh mesh, Stats stats) {}

    private record Key(double x, double y, double z) {}
}
