package org.phaseframe.mesh;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Generated closed test volumes, every one watertight, with outward normals (m).
 *
 * <p>Used for the bundled meshes in {@code resources/meshes} and for tests: an icosphere, a regular
 * tetrahedron, a cube, a torus and two cuboids joined by a narrow bottleneck (the thesis's face-hit
 * test volume, "Initial testing and calibration"). Stateless.
 */
public final class Primitives {

    private Primitives() {}

    /** An icosphere of {@code radius} about the origin, with 20·4^subdivisions faces. */
    public static Mesh sphere(double radius, int subdivisions) {
        double t = (1 + Math.sqrt(5)) / 2;
        List<double[]> v = new ArrayList<>();
        double[][] ico = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
            {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
        for (double[] p : ico) v.add(unit(p));
        int[] f = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
            3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
        for (int s = 0; s < subdivisions; s++) {
            Map<Long, Integer> mid = new HashMap<>();
            int[] g = new int[f.length * 4];
            int at = 0;
            for (int i = 0; i < f.length; i += 3) {
                int a = f[i], b = f[i + 1], c = f[i + 2];
                int ab = midpoint(v, mid, a, b), bc = midpoint(v, mid, b, c), ca = midpoint(v, mid, c, a);
                int[] q = {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca};
                System.arraycopy(q, 0, g, at, 12);
                at += 12;
            }
            f = g;
        }
        double[] xyz = new double[3 * v.size()];
        for (int i = 0; i < v.size(); i++) for (int k = 0; k < 3; k++) xyz[3 * i + k] = radius * v.get(i)[k];
        return MeshBuilder.fromTriangles("sphere", xyz, f);
    }

    private static int midpoint(List<double[]> v, Map<Long, Integer> mid, int a, int b) {
        long key = Math.min(a, b) * 1_000_003L + Math.max(a, b);
        Integer m = mid.get(key);
        if (m != null) return m;
        double[] p = v.get(a), q = v.get(b);
        v.add(unit(new double[] {p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
        mid.put(key, v.size() - 1);
        return v.size() - 1;
    }

    private static double[] unit(double[] p) {
        double l = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        return new double[] {p[0] / l, p[1] / l, p[2] / l};
    }

    /** A regular tetrahedron with edge length {@code edge}, centroid at the origin. */
    public static Mesh tetrahedron(double edge) {
        double s = edge / (2 * Math.sqrt(2));
        double[] xyz = {s, s, s, s, -s, -s, -s, s, -s, -s, -s, s};
        int[] f = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
        return MeshBuilder.fromTriangles("tetrahedron", xyz, f);
    }

    /** An axis-aligned box from (x0, y0, z0) to (x1, y1, z1), two triangles per side. */
    public static Mesh box(double x0, double y0, double z0, double x1, double y1, double z1) {
        Builder b = new Builder();
        addBox(b, x0, y0, z0, x1, y1, z1, null);
        return b.build("box");
    }

    /** A cube of side {@code side} centred on the origin. */
    public static Mesh cube(double side) {
        double h = side / 2;
        Mesh m = box(-h, -h, -h, h, h, h);
        return MeshBuilder.fromTriangles("cube", m.xyz(), m.triangles());
    }

    /** A torus about the y axis: ring radius {@code major}, tube radius {@code minor}, n × m quads. */
    public static Mesh torus(double major, double minor, int n, int m) {
        double[] xyz = new double[3 * n * m];
        for (int i = 0; i < n; i++) {
            double u = 2 * Math.PI * i / n;
            for (int j = 0; j < m; j++) {
                double w = 2 * Math.PI * j / m;
                double r = major + minor * Math.cos(w);
                int k = 3 * (i * m + j);
                xyz[k] = r * Math.cos(u);
                xyz[k + 1] = minor * Math.sin(w);
                xyz[k + 2] = r * Math.sin(u);
            }
        }
        int[] f = new int[6 * n * m];
        int at = 0;
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < m; j++) {
                int a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
                int[] q = {a, d, c, a, c, b};
                System.arraycopy(q, 0, f, at, 6);
                at += 6;
            }
        }
        Mesh t = MeshBuilder.fromTriangles("torus", xyz, f);
        if (t.signedVolume() < 0) {
            for (int i = 0; i < f.length; i += 3) {
                int tmp = f[i + 1];
                f[i + 1] = f[i + 2];
                f[i + 2] = tmp;
            }
            t = MeshBuilder.fromTriangles("torus", xyz, f);
        }
        return t;
    }

    /**
     * Two unit-ish cuboids side by side along x, joined by a square tube of side {@code neck}
     * (a narrow bottleneck): box A [0,1]×[0,1]×[0,1], a tube of length {@code gap} from x = 1, box B
     * beyond it. One closed manifold shell; {@code neck} must be below 1.
     */
    public static Mesh bottleneck(double neck, double gap) {
        if (!(neck > 0 && neck < 1) || !(gap > 0)) throw new IllegalArgumentException("need 0 < neck < 1 and gap > 0");
        Builder b = new Builder();
        double lo = 0.5 - neck / 2, hi = 0.5 + neck / 2;
        double ax1 = 1, bx0 = 1 + gap, bx1 = 2 + gap;
        addBox(b, 0, 0, 0, ax1, 1, 1, "+x");
        addBox(b, bx0, 0, 0, bx1, 1, 1, "-x");
        // Rings around the tube's mouths on A's +x side and B's -x side.
        ring(b, ax1, lo, hi, +1);
        ring(b, bx0, lo, hi, -1);
        // The tube's four sides.
        b.quad(new double[] {ax1, lo, lo}, new double[] {bx0, lo, lo}, new double[] {bx0, lo, hi}, new double[] {ax1, lo, hi}, 0, -1, 0);
        b.quad(new double[] {ax1, hi, lo}, new double[] {bx0, hi, lo}, new double[] {bx0, hi, hi}, new double[] {ax1, hi, hi}, 0, 1, 0);
        b.quad(new double[] {ax1, lo, lo}, new double[] {bx0, lo, lo}, new double[] {bx0, hi, lo}, new double[] {ax1, hi, lo}, 0, 0, -1);
        b.quad(new double[] {ax1, lo, hi}, new double[] {bx0, lo, hi}, new double[] {bx0, hi, hi}, new double[] {ax1, hi, hi}, 0, 0, 1);
        return b.build("bottleneck");
    }

    /** The annulus between the unit square and the inner square [lo,hi]² in the plane x = {@code x}, normal ±x. */
    private static void ring(Builder b, double x, double lo, double hi, double nx) {
        double[][] o = {{x, 0, 0}, {x, 1, 0}, {x, 1, 1}, {x, 0, 1}};
        double[][] i = {{x, lo, lo}, {x, hi, lo}, {x, hi, hi}, {x, lo, hi}};
        for (int k = 0; k < 4; k++) {
            int l = (k + 1) % 4;
            b.quad(o[k], o[l], i[l], i[k], nx, 0, 0);
        }
    }

    /** Adds a box's sides; {@code open} names one side ("+x" or "-x") left out for a joint. */
    private static void addBox(Builder b, double x0, double y0, double z0, double x1, double y1, double z1, String open) {
        double[] p000 = {x0, y0, z0}, p100 = {x1, y0, z0}, p010 = {x0, y1, z0}, p110 = {x1, y1, z0};
        double[] p001 = {x0, y0, z1}, p101 = {x1, y0, z1}, p011 = {x0, y1, z1}, p111 = {x1, y1, z1};
        if (!"-x".equals(open)) b.quad(p000, p010, p011, p001, -1, 0, 0);
        if (!"+x".equals(open)) b.quad(p100, p110, p111, p101, 1, 0, 0);
        b.quad(p000, p100, p101, p001, 0, -1, 0);
        b.quad(p010, p110, p111, p011, 0, 1, 0);
        b.quad(p000, p100, p110, p010, 0, 0, -1);
        b.quad(p001, p101, p111, p011, 0, 0, 1);
    }

    /** Collects quads with welded corners, each oriented to a given outward normal. */
    private static final class Builder {
        private final List<double[]> points = new ArrayList<>();
        private final Map<String, Integer> index = new HashMap<>();
        private final List<Integer> tri = new ArrayList<>();

        int vertex(double[] p) {
            String key = p[0] + "," + p[1] + "," + p[2];
            return index.computeIfAbsent(key, k -> {
                points.add(p.clone());
                return points.size() - 1;
            });
        }

        /** Adds quad a-b-c-d (a planar convex loop) as two triangles facing (nx, ny, nz). */
        void quad(double[] a, double[] b, double[] c, double[] d, double nx, double ny, double nz) {
            double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
            double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
            double dot = (uy * vz - uz * vy) * nx + (uz * vx - ux * vz) * ny + (ux * vy - uy * vx) * nz;
            int ia = vertex(a), ib = vertex(b), ic = vertex(c), id = vertex(d);
            if (dot > 0) {
                tri.addAll(List.of(ia, ib, ic, ia, ic, id));
            } else {
                tri.addAll(List.of(ia, ic, ib, ia, id, ic));
            }
        }

        Mesh build(String name) {
            double[] xyz = new double[3 * points.size()];
            for (int i = 0; i < points.size(); i++) System.arraycopy(points.get(i), 0, xyz, 3 * i, 3);
            int[] t = tri.stream().mapToInt(Integer::intValue).toArray();
            return MeshBuilder.fromTriangles(name, xyz, t);
        }
    }
}
