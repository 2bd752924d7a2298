package org.phaseframe.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.geom.Tolerances;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.mesh.Mesh;
import org.phaseframe.mesh.MeshBuilder;
import org.phaseframe.mesh.Primitives;

class SimulationTest {

    private static VolumeLoader.Loaded load(String name) throws Exception {
        if (name.equals("bottleneck")) return VolumeLoader.judge(Primitives.bottleneck(0.2, 0.5), null, false);
        return VolumeLoader.load(Path.of("resources/meshes/" + name + ".obj"), false);
    }

    private static Simulation gas(VolumeLoader.Loaded v, int n, long seed, double temperatureScale) {
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Rng rng = new Rng(seed);
        GasParameters g = GasParameters.defaults(v.report().volume());
        g = g.withTemperature(g.temperature() * temperatureScale);
        Particles p = new Particles(n);
        Emitter.defaultFor(b, v.mesh().bounds(), v.report().volume(), rng).emit(n, p, b, rng);
        return new Simulation(b, p, g, rng, v.report().volume());
    }

    /** The containment test: at least 10^6 particle-steps at high temperature, checked every step. */
    @ParameterizedTest
    @ValueSource(strings = {"torus", "bunny", "cube_with_spherical_void", "bottleneck"})
    void noParticleEscapesAtHighTemperature(String name) throws Exception {
        VolumeLoader.Loaded v = load(name);
        int n = 500;
        // Ten times the default temperature: kicks of 4% of the length scale, velocities of about a tenth of it.
        Simulation sim = gas(v, n, 11, 10);
        Boundary b = sim.boundary();
        Particles p = sim.particles();
        int steps = 2_000;
        for (int s = 0; s < steps; s++) {
            sim.step();
            for (int i = 0; i < n; i++) {
                if (!b.contains(p.x[i], p.y[i], p.z[i])) {
                    throw new AssertionError(name + ": particle " + i + " escaped at step " + s + " to " + p.x[i] + ", " + p.y[i] + ", " + p.z[i]);
                }
            }
        }
        assertTrue((long) n * steps >= 1_000_000);
        for (int i = 0; i < n; i++) assertTrue(b.windingNumber(p.x[i], p.y[i], p.z[i]) > 0.5, "winding number check");
        assertTrue(sim.bounces() > 10_000, "the test must actually exercise the boundary: " + sim.bounces() + " bounces");
    }

    @ParameterizedTest
    @ValueSource(strings = {"bottleneck", "bunny"})
    void brownianGasHitsEveryFace(String name) throws Exception {
        VolumeLoader.Loaded v = load(name);
        Simulation sim = gas(v, 2000, 1, 1);
        int steps = 0;
        while (sim.facesHitFraction() < 1 && steps < 20_000) {
            sim.step();
            steps++;
        }
        assertEquals(1.0, sim.facesHitFraction(), name + ": faces hit after " + steps + " steps");
    }

    @Test
    void sameSeedSameRunBitForBit() throws Exception {
        VolumeLoader.Loaded v = load("torus");
        Simulation a = gas(v, 300, 5, 1), b = gas(v, 300, 5, 1), c = gas(v, 300, 6, 1);
        for (int s = 0; s < 500; s++) {
            a.step();
            b.step();
            c.step();
        }
        assertArrayEquals(a.particles().positions(), b.particles().positions());
        assertTrue(!java.util.Arrays.equals(a.particles().positions(), c.particles().positions()));
    }

    @Test
    void fixedParticlesDoNotMove() throws Exception {
        VolumeLoader.Loaded v = load("bottleneck");
        Simulation sim = gas(v, 50, 3, 1);
        Particles p = sim.particles();
        int f = p.add(0.5, 0.5, 0.5, true);
        for (int s = 0; s < 200; s++) sim.step();
        assertEquals(0.5, p.x[f]);
        assertEquals(0.5, p.y[f]);
        assertEquals(0.5, p.z[f]);
        assertEquals(1, p.fixedCount());
    }

    @Test
    void defaultsScaleWithTheVolume() throws Exception {
        // The same sphere in metres and in millimetres: the default run is the same run, scaled.
        Mesh m = Primitives.sphere(1, 3);
        double[] mm = m.xyz().clone();
        for (int i = 0; i < mm.length; i++) mm[i] *= 1000;
        Mesh big = MeshBuilder.fromTriangles("mm", mm, m.triangles());
        VolumeLoader.Loaded a = VolumeLoader.judge(m, null, false), b = VolumeLoader.judge(big, null, false);
        Simulation sa = gas(a, 100, 9, 1), sb = gas(b, 100, 9, 1);
        for (int s = 0; s < 200; s++) {
            sa.step();
            sb.step();
        }
        double[] pa = sa.particles().positions(), pb = sb.particles().positions();
        double worst = 0;
        for (int i = 0; i < pa.length; i++) worst = Math.max(worst, Math.abs(pb[i] / 1000 - pa[i]));
        assertTrue(worst < 1e-6, "largest difference after scaling back: " + worst + " m");
        assertEquals(sa.bounces(), sb.bounces());
    }

    @Test
    void gasParametersAreCheckedWhenSet() {
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> new GasParameters(Double.NaN, 0, 0.01));
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> new GasParameters(1, 1, 0.01));
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> new GasParameters(1, 0, 0));
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> Tolerances.forScale(0));
    }
}
