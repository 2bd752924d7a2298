package org.phaseframe.boundary;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.phaseframe.geom.Tolerances;
import org.phaseframe.mesh.Mesh;
import org.phaseframe.mesh.MeshBuilder;
import org.phaseframe.mesh.MeshValidator;
import org.phaseframe.mesh.Primitives;

class SurfaceContactTest {

    private static final double EXACT = 1e-12;

    private static SurfaceContact contact(Mesh m) {
        return new SurfaceContact(m, Boundary.build(m.xyz(), m.triangles(), Tolerances.forBounds(m.bounds())));
    }

    @Test
    void theFourContactCasesOnACube() {
        Mesh cube = Primitives.box(0, 0, 0, 1, 1, 1);
        SurfaceContact sc = contact(cube);
        double[] d = new double[3];
        assertEquals(SurfaceContact.Contact.NONE, sc.inwardDirection(0.5, 0.5, 0.5, d));
        assertArrayEquals(new double[] {0, 0, 0}, d);
        assertEquals(SurfaceContact.Contact.FACE, sc.inwardDirection(0.3, 0.6, 0, d));
        assertArrayEquals(new double[] {0, 0, 1}, d, EXACT);
        assertEquals(SurfaceContact.Contact.EDGE, sc.inwardDirection(0.4, 0, 0, d));
        assertArrayEquals(new double[] {0, Math.sqrt(0.5), Math.sqrt(0.5)}, d, EXACT);
        assertEquals(SurfaceContact.Contact.VERTEX, sc.inwardDirection(1, 1, 1, d));
        double s = -1 / Math.sqrt(3);
        assertArrayEquals(new double[] {s, s, s}, d, EXACT);
    }

    /** Thesis Figure 18: a dense fan on one side must not outvote the other faces at a vertex. */
    @Test
    void angleWeightedNormalIgnoresTessellation() throws Exception {
        // A unit cube whose bottom face is a fan of 16 thin triangles around the corner (0,0,0); the
        // x = 1 and y = 1 sides are polygons carrying the split points of their bottom edges.
        StringBuilder obj = new StringBuilder("v 0 0 0\n");
        for (int i = 0; i <= 8; i++) obj.append("v 1 ").append(i / 8.0).append(" 0\n");   // 2..10: (1, y, 0)
        for (int i = 7; i >= 0; i--) obj.append("v ").append(i / 8.0).append(" 1 0\n");   // 11..18: (x, 1, 0)
        obj.append("v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n");                          // 19..22
        for (int i = 2; i < 18; i++) obj.append("f 1 ").append(i + 1).append(' ').append(i).append('\n');
        obj.append("f 1 2 20 19\n");                                                      // y = 0
        obj.append("f 1 19 22 18\n");                                                     // x = 0
        obj.append("f 19 20 21 22\n");                                                    // z = 1
        obj.append("f 2 3 4 5 6 7 8 9 10 21 20\n");                                        // x = 1
        obj.append("f 10 11 12 13 14 15 16 17 18 22 21\n");                                // y = 1
        Mesh raw = MeshBuilder.build(org.phaseframe.io.ObjReader.parse("fan.obj", obj.toString().getBytes()));
        Tolerances tol = Tolerances.forBounds(raw.bounds());
        Mesh fan = org.phaseframe.mesh.MeshRepair.repair(raw, tol).mesh();
        MeshValidator.Report r = MeshValidator.check(fan, tol);
        assertTrue(r.ok(), r.lines().toString());
        int origin = -1;
        for (int v = 0; v < fan.vertexCount(); v++) if (fan.x(v) == 0 && fan.y(v) == 0 && fan.z(v) == 0) origin = v;
        // The plain average of the 18 face normals at the corner leans towards +z; the angle-weighted one does not.
        double[] d = new double[3];
        contact(fan).vertexInward(origin, d);
        double s = 1 / Math.sqrt(3);
        assertArrayEquals(new double[] {s, s, s}, d, EXACT);
    }

    @Test
    void offsetMovesBoundaryPointsJustInside() {
        Mesh torus = Primitives.torus(1, 0.25, 32, 16);
        SurfaceContact sc = contact(torus);
        Tolerances tol = Tolerances.forBounds(torus.bounds());
        double[] out = new double[3];
        for (int v = 0; v < torus.vertexCount(); v++) {
            assertEquals(SurfaceContact.Contact.VERTEX, sc.offsetVertexInward(v, tol.inwardOffset(), out));
            double moved = Math.sqrt(Math.pow(out[0] - torus.x(v), 2) + Math.pow(out[1] - torus.y(v), 2) + Math.pow(out[2] - torus.z(v), 2));
            assertEquals(tol.inwardOffset(), moved, 1e-12, "vertex " + v);
        }
        // A point in the middle of a face: offset along the face's inward normal, and inside.
        int f = 7;
        int[] t = torus.triangles();
        double cx = 0, cy = 0, cz = 0;
        for (int k = 0; k < 3; k++) {
            cx += torus.x(t[3 * f + k]) / 3;
            cy += torus.y(t[3 * f + k]) / 3;
            cz += torus.z(t[3 * f + k]) / 3;
        }
        assertEquals(SurfaceContact.Contact.FACE, sc.offsetInward(cx, cy, cz, tol.inwardOffset(), out));
        assertThrows(IllegalArgumentException.class, () -> sc.offsetInward(5, 5, 5, tol.inwardOffset(), new double[3]));
    }
}
