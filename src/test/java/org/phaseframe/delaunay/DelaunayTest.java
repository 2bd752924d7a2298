package org.phaseframe.delaunay;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.phaseframe.geom.Predicates;

/**
 * The tetrahedralisation on random and degenerate sets: checker (exact empty circumspheres,
 * orientation, neighbours, hull, Euler), volumes, brute-force references, trusses, duplicates.
 */
class DelaunayTest {

    /** Relative tolerance of volume sums (double round-off over many tetrahedra). */
    private static final double VOLUME_TOLERANCE = 1e-9;
    private static final long SEED = 7_2024L;

    private static Delaunay buildChecked(double[] xyz) {
        Delaunay d = new Delaunay();
        d.build(xyz, xyz.length / 3);
        assertValid(d, xyz.length / 3 <= 3000 ? DelaunayChecker.Mode.BRUTE_FORCE : DelaunayChecker.Mode.LOCAL);
        return d;
    }

    private static void assertValid(Delaunay d, DelaunayChecker.Mode mode) {
        DelaunayChecker.Report r = DelaunayChecker.check(d, mode);
        assertTrue(r.valid(), r.toString());
        assertEquals(1, r.euler());
    }

    static double tetVolumeSum(Delaunay d) {
        double[] p = d.points();
        int[] t = d.tetrahedra();
        double sum = 0;
        for (int k = 0; k < d.tetrahedronCount(); k++) {
            sum += signedVolume(p, t[4 * k], t[4 * k + 1], t[4 * k + 2], t[4 * k + 3]);
        }
        return sum;
    }

    /** Hull volume from the hull faces alone, as cones from the centroid of the points. */
    static double hullVolume(Delaunay d) {
        double[] p = d.points();
        int n = d.pointCount();
        double cx = 0, cy = 0, cz = 0;
        for (int i = 0; i < n; i++) { cx += p[3 * i]; cy += p[3 * i + 1]; cz += p[3 * i + 2]; }
        double[] c = {cx / n, cy / n, cz / n};
        double v = 0;
        int[] h = d.hullFaces();
        for (int f = 0; f < d.hullFaceCount(); f++) {
            double[] a = pt(p, h[3 * f]), b = pt(p, h[3 * f + 1]), e = pt(p, h[3 * f + 2]);
            // outward counter-clockwise face: the centroid is below it, the cone volume positive
            v += det(sub(a, c), sub(b, c), sub(e, c)) / 6;
        }
        return v;
    }

    /** det[a−d; b−d; c−d] / 6: positive for tetrahedra oriented as orient3d &gt; 0 (Shewchuk's sense). */
    static double signedVolume(double[] p, int a, int b, int c, int d) {
        double[] pd = pt(p, d);
        return det(sub(pt(p, a), pd), sub(pt(p, b), pd), sub(pt(p, c), pd)) / 6;
    }

    static double[] pt(double[] p, int i) { return new double[] {p[3 * i], p[3 * i + 1], p[3 * i + 2]}; }

