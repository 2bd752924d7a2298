package org.phaseframe.structure;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** Hand-checkable frames, equilibrium on random frames, combinations, stability reports. */
class AnalysisTest {

    /** Relative tolerance of hand-checkable results. */
    private static final double REL = 1e-9;

    private static final Material STEEL = Material.S355;
    private static final double E = STEEL.youngsModulus();

    private static void assertRel(double expected, double actual, String what) {
        assertEquals(expected, actual, REL * Math.abs(expected), what);
    }

    @Test
    void twoBarTrussUnderAVerticalLoad() throws Exception {
        double a = 3.0, h = 4.0, area = 2e-3, p = 50e3;   // L = 5, sin θ = 0.8
        Frame.Builder b = Frame.builder(STEEL);
        int left = b.node(0, -a, 0, 0, true, true, true);
        int right = b.node(1, a, 0, 0, true, true, true);
        int apex = b.node(2, 0, 0, h, false, true, false);
        b.member(10, left, apex, area);
        b.member(11, right, apex, area);
        Frame f = b.build();
        LoadCase c = LoadCase.ofNodalLoads("P", List.of(new LoadCase.NodalLoad(apex, 0, 0, -p)));
        CaseResult r = Analysis.analyse(f, List.of(c), List.of()).cases().get(0);
        double l = 5.0, sin = 0.8, cos = 0.6;
        assertRel(-p / (2 * sin), r.axialForces()[0], "N left");
        assertRel(-p / (2 * sin), r.axialForces()[1], "N right");
        assertRel(-p * l / (2 * E * area * sin * sin), r.displacements()[3 * apex + 2], "apex dz");
        assertEquals(0, r.displacements()[3 * apex], 1e-18);
        assertRel(p / 2, r.reactions()[3 * left + 2], "left Rz");
        assertRel(p / 2, r.reactions()[3 * right + 2], "right Rz");
        assertRel(p / (2 * sin) * cos, r.reactions()[3 * left], "left Rx (pushed outwards, reaction inwards)");
        assertRel(-p / (2 * sin) * cos, r.reactions()[3 * right], "right Rx");
        assertRel(p * l / (2 * E * area * sin * sin), r.maxDisplacement(), "max displacement");
    }

    @Test
    void tripodUnderVerticalAndLateralLoads() throws Exception {
        double rad = 2.0, h = 3.0, area = 1.5e-3, p = 80e3, hx = 10e3;
        Frame.Builder b = Frame.builder(STEEL);
        int apex = b.node(0, 0, 0, h);
        for (int k = 0; k < 3; k++) {
            double phi = 2 * Math.PI * k / 3;
            int base = b.node(1 + k, rad * Math.cos(phi), rad * Math.sin(phi), 0, true, true, true);
            b.member(k, base, apex, area);
        }
        Frame f = b.build();
        LoadCase v = LoadCase.ofNodalLoads("V", List.of(new LoadCase.NodalLoad(apex, 0, 0, -p)));
        LoadCase lat = LoadCase.ofNodalLoads("H", List.of(new LoadCase.NodalLoad(apex, hx, 0, 0)));
        AnalysisResult res = Analysis.analyse(f, List.of(v, lat), List.of());
        double l = Math.hypot(rad, h), sin = h / l, cos = rad / l;
        CaseResult rv = res.cases().get(0), rh = res.cases().get(1);
        for (int k = 0; k < 3; k++) assertRel(-p / (3 * sin), rv.axialForces()[k], "leg " + k);
        assertRel(-p * l / (3 * E * area * sin * sin), rv.displacements()[2], "apex dz");
        // Lateral stiffness Σ (EA/L) cos²θ cos²φ = (3/2)(EA/L) cos²θ.
        assertRel(2 * hx * l / (3 * E * area * cos * cos), rh.displacements()[0], "apex dx");
        assertEquals(0, rh.displacements()[1], 1e-12 * Math.abs(rh.displacements()[0]));
    }

