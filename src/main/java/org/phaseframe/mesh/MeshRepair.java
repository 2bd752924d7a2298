package org.phaseframe.mesh;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.phaseframe.geom.Tolerances;

/**
 * Repairs the mesh doctor offers, applied on request only: weld vertices closer than
 * {@link Tolerances#weld()}, drop faces whose corners coincide, orient each shell consistently, and
 * flip shells so that outer shells face outward and voids face into the void.
 *
 * <p>Never invents geometry: holes stay holes and non-manifold edges stay (the doctor still reports
 * them after repair). Stateless.
 */
public final class MeshRepair {

    private MeshRepair() {}

    /** A repaired mesh and one line per action taken (empty when nothing needed doing). */
    public record Result(Mesh mesh, List<String> actions) {}

    /** Applies every repair in turn and returns the new mesh; {@code mesh} is not modified. */
    public static Result repair(Mesh mesh, Tolerances tol) {
        List<String> actions = new ArrayList<>();
        String src = mesh.source();
        double[] xyz = mesh.xyz().clone();
        int nv = mesh.vertexCount();
        int[] canon = weld(xyz, nv, tol.weld());
        int welded = 0;
        for (int v = 0; v < nv; v++) if (canon[v] != v) welded++;
        if (welded > 0) actions.add(src + ": welded " + welded + " vertices closer than " + tol.weld() + " m");
        int[] tri = mesh.triangles();
        int nf = mesh.faceCount();
        int[] newTri = new int[tri.length];
        int[] newLine = new int[nf];
        int kept = 0;
        for (int f = 0; f < nf; f++) {
            int a = canon[tri[3 * f]], b = canon[tri[3 * f + 1]], c = canon[tri[3 * f + 2]];
            if (a == b || b == c || a == c) continue;
            newTri[3 * kept] = a;
            newTri[3 * kept + 1] = b;
            newTri[3 * kept + 2] = c;
            newLine[kept] = mesh.faceLine(f);
            kept++;
        }
        if (kept < nf) actions.add(src + ": removed " + (nf - kept) + " faces whose corners coincide");
        newTri = Arrays.copyOf(newTri, 3 * kept);
        newLine = Arrays.copyOf(newLine, kept);
        int[] vline = new int[nv];
        for (int v = 0; v < nv; v++) vline[v] = mesh.vertexLine(v);
        Mesh m = compact(src, xyz, vline, newTri, newLine);
        int flippedFaces = orientConsistently(m, m.triangles());
        if (flippedFaces > 0) {
            actions.add(src + ": flipped " + flippedFaces + " faces to agree with their neighbours");
            m = MeshBuilder.fromTriangles(src, m.xyz(), lines(m), m.triangles(), faceLines(m));
        }
        MeshValidator.Report r = MeshValidator.check(m, tol);
        boolean flippedShell = false;
        for (MeshValidator.Shell s : r.shells()) {
            if (!s.inward()) continue;
            int[] t = m.triangles();
            for (int f = 0; f < m.faceCount(); f++) {
                if (m.shell(f) == s.index()) {
                    int tmp = t[3 * f + 1];
                    t[3 * f + 1] = t[3 * f + 2];
                    t[3 * f + 2] = tmp;
                }
            }
            flippedShell = true;
            actions.add(src + ": flipped shell " + (s.index() + 1) + " to face " + (s.isVoid() ? "into its void" : "outward"));
        }
        if (flippedShell) m = MeshBuilder.fromTriangles(src, m.xyz(), lines(m), m.triangles(), faceLines(m));
        return new Result(m, List.copyOf(actions));
    }

    private static int[] lines(Mesh m) {
        int[] l = new int[m.vertexCount()];
        for (int v = 0; v < l.length; v++) l[v] = m.vertexLine(v);
        return l;
    }

    private static int[] faceLines(Mesh m) {
        int[] l = new int[m.faceCount()];
        for (int f = 0; f < l.length; f++) l[f] = m.faceLine(f);
        return l;
    }

