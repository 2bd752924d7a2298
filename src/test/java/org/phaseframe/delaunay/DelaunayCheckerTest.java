package org.phaseframe.delaunay;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;

/** The checker must fail on corrupted tetrahedralisations (tests that can fail). */
class DelaunayCheckerTest {

    private static DelaunayChecker.Report checkCopy(Delaunay d, int[] tets, int[] nbrs, DelaunayChecker.Mode mode) {
        return DelaunayChecker.check(d.points(), d.pointCount(), tets, d.tetrahedronCount(), nbrs, d.hullFaces(),
                d.hullFaceCount(), d.hullFaceTetrahedra(), d.mergedInto(), mode);
    }

    @Test
    void detectsCorruption() {
        double[] xyz = PointSets.random(99, 200);
        Delaunay d = new Delaunay();
        d.build(xyz, 200);
        int[] tets = Arrays.copyOf(d.tetrahedra(), 4 * d.tetrahedronCount());
        int[] nbrs = Arrays.copyOf(d.neighbours(), 4 * d.tetrahedronCount());
        assertTrue(checkCopy(d, tets, nbrs, DelaunayChecker.Mode.BRUTE_FORCE).valid());

        int[] flipped = tets.clone(); // swap two vertices: negative orientation
        int t = flipped[0]; flipped[0] = flipped[1]; flipped[1] = t;
        assertFalse(checkCopy(d, flipped, nbrs, DelaunayChecker.Mode.LOCAL).valid());

        int[] badNb = nbrs.clone(); // a neighbour that does not point back
        for (int k = 0; k < badNb.length; k++) if (badNb[k] >= 0) { badNb[k] = (badNb[k] + 5) % d.tetrahedronCount(); break; }
        assertFalse(checkCopy(d, tets, badNb, DelaunayChecker.Mode.LOCAL).valid());

        // flip an internal face's pair of tetrahedra into the non-Delaunay 2-3 configuration is hard to fake;
        // instead move a vertex: the old tetrahedra are then no longer Delaunay for the new positions
        double[] moved = xyz.clone();
        int v = tets[0];
        for (int a = 0; a < 3; a++) moved[3 * v + a] = 0.5 * moved[3 * v + a] + 0.25;
        DelaunayChecker.Report r = DelaunayChecker.check(moved, 200, tets, d.tetrahedronCount(), nbrs, d.hullFaces(),
                d.hullFaceCount(), d.hullFaceTetrahedra(), d.mergedInto(), DelaunayChecker.Mode.BRUTE_FORCE);
        assertFalse(r.valid(), r.toString());
    }
}
