package org.phaseframe.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.io.Json;
import org.phaseframe.io.ParticlesCsv;
import org.phaseframe.io.Session;
import org.phaseframe.io.SessionFile;
import org.phaseframe.sim.Particles;
import org.phaseframe.sim.State;

/** {@code fill --save-session} and {@code resume}. */
class SessionResumeCommandTest {

    @Test
    void fillSavesAndResumeContinues(@TempDir Path dir) throws Exception {
        Path session = dir.resolve("fill.phaseframe");
        FillCommandTest.Run r = FillCommandTest.run("fill", "resources/meshes/bottleneck.obj", "--particles", "120", "--seed", "3",
                "--gas-steps", "300", "--liquid-steps", "30", "--solid-steps", "200", "--out", dir.resolve("fill").toString(),
                "--save-session", session.toString());
        assertEquals(0, r.code(), r.err());
        Session saved = SessionFile.load(session);
        assertEquals(State.LIQUID, saved.simulation().state(), "fill thaws the solid at the end");
        assertEquals(0, saved.simulation().stateSteps());
        assertEquals("bottleneck.obj", saved.volumeName());
        assertEquals(3, saved.seed());
        // The saved particles are the fill's output (the frame's geometry).
        assertEquals(Files.readString(dir.resolve("fill/particles.csv")), ParticlesCsv.toText(saved.simulation().particles(), true));

        Path out = dir.resolve("resumed");
        r = FillCommandTest.run("resume", session.toString(), "--steps", "25", "--out", out.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().startsWith("state=LIQUID steps=25"), r.out());
        JsonNode rep = Json.mapper().readTree(out.resolve("report.json").toFile());
        assertEquals("LIQUID", rep.get("state").asText());
        assertEquals(25, rep.get("steps").asLong());
        assertEquals(120, rep.get("particles").asInt());
        // The same continuation in memory gives the same session, bit for bit.
        saved.simulation().run(25, (d, t) -> true);
        Session resumed = SessionFile.load(out.resolve(SessionFile.FILE_NAME));
        Particles a = saved.simulation().particles(), b = resumed.simulation().particles();
        int n = a.size();
        assertTrue(Arrays.equals(Arrays.copyOf(a.x, n), Arrays.copyOf(b.x, n)));
        assertTrue(Arrays.equals(Arrays.copyOf(a.z, n), Arrays.copyOf(b.z, n)));
        assertEquals(Files.readString(out.resolve("particles.csv")), ParticlesCsv.toText(a, true));
        assertTrue(Arrays.equals(SessionFile.encode(saved), Files.readAllBytes(out.resolve(SessionFile.FILE_NAME))));
    }

    @Test
    void resumeRefusesBadSessionsAndArguments(@TempDir Path dir) throws Exception {
        Path bad = dir.resolve("bad.phaseframe");
        Files.writeString(bad, "{\"format\": \"phaseframe-session\", \"version\": 9}");
        Path out = dir.resolve("out");
        FillCommandTest.Run r = FillCommandTest.run("resume", bad.toString(), "--steps", "5", "--out", out.toString());
        assertEquals(2, r.code());
        assertEquals(1, r.errLines().size(), r.err());
        assertTrue(r.err().startsWith("phaseframe resume: " + bad + ": session format version 9 is newer"), r.err());
        assertFalse(Files.exists(out), "nothing written");
        r = FillCommandTest.run("resume", bad.toString(), "--out", out.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("missing required option --steps"), r.err());
        r = FillCommandTest.run("resume", "--steps", "3", "--out", out.toString());
        assertEquals(2, r.code());
        assertTrue(Main.usage().contains("phaseframe resume SESSION --steps N --out DIR"));
    }
}
