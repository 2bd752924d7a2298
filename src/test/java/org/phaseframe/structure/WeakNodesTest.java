package org.phaseframe.structure;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class WeakNodesTest {

    /** Bracing is a ratio of products of unit-vector sums: round-off only. */
    private static final double TOL = 1e-12;

    /**
     * A tripod apex (node 10) on three supports, and node 30 held by two supported members along
     * x and y and a third member that rises θ out of their plane, from the apex's side.
     */
    private static Frame tripodWithFlatNode(double thetaDegrees) throws InvalidFrameException {
        Frame.Builder b = Frame.builder(Material.S355);
        int apex = b.node(10, 0, 0, 3);
        for (int k = 0; k < 3; k++) {
            double phi = 2 * Math.PI * k / 3;
            b.member(k, b.node(20 + k, 2 * Math.cos(phi), 2 * Math.sin(phi), 0, true, true, true), apex, 1e-3);
        }
        int weak = b.node(30, 6, 0, 0);
        b.member(10, b.node(40, 7, 0, 0, true, true, true), weak, 1e-3);
        b.member(11, b.node(41, 6, 1, 0, true, true, true), weak, 1e-3);
        double t = Math.toRadians(thetaDegrees), l = 2;
        b.member(12, b.node(42, 6 - l * Math.cos(t) / Math.sqrt(2), -l * Math.cos(t) / Math.sqrt(2), l * Math.sin(t), true, true, true), weak, 1e-3);
        b.member(13, apex, b.node(43, 0, 0, 5, true, true, true), 1e-3);
        return b.build();
    }

    @Test
    void bracingOfThreeOrthogonalMembersIsOneAndOfAFlatNodeAboutThreeSinSquared() throws Exception {
        Frame.Builder b = Frame.builder(Material.S355);
        int c = b.node(0, 0, 0, 0);
        for (int a = 0; a < 3; a++) b.member(a, c, b.node(1 + a, a == 0 ? 1 : 0, a == 1 ? 1 : 0, a == 2 ? 1 : 0, true, true, true), 1e-3);
        assertEquals(1.0, WeakNodes.bracing(b.build())[0], TOL);
        // Node 30's third member is 1° out of the plane of the other two: bracing ≈ 3.4 sin² 1° ≈ 1e-3.
        Frame f = tripodWithFlatNode(1);
        double[] br = WeakNodes.bracing(f);
        int weak = f.nodeIndex(30);
        assertTrue(br[weak] < WeakNodes.DEFAULT_MIN_BRACING, "bracing " + br[weak]);
        assertTrue(br[f.nodeIndex(10)] > 0.1, "the tripod apex is well braced: " + br[f.nodeIndex(10)]);
    }

    @Test
    void weakNodeIsRemovedWithItsMembersAndAWellBracedOneKept() throws Exception {
        Frame f = tripodWithFlatNode(1);
        // It passes the exact mechanism test but deflects far more than a braced node.
        StabilityCheck.check(f);
        WeakNodes.Pruned p = WeakNodes.prune(f, WeakNodes.DEFAULT_MIN_BRACING);
        assertArrayEquals(new int[] {30}, p.removedNodeIds());
        assertEquals(f.nodeCount() - 1, p.frame().nodeCount());
        assertEquals(f.memberCount() - 3, p.frame().memberCount());
        assertEquals(-1, p.frame().nodeIndex(30));
        // Tilted enough (30°), the node is a proper joint and stays: the same frame object comes back.
        Frame braced = tripodWithFlatNode(30);
        assertSame(braced, WeakNodes.prune(braced, WeakNodes.DEFAULT_MIN_BRACING).frame());
        assertThrows(IllegalArgumentException.class, () -> WeakNodes.prune(braced, 0));
    }

    @Test
    void removalCascadesToNodesLeftWeak() throws Exception {
        // A chain: node 1 on three supports, node 2 hangs on node 1 and two supports nearly in a plane; node 3 on node 2 only.
        Frame.Builder b = Frame.builder(Material.S355);
        int n1 = b.node(1, 0, 0, 1);
        b.member(0, b.node(100, 1, 0, 0, true, true, true), n1, 1e-3);
        b.member(1, b.node(101, 0, 1, 0, true, true, true), n1, 1e-3);
        b.member(2, b.node(102, -1, -1, 0, true, true, true), n1, 1e-3);
        int n2 = b.node(2, 3, 0, 1.02);
        b.member(3, n1, n2, 1e-3);
        b.member(4, b.node(103, 3, -1, 1, true, true, true), n2, 1e-3);
        b.member(5, b.node(104, 3, 1, 1, true, true, true), n2, 1e-3);
        int n3 = b.node(3, 4, 0, 2);
        b.member(6, n2, n3, 1e-3);
        WeakNodes.Pruned p = WeakNodes.prune(b.build(), WeakNodes.DEFAULT_MIN_BRACING);
        // Node 3 (one member) goes first; then node 2 has three nearly coplanar members and goes too.
        assertEquals(List.of(2, 3), java.util.Arrays.stream(p.removedNodeIds()).sorted().boxed().toList());
        assertEquals(3, p.frame().memberCount());
    }

    /**
     * A supported tetrahedron (base 100–102 fixed, apex 1) with a second tetrahedron hinged to it on
     * the edge 1–100: nodes 2 and 3 each have three non-coplanar members (so no node-by-node check
     * sees anything), yet the pair turns about the line 1–100 — a mechanism only the factorisation
     * finds. With {@code brace} a member 2–101 locks the hinge.
     */
    /**
     * A unit square in z = 0 (nodes 0..3 counter-clockwise from the origin, ids = indices), every
     * node held in z, node 0 pinned, node 1 on a roller along x; without the diagonal 0–2 (member 4) it shears.
     */
    static Frame shearSquare(boolean diagonal) throws InvalidFrameException {
        Frame.Builder b = Frame.builder(Material.S355);
        int n0 = b.node(0, 0, 0, 0, true, true, true), n1 = b.node(1, 1, 0, 0, false, true, true);
        int n2 = b.node(2, 1, 1, 0, false, false, true), n3 = b.node(3, 0, 1, 0, false, false, true);
        b.member(0, n0, n1, 1e-3);
        b.member(1, n1, n2, 1e-3);
        b.member(2, n2, n3, 1e-3);
        b.member(3, n3, n0, 1e-3);
        if (diagonal) b.member(4, n0, n2, 1e-3);
        return b.build();
    }

    static Frame hingedPair(boolean brace) throws InvalidFrameException {
        Frame.Builder b = Frame.builder(Material.S355);
        int s0 = b.node(100, 0, 0, 0, true, true, true), s1 = b.node(101, 2, 0, 0, true, true, true);
        int s2 = b.node(102, 1, 2, 0, true, true, true);
        int apex = b.node(1, 1, 0.7, 1.6);
        b.member(0, s0, apex, 1e-3);
        b.member(1, s1, apex, 1e-3);
        b.member(2, s2, apex, 1e-3);
        int h2 = b.node(2, -0.8, -0.6, 1.1), h3 = b.node(3, -0.2, -1.1, 0.4);
        b.member(3, h2, apex, 1e-3);
        b.member(4, h2, s0, 1e-3);
        b.member(5, h3, apex, 1e-3);
        b.member(6, h3, s0, 1e-3);
        b.member(7, h2, h3, 1e-3);
        if (brace) b.member(8, h2, s1, 1e-3);
        return b.build();
    }

    @Test
    void hingedNodesAreRemovedUntilTheFrameIsStableAndAStableFrameIsLeftAlone() throws Exception {
        Frame hinged = hingedPair(false);
        StabilityCheck.check(hinged); // every node is braced by itself
        assertThrows(UnstableFrameException.class, () -> {
            StiffnessSystem s = new Analysis(hinged, 1).system();
            s.assemble(hinged.areas());
            s.factor();
        });
        WeakNodes.Stabilised p = WeakNodes.stabilise(hinged, 10, 0.5, WeakNodes.Bracing.NONE);
        // Without braces the nodes that carry the mode go, and only they: the turning pair.
        int[] removed = p.removedNodeIds().clone();
        java.util.Arrays.sort(removed);
        assertArrayEquals(new int[] {2, 3}, removed);
        assertEquals(0, p.braceCount());
        assertEquals(-1, p.frame().nodeIndex(2));
        assertEquals(-1, p.frame().nodeIndex(3));
        // what is left solves
        Analysis.analyse(p.frame(), List.of(new LoadCase("G", true, List.of(), List.of())), List.of());
        // braced, nothing is removed and the same frame comes back
        Frame braced = hingedPair(true);
        WeakNodes.Stabilised q = WeakNodes.stabilise(braced, 10, 0.5, WeakNodes.Bracing.NONE);
        assertSame(braced, q.frame());
        assertEquals(0, q.removedNodeIds().length);
        // a share too small to remove the pair: the mechanism is reported, not hidden
        assertThrows(UnstableFrameException.class, () -> WeakNodes.stabilise(hinged, 10, 0.1, WeakNodes.Bracing.NONE));
        assertThrows(IllegalArgumentException.class, () -> WeakNodes.stabilise(hinged, 0, 0.5, WeakNodes.Bracing.NONE));
    }

    /** Every pair may be braced (a volume without concavities). */
    private static final WeakNodes.BraceTest ANY = (a, b) -> true;

    private static void assertStable(Frame f) throws Exception {
        StiffnessSystem s = new Analysis(f, 1).system();
        s.assemble(f.areas());
        s.factor();
    }

    @Test
    void hingeIsBracedAcrossItWithAllNodesKept() throws Exception {
        Frame hinged = hingedPair(false);
        WeakNodes.Stabilised s = WeakNodes.stabilise(hinged, 10, 0.5, new WeakNodes.Bracing(5, ANY));
        assertEquals(0, s.removedNodeIds().length);
        assertEquals(1, s.braceCount());
        int a = Math.min(s.addedBraces()[0], s.addedBraces()[1]), b = Math.max(s.addedBraces()[0], s.addedBraces()[1]);
        // From the turning pair to a support off the hinge line (100–1): the only pairs the turn stretches.
        assertTrue((a == 2 || a == 3) && (b == 101 || b == 102), "brace " + a + "–" + b);
        Frame f = s.frame();
        assertEquals(hinged.nodeCount(), f.nodeCount());
        assertEquals(hinged.memberCount() + 1, f.memberCount());
        assertStable(f);
        int brace = f.memberCount() - 1;
        assertEquals(8, f.memberId(brace)); // the next id above every original one (0..7)
        assertEquals(1e-3, f.area(brace));
        assertTrue(!f.hidden(brace));
        // Too short a reach: no brace can be found, so the pair is removed as without braces.
        WeakNodes.Stabilised shortReach = WeakNodes.stabilise(hinged, 10, 0.5, new WeakNodes.Bracing(0.5, ANY));
        assertEquals(0, shortReach.braceCount());
        assertEquals(2, shortReach.removedNodeIds().length);
        // A stable frame comes back as it is.
        Frame braced = hingedPair(true);
        assertSame(braced, WeakNodes.stabilise(braced, 10, 0.5, new WeakNodes.Bracing(5, ANY)).frame());
    }

    @Test
    void squareGetsTheDiagonalTheTestAdmits() throws Exception {
        Frame square = shearSquare(false);
        assertThrows(UnstableFrameException.class, () -> assertStable(square));
        // The diagonal 0–2 would cross the boundary (say): 1–3 is taken.
        WeakNodes.BraceTest not02 = (x, y) -> Math.min(x, y) != 0 || Math.max(x, y) != 2;
        WeakNodes.Stabilised s = WeakNodes.stabilise(square, 5, 0.5, new WeakNodes.Bracing(1.5, not02));
        assertEquals(1, s.braceCount());
        assertEquals(java.util.Set.of(1, 3), java.util.Set.of(s.addedBraces()[0], s.addedBraces()[1]));
        assertStable(s.frame());
        // Neither diagonal admitted, no brace; removing half the square is beyond a share of 0.3.
        assertThrows(UnstableFrameException.class, () -> WeakNodes.stabilise(square, 5, 0.3, new WeakNodes.Bracing(1.5, (x, y) -> false)));
    }

    @Test
    void twoHingedFlapsGetOneBraceEachInOneRound() throws Exception {
        // The hinged pair of hingedPair, and its mirror image in the plane x = 1 hinged on the edge 101–1.
        Frame.Builder b = Frame.builder(Material.S355);
        int s0 = b.node(100, 0, 0, 0, true, true, true), s1 = b.node(101, 2, 0, 0, true, true, true);
        int s2 = b.node(102, 1, 2, 0, true, true, true);
        int apex = b.node(1, 1, 0.7, 1.6);
        b.member(0, s0, apex, 1e-3);
        b.member(1, s1, apex, 1e-3);
        b.member(2, s2, apex, 1e-3);
        int id = 3;
        for (int side = 0; side < 2; side++) {
            double sx = side == 0 ? 1 : -1, ox = side == 0 ? 0 : 2;
            int hinge = side == 0 ? s0 : s1;
            int h2 = b.node(2 + 2 * side, ox + sx * -0.8, -0.6, 1.1), h3 = b.node(3 + 2 * side, ox + sx * -0.2, -1.1, 0.4);
            b.member(id++, h2, apex, 1e-3);
            b.member(id++, h2, hinge, 1e-3);
            b.member(id++, h3, apex, 1e-3);
            b.member(id++, h3, hinge, 1e-3);
            b.member(id++, h2, h3, 1e-3);
        }
        Frame flaps = b.build();
        StiffnessSystem sys = new StiffnessSystem(flaps, 1);
        sys.assemble(flaps.areas());
        assertEquals(2, sys.mechanismModes().length);
        // Two rounds: one to brace both modes, one to verify.
        WeakNodes.Stabilised s = WeakNodes.stabilise(flaps, 2, 0.9, new WeakNodes.Bracing(5, ANY));
        assertEquals(0, s.removedNodeIds().length);
        assertEquals(2, s.braceCount());
        java.util.Set<Integer> flapOf = new java.util.HashSet<>();
        for (int k = 0; k < 2; k++) {
            int x = s.addedBraces()[2 * k], y = s.addedBraces()[2 * k + 1];
            int flap = x >= 2 && x <= 5 ? x : y;
            flapOf.add(flap <= 3 ? 0 : 1);
        }
        assertEquals(java.util.Set.of(0, 1), flapOf, "one brace per flap: " + java.util.Arrays.toString(s.addedBraces()));
        assertStable(s.frame());
        // Braces count against the share (of the 13 members: one brace allowed at 0.1).
        assertThrows(UnstableFrameException.class, () -> WeakNodes.stabilise(flaps, 5, 0.1, new WeakNodes.Bracing(5, ANY)));
    }
}
