package org.phaseframe.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CancellationException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.io.Session;
import org.phaseframe.io.SessionFile;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.sim.Emitter;
import org.phaseframe.sim.GasParameters;
import org.phaseframe.sim.Particles;
import org.phaseframe.sim.Rng;
import org.phaseframe.sim.Simulation;

/** The GUI's volume loading off the FX thread: stage by stage progress, cancellation (also inside the boundary build), sessions. Headless. */
class VolumeModelTest {

    private static final Path TORUS = Path.of("resources/meshes/torus.obj");

    @Test
    void importReportsEveryStageInOrder() throws Exception {
        List<long[]> calls = new ArrayList<>();
        VolumeModel v = VolumeModel.load(TORUS, false, (d, t) -> calls.add(new long[] {d, t}));
        // Every stage's end, in order; reports within the boundary build repeat the stage reached.
        List<Long> ends = new ArrayList<>();
        long last = 0;
        for (long[] c : calls) {
            assertEquals(VolumeModel.LOAD_STAGES, c[1], "total");
            assertTrue(c[0] >= last && c[0] <= last + 1, "stage by stage: " + c[0] + " after " + last);
            if (c[0] > last) ends.add(c[0]);
            last = c[0];
        }
        assertEquals(List.of(1L, 2L, 3L, 4L, 5L), ends, "every stage ends");
        long insideBoundary = calls.stream().filter(c -> c[0] == VolumeLoader.STAGES).count() - 1;
        assertTrue(insideBoundary >= 3, "the boundary build asks on the way: " + insideBoundary + " reports");
        assertEquals(v.mesh().faceCount(), v.boundary().faceCount());
    }

    @Test
    void cancelStopsAtTheStageItWasAskedIn() {
        for (int stop = 1; stop <= VolumeModel.LOAD_STAGES; stop++) {
            int at = stop;
            List<Long> calls = new ArrayList<>();
            assertThrows(CancellationException.class, () -> VolumeModel.load(TORUS, false, (d, t) -> {
                calls.add(d);
                return d < at;
            }));
            assertEquals(at, calls.get(calls.size() - 1), "refused at stage " + at);
            assertEquals(1, calls.stream().filter(d -> d >= at).count(), "nothing runs after the cancel at stage " + at);
        }
    }

    @Test
    void cancelInsideTheBoundaryBuildStopsThere() {
        // Refuse the second report of the boundary stage: one from inside the build, before its end.
        List<Long> calls = new ArrayList<>();
        assertThrows(CancellationException.class, () -> VolumeModel.load(TORUS, false, (d, t) -> {
            calls.add(d);
            return calls.stream().filter(x -> x == VolumeLoader.STAGES).count() < 2;
        }));
        assertEquals(VolumeLoader.STAGES, calls.get(calls.size() - 1), "stopped in the boundary stage");
        assertTrue(calls.stream().noneMatch(d -> d > VolumeLoader.STAGES), "the boundary build did not finish: " + calls);
    }

    @Test
    void aSessionsVolumeKeepsItsFaceOrderAndBoundary(@TempDir Path dir) throws Exception {
        VolumeModel v = VolumeModel.load(TORUS, false, (d, t) -> true);
        Rng rng = new Rng(4);
        Particles p = new Particles(200);
        Emitter.defaultFor(v.boundary(), v.bounds(), v.volume(), rng).emit(200, p, v.boundary(), rng);
        Simulation sim = new Simulation(v.boundary(), p, GasParameters.defaults(v.volume()), rng, v.volume());
        sim.run(20, (d, t) -> true);
        Path f = dir.resolve("s.phaseframe");
        SessionFile.save(f, new Session("torus.obj", v.mesh().xyz(), v.mesh().triangles(), 4, sim));
        Session s = SessionFile.load(f);
        List<Long> stages = new ArrayList<>();
        VolumeModel w = VolumeModel.fromSession(s, f, (d, t) -> stages.add(d));
        assertEquals(List.of(2L, 3L), stages);
        assertEquals("torus.obj", w.file().toString());
        assertArrayEquals(v.mesh().triangles(), w.mesh().triangles());
        assertArrayEquals(v.mesh().xyz(), w.mesh().xyz());
        assertArrayEquals(v.normals(), w.normals());
        assertEquals(v.volume(), w.volume(), 0);
        assertEquals(s.simulation().boundary(), w.boundary());
    }
}
