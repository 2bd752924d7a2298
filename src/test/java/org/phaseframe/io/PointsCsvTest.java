package org.phaseframe.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The point reader's format rules and error lines; the atomic tuple writer. */
class PointsCsvTest {

    @TempDir
    Path dir;

    private Path file(String content) throws IOException {
        Path f = dir.resolve("p.csv");
        Files.writeString(f, content);
        return f;
    }

    @Test
    void readsPointsWithOrWithoutHeader() throws Exception {
        PointsCsv.Points p = PointsCsv.read(file("0,0,0\n1, 2.5 ,-3e2\n\n4,5,6\n"));
        assertEquals(3, p.n());
        assertArrayEquals(new double[] {0, 0, 0, 1, 2.5, -300, 4, 5, 6}, Arrays.copyOf(p.xyz(), 9));
        PointsCsv.Points h = PointsCsv.read(file("x,y,z\n1,2,3\n"));
        assertEquals(1, h.n());
        // a particles.csv-style header declares a fourth column, which is then required and ignored
        PointsCsv.Points f = PointsCsv.read(file("X,Y,Z,fixed\n1,2,3,true\n4,5,6,false\n"));
        assertEquals(2, f.n());
        assertEquals(6.0, f.xyz()[5]);
    }

    @Test
    void reportsFileAndLine() throws Exception {
        assertProblem("0,0,0\n1,2\n", "p.csv:2: expected 3");
        assertProblem("0,0,0\n1,a,3\n", "p.csv:2: column 2 is not a number: 'a'");
        assertProblem("0,0,0\n\n1,2,NaN\n", "p.csv:3: column 3 is not finite");
        assertProblem("0,0,0\n1,2,3,4\n", "p.csv:2: expected 3");
        assertProblem("x,y,z,w\n1,2,3\n", "p.csv:2: expected 4");
        assertProblem("x,y,z\n1,2,3\nx,y,z\n", "p.csv:3: column 1 is not a number");
        BadInputException e = assertThrows(BadInputException.class, () -> PointsCsv.read(dir.resolve("missing.csv")));
        assertTrue(e.problems().get(0).endsWith("missing.csv: no such file"), e.problems().get(0));
    }

    private void assertProblem(String content, String expected) throws IOException {
        BadInputException e = assertThrows(BadInputException.class, () -> PointsCsv.read(file(content)));
        assertEquals(1, e.problems().size());
        assertTrue(e.problems().get(0).contains(expected), e.problems().get(0));
    }

    @Test
    void writesTuplesAtomically() throws Exception {
        Path out = dir.resolve("t.csv");
        PointsCsv.writeTuples(out, new int[] {0, 1, 2, 3, 10, 200, 3000, 45678}, 2, 4);
        assertEquals("0,1,2,3\n10,200,3000,45678\n", Files.readString(out));
        try (var s = Files.list(dir)) {
            assertEquals(1, s.count(), "no temporary file left");
        }
    }
}
