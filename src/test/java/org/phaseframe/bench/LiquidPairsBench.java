package org.phaseframe.bench;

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
import org.phaseframe.delaunay.Topology;
import org.phaseframe.sim.Particles;
import org.phaseframe.sim.Simulation;

/**
 * The parts of a liquid step on the bunny outside the Delaunay build, on the state of
 * {@link LiquidStepBench} ({@link LiquidBunny}: 2,000 gas and 50 liquid steps): the 2-step pair list
 * ({@link Topology#buildPairs}) against gathering every particle's neighbourhood, and the outside
 * length of the connections the distance filter cannot clear (near the surface), by
 * {@link Boundary#outsideLength} against the same formula over two {@link Boundary#firstHit}
 * calls. Time per operation = per step's worth of work (all particles, or all such connections).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgs = {"-Xmx4g"})
@Warmup(iterations = 3, time = 3)
@Measurement(iterations = 8, time = 3)
public class LiquidPairsBench {

    @Param({"5000"})
    int particles;

    Boundary boundary;
    Topology topo;
    int n;
    int[] nbr;
    double[] xyz;
    /** The connections whose end points' surface distances do not prove them inside: i, j pairs. */
    int[] near;
    int nearCount;
    final double[] hit = new double[4];

    @Setup(Level.Trial)
    public void setUp() throws Exception {
        Simulation sim = LiquidBunny.settled(particles);
        boundary = sim.boundary();
        Particles p = sim.particles();
        sim.updateTopology();
        topo = sim.topology();
        n = p.size();
        nbr = new int[n];
        xyz = p.copyPositions(null);
        double[] sd = new double[n], c = new double[3];
        for (int i = 0; i < n; i++) {
            boundary.closestPoint(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], c);
            double dx = c[0] - xyz[3 * i], dy = c[1] - xyz[3 * i + 1], dz = c[2] - xyz[3 * i + 2];
            sd[i] = Math.sqrt(dx * dx + dy * dy + dz * dz);
        }
        int pairs = topo.buildPairs(2, false);
        near = new int[2 * pairs];
        for (int i = 0; i < n; i++) {
            for (int q = topo.pairStart()[i]; q < topo.pairStart()[i + 1]; q++) {
                int j = topo.pairOther()[q];
                double dx = xyz[3 * i] - xyz[3 * j], dy = xyz[3 * i + 1] - xyz[3 * j + 1], dz = xyz[3 * i + 2] - xyz[3 * j + 2];
                if (sd[i] + sd[j] > Math.sqrt(dx * dx + dy * dy + dz * dz)) continue;
                near[2 * nearCount] = i;
                near[2 * nearCount + 1] = j;
                nearCount++;
            }
        }
        System.out.println("\n" + pairs + " 2-step pairs, " + nearCount + " not cleared by the surface distances");
    }

    /** The old way: every particle's whole 2-step neighbourhood, pairs with j &lt;= i dropped. */
    @Benchmark
    public long neighbourhoods() {
        long sum = 0;
        for (int i = 0; i < n; i++) {
            int m = topo.neighbourhood(i, 2, false, nbr);
            for (int q = 0; q < m; q++) if (nbr[q] > i) sum += nbr[q];
        }
        return sum;
    }

    @Benchmark
    public int pairList() {
        return topo.buildPairs(2, false);
    }

    @Benchmark
    public double outsideLengthGridWalk() {
        double sum = 0;
        for (int k = 0; k < nearCount; k++) {
            int a = 3 * near[2 * k], b = 3 * near[2 * k + 1];
            sum += boundary.outsideLength(xyz[a], xyz[a + 1], xyz[a + 2], xyz[b], xyz[b + 1], xyz[b + 2]);
        }
        return sum;
    }

    /** The old way: the same formula over firstHit (BVH for segments longer than 16 grid cells). */
    @Benchmark
    public double outsideLengthFirstHit() {
        double sum = 0;
        for (int k = 0; k < nearCount; k++) {
            int a = 3 * near[2 * k], b = 3 * near[2 * k + 1];
            if (boundary.firstHit(xyz[a], xyz[a + 1], xyz[a + 2], xyz[b], xyz[b + 1], xyz[b + 2], hit) < 0) continue;
            double tExit = hit[0];
            double tEnter = boundary.firstHit(xyz[b], xyz[b + 1], xyz[b + 2], xyz[a], xyz[a + 1], xyz[a + 2], hit) < 0 ? 0 : hit[0];
            double dx = xyz[b] - xyz[a], dy = xyz[b + 1] - xyz[a + 1], dz = xyz[b + 2] - xyz[a + 2];
            sum += Math.max(0, 1 - tExit - tEnter) * Math.sqrt(dx * dx + dy * dy + dz * dz);
        }
        return sum;
    }
}
