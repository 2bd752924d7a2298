package org.phaseframe.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.phaseframe.ui.UiHarness.await;
import static org.phaseframe.ui.UiHarness.fx;
import static org.phaseframe.ui.UiHarness.fxGet;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.concurrent.TimeUnit;
import javafx.concurrent.Task;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.io.Session;
import org.phaseframe.io.SessionFile;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.sim.Particles;
import org.phaseframe.sim.State;

/**
 * The File menu's sessions and the cancellable import, in the real window (under Xvfb in CI):
 * save, change the run, refuse a corrupt and a missing file without touching the run, open the
 * saved one and find its particles, state and parameters back; cancel an import of the large hammer
 * mesh and keep the current volume. Shares the window with {@link UiSmokeTest}; skips without a display.
 */
class UiSessionTest {

    private static MainWindow w;

    @BeforeAll
    static void start() throws Exception {
        w = UiHarness.openSample();
    }

    private static void pause(SimDriver d) throws InterruptedException {
        d.setRunning(false);
        await("paused", () -> !d.latest().stats().running(), 30);
        Thread.sleep(300); // a snapshot published after the pause holds the positions that stay
    }

    @Test
    void saveChangeRefuseAndOpenASession(@TempDir Path dir) throws Exception {
        SimDriver d = w.driver();
        fx(() -> w.panel().liquid.fire());
        await("the liquid runs", () -> d.latest().stats().state() == State.LIQUID && d.latest().stats().running(), 60);
        fx(() -> w.panel().forceFactor.userSet(0.004));
        long s0 = d.latest().stats().steps();
        await("liquid steps run", () -> d.latest().stats().steps() > s0 + 3, 120);
        pause(d);
        Snapshot before = d.latest();
        assertEquals(0.004, before.stats().liquid().forceFactor(), 1e-12, "the slider's value reached the simulation");

        Path file = dir.resolve("run.phaseframe");
        String line = w.saveSession(file).get(60, TimeUnit.SECONDS);
        assertTrue(line.contains("saved"), line);
        Session saved = SessionFile.load(file);
        Particles sp = saved.simulation().particles();
        assertEquals(before.n(), sp.size(), "every particle saved");
        assertArrayEquals(before.xyz(), floats(sp), "positions saved as the viewport showed them");
        assertEquals(State.LIQUID, saved.simulation().state());
        assertEquals(before.stats().steps(), saved.simulation().steps());

        // change the run: other parameters, gas steps
        fx(() -> w.panel().forceFactor.userSet(0.02));
        fx(() -> w.panel().gas.fire());
        long g0 = d.latest().stats().steps();
        await("gas steps run", () -> d.latest().stats().steps() > g0 + 50, 60);
        pause(d);
        Snapshot changed = d.latest();
        assertFalse(Arrays.equals(before.xyz(), changed.xyz()), "the run moved on");

        // a truncated and a missing session: one-line error, the run untouched
        byte[] bytes = Files.readAllBytes(file);
        Path bad = dir.resolve("truncated.phaseframe");
        Files.write(bad, Arrays.copyOf(bytes, bytes.length / 2));
        for (Path f : new Path[] {bad, dir.resolve("missing.phaseframe")}) {
            String lastBefore = w.lastError();
            Task<?> t = fxGet(() -> w.openSession(f));
            await("the open fails", () -> done(t) && !w.lastError().equals(lastBefore), 30);
            String err = w.lastError();
            assertTrue(err.startsWith("Open session: ") && err.contains(f.getFileName().toString()) && !err.contains("\n") && !err.contains("Exception"),
                    "one clear line naming the file: " + err);
            Thread.sleep(300);
            Snapshot now = d.latest();
            assertSame(changed.volume(), now.volume(), "the volume stays");
            assertEquals(changed.stats().steps(), now.stats().steps(), "the run stays");
            assertArrayEquals(changed.xyz(), now.xyz(), "the particles stay");
        }

        // open the saved session: particles, state, step count and parameters come back, paused
        Task<?> t = fxGet(() -> w.openSession(file));
        await("the session is open", () -> done(t) && d.latest().volume() != changed.volume(), 60);
        Throwable failure = fxGet(t::getException);
        assertTrue(failure == null, () -> "open failed: " + failure);
        Snapshot opened = d.latest();
        assertNotSame(changed.volume(), opened.volume());
        assertEquals(before.n(), opened.n());
        assertArrayEquals(before.xyz(), opened.xyz(), "the saved positions are back");
        assertEquals(State.LIQUID, opened.stats().state());
        assertEquals(before.stats().steps(), opened.stats().steps());
        assertFalse(opened.stats().running(), "opened paused");
        assertEquals(0.004, opened.stats().liquid().forceFactor(), 1e-12, "the saved parameters are back in the simulation");
        await("the panel shows the loaded parameters", () -> {
            try {
                return Math.abs(fxGet(() -> w.panel().forceFactor.get()) - 0.004) < 1e-4;
            } catch (Exception e) {
                return false;
            }
        }, 10);
        Files.createDirectories(Path.of("target/screenshots"));
        fxGet(() -> w.screenshot(Path.of("target/screenshots/session-opened.png"))).get(30, TimeUnit.SECONDS);

        // and it continues from there
        fx(() -> w.panel().pause.fire());
        await("the opened run continues", () -> d.latest().stats().steps() > before.stats().steps() + 2, 120);
        pause(d);
    }