    @Test
    void verticalBarUnderSelfWeight() throws Exception {
        double l = 6.0, area = 4e-3;
        Frame.Builder b = Frame.builder(STEEL);
        int bottom = b.node(0, 0, 0, 0, true, true, true);
        int top = b.node(1, 0, 0, l, true, true, false);
        b.member(0, bottom, top, area);
        Frame f = b.build();
        AnalysisResult r = Analysis.analyse(f, List.of(new LoadCase("G", true, List.of(), List.of())), List.of());
        double w = STEEL.density() * LoadCase.GRAVITY * area * l;
        CaseResult g = r.cases().get(0);
        assertRel(-w / 2, g.axialForces()[0], "N");
        assertRel(-(w / 2) * l / (E * area), g.displacements()[5], "top dz");
        assertRel(w, g.reactions()[2], "bottom Rz carries the whole weight");
        assertRel(STEEL.density() * area * l, r.mass(), "mass");
    }

    @Test
    void combinationsSuperposeAndEnvelope() throws Exception {
        Frame f = Lattices.octetBlock(2, 2, 2, 1.0, 1e-3, STEEL);
        int top = f.nodeCount() - 1;
        LoadCase g = new LoadCase("G", true, List.of(), List.of());
        LoadCase q = LoadCase.ofNodalLoads("Q", List.of(new LoadCase.NodalLoad(top, 5e3, 0, -20e3)));
        Combination uls = new Combination("ULS", Combination.LimitState.ULS, Map.of("G", 1.35, "Q", 1.5));
        Combination sls = new Combination("SLS", Combination.LimitState.SLS, Map.of("G", 1.0, "Q", 1.0));
        AnalysisResult r = Analysis.analyse(f, List.of(g, q), List.of(uls, sls));
        CaseResult rg = r.find("G"), rq = r.find("Q"), ru = r.find("ULS"), rs = r.find("SLS");
        for (int e = 0; e < f.memberCount(); e++) {
            assertEquals(1.35 * rg.axialForces()[e] + 1.5 * rq.axialForces()[e], ru.axialForces()[e], 1e-6);
            assertEquals(Math.max(ru.axialForces()[e], rs.axialForces()[e]), r.envelope().maxAxialForce()[e], 0);
            assertEquals(Math.min(ru.axialForces()[e], rs.axialForces()[e]), r.envelope().minAxialForce()[e], 0);
        }
        // The same combination solved directly as one case agrees.
        List<LoadCase.NodalLoad> direct = new ArrayList<>(List.of(new LoadCase.NodalLoad(top, 1.5 * 5e3, 0, -1.5 * 20e3)));
        double[] fg = new double[3 * f.nodeCount()];
        g.loadVector(f, f.areas(), fg);
        for (int i = 0; i < f.nodeCount(); i++) if (fg[3 * i + 2] != 0) direct.add(new LoadCase.NodalLoad(i, 0, 0, 1.35 * fg[3 * i + 2]));
        CaseResult d = Analysis.analyse(f, List.of(LoadCase.ofNodalLoads("D", direct)), List.of()).cases().get(0);
        for (int i = 0; i < d.displacements().length; i++) {
            assertEquals(d.displacements()[i], ru.displacements()[i], 1e-9 * ru.maxDisplacement() + 1e-18);
        }
        assertEquals(Math.max(ru.maxDisplacement(), rs.maxDisplacement()), r.envelope().maxDisplacement(), 0);
        assertEquals(ru.maxUtilisation(), r.maxUtilisation(), 0, "SLS does not count for utilisation");
    }

