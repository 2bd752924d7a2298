package org.phaseframe.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code phaseframe tetrahedralize} end to end through {@link Main#run}. */
class TetrahedralizeCommandTest {

    @TempDir
    Path dir;

    private record Run(int code, String out, String err) {}

    private static Run run(String... argv) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int code = Main.run(argv, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    @Test
    void tetrahedralizesAPointFile() throws Exception {
        SplittableRandom r = new SplittableRandom(5);
        StringBuilder sb = new StringBuilder("x,y,z\n");
        for (int i = 0; i < 500; i++) sb.append(r.nextDouble()).append(',').append(r.nextDouble()).append(',').append(r.nextDouble()).append('\n');
        Path in = dir.resolve("points.csv"), out = dir.resolve("tets.csv");
        Files.writeString(in, sb);
        Run res = run("tetrahedralize", in.toString(), "--out", out.toString(), "--repeat", "3");
        assertEquals(0, res.code(), res.err());
        assertTrue(res.out().matches("points=500 tetrahedra=(\\d+) seconds=\\d+\\.\\d+\\n"), res.out());
        int m = Integer.parseInt(res.out().replaceAll(".*tetrahedra=(\\d+).*\\s*", "$1"));
        List<String> lines = Files.readAllLines(out);
        assertEquals(m, lines.size());
        for (String l : lines) {
            String[] f = l.split(",");
            assertEquals(4, f.length);
            for (String s : f) {
                int v = Integer.parseInt(s);
                assertTrue(v >= 0 && v < 500);
            }
        }
    }

    @Test
    void badInputExitsTwoAndWritesNothing() throws Exception {
        Path out = dir.resolve("tets.csv");
        Path bad = dir.resolve("bad.csv");
        Files.writeString(bad, "0,0,0\n1,0,0\n0,1,x\n0,0,1\n");
        Path few = dir.resolve("few.csv");
        Files.writeString(few, "0,0,0\n1,0,0\n0,1,0\n");
        Path flat = dir.resolve("flat.csv");
        Files.writeString(flat, "0,0,0\n1,0,0\n0,1,0\n1,1,0\n2,3,0\n");
        Path nan = dir.resolve("nan.csv");
        Files.writeString(nan, "0,0,0\n1,0,0\n0,1,0\nNaN,1,1\n");
        String[][] cases = {
            {bad.toString(), "bad.csv:3: column 3 is not a number"},
            {few.toString(), "at least 4 points, got 3"},
            {flat.toString(), "coplanar"},
            {nan.toString(), "nan.csv:4: column 1 is not finite"},
            {dir.resolve("missing.csv").toString(), "missing.csv: no such file"},
        };
        for (String[] c : cases) {
            Run res = run("tetrahedralize", c[0], "--out", out.toString());
            assertEquals(2, res.code(), c[0]);
            assertEquals("", res.out());
            assertEquals(1, res.err().lines().count(), res.err());
            assertTrue(res.err().contains(c[1]), res.err());
            assertTrue(res.err().startsWith("phaseframe tetrahedralize: "), res.err());
            assertFalse(Files.exists(out), "nothing written for " + c[0]);
        }
        Run noOut = run("tetrahedralize", bad.toString());
        assertEquals(2, noOut.code());
        assertTrue(noOut.err().contains("--out"));
        try (var s = Files.list(dir)) {
            assertEquals(4, s.count(), "only the inputs: no temporary or partial files");
        }
    }

    @Test
    void usageListsTheCommand() {
        assertTrue(run("help").out().contains("phaseframe tetrahedralize POINTS.csv --out TETS.csv"));
    }
}
