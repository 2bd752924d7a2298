package org.phaseframe.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.structure.ChsSection;
import org.phaseframe.structure.LoadCase;
import org.phaseframe.structure.MemberChecks;
import org.phaseframe.structure.Material;
import org.phaseframe.structure.SectionCatalogue;

/** frame.json reading (every problem by element), writing round trip, and the bundled catalogue. */
class StructureJsonTest {

    @TempDir
    Path dir;

    static final String SMALL = """
            { "format": "phaseframe-structure", "version": 1,
              "units": {"length": "m", "force": "N", "mass": "kg"},
              "material": {"name": "S355", "youngsModulus": 2.1e11, "density": 7850, "yieldStrength": 3.55e8},
              "nodes": [
                {"id": 0, "position": [0, 0, 0], "support": [true, true, true]},
                {"id": 1, "position": [2, 0, 0], "support": [true, true, true]},
                {"id": 2, "position": [1, 1.7320508075688772, 0], "support": [true, true, true]},
                {"id": 3, "position": [1, 0.5773502691896258, 1.5]}],
              "members": [
                {"id": 0, "nodes": [0, 3], "section": "CHS 88.9x5.0"},
                {"id": 1, "nodes": [1, 3], "area": 1.32e-3, "section": "CHS 88.9x5"},
                {"id": 2, "nodes": [2, 3], "area": 1.0e-3},
                {"id": 3, "nodes": [0, 1], "area": 1.0e-3, "hidden": true}],
              "faces": [{"id": 0, "nodes": [0, 1, 3]}],
              "loadCases": [
                {"name": "G", "selfWeight": true},
                {"name": "Q", "nodalLoads": [{"node": 3, "force": [0, 0, -50000]}],
                 "areaLoads": [{"faces": [0], "pressure": 1500, "direction": "gravity", "per": "plan"}]},
                {"name": "W", "areaLoads": [{"faces": "all", "pressure": 800, "direction": "normal"}]}],
              "combinations": [
                {"name": "ULS", "factors": {"G": 1.35, "Q": 1.5}},
                {"name": "SLS", "limitState": "SLS", "factors": {"G": 1.0, "Q": 1.0, "W": 0.6}}] }
            """;

    private Path write(String name, String text) throws Exception {
        Path p = dir.resolve(name);
        Files.writeString(p, text);
        return p;
    }

    @Test
    void readsTheContractExampleWithExtensions() throws Exception {
        StructureJson.StructureFile sf = StructureJson.read(write("frame.json", SMALL), StructureJson.bundledCatalogue());
        assertEquals(4, sf.frame().nodeCount());
        assertEquals("CHS 88.9x5", sf.frame().section(0).designation());
        assertEquals(sf.frame().section(0).area(), sf.frame().area(0), 0, "section area when no area is given");
        assertEquals(1.32e-3, sf.frame().area(1), 0);
        assertTrue(sf.frame().hidden(3));
        assertEquals(3, sf.loadCases().size());
        assertEquals(LoadCase.Direction.GRAVITY_PLAN_AREA, sf.loadCases().get(1).areaLoads().get(0).direction());
        assertEquals(LoadCase.Direction.NORMAL, sf.loadCases().get(2).areaLoads().get(0).direction());
        assertEquals(2, sf.combinations().size());
    }

    @Test
    void writeThenReadRoundTrips() throws Exception {
        SectionCatalogue cat = StructureJson.bundledCatalogue();
        StructureJson.StructureFile a = StructureJson.read(write("frame.json", SMALL), cat);
        Path out = dir.resolve("copy/frame.json");
        StructureJson.write(out, a.frame(), a.loadCases(), a.combinations());
        StructureJson.StructureFile b = StructureJson.read(out, cat);
        assertArrayEquals(a.frame().positions(), b.frame().positions());
        assertArrayEquals(a.frame().areas(), b.frame().areas());
        for (int e = 0; e < a.frame().memberCount(); e++) assertEquals(a.frame().section(e), b.frame().section(e));
        assertEquals(a.loadCases().size(), b.loadCases().size());
        assertEquals(a.combinations(), b.combinations());
    }

