package org.phaseframe.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.delaunay.FrameQuality;
import org.phaseframe.geom.Progress;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.mesh.Primitives;
import org.phaseframe.sim.force.ForceLaw;
import org.phaseframe.structure.Analysis;
import org.phaseframe.structure.AnalysisResult;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.LoadCase;
import org.phaseframe.structure.Material;

/** The liquid, solid and freeze-thaw states (thesis chapters 3–5). */
class StatesTest {

    private static Simulation filled(VolumeLoader.Loaded v, int n, long seed) {
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Rng rng = new Rng(seed);
        double vol = v.report().volume();
        Particles p = new Particles(n);
        Emitter.defaultFor(b, v.mesh().bounds(), vol, rng).emit(n, p, b, rng);
        return new Simulation(b, p, GasParameters.defaults(vol), rng, vol);
    }

    @Test
    void forceLawsAreThoseOfFigure27() {
        assertEquals(0.75, ForceLaw.LINEAR.magnitude(0.25, 0.1), 0);
        assertEquals(0, ForceLaw.LINEAR.magnitude(1.5, 0.1), 0);
        assertEquals(0.5, ForceLaw.INVERSE.magnitude(2, 0.1), 0);
        assertEquals(0.25, ForceLaw.INVERSE_SQUARE.magnitude(2, 0.1), 0);
        assertEquals(0.125, ForceLaw.INVERSE_CUBE.magnitude(2, 0.1), 0);
        assertEquals(0.0625, ForceLaw.INVERSE_FOURTH.magnitude(2, 0.1), 0);
        assertEquals(1.0 / 64, ForceLaw.INVERSE_SIXTH.magnitude(2, 0.1), 0);
        assertEquals(1e4, ForceLaw.INVERSE_FOURTH.magnitude(1e-9, 0.1), 1e-6, "clamped at the cut-off");
        assertEquals(ForceLaw.INVERSE_FOURTH, ForceLaw.byNumber(5));
    }