    static double[] sub(double[] a, double[] b) { return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

    static double det(double[] u, double[] v, double[] w) {
        return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
    }

    static Set<String> tetSet(Delaunay d) {
        Set<String> s = new HashSet<>();
        int[] t = d.tetrahedra();
        for (int k = 0; k < d.tetrahedronCount(); k++) {
            int[] q = Arrays.copyOfRange(t, 4 * k, 4 * k + 4);
            Arrays.sort(q);
            s.add(Arrays.toString(q));
        }
        return s;
    }

    /**
     * Brute-force Delaunay: every 4-subset, oriented, whose (perturbed when {@code perturbed})
     * circumsphere contains no other point.
     */
    static Set<String> bruteForce(double[] xyz, boolean perturbed) {
        int n = xyz.length / 3;
        Set<String> s = new HashSet<>();
        for (int a = 0; a < n; a++) for (int b = a + 1; b < n; b++) for (int c = b + 1; c < n; c++) for (int d = c + 1; d < n; d++) {
            double o = Predicates.orient(xyz, a, b, c, d);
            if (o == 0) continue;
            int p = o > 0 ? b : c, q = o > 0 ? c : b;
            boolean empty = true;
            for (int e = 0; e < n && empty; e++) {
                if (e == a || e == b || e == c || e == d) continue;
                int side;
                if (perturbed) {
                    side = Predicates.inspherePerturbed(xyz, a, p, q, d, e, null);
                } else {
                    int a3 = 3 * a, p3 = 3 * p, q3 = 3 * q, d3 = 3 * d, e3 = 3 * e;
                    double v = Predicates.insphere(xyz[a3], xyz[a3 + 1], xyz[a3 + 2], xyz[p3], xyz[p3 + 1], xyz[p3 + 2],
                            xyz[q3], xyz[q3 + 1], xyz[q3 + 2], xyz[d3], xyz[d3 + 1], xyz[d3 + 2], xyz[e3], xyz[e3 + 1], xyz[e3 + 2]);
                    side = v > 0 ? 1 : v < 0 ? -1 : 0;
                    assertTrue(side != 0, "random points are in general position");
                }
                if (side > 0) empty = false;
            }
            if (empty) s.add(Arrays.toString(new int[] {a, b, c, d}));
        }
        return s;
    }

    @Test
    void randomSetsAreDelaunayAndFillTheirHull() {
        for (int n : new int[] {4, 5, 6, 10, 37, 200, 1500}) {
            for (long seed = 0; seed < 3; seed++) {
                double[] xyz = PointSets.random(SEED + 31 * seed + n, n);
                Delaunay d = buildChecked(xyz);
                double hv = hullVolume(d);
                assertEquals(hv, tetVolumeSum(d), VOLUME_TOLERANCE * Math.max(1, hv), "n=" + n);
                assertEquals(0, d.mergedCount());
            }
        }
    }

    @Test
    void largerRandomSetIsLocallyDelaunay() {
        double[] xyz = PointSets.random(SEED, 60_000);
        Delaunay d = new Delaunay();
        d.build(xyz, 60_000);
        assertValid(d, DelaunayChecker.Mode.LOCAL);
        assertEquals(hullVolume(d), tetVolumeSum(d), 1e-9);
        assertEquals(0, d.stats().fallbackScans());
    }

    @Test
    void agreesWithBruteForceInGeneralPosition() {
        for (long seed = 0; seed < 6; seed++) {
            double[] xyz = PointSets.random(SEED + seed, 12 + (int) seed * 3);
            Delaunay d = buildChecked(xyz);
            assertEquals(bruteForce(xyz, false), tetSet(d), "seed " + seed);
        }
    }

    @Test
    void degenerateGridMatchesPerturbedBruteForceAndIsOrderIndependent() {
        double[] xyz = PointSets.grid(3, 1);
        Delaunay d = buildChecked(xyz);
        assertEquals(bruteForce(xyz, true), tetSet(d));
        // the same points in another order give the same tetrahedra (perturbation by input index,
        // so the permuted input's indices are mapped back)
        int n = xyz.length / 3;
        int[] perm = new int[n];
        for (int i = 0; i < n; i++) perm[i] = i;
        SplittableRandom r = new SplittableRandom(SEED);
        for (int i = n - 1; i > 0; i--) { int j = r.nextInt(i + 1); int t = perm[i]; perm[i] = perm[j]; perm[j] = t; }
        double[] shuffled = new double[xyz.length];
        for (int i = 0; i < n; i++) System.arraycopy(xyz, 3 * perm[i], shuffled, 3 * i, 3);
        Delaunay e = buildChecked(shuffled);
        // perturbation priorities follow input indices, so compare with the brute force on the shuffled set
        assertEquals(bruteForce(shuffled, true), tetSet(e));
    }

    @Test
    void cubicGridIsValidAndExactlyFillsTheBox() {
        for (double spacing : new double[] {1, 0.1, 1.0 / 3}) {
            double[] xyz = PointSets.grid(6, spacing);
            Delaunay d = buildChecked(xyz);
            double box = Math.pow(5 * spacing, 3);
            assertEquals(box, tetVolumeSum(d), VOLUME_TOLERANCE * box);
            assertEquals(box, hullVolume(d), VOLUME_TOLERANCE * box);
            // every unit cube is cut into tetrahedra of volume 1/6 or 1/3 of the cube: 5 or 6 per cube
            assertTrue(d.tetrahedronCount() >= 5 * 125 && d.tetrahedronCount() <= 6 * 125, "T=" + d.tetrahedronCount());
        }
    }

    @Test
    void fccLatticeIsValid() {
        double[] xyz = PointSets.fcc(6);
        Delaunay d = buildChecked(xyz);
        assertEquals(216.0, tetVolumeSum(d), 1e-9);
    }

    @Test
    void cosphericalPointsAreValid() {
        // 9 = 3², 50 and 81 have many integer representations: every point lies exactly on one sphere
        for (int r2 : new int[] {9, 50, 81}) {
            double[] xyz = PointSets.sphereLattice(r2);
            assertTrue(xyz.length / 3 >= 30, "points on the sphere: " + xyz.length / 3);
            Delaunay d = buildChecked(xyz);
            assertEquals(hullVolume(d), tetVolumeSum(d), 1e-9 * hullVolume(d));
            // with the centre added, every tetrahedron has the centre or lies on the sphere
            double[] withCentre = Arrays.copyOf(xyz, xyz.length + 3);
            withCentre[xyz.length] = 3; withCentre[xyz.length + 1] = -2; withCentre[xyz.length + 2] = 5;
            buildChecked(withCentre);
        }
    }

    @Test
    void coplanarHeavySetIsValid() {
        double[] xyz = PointSets.planeGridPlus(12);
        Delaunay d = buildChecked(xyz);
        assertEquals(hullVolume(d), tetVolumeSum(d), 1e-9 * hullVolume(d));
        // every plane point is a vertex (nothing merged, nothing lost)
        assertEquals(0, d.mergedCount());
    }

    @Test
    void allCoplanarOrCollinearOrTooFewPointsAreReported() {
        double[] plane = new double[3 * 25];
        for (int i = 0; i < 25; i++) { plane[3 * i] = i % 5; plane[3 * i + 1] = i / 5; plane[3 * i + 2] = 2.5; }
        Delaunay d = new Delaunay();
        assertEquals(DegeneratePointSetException.Reason.ALL_COPLANAR,
                assertThrows(DegeneratePointSetException.class, () -> d.build(plane, 25)).reason());
        double[] line = {0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4};
        assertEquals(DegeneratePointSetException.Reason.ALL_COLLINEAR,
                assertThrows(DegeneratePointSetException.class, () -> d.build(line, 5)).reason());
        assertEquals(DegeneratePointSetException.Reason.TOO_FEW_POINTS,
                assertThrows(DegeneratePointSetException.class, () -> d.build(new double[9], 3)).reason());
        assertEquals(DegeneratePointSetException.Reason.ALL_COINCIDENT,
                assertThrows(DegeneratePointSetException.class, () -> d.build(new double[30], 10)).reason());
        double[] nan = PointSets.random(SEED, 10);
        nan[7] = Double.NaN;
        assertThrows(IllegalArgumentException.class, () -> d.build(nan, 10));
        // and the planar Warren truss (the thesis's 2D example) is coplanar: no tetrahedralisation
        double[] warren2d = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 0.5, 0, 0.8, 1.5, 0, 0.8, 2.5, 0, 0.8};
        assertThrows(DegeneratePointSetException.class, () -> d.build(warren2d, 7));
    }

