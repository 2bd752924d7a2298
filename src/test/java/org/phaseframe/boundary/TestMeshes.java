package org.phaseframe.boundary;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.phaseframe.geom.Aabb;
import org.phaseframe.geom.Tolerances;

/**
 * Test meshes: a minimal OBJ reader (v and f lines only; test use, the real reader lives in io/mesh)
 * and generators for closed, outward-oriented triangle meshes (subdivided cube, dumbbell).
 */
final class TestMeshes {

    /** A flat triangle mesh: (x, y, z) triples and 3 vertex indices per face. */
    record Flat(double[] xyz, int[] tri) {
        Tolerances tolerances() { return Tolerances.forBounds(Aabb.of(xyz)); }

        Boundary boundary() { return Boundary.build(xyz, tri, tolerances()); }

        int faces() { return tri.length / 3; }

        double diagonal() { return Aabb.of(xyz).diagonal(); }
    }

    private TestMeshes() {}

    /** Reads resources/meshes/NAME.obj: "v x y z" and "f a b c" with optional /t/n parts (1-based or negative). */
    static Flat obj(String name) {
        Path p = Path.of("resources", "meshes", name + ".obj");
        List<String> lines;
        try {
            lines = Files.readAllLines(p);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        List<double[]> v = new ArrayList<>();
        List<int[]> f = new ArrayList<>();
        for (String line : lines) {
            String[] t = line.trim().split("\\s+");
            if (t[0].equals("v")) {
                v.add(new double[] {Double.parseDouble(t[1]), Double.parseDouble(t[2]), Double.parseDouble(t[3])});
            } else if (t[0].equals("f")) {
                int[] idx = new int[t.length - 1];
                for (int i = 1; i < t.length; i++) {
                    int k = Integer.parseInt(t[i].split("/")[0]);
                    idx[i - 1] = k > 0 ? k - 1 : v.size() + k;
                }
                for (int i = 1; i + 1 < idx.length; i++) f.add(new int[] {idx[0], idx[i], idx[i + 1]});
            }
        }
        double[] xyz = new double[3 * v.size()];
        for (int i = 0; i < v.size(); i++) System.arraycopy(v.get(i), 0, xyz, 3 * i, 3);
        int[] tri = new int[3 * f.size()];
        for (int i = 0; i < f.size(); i++) System.arraycopy(f.get(i), 0, tri, 3 * i, 3);
        return new Flat(xyz, tri);
    }

    /** Builds welded meshes from quads; each quad is oriented so its normal agrees with a hint. */
    static final class Builder {
        private final Map<String, Integer> index = new HashMap<>();
        private final List<double[]> verts = new ArrayList<>();
        private final List<int[]> tris = new ArrayList<>();

        int vertex(double x, double y, double z) {
            String key = x + "," + y + "," + z;
            Integer i = index.get(key);
            if (i != null) return i;
            verts.add(new double[] {x, y, z});
            index.put(key, verts.size() - 1);
            return verts.size() - 1;
        }

        /** Adds quad (a, b, c, d) (a planar loop) as two triangles, flipped if needed so the normal . hint > 0. */
        void quad(double[] a, double[] b, double[] c, double[] d, double[] hint) {
            double[] n = cross(sub(b, a), sub(c, a));
            boolean flip = n[0] * hint[0] + n[1] * hint[1] + n[2] * hint[2] < 0;
            int ia = vertex(a[0], a[1], a[2]), ib = vertex(b[0], b[1], b[2]);
            int ic = vertex(c[0], c[1], c[2]), id = vertex(d[0], d[1], d[2]);
            if (flip) {
                tris.add(new int[] {ia, ic, ib});
                tris.add(new int[] {ia, id, ic});
            } else {
                tris.add(new int[] {ia, ib, ic});
                tris.add(new int[] {ia, ic, id});
            }
        }

        /** Adds the axis-aligned rectangle spanned by corner o and edge vectors u, w, subdivided n x n. */
        void grid(double[] o, double[] u, double[] w, int n, double[] hint) {
            for (int i = 0; i < n; i++) {
                for (int j = 0; j < n; j++) {
                    double[] a = at(o, u, w, (double) i / n, (double) j / n);
                    double[] b = at(o, u, w, (double) (i + 1) / n, (double) j / n);
                    double[] c = at(o, u, w, (double) (i + 1) / n, (double) (j + 1) / n);
                    double[] d = at(o, u, w, (double) i / n, (double) (j + 1) / n);
                    quad(a, b, c, d, hint);
                }
            }
        }

        Flat build() {
            double[] xyz = new double[3 * verts.size()];
            for (int i = 0; i < verts.size(); i++) System.arraycopy(verts.get(i), 0, xyz, 3 * i, 3);
            int[] tri = new int[3 * tris.size()];
            for (int i = 0; i < tris.size(); i++) System.arraycopy(tris.get(i), 0, tri, 3 * i, 3);
            checkClosedAndOriented(tri);
            return new Flat(xyz, tri);
        }

        private static double[] at(double[] o, double[] u, double[] w, double s, double t) {
            return new double[] {o[0] + s * u[0] + t * w[0], o[1] + s * u[1] + t * w[1], o[2] + s * u[2] + t * w[2]};
        }
    }

    /** Throws unless every directed edge occurs exactly once and its reverse exactly once. */
    static void checkClosedAndOriented(int[] tri) {
        Map<Long, Integer> directed = new HashMap<>();
        for (int f = 0; f < tri.length / 3; f++) {
            for (int k = 0; k < 3; k++) {
                long a = tri[3 * f + k], b = tri[3 * f + (k + 1) % 3];
                directed.merge(a << 32 | b, 1, Integer::sum);
            }
        }
        for (Map.Entry<Long, Integer> e : directed.entrySet()) {
            long a = e.getKey() >>> 32, b = e.getKey() & 0xffffffffL;
            if (e.getValue() != 1 || directed.getOrDefault(b << 32 | a, 0) != 1) {
                throw new IllegalStateException("edge " + a + "-" + b + " is not closed/consistently oriented");
            }
        }
    }

    /** The cube [-1, 1]^3, each face an n x n grid of quads split into two triangles; outward normals. */
    static Flat cube(int n) {
        Builder b = new Builder();
        for (int axis = 0; axis < 3; axis++) {
            for (int side = -1; side <= 1; side += 2) {
                double[] o = {-1, -1, -1};
                o[axis] = side;
                double[] u = new double[3], w = new double[3], hint = new double[3];
                u[(axis + 1) % 3] = 2;
                w[(axis + 2) % 3] = 2;
                hint[axis] = side;
                b.grid(o, u, w, n, hint);
            }
        }
        return b.build();
    }

    /**
     * A dumbbell: box A = [0,1]^3 and box B = [2,3]x[0,1]^2 joined by the square tube
     * [1,2] x [0.45,0.55]^2 (a narrow bottleneck), one closed manifold with outward normals.
     * The box faces touching the tube are square annuli around the tube's opening.
     */
    static Flat dumbbell() {
        Builder b = new Builder();
        double lo = 0.45, hi = 0.55;
        for (int box = 0; box < 2; box++) {
            double x0 = box == 0 ? 0 : 2, x1 = x0 + 1;
            double inner = box == 0 ? x1 : x0; // the face with the opening
            double outer = box == 0 ? x0 : x1;
            // solid end face
            b.quad(v(outer, 0, 0), v(outer, 1, 0), v(outer, 1, 1), v(outer, 0, 1), v(box == 0 ? -1 : 1, 0, 0));
            // four side faces
            b.quad(v(x0, 0, 0), v(x1, 0, 0), v(x1, 0, 1), v(x0, 0, 1), v(0, -1, 0));
            b.quad(v(x0, 1, 0), v(x1, 1, 0), v(x1, 1, 1), v(x0, 1, 1), v(0, 1, 0));
            b.quad(v(x0, 0, 0), v(x1, 0, 0), v(x1, 1, 0), v(x0, 1, 0), v(0, 0, -1));
            b.quad(v(x0, 0, 1), v(x1, 0, 1), v(x1, 1, 1), v(x0, 1, 1), v(0, 0, 1));
            // annulus around the opening
            double[][] o = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            double[][] in = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
            double[] hint = v(box == 0 ? 1 : -1, 0, 0);
            for (int i = 0; i < 4; i++) {
                int j = (i + 1) % 4;
                b.quad(v(inner, o[i][0], o[i][1]), v(inner, o[j][0], o[j][1]),
                        v(inner, in[j][0], in[j][1]), v(inner, in[i][0], in[i][1]), hint);
            }
        }
        // tube
        b.quad(v(1, lo, lo), v(2, lo, lo), v(2, lo, hi), v(1, lo, hi), v(0, -1, 0));
        b.quad(v(1, hi, lo), v(2, hi, lo), v(2, hi, hi), v(1, hi, hi), v(0, 1, 0));
        b.quad(v(1, lo, lo), v(2, lo, lo), v(2, hi, lo), v(1, hi, lo), v(0, 0, -1));
        b.quad(v(1, lo, hi), v(2, lo, hi), v(2, hi, hi), v(1, hi, hi), v(0, 0, 1));
        return b.build();
    }

    private static double[] v(double x, double y, double z) { return new double[] {x, y, z}; }

    private static double[] sub(double[] a, double[] b) { return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }
}