    /** The thesis's calibration set-up: 64 particles in a sphere spread by repulsion into good tetrahedra. */
    @Test
    void liquidSpreadsParticlesIntoGoodTetrahedra() throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.judge(Primitives.sphere(1, 3), null, false);
        Simulation sim = filled(v, 64, 3);
        sim.updateTopology();
        FrameQuality fq = new FrameQuality();
        double before = fq.measure(sim.delaunay(), sim.topology()).edgeLengthCV();
        sim.setState(State.LIQUID);
        sim.run(800, Progress.NONE);
        assertTrue(sim.updateTopology());
        FrameQuality.Report after = fq.measure(sim.delaunay(), sim.topology());
        assertTrue(after.edgeLengthCV() < 0.5 * before, "edge CV " + before + " -> " + after.edgeLengthCV());
        assertTrue(after.equilateralFitness() < 0.1, "eg " + after.equilateralFitness());
        // Repulsion pushes particles against the boundary: the outermost reach it.
        double maxR = 0;
        Particles p = sim.particles();
        for (int i = 0; i < p.size(); i++) maxR = Math.max(maxR, Math.sqrt(p.x[i] * p.x[i] + p.y[i] * p.y[i] + p.z[i] * p.z[i]));
        assertTrue(maxR > 0.95, "particles reach the sphere: " + maxR);
        for (int i = 0; i < p.size(); i++) assertTrue(sim.boundary().contains(p.x[i], p.y[i], p.z[i]));
    }

    @Test
    void liquidIsReproducible() throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.judge(Primitives.torus(1, 0.3, 32, 16), null, false);
        Simulation a = filled(v, 200, 8), b = filled(v, 200, 8);
        for (Simulation s : List.of(a, b)) {
            s.run(200, Progress.NONE);
            s.setState(State.LIQUID);
            s.run(100, Progress.NONE);
        }
        assertEquals(java.util.Arrays.toString(a.particles().positions()), java.util.Arrays.toString(b.particles().positions()));
    }

    /** The solid under self-weight settles where the direct stiffness method puts it (a tripod). */
    @Test
    void solidMatchesTheLinearAnalysisOfTheSameFrame() throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.judge(Primitives.cube(10), null, false);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Particles p = new Particles(4);
        double s = 2;
        p.add(-s, -s / Math.sqrt(3), -1, true, true, -s, -s / Math.sqrt(3), -1);
        p.add(s, -s / Math.sqrt(3), -1, true, true, s, -s / Math.sqrt(3), -1);
        p.add(0, 2 * s / Math.sqrt(3), -1, true, true, 0, 2 * s / Math.sqrt(3), -1);
        p.add(0, 0, 2, false);
        Simulation sim = new Simulation(b, p, GasParameters.defaults(1000), new Rng(1), 1000);
        sim.setSolid(SolidParameters.defaults().withStiffness(2e5)); // soft, so the deflection is large enough to measure
        sim.freeze();
        assertEquals(6, sim.springCount());
        long steps = sim.runUntilSettled(2_000_000, Progress.NONE);
        assertTrue(sim.settled(), "settled after " + steps + " steps");
        // The same frame analysed by the direct stiffness method, with the same mass per length.
        double ea = sim.solid().axialStiffness();
        double area = 1e-3;
        Material m = new Material("spring", ea / area, sim.solid().weightPerLength() / area, 3.55e8);
        Frame.Builder fb = Frame.builder(m);
        for (int i = 0; i < 4; i++) fb.node(i, frozen(sim, i)[0], frozen(sim, i)[1], frozen(sim, i)[2], i < 3, i < 3, i < 3);
        int[] sp = sim.springs();
        for (int k = 0; k < sim.springCount(); k++) fb.member(k, sp[2 * k], sp[2 * k + 1], area);
        Frame f = fb.build();
        AnalysisResult r = Analysis.analyse(f, List.of(new LoadCase("G", true, List.of(), List.of())), List.of());
        double expected = r.cases().get(0).maxDisplacement();
        assertEquals(expected, sim.maxDeflection(), 2e-3 * expected, "spring solid vs direct stiffness");
        // The legs are in compression (blue), the base between supports carries nothing.
        int legs = 0;
        for (int k = 0; k < sim.springCount(); k++) {
            boolean leg = sp[2 * k] == 3 || sp[2 * k + 1] == 3;
            if (leg) {
                assertTrue(sim.springStrains()[k] < 0, "leg " + k + " in compression");
                legs++;
            } else {
                assertEquals(0, sim.springStrains()[k], 0);
            }
        }
        assertEquals(3, legs);
    }

    private static double[] frozen(Simulation sim, int i) {
        double[] out = new double[3];
        sim.frozenPosition(i, out);
        return out;
    }

    @Test
    void freezeThawMovesDensityAndRestoresPositions() throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.judge(Primitives.box(0, 0, 0, 4, 1, 1), null, false);
        Simulation sim = filled(v, 150, 2);
        sim.run(1000, Progress.NONE);
        sim.setState(State.LIQUID);
        sim.run(300, Progress.NONE);
        // Cantilever: supports are the particles near the x = 0 face, selected before each freeze.
        FreezeThaw.SupportSelector cantilever = ps -> {
            for (int i = 0; i < ps.size(); i++) ps.support[i] = ps.x[i] < 0.25;
        };
        cantilever.select(sim.particles());
        double[] before = sim.particles().positions();
        sim.freeze();
        sim.runUntilSettled(200_000, Progress.NONE);
        assertTrue(sim.maxDeflection() > 0);
        FreezeThaw.updateForceFactors(sim, 4);
        Particles p = sim.particles();
        double min = Double.POSITIVE_INFINITY, max = 0;
        for (int i = 0; i < p.size(); i++) {
            assertTrue(p.forceFactor[i] >= 0 && p.forceFactor[i] <= 16, "factor in [0, 2^4]: " + p.forceFactor[i]);
            min = Math.min(min, p.forceFactor[i]);
            max = Math.max(max, p.forceFactor[i]);
        }
        assertTrue(max > min, "factors differ");
        // Strain is highest near the fixed end: factors there are lower than at the free end on average.
        double nearFixed = 0, nearFree = 0;
        int nf = 0, nt = 0;
        for (int i = 0; i < p.size(); i++) {
            if (p.x[i] < 1) { nearFixed += p.forceFactor[i]; nf++; }
            if (p.x[i] > 3) { nearFree += p.forceFactor[i]; nt++; }
        }
        assertTrue(nearFixed / nf < nearFree / nt, "denser where strained: " + nearFixed / nf + " vs " + nearFree / nt);
        sim.thaw();
        assertEquals(State.LIQUID, sim.state());
        assertEquals(java.util.Arrays.toString(before), java.util.Arrays.toString(p.positions()), "positions restored at thaw");
        List<FreezeThaw.Iteration> its = FreezeThaw.run(sim, 2, 200, 200_000, 4, cantilever, Progress.NONE);
        assertEquals(2, its.size());
        for (FreezeThaw.Iteration it : its) assertTrue(it.maxDeflection() > 0 && it.sumDeflection() >= it.maxDeflection());
    }

    @Test
    void randomDeletionNeverTakesFixedParticles() throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.judge(Primitives.cube(1), null, false);
        Simulation sim = filled(v, 50, 4);
        Particles p = sim.particles();
        for (int i = 0; i < 5; i++) p.add(0.1 * i - 0.2, 0, 0, true);
        assertEquals(40, sim.deleteRandom(40));
        assertEquals(15, p.size());
        assertEquals(5, p.fixedCount());
        assertEquals(10, sim.deleteRandom(100), "only the free ones go");
        assertEquals(5, p.size());
        assertEquals(5, p.fixedCount());
    }
}
