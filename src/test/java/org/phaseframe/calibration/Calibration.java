package org.phaseframe.calibration;

import java.util.ArrayList;
import java.util.List;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.boundary.SurfaceContact;
import org.phaseframe.delaunay.FrameQuality;
import org.phaseframe.delaunay.Topology;
import org.phaseframe.geom.Progress;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.mesh.Mesh;
import org.phaseframe.mesh.Primitives;
import org.phaseframe.sim.Emitter;
import org.phaseframe.sim.FreezeThaw;
import org.phaseframe.sim.GasParameters;
import org.phaseframe.sim.Particles;
import org.phaseframe.sim.Rng;
import org.phaseframe.sim.Simulation;
import org.phaseframe.sim.State;
import org.phaseframe.sim.force.ForceLaw;

/**
 * The thesis's calibration experiments (chapter 4, Figures 28, 29 and 35), run on our engine.
 * Used by {@code CalibrationTest} (the trends as assertions) and {@code CalibrationReport} (the
 * figures and plots of docs/calibration.md). Every run is seeded.
 */
public final class Calibration {

    private Calibration() {}

    /** Quality of a settled liquid: εg and edge-length deviation of the frame (kept tetrahedra, visible members). */
    public record Quality(double equilateralFitness, double edgeLengthStd, double edgeLengthCV, double meanEdge, int tetrahedra) {}

    static Simulation emitted(Mesh mesh, int n, long seed, boolean fixVertices) throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.judge(mesh, null, false);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Rng rng = new Rng(seed);
        double vol = v.report().volume();
        Particles p = new Particles(n);
        if (fixVertices) {
            SurfaceContact sc = new SurfaceContact(v.mesh(), b);
            double[] at = new double[3];
            for (int k = 0; k < v.mesh().vertexCount(); k++) {
                sc.offsetVertexInward(k, v.tolerances().inwardOffset(), at);
                p.add(at[0], at[1], at[2], true, true, v.mesh().x(k), v.mesh().y(k), v.mesh().z(k));
            }
        }
        // Thesis: particles placed randomly in the centre of the volume.
        Emitter e = Emitter.defaultFor(b, v.mesh().bounds(), vol, rng);
        e.emit(n, p, b, rng);
        return new Simulation(b, p, GasParameters.defaults(vol), rng, vol);
    }

    /**
     * Thesis Figures 28–29: {@code n} particles released in the middle of {@code mesh}; Brownian motion and
     * the force together, then the force alone until equilibrium; the frame's quality.
     */
    public static Quality forceTest(Mesh mesh, int n, ForceLaw law, long seed, boolean fixVertices) throws Exception {
        Simulation sim = emitted(mesh, n, seed, fixVertices);
        sim.setLiquid(sim.liquid().withForceLaw(law).withTemperature(sim.gas().temperature()));
        sim.setFilter(0, 0.0);
        sim.setState(State.LIQUID);
        sim.run(300, Progress.NONE); // Brownian motion and the force (the residual temperature cools)
        sim.setLiquid(sim.liquid().withTemperature(0));
        sim.setState(State.GAS);
        sim.setState(State.LIQUID); // restart the liquid without Brownian motion
        sim.runUntilSettled(1500, Progress.NONE);
        return quality(sim);
    }

    static Quality quality(Simulation sim) {
        sim.updateFrame();
        Topology ft = sim.frame().frameTopology(sim.delaunay(), sim.topology());
        FrameQuality.Report r = new FrameQuality().measure(sim.particles().positions(), sim.frame().keptTetrahedra(sim.delaunay()),
                sim.frame().keptCount(), ft);
        return new Quality(r.equilateralFitness(), r.edgeLengthStd(), r.edgeLengthCV(), r.meanEdgeLength(), r.tetrahedra());
    }

    /** Support conditions of the thesis's freeze-thaw tests on a cuboid (Figure 35). */
    public enum Supports { CANTILEVER, FIXED_BEAM, SIMPLY_SUPPORTED }

    /**
     * Thesis Figure 35: a 4 × 1 × 1 cuboid filled with {@code n} particles, supports re-selected every
     * iteration (particles within 0.15 of the support faces; simply supported: within 0.15 of the
     * bottom edges at both ends), self-weight, {@code iterations} freeze-thaw iterations with the
     * given forceFactorPower. Returns max and summed deflection per iteration.
     */
    public static List<FreezeThaw.Iteration> freezeThaw(Supports s, int n, double power, int iterations, long seed) throws Exception {
        Mesh beam = Primitives.box(0, 0, 0, 4, 1, 1);
        Simulation sim = emitted(beam, n, seed, false);
        sim.setFilter(0, 0.02);
        sim.run(1500, Progress.NONE);
        sim.setState(State.LIQUID);
        sim.runUntilSettled(600, Progress.NONE);
        FreezeThaw.SupportSelector selector = p -> {
            for (int i = 0; i < p.size(); i++) {
                p.support[i] = switch (s) {
                    case CANTILEVER -> p.x[i] < 0.15;
                    case FIXED_BEAM -> p.x[i] < 0.15 || p.x[i] > 3.85;
                    case SIMPLY_SUPPORTED -> (p.x[i] < 0.15 || p.x[i] > 3.85) && p.z[i] < 0.15;
                };
            }
        };
        return new ArrayList<>(FreezeThaw.run(sim, iterations, 400, 400_000, power, selector, Progress.NONE));
    }
}
