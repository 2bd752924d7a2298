package org.phaseframe.bench;

import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.sim.Emitter;
import org.phaseframe.sim.GasParameters;
import org.phaseframe.sim.Particles;
import org.phaseframe.sim.Rng;
import org.phaseframe.sim.Simulation;

/**
 * One gas step (Brownian force, Verlet, recursive bounce) of 10,000 particles in the bunny, at the
 * default temperature, after the gas has spread from the emitter. Target: under 5 ms.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgs = {"-Xmx2g"})
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
public class GasStepBench {

    Simulation sim;

    @Setup(Level.Trial)
    public void setUp() throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.load(Path.of("resources/meshes/bunny.obj"), false);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Rng rng = new Rng(1);
        Particles p = new Particles(10_000);
        Emitter.defaultFor(b, v.mesh().bounds(), v.report().volume(), rng).emit(10_000, p, b, rng);
        sim = new Simulation(b, p, GasParameters.defaults(v.report().volume()), rng, v.report().volume());
        for (int s = 0; s < 2000; s++) sim.step(); // spread out: most particles away from the emitter
    }

    @Benchmark
    public long gasStep10kBunny() {
        sim.step();
        return sim.bounces();
    }
}