    private static Mesh compact(String src, double[] xyz, int[] vline, int[] tri, int[] faceLine) {
        int nv = xyz.length / 3;
        int[] idx = new int[nv];
        Arrays.fill(idx, -1);
        int used = 0;
        for (int c : tri) if (idx[c] < 0) idx[c] = -2;
        for (int v = 0; v < nv; v++) if (idx[v] == -2) idx[v] = used++;
        double[] out = new double[3 * used];
        int[] ol = new int[used];
        for (int v = 0; v < nv; v++) {
            if (idx[v] < 0) continue;
            System.arraycopy(xyz, 3 * v, out, 3 * idx[v], 3);
            ol[idx[v]] = vline[v];
        }
        int[] t = new int[tri.length];
        for (int i = 0; i < tri.length; i++) t[i] = idx[tri[i]];
        return MeshBuilder.fromTriangles(src, out, ol, t, faceLine);
    }

    /** Union of vertices within {@code weld} of each other (grid hashing); returns each vertex's representative. */
    static int[] weld(double[] xyz, int nv, double weld) {
        int[] parent = new int[nv];
        for (int v = 0; v < nv; v++) parent[v] = v;
        if (!(weld > 0)) return parent;
        double cell = weld * 2;
        Map<Long, List<Integer>> grid = new HashMap<>();
        for (int v = 0; v < nv; v++) {
            long gx = (long) Math.floor(xyz[3 * v] / cell), gy = (long) Math.floor(xyz[3 * v + 1] / cell), gz = (long) Math.floor(xyz[3 * v + 2] / cell);
            for (long dx = -1; dx <= 1; dx++) {
                for (long dy = -1; dy <= 1; dy++) {
                    for (long dz = -1; dz <= 1; dz++) {
                        List<Integer> bucket = grid.get(key(gx + dx, gy + dy, gz + dz));
                        if (bucket == null) continue;
                        for (int w : bucket) {
                            double ex = xyz[3 * v] - xyz[3 * w], ey = xyz[3 * v + 1] - xyz[3 * w + 1], ez = xyz[3 * v + 2] - xyz[3 * w + 2];
                            if (ex * ex + ey * ey + ez * ez <= weld * weld) {
                                int ra = find(parent, v), rb = find(parent, w);
                                if (ra != rb) parent[Math.max(ra, rb)] = Math.min(ra, rb);
                            }
                        }
                    }
                }
            }
            grid.computeIfAbsent(key(gx, gy, gz), k -> new ArrayList<>()).add(v);
        }
        for (int v = 0; v < nv; v++) parent[v] = find(parent, v);
        return parent;
    }

    private static long key(long x, long y, long z) {
        return (x * 73856093L) ^ (y * 19349663L) ^ (z * 83492791L);
    }

    private static int find(int[] p, int i) {
        while (p[i] != i) {
            p[i] = p[p[i]];
            i = p[i];
        }
        return i;
    }

    /**
     * Flips faces in place (in {@code tri}) so that every manifold edge is used once in each direction,
     * walking each shell breadth-first from its first face. Returns the number of faces flipped.
     */
    private static int orientConsistently(Mesh m, int[] tri) {
        int nf = m.faceCount();
        int ne = m.edgeCount();
        int[] a = new int[ne], b = new int[ne], uses = new int[ne];
        Arrays.fill(a, -1);
        Arrays.fill(b, -1);
        for (int h = 0; h < tri.length; h++) {
            int e = m.edge(h);
            if (uses[e] == 0) a[e] = h;
            else if (uses[e] == 1) b[e] = h;
            uses[e]++;
        }
        boolean[] flip = new boolean[nf];
        boolean[] seen = new boolean[nf];
        int flipped = 0;
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int start = 0; start < nf; start++) {
            if (seen[start]) continue;
            seen[start] = true;
            queue.add(start);
            while (!queue.isEmpty()) {
                int f = queue.poll();
                for (int k = 0; k < 3; k++) {
                    int h = 3 * f + k;
                    int e = m.edge(h);
                    if (uses[e] != 2) continue;
                    int o = a[e] == h ? b[e] : a[e];
                    int g = o / 3;
                    if (seen[g]) continue;
                    // Directions as they will be after flips: same origin means they disagree.
                    boolean sameOrigin = tri[h] == tri[o];
                    flip[g] = flip[f] ^ sameOrigin;
                    seen[g] = true;
                    queue.add(g);
                }
            }
        }
        for (int f = 0; f < nf; f++) {
            if (!flip[f]) continue;
            int tmp = tri[3 * f + 1];
            tri[3 * f + 1] = tri[3 * f + 2];
            tri[3 * f + 2] = tmp;
            flipped++;
        }
        return flipped;
    }
}
