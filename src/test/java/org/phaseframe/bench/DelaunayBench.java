package org.phaseframe.bench;

import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.phaseframe.delaunay.Delaunay;
import org.phaseframe.delaunay.Topology;
import org.phaseframe.geom.Predicates;
import org.phaseframe.sim.Particles;
import org.phaseframe.sim.Simulation;

/**
 * Delaunay build throughput on uniform random points in the unit cube (single thread), and the
 * rebuild of a moving 5,000-point set reusing one {@link Delaunay}, and the {@link Topology} (edge graph
 * + CSR) built from a 5,000-point tetrahedralisation, as after every liquid step; and, on recorded
 * liquid motion, the repair of the last tetrahedralisation ({@code liquidUpdate}) against a rebuild
 * ({@code liquidRebuild}). Points/s = n / (ms/op) × 1000.
 * Run: {@code bench/run DelaunayBench -f 1 -wi 2 -i 3}.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Xmx8g"})
public class DelaunayBench {

    @State(Scope.Benchmark)
    public static class Uniform {
        @Param({"10000", "100000", "1000000"})
        public int n;
        double[] xyz;
        Delaunay d;
        long exact0, builds;
        long conflicts;

        @Setup(Level.Trial)
        public void setUp() {
            SplittableRandom r = new SplittableRandom(2024);
            xyz = new double[3 * n];
            for (int i = 0; i < xyz.length; i++) xyz[i] = r.nextDouble();
            d = new Delaunay();
            exact0 = Predicates.exactCalls();
        }

        @TearDown(Level.Trial)
        public void report() {
            long exact = Predicates.exactCalls() - exact0;
            System.out.printf("%n[DelaunayBench n=%d] tetrahedra=%d builds=%d exact calls/build=%.1f conflict tests/build=%d exact rate=%.2e%n",
                    n, d.tetrahedronCount(), builds, builds == 0 ? 0.0 : (double) exact / builds, conflicts,
                    conflicts == 0 ? 0.0 : (double) exact / builds / conflicts);
        }
    }

    @Benchmark
    public int build(Uniform s) {
        s.d.build(s.xyz, s.n);
        s.builds++;
        s.conflicts = s.d.stats().conflictTests();
        return s.d.tetrahedronCount();
    }

    @State(Scope.Benchmark)
    public static class Moving {
        final int n = 5000;
        double[] xyz;
        Delaunay d;
        SplittableRandom r;

        @Setup(Level.Trial)
        public void setUp() {
            r = new SplittableRandom(7);
            xyz = new double[3 * n];
            for (int i = 0; i < xyz.length; i++) xyz[i] = r.nextDouble();
            d = new Delaunay();
            d.build(xyz, n);
        }

        @Setup(Level.Invocation)
        public void move() {
            // a liquid-state step: every particle moves a little (about 1 % of the spacing)
            for (int i = 0; i < xyz.length; i++) xyz[i] += (r.nextDouble() - 0.5) * 5e-4;
        }
    }

    @Benchmark
    public int rebuild5000(Moving s) {
        s.d.build(s.xyz, s.n);
        return s.d.tetrahedronCount();
    }

    @State(Scope.Benchmark)
    public static class Graph {
        final int n = 5000;
        Delaunay d;
        Topology t;

        @Setup(Level.Trial)
        public void setUp() {
            SplittableRandom r = new SplittableRandom(7);
            double[] xyz = new double[3 * n];
            for (int i = 0; i < xyz.length; i++) xyz[i] = r.nextDouble();
            d = new Delaunay();
            d.build(xyz, n);
            t = new Topology();
            t.build(d);
        }
    }

    @Benchmark
    public int topology5000(Graph s) {
        s.t.build(s.d);
        return s.t.edgeCount();
    }

    /**
     * Recorded liquid motion on the bunny (the {@link LiquidBunny} set-up of LiquidStepBench: 2,000 gas
     * steps, 50 liquid steps past the first spreading, then 40 recorded frames), replayed back and forth so that
     * every call moves the points by one real liquid step: {@link Delaunay#update} against a full
     * {@link Delaunay#build} of the same frames.
     */
    @State(Scope.Benchmark)
    public static class Liquid {
        @Param({"5000", "20000"})
        public int particles;
        static final int FRAMES = 40;
        double[][] frames;
        Delaunay updated, rebuilt;
        int frame, direction = 1;

        @Setup(Level.Trial)
        public void setUp() throws Exception {
            Simulation sim = LiquidBunny.settled(particles);
            Particles p = sim.particles();
            frames = new double[FRAMES][];
            for (int f = 0; f < FRAMES; f++) {
                sim.step();
                frames[f] = p.copyPositions(null);
            }
            updated = new Delaunay();
            updated.build(frames[0], particles);
            rebuilt = new Delaunay();
            rebuilt.build(frames[0], particles);
        }

        int next() {
            if (frame + direction < 0 || frame + direction >= FRAMES) direction = -direction;
            frame += direction;
            return frame;
        }

        @TearDown(Level.Trial)
        public void report() {
            System.out.printf("%n[DelaunayBench.Liquid n=%d] %s%n", particles, updated.updateStats());
        }
    }

    @Benchmark
    public int liquidUpdate(Liquid s) {
        s.updated.update(s.frames[s.next()], s.particles);
        return s.updated.tetrahedronCount();
    }

    @Benchmark
    public int liquidRebuild(Liquid s) {
        s.rebuilt.build(s.frames[s.next()], s.particles);
        return s.rebuilt.tetrahedronCount();
    }
}