    @Test
    void reactionsBalanceLoadsAndEveryNodeIsInEquilibriumOnRandomFrames() throws Exception {
        Random rnd = new Random(20240611L);
        for (int trial = 0; trial < 8; trial++) {
            Frame base = Lattices.octetBlock(2 + rnd.nextInt(3), 2 + rnd.nextInt(2), 1 + rnd.nextInt(3), 1.0, 1e-3, STEEL);
            Frame.Builder b = Frame.builder(STEEL);
            for (int i = 0; i < base.nodeCount(); i++) {
                boolean fixed = base.supported(i, 0);
                double j = fixed ? 0 : 0.15;
                b.node(i, base.coordinate(i, 0) + j * rnd.nextGaussian(), base.coordinate(i, 1) + j * rnd.nextGaussian(),
                        base.coordinate(i, 2) + j * rnd.nextGaussian(), fixed, fixed, fixed);
            }
            for (int e = 0; e < base.memberCount(); e++) b.member(e, base.start(e), base.end(e), 1e-4 * (1 + 50 * rnd.nextDouble()));
            Frame f = b.build();
            List<LoadCase.NodalLoad> loads = new ArrayList<>();
            for (int i = 0; i < f.nodeCount(); i++) {
                if (rnd.nextDouble() < 0.3) loads.add(new LoadCase.NodalLoad(i, 1e4 * rnd.nextGaussian(), 1e4 * rnd.nextGaussian(), 1e4 * rnd.nextGaussian()));
            }
            LoadCase c = new LoadCase("L", true, loads, List.of());
            CaseResult r = Analysis.analyse(f, List.of(c), List.of()).cases().get(0);
            double[] fv = new double[3 * f.nodeCount()];
            c.loadVector(f, f.areas(), fv);
            double scale = 0;
            for (double v : fv) scale = Math.max(scale, Math.abs(v));
            // Global: Σ loads + Σ reactions = 0, and moments about the origin too.
            double[] sum = new double[6];
            for (int i = 0; i < f.nodeCount(); i++) {
                double fx = fv[3 * i] + r.reactions()[3 * i], fy = fv[3 * i + 1] + r.reactions()[3 * i + 1], fz = fv[3 * i + 2] + r.reactions()[3 * i + 2];
                double x = f.coordinate(i, 0), y = f.coordinate(i, 1), z = f.coordinate(i, 2);
                sum[0] += fx; sum[1] += fy; sum[2] += fz;
                sum[3] += y * fz - z * fy; sum[4] += z * fx - x * fz; sum[5] += x * fy - y * fx;
            }
            for (int k = 0; k < 6; k++) assertEquals(0, sum[k], 1e-8 * scale * f.nodeCount(), "trial " + trial + " resultant " + k);
            // Local: at every free axis, member forces balance the load.
            double[] node = new double[3 * f.nodeCount()];
            for (int e = 0; e < f.memberCount(); e++) {
                int a = f.start(e), bb = f.end(e);
                for (int q = 0; q < 3; q++) {
                    double dir = (f.coordinate(bb, q) - f.coordinate(a, q)) / f.length(e);
                    node[3 * a + q] += r.axialForces()[e] * dir;
                    node[3 * bb + q] -= r.axialForces()[e] * dir;
                }
            }
            for (int i = 0; i < 3 * f.nodeCount(); i++) {
                if (f.supported(i / 3, i % 3)) continue;
                assertEquals(0, node[i] + fv[i], 1e-8 * scale, "trial " + trial + " node " + i / 3 + " axis " + i % 3);
            }
        }
    }

