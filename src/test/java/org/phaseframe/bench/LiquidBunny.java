package org.phaseframe.bench;

import java.nio.file.Path;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.geom.Progress;
import org.phaseframe.io.BadInputException;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.sim.Emitter;
import org.phaseframe.sim.GasParameters;
import org.phaseframe.sim.Particles;
import org.phaseframe.sim.Rng;
import org.phaseframe.sim.Simulation;
import org.phaseframe.sim.State;

/**
 * The liquid state the liquid benchmarks start from ({@link LiquidStepBench}, {@link LiquidPairsBench},
 * {@code DelaunayBench.Liquid}): {@code resources/meshes/bunny.obj}, the default emitter, seed 1,
 * 2,000 gas steps to spread the particles, then {@value #LIQUID_STEPS} liquid steps with the default
 * parameters, past the first violent spreading. Deterministic: the same state for the same count.
 */
final class LiquidBunny {

    static final int GAS_STEPS = 2000;
    static final int LIQUID_STEPS = 50;

    private LiquidBunny() {}

    /**
     * A simulation of {@code particles} particles in the bunny, in the liquid state after
     * {@value #GAS_STEPS} gas and {@value #LIQUID_STEPS} liquid steps; its boundary and particles
     * are reached through {@link Simulation#boundary()} and {@link Simulation#particles()}.
     *
     * @throws BadInputException when the bundled mesh cannot be read (run from the repository root)
     */
    static Simulation settled(int particles) throws BadInputException {
        VolumeLoader.Loaded v = VolumeLoader.load(Path.of("resources/meshes/bunny.obj"), false);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Rng rng = new Rng(1);
        Particles p = new Particles(particles);
        Emitter.defaultFor(b, v.mesh().bounds(), v.report().volume(), rng).emit(particles, p, b, rng);
        Simulation sim = new Simulation(b, p, GasParameters.defaults(v.report().volume()), rng, v.report().volume());
        sim.run(GAS_STEPS, Progress.NONE);
        sim.setState(State.LIQUID);
        sim.run(LIQUID_STEPS, Progress.NONE);
        return sim;
    }
}
