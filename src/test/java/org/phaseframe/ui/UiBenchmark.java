package org.phaseframe.ui;

import static org.phaseframe.ui.UiHarness.await;
import static org.phaseframe.ui.UiHarness.fx;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.phaseframe.sim.State;

/**
 * The viewport speed check of docs/benchmarks-ui.md (not part of the test suite; its name does not
 * match surefire's patterns). Run under a screen large enough for a 1280×800 viewport:
 * {@code xvfb-run -a -s "-screen 0 1920x1200x24" mvn -B -q -Dtest=UiBenchmark -Dsurefire.failIfNoSpecifiedTests=false test}.
 * Writes target/benchmarks-ui.txt.
 */
class UiBenchmark {

    @Test
    void liquidWith5000Particles() throws Exception {
        UiHarness.assumeDisplay();
        int particles = Integer.getInteger("bench.particles", 5000);
        String mesh = System.getProperty("bench.mesh", "bunny");
        MainWindow w = UiHarness.open(UiHarness.options(mesh, particles, 1280, 800));
        SimDriver d = w.driver();
        List<String> out = new ArrayList<>();
        fx(() -> w.panel().gas.fire());
        Thread.sleep(8000);
        out.add(measure(w, "gas", 10));
        fx(() -> w.panel().liquid.fire());
        await("the liquid frame is classified", () -> d.latest().stats().state() == State.LIQUID && d.latest().members().length > 0, 120);
        Thread.sleep(3000);
        out.add(measure(w, "liquid", 30));
        fx(() -> w.panel().pause.fire());
        await("paused", () -> !d.latest().stats().running(), 30);
        out.add(measure(w, "liquid frame, simulation paused (drawing only)", 10));
        fx(() -> w.panel().pause.fire());
        await("running", () -> d.latest().stats().running(), 30);
        out.add(String.format(Locale.ROOT, "load average while measuring: %.2f on %d cores (other jobs share the machine)",
                java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage(), Runtime.getRuntime().availableProcessors()));
        // panel input: slider moves on the FX thread, timed until the simulation thread applied them
        double worst = 0, sum = 0;
        int k = 10;
        for (int i = 0; i < k; i++) {
            int v = 5 + i;
            long t0 = System.nanoTime();
            fx(() -> w.panel().stepsPerFrame.userSet(v));
            double fxMs = (System.nanoTime() - t0) * 1e-6;
            await("the command is applied", () -> d.latest().stats().stepsPerFrame() == v, 10);
            double ms = (System.nanoTime() - t0) * 1e-6;
            worst = Math.max(worst, ms);
            sum += ms;
            out.add(String.format(Locale.ROOT, "input %d: FX handled in %.1f ms, applied by the simulation thread and visible in a snapshot after %.0f ms", i, fxMs, ms));
            Thread.sleep(700);
        }
        out.add(String.format(Locale.ROOT, "panel input -> applied: mean %.0f ms, worst %.0f ms; longest FX pulse gap %.0f ms", sum / k, worst, w.maxPulseGapMs()));
        for (String s : out) System.err.println("bench: " + s);
        Files.write(Path.of("target/benchmarks-ui.txt"), out);
    }

    private static String measure(MainWindow w, String what, int seconds) throws InterruptedException {
        double sum = 0, min = Double.MAX_VALUE, steps = 0;
        int edges = 0, n = 0;
        for (int s = 0; s < seconds; s++) {
            Thread.sleep(1000);
            double f = w.viewport().fps();
            sum += f;
            min = Math.min(min, f);
            steps += w.driver().latest().stats().stepsPerSecond();
            edges = Math.max(edges, w.viewport().edgesDrawn());
            n = w.driver().latest().n();
        }
        return String.format(Locale.ROOT, "%s: %d particles, %d edges drawn, viewport %dx%d: mean %.1f frames/s (lowest 1-s window %.1f), %.1f steps/s",
                what, n, edges, w.viewport().width, w.viewport().height, sum / seconds, min, steps / seconds);
    }
}
