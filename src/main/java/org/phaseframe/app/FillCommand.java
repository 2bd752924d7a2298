package org.phaseframe.app;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.io.BadInputException;
import org.phaseframe.io.Json;
import org.phaseframe.io.ParticlesCsv;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.sim.Emitter;
import org.phaseframe.sim.GasParameters;
import org.phaseframe.sim.Particles;
import org.phaseframe.sim.Rng;
import org.phaseframe.sim.Simulation;

/**
 * {@code phaseframe fill VOLUME.obj --particles N --out DIR [options]}: the headless fill.
 *
 * <p>Loads and checks the volume (the mesh doctor; {@code --repair} applies its repairs), emits the
 * particles from the emitter cube, runs the gas state, counts escaped particles with an independent
 * containment test and writes {@code DIR/report.json} and {@code DIR/particles.csv}. Every argument
 * and the volume are checked before anything is written.
 */
final class FillCommand implements Main.Command {

    /** Particle-face pairs up to which escapes are counted by the O(F) winding number; above, by ray parity. */
    static final long WINDING_CHECK_LIMIT = 400_000_000L;

    @Override
    public int run(List<String> words, PrintStream out, PrintStream err) throws Exception {
        Args a = Args.parse(words, Set.of("particles", "seed", "gas-steps", "temperature", "damping", "emitter", "out"), Set.of("repair"));
        if (a.positional().size() != 1) throw new BadInputException("fill needs exactly one VOLUME.obj, got " + a.positional().size() + " positional arguments");
        Path volumeFile = Path.of(a.positional().get(0));
        int count = (int) a.integer("particles", -1, 1, 10_000_000);
        if (count < 0) throw new BadInputException("missing required option --particles");
        long seed = a.integer("seed", 1, Long.MIN_VALUE, Long.MAX_VALUE);
        long gasSteps = a.integer("gas-steps", 10_000, 0, 1_000_000_000L);
        double temperature = a.real("temperature", Double.NaN, 0, Double.MAX_VALUE);
        double damping = a.real("damping", Double.NaN, 0, 0.999999);
        double[] emitterArg = a.reals("emitter", 4);
        if (emitterArg != null && !(emitterArg[3] > 0)) throw new BadInputException("option --emitter size must be positive, got " + emitterArg[3]);
        Path outDir = Path.of(a.required("out"));
        if (Files.exists(outDir) && !Files.isDirectory(outDir)) throw new BadInputException(outDir + ": --out exists and is not a directory");

        long t0 = System.nanoTime();
        VolumeLoader.Loaded vol = VolumeLoader.load(volumeFile, a.has("repair"));
        for (String action : vol.actions()) err.println("fill: repair: " + action);
        Boundary boundary = Boundary.build(vol.mesh().xyz(), vol.mesh().triangles(), vol.tolerances());
        double volume = vol.report().volume();
        long t1 = System.nanoTime();

        Rng rng = new Rng(seed);
        GasParameters gas = GasParameters.defaults(volume);
        if (!Double.isNaN(temperature)) gas = gas.withTemperature(temperature);
        if (!Double.isNaN(damping)) gas = gas.withDamping(damping);
        Emitter emitter;
        if (emitterArg != null) {
            emitter = new Emitter(emitterArg[0], emitterArg[1], emitterArg[2], emitterArg[3]);
        } else {
            emitter = Emitter.defaultFor(boundary, vol.mesh().bounds(), volume, rng);
        }
        Particles particles = new Particles(count);
        try {
            emitter.emit(count, particles, boundary, rng);
        } catch (IllegalStateException e) {
            throw new BadInputException("option --emitter: " + e.getMessage());
        }
        Simulation sim = new Simulation(boundary, particles, gas, rng, volume);
        ProgressPrinter progress = new ProgressPrinter(err, "fill: gas step");
        sim.run(gasSteps, progress);
        progress.done();
        long t2 = System.nanoTime();

        int escaped = 0;
        boolean winding = (long) particles.size() * boundary.faceCount() <= WINDING_CHECK_LIMIT;
        for (int i = 0; i < particles.size(); i++) {
            boolean inside = winding
                    ? boundary.windingNumber(particles.x[i], particles.y[i], particles.z[i]) > 0.5
                    : boundary.contains(particles.x[i], particles.y[i], particles.z[i]);
            if (!inside) escaped++;
        }
        long t3 = System.nanoTime();

        Map<String, Object> report = new LinkedHashMap<>();
        Map<String, Object> v = new LinkedHashMap<>();
        v.put("file", volumeFile.toString());
        v.put("vertices", vol.mesh().vertexCount());
        v.put("faces", vol.mesh().faceCount());
        v.put("shells", vol.mesh().shellCount());
        v.put("volume", volume);
        v.put("watertight", vol.report().watertight());
        v.put("repairs", vol.actions());
        report.put("volume", v);
        report.put("seed", seed);
        report.put("particles", particles.size());
        report.put("fixed", particles.fixedCount());
        report.put("escaped", escaped);
        report.put("escapedTest", winding ? "generalised winding number" : "ray parity (BVH)");
        report.put("facesHitFraction", sim.facesHitFraction());
        Map<String, Object> g = new LinkedHashMap<>();
        g.put("steps", sim.steps());
        g.put("temperature", gas.temperature());
        g.put("damping", gas.damping());
        g.put("timeStep", gas.timeStep());
        g.put("emitter", Map.of("centre", List.of(emitter.cx(), emitter.cy(), emitter.cz()), "size", emitter.size()));
        g.put("bounces", sim.bounces());
        report.put("gas", g);
        Map<String, Object> timings = new LinkedHashMap<>();
        timings.put("loadSeconds", (t1 - t0) * 1e-9);
        timings.put("gasSeconds", (t2 - t1) * 1e-9);
        timings.put("checkSeconds", (t3 - t2) * 1e-9);
        timings.put("totalSeconds", (System.nanoTime() - t0) * 1e-9);
        report.put("timings", timings);

        Files.createDirectories(outDir);
        ParticlesCsv.write(particles, outDir.resolve("particles.csv"));
        Json.write(report, outDir.resolve("report.json"));
        out.println("particles=" + particles.size() + " escaped=" + escaped + " facesHitFraction=" + sim.facesHitFraction()
                + " out=" + outDir);
        return 0;
    }
}
