package org.phaseframe.delaunay;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** Radius ratio, equilateral fitness (Equation 1) and edge statistics on known shapes. */
class FrameQualityTest {

    /** Round-off tolerance of the closed-form measures. */
    private static final double TOL = 1e-12;

    private static final double[] REGULAR = {
        1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1
    };

    @Test
    void regularTetrahedronIsPerfect() {
        Delaunay d = new Delaunay();
        d.build(REGULAR, 4);
        assertEquals(1, d.tetrahedronCount());
        Topology topo = new Topology();
        topo.build(d);
        FrameQuality.Report q = new FrameQuality().measure(d, topo);
        assertEquals(1.0, q.minRadiusRatio(), TOL);
        assertEquals(1.0, q.meanRadiusRatio(), TOL);
        assertEquals(0.0, q.equilateralFitness(), TOL);
        assertEquals(6, q.edges());
        assertEquals(Math.sqrt(8), q.meanEdgeLength(), TOL);
        assertTrue(q.edgeLengthStd() < 1e-5, "length deviation " + q.edgeLengthStd());
        assertEquals(0.0, q.edgeLengthCV(), 1e-12);
        assertEquals(3, q.minValence());
        assertEquals(3, q.maxValence());
        assertEquals(0, q.slivers());
    }

    @Test
    void radiusRatioOfKnownShapes() {
        // the corner tetrahedron of a cube: r = (3 − √3)/6, R = √3/2 → ρ = 3r/R
        double[] corner = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
        double expected = 3 * ((3 - Math.sqrt(3)) / 6) / (Math.sqrt(3) / 2);
        assertEquals(expected, FrameQuality.radiusRatio(corner, 0, 1, 2, 3), TOL);
        // a nearly flat tetrahedron is a sliver; an exactly flat one has ρ = 0
        double[] flat = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1e-3};
        assertTrue(FrameQuality.radiusRatio(flat, 0, 1, 2, 3) < FrameQuality.SLIVER_RADIUS_RATIO);
        double[] planar = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
        assertEquals(0.0, FrameQuality.radiusRatio(planar, 0, 1, 2, 3));
        // orientation does not matter
        assertEquals(FrameQuality.radiusRatio(corner, 0, 1, 2, 3), FrameQuality.radiusRatio(corner, 1, 0, 2, 3), TOL);
    }

    @Test
    void gridStatisticsAreConsistent() {
        Delaunay d = new Delaunay();
        double[] xyz = PointSets.grid(4, 1);
        d.build(xyz, 64);
        Topology topo = new Topology();
        topo.build(d);
        FrameQuality.Report q = new FrameQuality().measure(d, topo);
        assertEquals(d.tetrahedronCount(), q.tetrahedra());
        assertEquals(1.0 / 3 - q.meanRadiusRatio() / 3, q.equilateralFitness(), TOL);
        assertTrue(q.minRadiusRatio() <= q.p01RadiusRatio() && q.p01RadiusRatio() <= q.meanRadiusRatio());
        assertTrue(q.minRadiusRatio() > 0.5, "cube-grid tetrahedra are fat: " + q.minRadiusRatio());
        assertEquals(1.0, q.minEdgeLength(), TOL);
        assertTrue(q.maxEdgeLength() <= Math.sqrt(3) + TOL);
        assertEquals(q.edgeLengthStd() / q.meanEdgeLength(), q.edgeLengthCV(), TOL);
        // hiding every edge leaves nothing to measure but the tetrahedra
        for (int e = 0; e < topo.edgeCount(); e++) topo.setHidden(e, true);
        FrameQuality.Report hidden = new FrameQuality().measure(d, topo);
        assertEquals(0, hidden.edges());
        assertEquals(0, hidden.maxValence());
    }
}
