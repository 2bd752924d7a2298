package org.phaseframe.structure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.phaseframe.geom.Aabb;

class OrthogonalTrussTest {

    /** Relative tolerance of equilibrium and lengths (round-off of sums over a few thousand members). */
    private static final double TOL = 1e-9;

    private static final ChsSection SECTION = ChsSection.fromDimensions("CHS 88.9x5", 0.0889, 0.005, 7850, 1);

    /** A box region [0, a] × [0, b] × [0, c]: convex, so a segment between inside points is inside. */
    private static OrthogonalTruss.Region box(double a, double b, double c) {
        return new OrthogonalTruss.Region() {
            @Override public boolean contains(double x, double y, double z) { return x > 0 && x < a && y > 0 && y < b && z > 0 && z < c; }
            @Override public boolean segmentInside(double ax, double ay, double az, double bx, double by, double bz) { return true; }
        };
    }

    /** A sphere of radius r at (r, r, r) less a ball of radius q at its centre: concave, with a void. */
    private static OrthogonalTruss.Region hollowSphere(double r, double q) {
        return new OrthogonalTruss.Region() {
            @Override public boolean contains(double x, double y, double z) {
                double d = Math.sqrt((x - r) * (x - r) + (y - r) * (y - r) + (z - r) * (z - r));
                return d < r && d > q;
            }
            @Override public boolean segmentInside(double ax, double ay, double az, double bx, double by, double bz) {
                for (int s = 0; s <= 64; s++) {
                    double t = s / 64.0;
                    if (!contains(ax + t * (bx - ax), ay + t * (by - ay), az + t * (bz - az))) return false;
                }
                return true;
            }
        };
    }

    @Test
    void unclippedGridHasKuhnMembersAndTheStatedMeanLength() {
        // Box 4.5 × 3.5 × 2.5 m with spacing 1: ceil(e/s) − 1 cells each way = 4 × 3 × 2 cells.
        Frame f = OrthogonalTruss.generate(new Aabb(0, 0, 0, 4.5, 3.5, 2.5), 1.0, box(4.5, 3.5, 2.5), SECTION, Material.S355,
                new double[] {0, 0, 0, 4.5, 0, 0, 0, 3.5, 0}, 0);
        int cx = 4, cy = 3, cz = 2;
        assertEquals((cx + 1) * (cy + 1) * (cz + 1), f.nodeCount());
        int edges = cx * (cy + 1) * (cz + 1) + (cx + 1) * cy * (cz + 1) + (cx + 1) * (cy + 1) * cz;
        int faceDiagonals = cx * cy * (cz + 1) + cx * (cy + 1) * cz + (cx + 1) * cy * cz;
        int bodyDiagonals = cx * cy * cz;
        assertEquals(edges + faceDiagonals + bodyDiagonals, f.memberCount());
        double sum = 0;
        for (int e = 0; e < f.memberCount(); e++) sum += f.length(e);
        double expected = (edges + faceDiagonals * Math.sqrt(2) + bodyDiagonals * Math.sqrt(3)) / f.memberCount();
        assertEquals(expected, sum / f.memberCount(), TOL);
        // Per node in an infinite grid: 3 + 3 + 1 members per node of length 1, √2, √3.
        assertEquals((3 + 3 * Math.sqrt(2) + Math.sqrt(3)) / 7, OrthogonalTruss.MEAN_LENGTH_FACTOR, 1e-15);
        // Centred: the margin is half the slack on each side.
        assertEquals(0.25, f.bounds().minX(), TOL);
        assertEquals(0.25, f.bounds().minY(), TOL);
        assertEquals(0.25, f.bounds().minZ(), TOL);
        // Hull faces of a box grid: 2 triangles per boundary square.
        assertEquals(4 * (cx * cy + cy * cz + cx * cz), f.faceCount());
    }

    @Test
    void clippedConcaveGridIsInsideStableAndInEquilibrium() throws Exception {
        double r = 5, q = 1.5;
        OrthogonalTruss.Region region = hollowSphere(r, q);
        double[] supports = {r, r, 0, 0, r, r, 2 * r, r, r, r, 0, r};
        Frame f = OrthogonalTruss.generate(new Aabb(0, 0, 0, 2 * r, 2 * r, 2 * r), 1.1, region, SECTION, Material.S355, supports, 0.8);
        assertTrue(f.nodeCount() > 300, "nodes " + f.nodeCount());
        for (int i = 0; i < f.nodeCount(); i++) assertTrue(region.contains(f.coordinate(i, 0), f.coordinate(i, 1), f.coordinate(i, 2)), "node " + i);
        for (int e = 0; e < f.memberCount(); e++) {
            int a = f.start(e), b = f.end(e);
            assertTrue(region.segmentInside(f.coordinate(a, 0), f.coordinate(a, 1), f.coordinate(a, 2), f.coordinate(b, 0), f.coordinate(b, 1), f.coordinate(b, 2)), "member " + e);
        }
        // Supports: every support point's nearest node, and nodes within 0.8 m of one.
        boolean[] s = SupportRegions.select(f.positions(), supports, 0.8);
        for (int i = 0; i < f.nodeCount(); i++) assertEquals(s[3 * i], f.supported(i, 0), "node " + i);
        // Stable (no exception) and reactions balance the self-weight.
        AnalysisResult res = Analysis.analyse(f, List.of(new LoadCase("G", true, List.of(), List.of())),
                List.of(new Combination("SLS", Combination.LimitState.SLS, Map.of("G", 1.0))));
        double rz = 0;
        for (int i = 0; i < f.nodeCount(); i++) rz += res.cases().get(0).reactions()[3 * i + 2];
        assertEquals(f.mass() * LoadCase.GRAVITY, rz, TOL * rz);
    }

    @Test
    void regionWithoutRoomForACellIsRejected() {
        assertThrows(IllegalArgumentException.class, () -> OrthogonalTruss.generate(new Aabb(0, 0, 0, 1, 1, 1), 2.0, box(1, 1, 1), SECTION,
                Material.S355, new double[] {0, 0, 0}, 0));
    }

    @Test
    void supportRuleTakesTheNearestNodeAndThoseWithinTheRadius() {
        double[] nodes = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0};
        boolean[] s = SupportRegions.select(nodes, new double[] {2.9, 0, 0, -5, 0, 0}, 1.0);
        // Point 1 at x=2.9: nodes 2 (0.9 away) and 3 (0.1); point 2 at x=-5: only the nearest, node 0.
        assertTrue(s[0] && !s[3] && s[6] && s[9]);
        assertEquals(5.0, SupportRegions.largestReach(nodes, new double[] {2.9, 0, 0, -5, 0, 0}), TOL);
    }
}