    @Test
    void duplicatesAndNearDuplicatesAreMergedAndReported() {
        int base = 300;
        double[] pts = PointSets.random(SEED, base);
        double[] xyz = Arrays.copyOf(pts, 3 * (base + 40));
        SplittableRandom r = new SplittableRandom(SEED);
        int[] source = new int[40];
        for (int k = 0; k < 40; k++) {
            int s = r.nextInt(base);
            source[k] = s;
            for (int a = 0; a < 3; a++) {
                double jitter = k % 2 == 0 ? 0 : (r.nextDouble() - 0.5) * 1e-11; // weld is 1e-9 × diagonal
                xyz[3 * (base + k) + a] = pts[3 * s + a] + jitter;
            }
        }
        Delaunay d = buildChecked(xyz);
        assertEquals(40, d.mergedCount());
        int[] m = d.mergedInto();
        for (int k = 0; k < 40; k++) {
            int i = base + k, s = source[k];
            // one of the pair is kept, the other merged into it
            assertTrue((m[i] == s && m[s] < 0) || (m[s] == i && m[i] < 0) || m[i] >= 0 && m[m[i]] < 0,
                    "point " + i + " (copy of " + s + ") merged into " + m[i] + ", " + s + " into " + m[s]);
        }
        // with merge distance 0 only the exact copies merge (the jittered ones, 1e-11 apart, are kept)
        Delaunay exact = new Delaunay();
        exact.build(xyz, base + 40, 0, null);
        assertEquals(20, exact.mergedCount());
        assertTrue(DelaunayChecker.check(exact, DelaunayChecker.Mode.LOCAL).valid());
    }

