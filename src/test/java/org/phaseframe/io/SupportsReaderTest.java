package org.phaseframe.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.structure.Frame;

/** Supports from an OBJ of points: ObjReader's points mode and its per-line problems. */
class SupportsReaderTest {

    @TempDir
    Path dir;

    private static SupportsReader.Points parse(String text) throws BadInputException {
        return SupportsReader.parse("supports.obj", text.getBytes(StandardCharsets.UTF_8));
    }

    @Test
    void readsVerticesWithoutFaces() throws Exception {
        SupportsReader.Points p = parse("# supports\nv 0 0 0\nv 1.5 -2 0.1 # comment\n\nv 3 4 5 1.0\np 1 2 3\n");
        assertEquals(3, p.count());
        assertArrayEquals(new double[] {0, 0, 0, 1.5, -2, 0.1, 3, 4, 5}, p.xyz(), 0.0);
        assertArrayEquals(new int[] {2, 3, 5}, p.line());
    }

    @Test
    void facesAreAllowedAndVerticesStillRead() throws Exception {
        Path f = dir.resolve("s.obj");
        Files.writeString(f, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        assertEquals(3, SupportsReader.read(f).count());
    }

    @Test
    void problemsNameFileAndLineLikeObjReader() {
        BadInputException e = assertThrows(BadInputException.class, () -> parse("v 0 0\nv 1 x 0\nv 1 2 NaN\n"));
        assertEquals(List.of("supports.obj:1: vertex needs three coordinates, got 2",
                "supports.obj:2: unparsable vertex coordinate 'x'",
                "supports.obj:3: vertex coordinate is NaN ('NaN')"), e.problems());
        // The same messages as the volume reader gives for the same lines.
        BadInputException v = assertThrows(BadInputException.class,
                () -> ObjReader.parse("supports.obj", "v 0 0\nv 1 x 0\nv 1 2 NaN\n".getBytes(StandardCharsets.UTF_8)));
        assertEquals(e.problems(), v.problems());
        assertEquals(List.of("supports.obj: empty file"), assertThrows(BadInputException.class, () -> parse("")).problems());
        assertEquals(List.of("supports.obj: no vertices found ('v' lines)"), assertThrows(BadInputException.class, () -> parse("# nothing\n")).problems());
        assertEquals(List.of(dir.resolve("none.obj") + ": file not found"),
                assertThrows(BadInputException.class, () -> SupportsReader.read(dir.resolve("none.obj"))).problems());
        // The volume reader still insists on faces.
        assertEquals(List.of("supports.obj: no faces found (1 vertices but no 'f' lines)"), assertThrows(BadInputException.class,
                () -> ObjReader.parse("supports.obj", "v 0 0 0\n".getBytes(StandardCharsets.UTF_8))).problems());
    }

    @Test
    void nearestNodes() throws Exception {
        Frame f = ExportFrames.octet().frame();
        SupportsReader.Points p = parse("v 0.01 0 0\nv 4 2 0\nv 50 50 50\n");
        BadInputException e = assertThrows(BadInputException.class, () -> SupportsReader.nearestNodes(f, p, 0.1));
        assertEquals(1, e.problems().size());
        assertEquals(true, e.problems().get(0).startsWith("supports.obj:3: support point is "), e.problems().get(0));
        int[] nodes = SupportsReader.nearestNodes(f, parse("v 0.01 0 0\nv 4 2 0\n"), 0.1);
        assertEquals(0.0, f.coordinate(nodes[0], 0), 0.0);
        assertEquals(4.0, f.coordinate(nodes[1], 0), 0.0);
        assertEquals(2.0, f.coordinate(nodes[1], 1), 0.0);
    }
}
