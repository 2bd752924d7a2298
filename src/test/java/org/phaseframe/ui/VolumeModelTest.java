package org.phaseframe.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CancellationException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.io.Session;
import org.phaseframe.io.SessionFile;
import org.phaseframe.sim.Emitter;
import org.phaseframe.sim.GasParameters;
import org.phaseframe.sim.Particles;
import org.phaseframe.sim.Rng;
import org.phaseframe.sim.Simulation;

/** The GUI's volume loading off the FX thread: stage by stage progress, cancellation, sessions. Headless. */
class VolumeModelTest {

    private static final Path TORUS = Path.of("resources/meshes/torus.obj");

    @Test
    void importReportsEveryStageInOrder() throws Exception {
        List<long[]> calls = new ArrayList<>();
        VolumeModel v = VolumeModel.load(TORUS, false, (d, t) -> calls.add(new long[] {d, t}));
        assertEquals(VolumeModel.LOAD_STAGES, calls.size());
        for (int k = 0; k < calls.size(); k++) assertArrayEquals(new long[] {k + 1, VolumeModel.LOAD_STAGES}, calls.get(k));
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
            assertEquals(at, calls.size(), "no stage runs after the cancel at stage " + at);
        }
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