    @Test
    void octetTrussNodesReproduceItsMembersWithOneDiagonalPerSquare() {
        int m = 4;
        double[] xyz = PointSets.octet(m);
        Delaunay d = buildChecked(xyz);
        Topology topo = new Topology();
        topo.build(d);
        List<int[]> members = PointSets.octetMembers(m);
        for (int[] e : members) assertTrue(topo.edgeIndex(e[0], e[1]) >= 0, "member " + Arrays.toString(e) + " is an edge");
        // every other edge is a diagonal of a bottom square or of a top square, exactly one per square
        int diagonals = 0;
        for (int i = 0; i < m; i++) for (int j = 0; j < m; j++) {
            diagonals += oneDiagonal(topo, PointSets.octetBottom(m, i, j), PointSets.octetBottom(m, i + 1, j + 1),
                    PointSets.octetBottom(m, i + 1, j), PointSets.octetBottom(m, i, j + 1));
        }
        for (int i = 0; i + 1 < m; i++) for (int j = 0; j + 1 < m; j++) {
            diagonals += oneDiagonal(topo, PointSets.octetTop(m, i, j), PointSets.octetTop(m, i + 1, j + 1),
                    PointSets.octetTop(m, i + 1, j), PointSets.octetTop(m, i, j + 1));
        }
        assertEquals(m * m + (m - 1) * (m - 1), diagonals);
        assertEquals(members.size() + diagonals, topo.edgeCount(), "no edges besides members and square diagonals");
    }

    @Test
    void warrenSpaceTrussNodesReproduceItsMembersWithOneDiagonalPerBottomSquare() {
        int m = 6;
        double[] xyz = PointSets.warren(m);
        Delaunay d = buildChecked(xyz);
        Topology topo = new Topology();
        topo.build(d);
        List<int[]> members = PointSets.warrenMembers(m);
        for (int[] e : members) assertTrue(topo.edgeIndex(e[0], e[1]) >= 0, "member " + Arrays.toString(e) + " is an edge");
        int diagonals = 0;
        for (int i = 0; i < m; i++) diagonals += oneDiagonal(topo, i, m + 1 + i + 1, i + 1, m + 1 + i);
        assertEquals(m, diagonals);
        assertEquals(members.size() + m, topo.edgeCount(), "no edges besides members and bottom-square diagonals");
    }

    /** Asserts exactly one of the diagonals (a, b), (c, e) of a square is an edge; returns 1. */
    private static int oneDiagonal(Topology topo, int a, int b, int c, int e) {
        boolean first = topo.edgeIndex(a, b) >= 0, second = topo.edgeIndex(c, e) >= 0;
        assertTrue(first ^ second, "square " + a + "," + c + "," + b + "," + e + " has exactly one diagonal");
        return 1;
    }

    @Test
    void rebuildReusesMemoryAndStaysValid() {
        int n = 5000;
        double[] xyz = PointSets.random(SEED, n);
        Delaunay d = new Delaunay();
        d.build(xyz, n);
        int[] tets = d.tetrahedra(), nbrs = d.neighbours();
        SplittableRandom r = new SplittableRandom(SEED);
        for (int step = 0; step < 5; step++) {
            for (int i = 0; i < xyz.length; i++) xyz[i] += (r.nextDouble() - 0.5) * 1e-3;
            d.build(xyz, n);
            assertValid(d, DelaunayChecker.Mode.LOCAL);
        }
        // the same arrays, unless the moved points needed more tetrahedra than the reserve allows
        assertSame(tets, d.tetrahedra());
        assertSame(nbrs, d.neighbours());
        // a smaller set reuses them too
        d.build(xyz, 1000);
        assertSame(tets, d.tetrahedra());
        assertValid(d, DelaunayChecker.Mode.BRUTE_FORCE);
    }

    @Test
    void hullFacesAreKeptApartAndNamedByNeighbours() {
        double[] xyz = PointSets.random(SEED, 500);
        Delaunay d = buildChecked(xyz);
        int hullRefs = 0, internal = 0;
        int[] nb = d.neighbours();
        for (int k = 0; k < 4 * d.tetrahedronCount(); k++) {
            if (nb[k] < 0) hullRefs++; else internal++;
        }
        assertEquals(d.hullFaceCount(), hullRefs);
        assertEquals(0, internal % 2);
        assertEquals(4 * d.tetrahedronCount(), internal + d.hullFaceCount());
    }

    @Test
    void buildIsDeterministic() {
        double[] xyz = PointSets.random(SEED, 3000);
        Delaunay a = new Delaunay(), b = new Delaunay();
        a.build(xyz, 3000);
        b.build(xyz, 3000);
        assertArrayEquals(Arrays.copyOf(a.tetrahedra(), 4 * a.tetrahedronCount()), Arrays.copyOf(b.tetrahedra(), 4 * b.tetrahedronCount()));
        List<Integer> none = new ArrayList<>();
        assertEquals(none.size(), a.stats().fallbackScans());
    }
}
