package org.phaseframe.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.structure.Analysis;
import org.phaseframe.structure.AnalysisResult;
import org.phaseframe.structure.Combination;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.LoadCase;
import org.phaseframe.structure.Material;

/** Exact round trips: frame.json (write → read → compare) and the CSV tables; number formatting. */
class FrameRoundTripTest {

    @TempDir
    Path dir;

    static void assertSameFrame(Frame a, Frame b) {
        assertEquals(a.material(), b.material());
        assertEquals(a.nodeCount(), b.nodeCount());
        assertEquals(a.memberCount(), b.memberCount());
        for (int i = 0; i < a.nodeCount(); i++) {
            assertEquals(a.nodeId(i), b.nodeId(i));
            for (int ax = 0; ax < 3; ax++) {
                assertEquals(Double.doubleToLongBits(a.coordinate(i, ax)), Double.doubleToLongBits(b.coordinate(i, ax)), "node " + a.nodeId(i));
                assertEquals(a.supported(i, ax), b.supported(i, ax));
            }
        }
        for (int e = 0; e < a.memberCount(); e++) {
            assertEquals(a.memberId(e), b.memberId(e));
            assertEquals(a.start(e), b.start(e));
            assertEquals(a.end(e), b.end(e));
            assertEquals(Double.doubleToLongBits(a.area(e)), Double.doubleToLongBits(b.area(e)), "member " + a.memberId(e));
            assertEquals(a.section(e), b.section(e));
            assertEquals(a.hidden(e), b.hidden(e));
            assertEquals(Double.doubleToLongBits(a.length(e)), Double.doubleToLongBits(b.length(e)));
        }
    }

    @Test
    void structureJsonRoundTripIsExact() throws Exception {
        for (ExportFrames.Case c : List.of(ExportFrames.octet(), ExportFrames.delaunay(6, 5, 4, 5L))) {
            Path file = dir.resolve("frame.json");
            StructureJson.write(file, c.frame(), c.cases(), c.combinations());
            StructureJson.StructureFile back = StructureJson.read(file, ExportFrames.CATALOGUE);
            assertSameFrame(c.frame(), back.frame());
            assertEquals(c.frame().faceCount(), back.frame().faceCount());
            for (int f = 0; f < c.frame().faceCount(); f++) {
                for (int k = 0; k < 3; k++) assertEquals(c.frame().faceNode(f, k), back.frame().faceNode(f, k));
            }
            assertEquals(c.cases().size(), back.loadCases().size());
            for (int k = 0; k < c.cases().size(); k++) {
                LoadCase x = c.cases().get(k), y = back.loadCases().get(k);
                assertEquals(x.name(), y.name());
                assertEquals(x.selfWeight(), y.selfWeight());
                assertEquals(x.nodalLoads(), y.nodalLoads());
                assertEquals(x.areaLoads().size(), y.areaLoads().size());
                for (int a = 0; a < x.areaLoads().size(); a++) {
                    assertArrayEquals(x.areaLoads().get(a).faces(), y.areaLoads().get(a).faces());
                    assertEquals(x.areaLoads().get(a).pressure(), y.areaLoads().get(a).pressure(), 0.0);
                    assertEquals(x.areaLoads().get(a).direction(), y.areaLoads().get(a).direction());
                }
            }
            assertEquals(c.combinations(), back.combinations());
            // Written again, the bytes are the same.
            assertArrayEquals(Files.readAllBytes(file), StructureJson.bytes(back.frame(), back.loadCases(), back.combinations()));
        }
    }

    @Test
    void csvRoundTripIsExactWithResults() throws Exception {
        ExportFrames.Case c = ExportFrames.octet();
        AnalysisResult r = new Analysis(c.frame()).run(c.cases(), c.combinations());
        for (String which : new String[] {null, "ULS", "G"}) {
            MemberResults mr = MemberResults.of(r, which);
            Path nodes = dir.resolve("nodes.csv"), members = dir.resolve("members.csv");
            FrameCsv.write(nodes, members, c.frame(), mr);
            assertEquals(FrameCsv.NODES_HEADER, Files.readAllLines(nodes).get(0));
            assertEquals(FrameCsv.MEMBERS_HEADER, Files.readAllLines(members).get(0));
            FrameCsv.Table t = FrameCsv.read(nodes, members, c.frame().material(), ExportFrames.CATALOGUE);
            assertSameFrame(c.frame(), t.frame());
            for (int e = 0; e < c.frame().memberCount(); e++) {
                if (c.frame().hidden(e)) {
                    assertTrue(Double.isNaN(t.force()[e]) && Double.isNaN(t.utilisation()[e]), "hidden members have empty results");
                } else {
                    assertEquals(mr.force()[e], t.force()[e], 0.0);
                    assertEquals(mr.utilisation()[e], t.utilisation()[e], 0.0);
                }
            }
        }
        // Before analysis the result columns are empty.
        String text = FrameCsv.membersText(c.frame(), null);
        assertTrue(text.lines().skip(1).allMatch(l -> l.endsWith(",,")), "force and utilisation empty");
        // Unknown results are named with the ones there are.
        BadInputException ex = assertThrows(BadInputException.class, () -> MemberResults.of(r, "WIND"));
        assertTrue(ex.getMessage().contains("G, Q, ULS, UPLIFT, envelope"), ex.getMessage());
    }