    @Test
    void reportsEveryProblemNamingTheElement() throws Exception {
        String bad = """
                { "material": {"name": "S355", "youngsModulus": 2.1e11, "density": 7850, "yieldStrength": 3.55e8},
                  "nodes": [
                    {"id": 0, "position": [0, 0, 0]},
                    {"id": 1, "position": [0, 0, 0]},
                    {"id": 2, "position": [NaN, 0, 0]}],
                  "members": [
                    {"id": 12, "nodes": [0, 99], "area": 1e-3},
                    {"id": 13, "nodes": [0, 1], "section": "CHS 1x1"},
                    {"id": 14, "nodes": [0, 1]}],
                  "loadCases": [{"name": "Q", "nodalLoads": [{"node": 42, "force": [0, 0, -1]}]}],
                  "combinations": [{"name": "ULS", "factors": {"X": 1.5}}] }
                """;
        BadInputException e = assertThrows(BadInputException.class, () -> StructureJson.read(write("frame.json", bad), StructureJson.bundledCatalogue()));
        List<String> p = e.problems();
        assertTrue(p.contains("frame.json: member 12: node 99 does not exist"), p.toString());
        assertTrue(p.contains("frame.json: node 2: position is not finite"), p.toString());
        assertTrue(p.contains("frame.json: member 13: section 'CHS 1x1' is not in the catalogue"), p.toString());
        assertTrue(p.contains("frame.json: member 14: needs an area or a section"), p.toString());
        assertTrue(p.contains("frame.json: load case Q: nodal load on node 42 which does not exist"), p.toString());
        for (String s : p) assertTrue(s.startsWith("frame.json: ") && !s.contains("\n"), s);
    }

    @Test
    void zeroLengthNoSupportsMalformedAndMissingFiles() throws Exception {
        String zero = SMALL.replace("[2, 0, 0], \"support\": [true, true, true]", "[0, 0, 0], \"support\": [true, true, true]");
        BadInputException z = assertThrows(BadInputException.class, () -> StructureJson.read(write("frame.json", zero), StructureJson.bundledCatalogue()));
        assertTrue(z.problems().stream().anyMatch(s -> s.startsWith("frame.json: member 3: zero length")), z.problems().toString());
        String free = SMALL.replace("\"support\": [true, true, true]", "\"support\": [false, false, false]");
        BadInputException f = assertThrows(BadInputException.class, () -> StructureJson.read(write("frame.json", free), StructureJson.bundledCatalogue()));
        assertTrue(f.problems().stream().anyMatch(s -> s.startsWith("frame.json: no supports")), f.problems().toString());
        BadInputException m = assertThrows(BadInputException.class, () -> StructureJson.read(write("frame.json", "{ \"nodes\": [ }"), StructureJson.bundledCatalogue()));
        assertEquals(1, m.problems().size());
        assertTrue(m.problems().get(0).startsWith("frame.json: malformed JSON at line 1"), m.problems().get(0));
        BadInputException nf = assertThrows(BadInputException.class, () -> StructureJson.read(dir.resolve("absent.json"), StructureJson.bundledCatalogue()));
        assertEquals(List.of("absent.json: file not found"), nf.problems());
    }

    @Test
    void bundledCatalogueIsTheResourceFileInSIUnits() throws Exception {
        assertArrayEquals(Files.readAllBytes(Path.of("resources/steel/steel_chs.json")),
                Files.readAllBytes(Path.of("src/main/resources/org/phaseframe/io/steel_chs.json")),
                "the bundled copy must equal resources/steel/steel_chs.json");
        SectionCatalogue cat = StructureJson.bundledCatalogue();
        assertEquals(30, cat.size());
        ChsSection s = cat.find("CHS 244.5 x 10.0").orElseThrow();
        assertEquals(0.2445, s.outerDiameter(), 1e-12);
        assertEquals(Math.PI * 0.010 * (0.2445 - 0.010), s.area(), 1e-4 * s.area());
        assertEquals(0.08298362037173361, s.radiusOfGyration(), 1e-4 * s.radiusOfGyration());
        assertEquals(0.8779, MemberChecks.bucklingReduction(s, 4.0, Material.S355, MemberChecks.ALPHA_CURVE_A), 2e-4);
        for (int i = 1; i < cat.size(); i++) assertTrue(cat.get(i).area() >= cat.get(i - 1).area());
    }
}
