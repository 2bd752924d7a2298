package org.phaseframe.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.mesh.Mesh;
import org.phaseframe.mesh.MeshBuilder;
import org.phaseframe.mesh.PolygonSoup;

class ObjReaderTest {

    private static PolygonSoup parse(String text) throws BadInputException {
        return ObjReader.parse("t.obj", text.getBytes(StandardCharsets.UTF_8));
    }

    private static BadInputException fails(String text) {
        return assertThrows(BadInputException.class, () -> parse(text));
    }

    @Test
    void readsAllFaceCornerForms() throws Exception {
        PolygonSoup s = parse("""
                # a comment
                mtllib x.mtl
                o thing
                g group1
                v 0 0 0
                v 1 0 0
                v 0 1 0
                v 0 0 1
                vt 0 0
                vn 0 0 1
                s off
                usemtl steel
                f 1 3 2
                f 1/1 2/1 4/1
                f 1//1 4//1 3//1
                f 2/1/1 3/1/1 4/1/1
                whatever 1 2 3
                """);
        assertEquals(4, s.vertexCount());
        assertEquals(4, s.polygonCount());
        assertEquals(1, s.index(1, 1));
        assertEquals(3, s.index(2, 1));
        assertEquals(13, s.polygonLine()[0]);
        assertEquals(5, s.vertexLine()[0]);
    }

    @Test
    void negativeIndicesCountBackFromLastVertex() throws Exception {
        PolygonSoup s = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
        assertEquals(0, s.index(0, 0));
        assertEquals(2, s.index(0, 2));
    }

    @Test
    void polygonsOfAnySizeAreTriangulatedKeepingOrientation() throws Exception {
        // A concave L-shaped hexagon in the z = 0 plane, counter-clockwise seen from +z.
        PolygonSoup s = parse("v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n");
        Mesh m = MeshBuilder.build(s);
        assertEquals(4, m.faceCount());
        double area = 0;
        int[] t = m.triangles();
        double[] p = m.xyz();
        for (int f = 0; f < m.faceCount(); f++) {
            int a = 3 * t[3 * f], b = 3 * t[3 * f + 1], c = 3 * t[3 * f + 2];
            double cz = (p[b] - p[a]) * (p[c + 1] - p[a + 1]) - (p[b + 1] - p[a + 1]) * (p[c] - p[a]);
            assertTrue(cz > 0, "every triangle keeps the polygon's counter-clockwise order");
            area += cz / 2;
            assertEquals(7, m.faceLine(f));
        }
        assertEquals(3.0, area, 1e-12, "ear clipping covers the L exactly (no triangle over the notch)");
    }

    @Test
    void reportsEveryBadLineWithItsNumber() {
        BadInputException e = fails("v 0 0 0\nv 1 x 0\nv 1 1\nv NaN 0 0\nf 1 2 9\nf 1 2\nf 0 1 2\nf a b c\n");
        var p = e.problems();
        assertEquals(7, p.size(), p.toString());
        assertTrue(p.get(0).startsWith("t.obj:2: unparsable vertex coordinate 'x'"), p.get(0));
        assertTrue(p.get(1).startsWith("t.obj:3: vertex needs three coordinates"), p.get(1));
        assertTrue(p.get(2).startsWith("t.obj:4: "), p.get(2));
        assertTrue(p.get(3).startsWith("t.obj:5: face index 9 out of range"), p.get(3));
        assertTrue(p.get(4).startsWith("t.obj:6: face needs at least three corners"), p.get(4));
        assertTrue(p.get(5).startsWith("t.obj:7: face index 0 out of range"), p.get(5));
        assertTrue(p.get(6).startsWith("t.obj:8: unparsable face index 'a'"), p.get(6));
    }

    @Test
    void infiniteCoordinatesAreRejected() {
        BadInputException e = fails("v 1e400 0 0\nv 0 0 0\nv 0 1 0\nf 1 2 3\n");
        assertEquals(1, e.problems().size());
        assertTrue(e.problems().get(0).contains("t.obj:1: vertex coordinate is infinite"), e.problems().get(0));
    }

    @Test
    void garbageIsOneLine() {
        byte[] junk = new byte[4096];
        new java.util.Random(7).nextBytes(junk);
        BadInputException e = assertThrows(BadInputException.class, () -> ObjReader.parse("junk.obj", junk));
        assertEquals(1, e.problems().size());
        assertTrue(e.problems().get(0).startsWith("junk.obj: not a text OBJ file"), e.problems().get(0));
        BadInputException text = fails("hello world\nthis is not a mesh\n");
        assertEquals(1, text.problems().size());
        assertTrue(text.problems().get(0).contains("no vertices or faces"));
        assertEquals("t.obj: empty file", fails("").problems().get(0));
        assertTrue(fails("v 0 0 0\n").problems().get(0).contains("no faces found"));
    }

    @Test
    void manyProblemsAreCapped() {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < 100; i++) b.append("v a b c\n");
        var p = fails(b.toString()).problems();
        assertEquals(ObjReader.MAX_PROBLEMS + 1, p.size());
        assertTrue(p.get(p.size() - 1).contains("and 280 more problems"), p.get(p.size() - 1));
    }

    @Test
    void missingFileNamesThePath(@TempDir Path dir) {
        Path f = dir.resolve("nope.obj");
        BadInputException e = assertThrows(BadInputException.class, () -> ObjReader.read(f));
        assertEquals(f + ": file not found", e.problems().get(0));
    }

    @Test
    void writerRoundTripsExactly(@TempDir Path dir) throws Exception {
        Mesh m = org.phaseframe.mesh.Primitives.sphere(0.123456789, 2);
        Path f = dir.resolve("s.obj");
        ObjWriter.write(m, f, "test");
        Mesh back = MeshBuilder.build(ObjReader.read(f));
        assertArrayEquals(m.xyz(), back.xyz());
        assertArrayEquals(m.triangles(), back.triangles());
        assertTrue(Files.readString(f).startsWith("# test\n"));
    }
}