    @Test
    void cancellingAnImportKeepsTheCurrentVolume() throws Exception {
        SimDriver d = w.driver();
        VolumeModel current = d.latest().volume();
        Task<?> t = fxGet(() -> {
            Task<?> x = w.importVolume(Path.of("resources/meshes/hammer.obj"), false, false);
            x.progressProperty().addListener((o, a, b) -> {
                if (b.doubleValue() > 0) x.cancel();
            });
            return x;
        });
        await("the import is cancelled", () -> done(t), 60);
        assertTrue(fxGet(t::isCancelled), "cancelled, not " + fxGet(t::getState));
        await("the background work stops", () -> Thread.getAllStackTraces().keySet().stream()
                .noneMatch(th -> th.getName().equals("phaseframe-background") && th.isAlive()), 30);
        Thread.sleep(300);
        assertSame(current, d.latest().volume(), "the current volume stays");
    }

    @Test
    void cancellingDuringTheBoundaryBuildStopsWithinIt() throws Exception {
        SimDriver d = w.driver();
        VolumeModel current = d.latest().volume();
        double boundaryStage = (double) VolumeLoader.STAGES / VolumeModel.LOAD_STAGES;
        double afterBoundary = (VolumeLoader.STAGES + 1.0) / VolumeModel.LOAD_STAGES;
        Task<?> t = fxGet(() -> {
            Task<?> x = w.importVolume(Path.of("resources/meshes/hammer.obj"), false, false);
            // Cancel as soon as the mesh doctor is done: the boundary build of the 60,000 faces runs.
            x.progressProperty().addListener((o, a, b) -> {
                if (b.doubleValue() >= boundaryStage - 1e-9) x.cancel();
            });
            return x;
        });
        await("the import is cancelled", () -> done(t), 60);
        assertTrue(fxGet(t::isCancelled), "cancelled, not " + fxGet(t::getState));
        await("the background work stops", () -> Thread.getAllStackTraces().keySet().stream()
                .noneMatch(th -> th.getName().equals("phaseframe-background") && th.isAlive()), 30);
        Thread.sleep(300); // the last progress report reaches the FX thread
        double last = fxGet(t::getProgress);
        assertTrue(last >= boundaryStage - 1e-9 && last < afterBoundary - 1e-9,
                "stopped inside the boundary build, not at its end: progress " + last);
        assertSame(current, d.latest().volume(), "the current volume stays");
    }

    /** Whether {@code t} is done (Task state may only be read on the FX thread). */
    private static boolean done(Task<?> t) {
        try {
            return fxGet(t::isDone);
        } catch (Exception e) {
            throw new AssertionError(e);
        }
    }

    private static float[] floats(Particles p) {
        float[] f = new float[3 * p.size()];
        for (int i = 0; i < p.size(); i++) {
            f[3 * i] = (float) p.x[i];
            f[3 * i + 1] = (float) p.y[i];
            f[3 * i + 2] = (float) p.z[i];
        }
        return f;
    }
}
