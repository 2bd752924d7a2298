package org.phaseframe.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.io.Json;
import org.phaseframe.io.ObjWriter;
import org.phaseframe.io.StructureJson;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.mesh.Mesh;
import org.phaseframe.mesh.RoofVolume;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.LoadCase;
import org.phaseframe.structure.SupportRegions;

/** {@code phaseframe example roof} end to end at a small size, and the roof scenario as shipped. */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class ExampleRoofTest {

    /** Relative tolerance of sums over a few thousand loads, reactions and members (round-off). */
    private static final double TOL = 1e-9;
    private static final List<String> VARIANTS = List.of("orthogonal", "volume-filled", "volume-filled+freeze-thaw");

    @TempDir
    static Path dir;
    private Path out;
    private FillCommandTest.Run run;
    private JsonNode study;

    @BeforeAll
    void runTheExampleSmall() throws Exception {
        out = dir.resolve("roof");
        run = FillCommandTest.run("example", "roof", "--particles", "100", "--seed", "2", "--freeze-thaw", "2", "--gas-steps", "500",
                "--liquid-steps", "120", "--out", out.toString());
        assertEquals(0, run.code(), run.err());
        study = Json.mapper().readTree(out.resolve("case-study.json").toFile());
    }

    private StructureJson.StructureFile structure(String variant) throws Exception {
        return StructureJson.read(out.resolve(variant).resolve("frame.json"), StructureJson.bundledCatalogue());
    }

    @Test
    void writesTheThreeVariantsWhichAnalyseAcceptsWithTheSameMassAndDeflection() throws Exception {
        JsonNode v = study.get("variants");
        assertEquals(3, v.size());
        double limit = study.at("/setup/deflectionLimit").asDouble();
        assertEquals(20.0 / 250, limit, 1e-15);
        for (int k = 0; k < 3; k++) {
            String name = VARIANTS.get(k);
            assertEquals(name, v.get(k).get("name").asText());
            double mass = v.get(k).get("mass").asDouble(), defl = v.get(k).get("maxDeflection").asDouble();
            assertTrue(mass > 0 && Double.isFinite(mass), name + " mass " + mass);
            assertTrue(defl > 0 && defl <= limit, name + " deflection " + defl);
            assertTrue(v.get(k).get("maxUtilisation").asDouble() <= 1.0, name);
            Path a = dir.resolve("analysed-" + k);
            FillCommandTest.Run r = FillCommandTest.run("analyse", out.resolve(name).resolve("frame.json").toString(), "--out", a.toString());
            assertEquals(0, r.code(), name + ": " + r.err());
            JsonNode res = Json.mapper().readTree(a.resolve("results.json").toFile());
            assertEquals(mass, res.get("mass").asDouble(), TOL * mass, name);
            assertEquals(Files.readString(out.resolve(name).resolve("results.json")), Files.readString(a.resolve("results.json")), name + ": results.json is analyse's");
            double sls = 0;
            for (JsonNode c : res.get("combinations")) if (c.get("name").asText().equals("SLS")) sls = c.get("maxDisplacement").asDouble();
            assertEquals(defl, sls, TOL * defl, name);
            // Mass = Σ ρ A L over the visible members.
            Frame f = structure(name).frame();
            double m = 0;
            for (int e = 0; e < f.memberCount(); e++) if (!f.hidden(e)) m += f.material().density() * f.section(e).area() * f.length(e);
            assertEquals(m, mass, TOL * mass, name);
        }
        JsonNode its = v.get(2).get("iterations");
        assertEquals(2, its.size());
        for (JsonNode it : its) assertTrue(it.get("mass").asDouble() > 0 && it.get("maxDeflection").asDouble() > 0, it.toString());
    }

    @Test
    void reactionsBalanceTheLoadsAndEveryFrameGetsTheSameSurfaceLoad() throws Exception {
        Map<String, double[]> totals = new HashMap<>();
        for (String name : VARIANTS) {
            StructureJson.StructureFile sf = structure(name);
            Frame f = sf.frame();
            double[] applied = new double[3];
            List<String> surfaceCases = List.of("G2", "Q", "W");
            double[] perCase = new double[3];
            for (LoadCase c : sf.loadCases()) {
                double[] vec = new double[3 * f.nodeCount()];
                c.loadVector(f, f.areas(), vec);
                double z = 0;
                for (int i = 0; i < f.nodeCount(); i++) z += vec[3 * i + 2];
                int at = surfaceCases.indexOf(c.name());
                if (at >= 0) perCase[at] = z;
                // SLS = G1 + G2 + Q.
                if (!c.name().equals("W")) applied[2] += z;
            }
            totals.put(name, perCase);
            JsonNode res = Json.mapper().readTree(out.resolve(name).resolve("results.json").toFile());
            double rz = 0;
            for (JsonNode c : res.get("combinations")) {
                if (!c.get("name").asText().equals("SLS")) continue;
                for (JsonNode r : c.get("reactions")) rz += r.get(2).asDouble();
            }
            assertEquals(-applied[2], rz, TOL * Math.abs(applied[2]), name + ": vertical reactions balance the SLS loads");
        }
        // The surface loads come from the same tributary samples of the same surfaces: equal to round-off,
        // and equal to pressure × area of the roof and mirror.
        RoofVolume roof = RoofVolume.caseStudy();
        double g2 = -(LoadModel.ROOF_FINISHES * roof.roofArea() + LoadModel.MIRROR_CLADDING * roof.mirrorArea());
        double q = -LoadModel.LIVE * roof.side() * roof.side();
        for (String name : VARIANTS) {
            assertEquals(g2, totals.get(name)[0], TOL * Math.abs(g2), name + " G2");
            assertEquals(q, totals.get(name)[1], TOL * Math.abs(q), name + " Q");
            assertEquals(totals.get("orthogonal")[2], totals.get(name)[2], TOL * Math.abs(g2), name + " W");
            // Wind: pressure on the steep part (8 m × 20 m in plan), suction on the flat part (12 m × 20 m).
            double w = -LoadModel.WIND_PRESSURE * (roof.side() - roof.kinkX()) * roof.side() - LoadModel.WIND_SUCTION * roof.kinkX() * roof.side();
            assertEquals(w, totals.get(name)[2], TOL * Math.abs(g2), name + " W");
        }
    }

    @Test
    void orthogonalTrussIsInsideTheVolumeAndSharesTheSupportRule() throws Exception {
        Mesh mesh = RoofVolume.caseStudy().mesh();
        Boundary b = Boundary.build(mesh.xyz(), mesh.triangles(), VolumeLoader.judge(mesh, null, false).tolerances());
        double[] points = RoofVolume.caseStudy().supportPoints();
        for (String name : VARIANTS) {
            Frame f = structure(name).frame();
            if (name.equals("orthogonal")) {
                double[] hit = new double[4];
                for (int i = 0; i < f.nodeCount(); i++) assertTrue(b.contains(f.coordinate(i, 0), f.coordinate(i, 1), f.coordinate(i, 2)), "node " + f.nodeId(i));
                for (int e = 0; e < f.memberCount(); e++) {
                    int s = f.start(e), t = f.end(e);
                    assertEquals(-1, b.firstHit(f.coordinate(s, 0), f.coordinate(s, 1), f.coordinate(s, 2), f.coordinate(t, 0), f.coordinate(t, 1), f.coordinate(t, 2), hit), "member " + f.memberId(e));
                }
            }
            // Every frame's supports include its node nearest each support point and those within the radius.
            boolean[] rule = SupportRegions.select(f.positions(), points, ExampleCommand.SUPPORT_RADIUS);
            for (int i = 0; i < f.nodeCount(); i++) if (rule[3 * i]) assertTrue(f.supported(i, 0) && f.supported(i, 1) && f.supported(i, 2), name + " node " + f.nodeId(i));
            if (name.equals("orthogonal")) for (int i = 0; i < f.nodeCount(); i++) assertEquals(rule[3 * i], f.supported(i, 2), "orthogonal node " + f.nodeId(i));
        }
    }

    @Test
    void shippedRoofFilesAreWhatTheExampleWrites() throws Exception {
        assertEquals(Files.readString(out.resolve("roof.obj")), Files.readString(Path.of("resources/meshes/roof.obj")));
        assertEquals(Files.readString(out.resolve("roof-supports.obj")), Files.readString(Path.of("resources/meshes/roof-supports.obj")));
    }

    @Test
    void roofScenarioAsShippedRunsAtASmallSize(@TempDir Path tmp) throws Exception {
        ObjectNode sc = (ObjectNode) Json.mapper().readTree(Path.of("resources/scenarios/roof.json").toFile());
        // Everything as shipped but the size of the run; the meshes beside it as in resources/.
        sc.put("particles", 80);
        sc.put("gas-steps", 400);
        sc.put("liquid-steps", 80);
        sc.put("freeze-thaw", 1);
        Files.createDirectories(tmp.resolve("meshes"));
        Files.createDirectories(tmp.resolve("scenarios"));
        Files.copy(Path.of("resources/meshes/roof.obj"), tmp.resolve("meshes/roof.obj"));
        Files.copy(Path.of("resources/meshes/roof-supports.obj"), tmp.resolve("meshes/roof-supports.obj"));
        Path file = tmp.resolve("scenarios/roof.json");
        Files.write(file, Json.bytes(sc));
        FillCommandTest.Run r = FillCommandTest.run("run", file.toString(), "--out", tmp.resolve("o").toString());
        assertEquals(0, r.code(), r.err());
        JsonNode rep = Json.mapper().readTree(tmp.resolve("o/report.json").toFile());
        assertEquals("roof", rep.at("/loads/model").asText());
        assertTrue(rep.at("/analysis/sizing/massKg").asDouble() > 0);
        assertTrue(rep.at("/freezeThaw/0/sizedMassKg").asDouble() > 0, rep.get("freezeThaw").toString());
        assertTrue(Files.exists(tmp.resolve("o/results.json")) && Files.exists(tmp.resolve("o/frame.obj")));
    }

    @Test
    void fillSizesUnderSelfWeightToo(@TempDir Path tmp) throws Exception {
        FillCommandTest.Run r = FillCommandTest.run("fill", "resources/meshes/cube.obj", "--particles", "120", "--seed", "3", "--gas-steps", "800",
                "--liquid-steps", "100", "--solid-steps", "0", "--size", "--out", tmp.toString());
        assertEquals(0, r.code(), r.err());
        JsonNode rep = Json.mapper().readTree(tmp.resolve("report.json").toFile());
        assertEquals("self-weight", rep.at("/loads/model").asText());
        JsonNode res = Json.mapper().readTree(tmp.resolve("results.json").toFile());
        assertEquals(rep.at("/analysis/sizing/massKg").asDouble(), res.get("mass").asDouble(), TOL * res.get("mass").asDouble());
        // The written frame is the sized one: its sections are from the catalogue's lightest that work, not the fill's.
        assertTrue(Files.readString(tmp.resolve("frame.json")).contains("CHS 33.7x3.2"));
    }

    @Test
    void badInputIsOneLineAndExit2(@TempDir Path tmp) {
        List<String[]> bad = new ArrayList<>();
        bad.add(new String[] {"example", "tower", "--out", tmp.resolve("a").toString()});
        bad.add(new String[] {"example", "roof"});
        bad.add(new String[] {"example", "roof", "--particles", "10", "--out", tmp.resolve("b").toString()});
        bad.add(new String[] {"fill", "resources/meshes/cube.obj", "--particles", "50", "--freeze-thaw-strain", "magic", "--out", tmp.resolve("c").toString()});
        bad.add(new String[] {"fill", "resources/meshes/cube.obj", "--particles", "50", "--loads", "snow", "--out", tmp.resolve("d").toString()});
        bad.add(new String[] {"fill", "resources/meshes/cube.obj", "--particles", "50", "--support-radius", "1", "--out", tmp.resolve("e").toString()});
        for (String[] args : bad) {
            FillCommandTest.Run r = FillCommandTest.run(args);
            assertEquals(2, r.code(), String.join(" ", args) + ": " + r.err());
            assertEquals(1, r.errLines().size(), r.err());
            assertFalse(r.err().contains("Exception"), r.err());
        }
        for (String d : List.of("a", "b", "c", "d", "e")) assertFalse(Files.exists(tmp.resolve(d)), d + " written");
    }
}
