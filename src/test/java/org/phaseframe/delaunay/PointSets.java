package org.phaseframe.delaunay;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/** Point sets for the tests: random, lattices, cospherical, coplanar-heavy, trusses. */
final class PointSets {

    private PointSets() {}

    static double[] random(long seed, int n) {
        SplittableRandom r = new SplittableRandom(seed);
        double[] xyz = new double[3 * n];
        for (int i = 0; i < xyz.length; i++) xyz[i] = r.nextDouble();
        return xyz;
    }

    /** A g×g×g cubic grid of spacing s (s = 1 gives integer, exactly representable points). */
    static double[] grid(int g, double s) {
        double[] xyz = new double[3 * g * g * g];
        int k = 0;
        for (int i = 0; i < g; i++) for (int j = 0; j < g; j++) for (int l = 0; l < g; l++) {
            xyz[k++] = i * s; xyz[k++] = j * s; xyz[k++] = l * s;
        }
        return xyz;
    }

    /** Face-centred cubic lattice points in [0, c]³ (cube corners and face centres, unit cells of 2). */
    static double[] fcc(int c) {
        List<double[]> p = new ArrayList<>();
        for (int i = 0; i <= c; i++) for (int j = 0; j <= c; j++) for (int l = 0; l <= c; l++) {
            if ((i + j + l) % 2 == 0) p.add(new double[] {i, j, l});
        }
        return flatten(p);
    }

    /** All integer points on the sphere x²+y²+z² = r2 (exactly cospherical), shifted by (3, -2, 5). */
    static double[] sphereLattice(int r2) {
        List<double[]> p = new ArrayList<>();
        int r = (int) Math.ceil(Math.sqrt(r2));
        for (int x = -r; x <= r; x++) for (int y = -r; y <= r; y++) for (int z = -r; z <= r; z++) {
            if (x * x + y * y + z * z == r2) p.add(new double[] {x + 3, y - 2, z + 5});
        }
        return flatten(p);
    }

    /** A g×g grid on the plane z = 0 plus a few points off the plane. */
    static double[] planeGridPlus(int g) {
        List<double[]> p = new ArrayList<>();
        for (int i = 0; i < g; i++) for (int j = 0; j < g; j++) p.add(new double[] {i, j, 0});
        p.add(new double[] {0.5 * g, 0.5 * g, 1.5});
        p.add(new double[] {0.25 * g, 0.75 * g, -2});
        p.add(new double[] {1, 1, 0.25});
        return flatten(p);
    }

    /**
     * A two-layer octet truss: bottom nodes (i, j, 0), i, j in 0..m; top nodes
     * (i + ½, j + ½, 1/√2), i, j in 0..m−1; all members of length 1.
     */
    static double[] octet(int m) {
        List<double[]> p = new ArrayList<>();
        for (int i = 0; i <= m; i++) for (int j = 0; j <= m; j++) p.add(new double[] {i, j, 0});
        double h = Math.sqrt(0.5);
        for (int i = 0; i < m; i++) for (int j = 0; j < m; j++) p.add(new double[] {i + 0.5, j + 0.5, h});
        return flatten(p);
    }

    static int octetBottom(int m, int i, int j) { return i * (m + 1) + j; }

    static int octetTop(int m, int i, int j) { return (m + 1) * (m + 1) + i * m + j; }

    /** Members of {@link #octet}: bottom and top chords, and the four diagonals from every top node. */
    static List<int[]> octetMembers(int m) {
        List<int[]> e = new ArrayList<>();
        for (int i = 0; i <= m; i++) for (int j = 0; j <= m; j++) {
            if (i < m) e.add(new int[] {octetBottom(m, i, j), octetBottom(m, i + 1, j)});
            if (j < m) e.add(new int[] {octetBottom(m, i, j), octetBottom(m, i, j + 1)});
        }
        for (int i = 0; i < m; i++) for (int j = 0; j < m; j++) {
            if (i + 1 < m) e.add(new int[] {octetTop(m, i, j), octetTop(m, i + 1, j)});
            if (j + 1 < m) e.add(new int[] {octetTop(m, i, j), octetTop(m, i, j + 1)});
            for (int di = 0; di <= 1; di++) for (int dj = 0; dj <= 1; dj++) {
                e.add(new int[] {octetTop(m, i, j), octetBottom(m, i + di, j + dj)});
            }
        }
        return e;
    }

    /**
     * A Warren space truss of triangular section: bottom chords (i, 0, 0) and (i, 1, 0) for
     * i in 0..m, top chord (i + ½, ½, 1/√2) for i in 0..m−1; all members of length 1.
     */
    static double[] warren(int m) {
        List<double[]> p = new ArrayList<>();
        for (int i = 0; i <= m; i++) p.add(new double[] {i, 0, 0});
        for (int i = 0; i <= m; i++) p.add(new double[] {i, 1, 0});
        for (int i = 0; i < m; i++) p.add(new double[] {i + 0.5, 0.5, Math.sqrt(0.5)});
        return flatten(p);
    }

    /** Members of {@link #warren}: chords, bottom transverse members and the Warren diagonals. */
    static List<int[]> warrenMembers(int m) {
        List<int[]> e = new ArrayList<>();
        int a = 0, b = m + 1, t = 2 * (m + 1);
        for (int i = 0; i <= m; i++) {
            e.add(new int[] {a + i, b + i});
            if (i < m) {
                e.add(new int[] {a + i, a + i + 1});
                e.add(new int[] {b + i, b + i + 1});
                e.add(new int[] {t + i, a + i});
                e.add(new int[] {t + i, a + i + 1});
                e.add(new int[] {t + i, b + i});
                e.add(new int[] {t + i, b + i + 1});
                if (i + 1 < m) e.add(new int[] {t + i, t + i + 1});
            }
        }
        return e;
    }

    static double[] flatten(List<double[]> p) {
        double[] xyz = new double[3 * p.size()];
        for (int i = 0; i < p.size(); i++) System.arraycopy(p.get(i), 0, xyz, 3 * i, 3);
        return xyz;
    }
}