    @Test
    void csvProblemsNameFileAndLine() throws Exception {
        Path nodes = dir.resolve("n.csv"), members = dir.resolve("m.csv");
        Files.writeString(nodes, FrameCsv.NODES_HEADER + "\n0,0,0,0,true,true,true\n1,1,0,x,false,false,false\n2,0,1,0,false,maybe,false\n");
        Files.writeString(members, FrameCsv.MEMBERS_HEADER + "\n0,0,1,1,\"CHS 1x1\",0.001,false,,\n1,0,7,1,,0.001,false,,\n2,0,1\n");
        BadInputException e = assertThrows(BadInputException.class, () -> FrameCsv.read(nodes, members, Material.S355, ExportFrames.CATALOGUE));
        List<String> p = e.problems();
        assertTrue(p.contains(members + ":4: expected 9 columns (" + FrameCsv.MEMBERS_HEADER + "), got 3"), p.toString());
        e = assertThrows(BadInputException.class, () -> {
            Files.writeString(members, FrameCsv.MEMBERS_HEADER + "\n0,0,1,1,\"CHS 1x1\",0.001,false,,\n1,0,7,1,,0.001,false,,\n");
            FrameCsv.read(nodes, members, Material.S355, ExportFrames.CATALOGUE);
        });
        p = e.problems();
        assertTrue(p.contains(nodes + ":3: z is not a number: 'x'"), p.toString());
        assertTrue(p.contains(nodes + ":4: supportY must be true or false, got 'maybe'"), p.toString());
        assertTrue(p.contains(members + ":2: section 'CHS 1x1' is not in the catalogue"), p.toString());
        assertTrue(p.contains(members + ":3: end node 7 does not exist"), p.toString());
        assertEquals(List.of("a", "b,c", "d\"e", ""), FrameCsv.split("a,\"b,c\",\"d\"\"e\","));
        assertEquals("\"x,y\"", FrameCsv.quote("x,y"));
    }

    @Test
    void shortestNumbersRoundTrip() {
        SplittableRandom rng = new SplittableRandom(42);
        for (int k = 0; k < 20000; k++) {
            double d = switch (k % 4) {
                case 0 -> rng.nextDouble() * 100 - 50;
                case 1 -> Double.longBitsToDouble(rng.nextLong());
                case 2 -> rng.nextDouble() * 1e-6;
                default -> Math.round(rng.nextDouble() * 1e6) / 1e3;
            };
            if (!Double.isFinite(d)) continue;
            String s = Numbers.shortest(d);
            assertEquals(d, Double.parseDouble(s), 0.0, s);
            String j = Double.toString(d).replace(".0E", "E");
            int sig = s.replaceAll("E.*", "").replaceAll("[-.]", "").replaceAll("^0+", "").length();
            int jsig = j.replaceAll("E.*", "").replaceAll("[-.]", "").replaceAll("^0+", "").replaceAll("0+$", "").length();
            assertTrue(sig <= Math.max(jsig, 1), s + " has no more digits than " + j);
            String f = Numbers.shortest(d, 20);
            assertTrue(f.length() <= 20, f);
            double a = Math.abs(d);
            assertEquals(d, Double.parseDouble(f), a * (a > 1e-99 && a < 1e99 ? 5e-14 : 5e-13), f);
        }
        assertEquals("3", Numbers.shortest(3.0));
        assertEquals("0", Numbers.shortest(-0.0));
        assertEquals("0.1", Numbers.shortest(0.1));
        assertEquals("1.0E-4", Numbers.shortest(1e-4));
        assertEquals("-25000000", Numbers.shortest(-2.5e7));
        assertEquals("-2.5E-7", Numbers.shortest(-2.5e-7));
        assertEquals("1.5E20", Numbers.shortest(1.5e20));
        assertEquals("0.002", Numbers.shortest(0.002));
        assertEquals("3.7319999999999996E-4", Numbers.shortest(3.7319999999999996E-4));
        assertEquals("3.732E-4", Numbers.shortest(3.7319999999999996E-4, 20));
    }

    @Test
    void combinationStepsMatchFactoredSums() throws Exception {
        // The .inp's combination steps are factored sums of case loads: check on the load vectors.
        ExportFrames.Case c = ExportFrames.octet();
        String text = InpWriter.toDeck(c.frame(), c.cases(), c.combinations(), "x").text();
        Combination uls = c.combinations().get(0);
        assertTrue(text.contains("** Step 3: combination " + uls.name() + " (ULS)"));
        assertTrue(text.contains("EALL, GRAV, " + Numbers.shortest(1.35 * LoadCase.GRAVITY, 20) + ", 0, 0, -1"));
    }
}
