package org.phaseframe.delaunay;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.boundary.SurfaceContact;
import org.phaseframe.io.ObjReader;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.mesh.MeshBuilder;

/**
 * The thesis's three cases for an edge between two fixed particles on the boundary ("Adapted
 * Delaunay tetrahedralisation"), on an L-shaped prism with a concave notch: with the particles offset
 * inward by the angle-weighted normals, an edge (1) between different faces through the volume is
 * kept, (2) along one face is kept, (3) across the concave notch, outside the volume, is hidden.
 */
class FixedBoundaryCasesTest {

    @Test
    void theThreeCases() throws Exception {
        String obj = """
                v 0 0 0
                v 2 0 0
                v 2 1 0
                v 1 1 0
                v 1 2 0
                v 0 2 0
                v 0 0 1
                v 2 0 1
                v 2 1 1
                v 1 1 1
                v 1 2 1
                v 0 2 1
                f 6 5 4 3 2 1
                f 7 8 9 10 11 12
                f 1 2 8 7
                f 2 3 9 8
                f 3 4 10 9
                f 4 5 11 10
                f 5 6 12 11
                f 6 1 7 12
                """;
        VolumeLoader.Loaded v = VolumeLoader.judge(MeshBuilder.build(ObjReader.parse("L.obj", obj.getBytes(StandardCharsets.UTF_8))), null, false);
        assertEquals(3.0, v.report().volume(), 1e-12);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        SurfaceContact sc = new SurfaceContact(v.mesh(), b);
        double[][] onSurface = {
            // (off the quads' diagonals, so each touches one triangle)
            {2, 0.3, 0.6},   // 0: face x = 2
            {0.3, 2, 0.6},   // 1: face y = 2
            {0, 0.3, 0.6},   // 2: face x = 0
            {0.5, 0, 0.6},   // 3: face y = 0
            {1.5, 0, 0.6},   // 4: face y = 0 again
            {1, 1, 0.5},     // 5: on the concave edge of the notch
        };
        double[] xyz = new double[3 * onSurface.length];
        double[] at = new double[3];
        for (int i = 0; i < onSurface.length; i++) {
            SurfaceContact.Contact c = sc.offsetInward(onSurface[i][0], onSurface[i][1], onSurface[i][2], v.tolerances().inwardOffset(), at);
            assertEquals(i == 5 ? SurfaceContact.Contact.EDGE : SurfaceContact.Contact.FACE, c, "point " + i);
            assertTrue(b.contains(at[0], at[1], at[2]), "offset point " + i + " is inside");
            System.arraycopy(at, 0, xyz, 3 * i, 3);
        }
        AdaptedFrame f = new AdaptedFrame();
        assertEquals(0, f.outsideLength(b, xyz, 2, 0), 0, "case 1: different faces, through the volume: kept");
        assertEquals(0, f.outsideLength(b, xyz, 3, 4), 0, "case 2: along one face: kept");
        double out = f.outsideLength(b, xyz, 0, 1);
        // Case 3: from x = 2 to y = 2 across the notch. With both ends moved inward by δ the segment runs
        // along x + y = 2.3 − δ and is outside between (1.3 − δ, 1) and (1, 1.3 − δ).
        double delta = v.tolerances().inwardOffset();
        assertEquals((0.3 - delta) * Math.sqrt(2), out, 1e-12, "case 3: across the concave notch: hidden, with its outside length");
        assertEquals(0, f.outsideLength(b, xyz, 5, 3), 0, "from the concave edge into the volume: kept");
    }
}