    @Test
    void aSwayingCubeIsReportedAsAMechanism() throws Exception {
        Frame.Builder b = Frame.builder(STEEL);
        int[] n = new int[8];
        for (int k = 0; k < 8; k++) {
            boolean bottom = (k & 4) == 0;
            n[k] = b.node(100 + k, k & 1, (k >> 1) & 1, (k >> 2) & 1, bottom, bottom, bottom);
        }
        int id = 0;
        for (int i = 0; i < 8; i++) for (int j = i + 1; j < 8; j++) {
            if (Integer.bitCount(i ^ j) == 1) b.member(id++, n[i], n[j], 1e-3);
        }
        Frame f = b.build();
        LoadCase c = LoadCase.ofNodalLoads("P", List.of(new LoadCase.NodalLoad(n[7], 1e3, 0, 0)));
        UnstableFrameException ex = assertThrows(UnstableFrameException.class, () -> Analysis.analyse(f, List.of(c), List.of()));
        assertTrue(ex.nodeIds().length >= 1);
        for (int idv : ex.nodeIds()) assertTrue(idv >= 104, "only top nodes can move, got " + idv);
        assertTrue(ex.getMessage().contains("mechanism"), ex.getMessage());
        // Bracing the top and two sides makes it stable.
        Frame.Builder b2 = Frame.builder(STEEL);
        for (int k = 0; k < 8; k++) {
            boolean bottom = (k & 4) == 0;
            b2.node(100 + k, k & 1, (k >> 1) & 1, (k >> 2) & 1, bottom, bottom, bottom);
        }
        id = 0;
        for (int i = 0; i < 8; i++) for (int j = i + 1; j < 8; j++) if (Integer.bitCount(i ^ j) == 1) b2.member(id++, i, j, 1e-3);
        b2.member(id++, 4, 7, 1e-3);   // top diagonal
        b2.member(id++, 0, 5, 1e-3);   // y = 0 side
        b2.member(id++, 0, 6, 1e-3);   // x = 0 side
        b2.member(id++, 1, 7, 1e-3);   // x = 1 side
        Analysis.analyse(b2.build(), List.of(c), List.of());
    }

    @Test
    void aFrameHeldAtOneNodeHasRigidBodyModes() throws Exception {
        Frame.Builder b = Frame.builder(STEEL);
        b.node(0, 0, 0, 0, true, true, true);
        b.node(1, 1, 0, 0);
        b.node(2, 0, 1, 0);
        b.node(3, 0, 0, 1);
        int id = 0;
        for (int i = 0; i < 4; i++) for (int j = i + 1; j < 4; j++) b.member(id++, i, j, 1e-3);
        Frame f = b.build();
        UnstableFrameException ex = assertThrows(UnstableFrameException.class,
                () -> Analysis.analyse(f, List.of(LoadCase.ofNodalLoads("P", List.of())), List.of()));
        assertTrue(ex.nodeIds().length >= 1);
    }

    @Test
    void nodeChecksNameLooseFlatAndHiddenOnlyNodes() throws Exception {
        Frame.Builder b = Frame.builder(STEEL);
        b.node(0, 0, 0, 0, true, true, true);
        b.node(1, 1, 0, 0, true, true, true);
        b.node(2, 0, 1, 0, true, true, true);
        b.node(7, 0.5, 0.5, 0);              // joined by three coplanar members
        b.node(8, 5, 5, 5);                  // joined to nothing
        b.node(9, 0.3, 0.3, 1);              // joined only through a hidden member
        b.member(0, 0, 3, 1e-3);
        b.member(1, 1, 3, 1e-3);
        b.member(2, 2, 3, 1e-3);
        b.member(3, 0, 5, 1e-3, null, true);
        Frame f = b.build();
        UnstableFrameException ex = assertThrows(UnstableFrameException.class, () -> new Analysis(f));
        assertArrayEquals(new int[] {7, 8, 9}, ex.nodeIds());
        assertEquals(3, ex.reasons().size(), ex.getMessage());
        assertTrue(ex.getMessage().contains("node 9: joined only through hidden members"), ex.getMessage());
        assertTrue(ex.getMessage().contains("node 8: not joined"), ex.getMessage());
        assertTrue(ex.getMessage().contains("node 7: fewer than three non-coplanar"), ex.getMessage());
    }

