package org.phaseframe.structure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** Mechanism modes of the stiffness: known null vectors of hand-made frames. */
class StiffnessSystemTest {

    /** Mode components are scaled to a largest of 1; the factor's round-off is far below this. */
    private static final double MODE_TOL = 1e-9;

    private static StiffnessSystem assembled(Frame f) {
        StiffnessSystem s = new StiffnessSystem(f, 1);
        s.assemble(f.areas());
        return s;
    }

    @Test
    void hingedTetrahedronHasOneModeTheRotationAboutItsHinge() throws Exception {
        Frame f = WeakNodesTest.hingedPair(false);
        StiffnessSystem s = assembled(f);
        double[][] modes = s.mechanismModes();
        assertEquals(1, modes.length);
        double[] u = modes[0];
        // The second tetrahedron (nodes 2, 3) turns about the line from node 100 to node 1: u = ω a × r.
        int hingeA = f.nodeIndex(100), hingeB = f.nodeIndex(1);
        double[] axis = new double[3];
        double al = 0;
        for (int q = 0; q < 3; q++) {
            axis[q] = f.coordinate(hingeB, q) - f.coordinate(hingeA, q);
            al += axis[q] * axis[q];
        }
        for (int q = 0; q < 3; q++) axis[q] /= Math.sqrt(al);
        double[] expected = new double[3 * f.nodeCount()];
        for (int id : new int[] {2, 3}) {
            int i = f.nodeIndex(id);
            double rx = f.coordinate(i, 0) - f.coordinate(hingeA, 0), ry = f.coordinate(i, 1) - f.coordinate(hingeA, 1),
                    rz = f.coordinate(i, 2) - f.coordinate(hingeA, 2);
            expected[3 * i] = axis[1] * rz - axis[2] * ry;
            expected[3 * i + 1] = axis[2] * rx - axis[0] * rz;
            expected[3 * i + 2] = axis[0] * ry - axis[1] * rx;
        }
        int big = 0;
        for (int k = 0; k < expected.length; k++) if (Math.abs(expected[k]) > Math.abs(expected[big])) big = k;
        double scale = u[big] / expected[big];
        double maxU = 0;
        for (int k = 0; k < u.length; k++) {
            assertEquals(scale * expected[k], u[k], MODE_TOL, "component " + k);
            maxU = Math.max(maxU, Math.abs(u[k]));
        }
        assertEquals(1.0, maxU, MODE_TOL);
        // A null vector: no visible member is stretched by it.
        double[] ext = new double[f.memberCount()];
        s.elongations(u, ext);
        for (int e = 0; e < ext.length; e++) assertEquals(0.0, ext[e], MODE_TOL, "member " + f.memberId(e));
        // And the frame is still reported unstable by node by the factorisation.
        assertThrows(IllegalStateException.class, () -> s.solve(new double[3 * f.nodeCount()], new double[3 * f.nodeCount()]));
        assertThrows(UnstableFrameException.class, s::factor);
    }

    @Test
    void squareWithoutDiagonalHasTheShearModeAndAStableFrameNone() throws Exception {
        // A unit square in z = 0, every node held in z; node 0 pinned, node 1 on a roller along x.
        Frame square = WeakNodesTest.shearSquare(false);
        int n2 = 2, n3 = 3;
        double[][] modes = assembled(square).mechanismModes();
        assertEquals(1, modes.length);
        // Shear: nodes 2 and 3 slide equally along x, nodes 0 and 1 stay (node 1 is stopped by member 0).
        double[] u = modes[0];
        double sx = u[3 * n2];
        assertEquals(1.0, Math.abs(sx), MODE_TOL);
        assertEquals(sx, u[3 * n3], MODE_TOL);
        for (int k : new int[] {0, 1, 2, 3, 4, 5, 3 * n2 + 1, 3 * n2 + 2, 3 * n3 + 1, 3 * n3 + 2}) assertEquals(0.0, u[k], MODE_TOL, "component " + k);
        // With a diagonal it is stable: no modes, and the factor that found none solves.
        StiffnessSystem s = assembled(WeakNodesTest.shearSquare(true));
        assertEquals(0, s.mechanismModes().length);
        double[] f = new double[12], d = new double[12];
        f[3 * n2] = 1000;
        s.solve(f, d);
        assertTrue(d[3 * n2] > 0, "pushed along +x, node 2 moves along +x: " + d[3 * n2]);
    }
}
