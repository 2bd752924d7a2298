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
import org.openjdk.jmh.annotations.Param;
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
 * One liquid step on the bunny with the default settings (DT rebuilt every step, 2-step influence,
 * boundary force reduction): Delaunay, edge graph, repulsion, bounce. Targets: 30 steps/s at 5,000
 * particles, 5 steps/s at 20,000. {@link #delaunayAndTopology} times the DT part alone.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(value = 1, jvmArgs = {"-Xmx4g"})
@Warmup(iterations = 2, time = 5)
@Measurement(iterations = 3, time = 5)
public class LiquidStepBench {

    @Param({"5000", "20000"})
    int particles;

    Simulation sim;

    @Setup(Level.Trial)
    public void setUp() throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.load(Path.of("resources/meshes/bunny.obj"), false);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Rng rng = new Rng(1);
        Particles p = new Particles(particles);
        Emitter.defaultFor(b, v.mesh().bounds(), v.report().volume(), rng).emit(particles, p, b, rng);
        sim = new Simulation(b, p, GasParameters.defaults(v.report().volume()), rng, v.report().volume());
        sim.run(2000, org.phaseframe.geom.Progress.NONE);
        sim.setState(org.phaseframe.sim.State.LIQUID);
        sim.run(50, org.phaseframe.geom.Progress.NONE); // past the first violent spreading
    }

    @Benchmark
    public long liquidStepBunny() {
        sim.step();
        return sim.steps();
    }

    /**
     * The Delaunay rebuild and edge graph of the same state alone ({@code particlesChanged} marks
     * the topology stale without moving anything), so that a step's time outside the DT is
     * {@code 1 / liquidStepBunny − delaunayAndTopology}.
     */
    @Benchmark
    public boolean delaunayAndTopology() {
        sim.particlesChanged();
        return sim.updateTopology();
    }
}