    @Test
    void hiddenMembersCarryNothing() throws Exception {
        Frame.Builder b = Frame.builder(STEEL);
        int left = b.node(0, -3, 0, 0, true, true, true);
        int right = b.node(1, 3, 0, 0, true, true, true);
        int apex = b.node(2, 0, 0, 4, false, true, false);
        b.member(0, left, apex, 2e-3);
        b.member(1, right, apex, 2e-3);
        b.member(2, left, right, 2e-3, null, true);
        b.member(3, apex, left, 50e-3, null, true);
        Frame f = b.build();
        AnalysisResult r = Analysis.analyse(f, List.of(LoadCase.ofNodalLoads("P", List.of(new LoadCase.NodalLoad(apex, 0, 0, -1e4)))), List.of());
        assertEquals(0, r.cases().get(0).axialForces()[2]);
        assertEquals(0, r.cases().get(0).axialForces()[3]);
        assertRel(-1e4 / 1.6, r.cases().get(0).axialForces()[0], "visible member unchanged");
        assertRel(STEEL.density() * 2e-3 * 10, r.mass(), "hidden members have no mass");
    }

    @Test
    void invalidFramesReportEveryProblemByElement() {
        Frame.Builder b = Frame.builder(STEEL);
        b.node(0, 0, 0, 0);
        b.node(1, 0, 0, 0);
        b.node(2, Double.NaN, 0, 0);
        b.member(12, 0, 1, 1e-3);
        b.member(13, 0, 5, 1e-3);
        b.member(14, 0, 1, -1);
        InvalidFrameException ex = assertThrows(InvalidFrameException.class, b::build);
        List<String> p = ex.problems();
        assertTrue(p.contains("node 2: position is not finite"), p.toString());
        assertTrue(p.stream().anyMatch(s -> s.startsWith("member 12: zero length")), p.toString());
        assertTrue(p.contains("member 13: node index 5 does not exist"), p.toString());
        assertTrue(p.stream().anyMatch(s -> s.startsWith("member 14: area must be positive")), p.toString());
        assertTrue(p.stream().anyMatch(s -> s.startsWith("no supports")), p.toString());
    }

    @Test
    void areaLoadsShareEachFaceResultantEquallyToItsNodes() throws Exception {
        // A 2 m × 1 m rectangle tilted 30° about x, split in two triangles.
        double t = Math.toRadians(30), c = Math.cos(t), s = Math.sin(t);
        Frame.Builder b = Frame.builder(STEEL);
        int n0 = b.node(0, 0, 0, 0, true, true, true), n1 = b.node(1, 2, 0, 0, true, true, true);
        int n2 = b.node(2, 2, c, s, true, true, true), n3 = b.node(3, 0, c, s, true, true, true);
        b.member(0, n0, n2, 1e-3);
        b.face(0, n0, n1, n2);
        b.face(1, n0, n2, n3);
        Frame f = b.build();
        double p = 1000;
        double[] v = new double[12];
        new LoadCase("plan", false, List.of(), List.of(new LoadCase.AreaLoad(new int[] {0, 1}, p, LoadCase.Direction.GRAVITY_PLAN_AREA))).loadVector(f, f.areas(), v);
        assertRel(-p * 2 * c, sum(v, 2), "plan-area resultant");
        assertRel(-p * 2 * c / 6, v[3 * n1 + 2], "corner n1 gets a third of one face");
        new LoadCase("true", false, List.of(), List.of(new LoadCase.AreaLoad(new int[] {0, 1}, p, LoadCase.Direction.GRAVITY_TRUE_AREA))).loadVector(f, f.areas(), v);
        assertRel(-p * 2, sum(v, 2), "true-area resultant");
        new LoadCase("wind", false, List.of(), List.of(new LoadCase.AreaLoad(new int[] {0, 1}, p, LoadCase.Direction.NORMAL))).loadVector(f, f.areas(), v);
        // Right-hand normal of (n0, n1, n2) is (0, -s, c); positive pressure pushes against it.
        assertRel(p * 2 * s, sum(v, 1), "wind y");
        assertRel(-p * 2 * c, sum(v, 2), "wind z");
        assertEquals(0, sum(v, 0), 1e-9);
    }

    private static double sum(double[] v, int axis) {
        double s = 0;
        for (int i = axis; i < v.length; i += 3) s += v[i];
        return s;
    }
}
