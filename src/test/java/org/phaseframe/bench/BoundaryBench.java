package org.phaseframe.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.infra.Blackhole;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.geom.Aabb;
import org.phaseframe.geom.Tolerances;

/**
 * Boundary query throughput on one thread. Each invocation runs a batch of {@value #BATCH}
 * precomputed queries, so the figures are queries per second.
 *
 * <ul>
 *   <li>{@code firstHitGasStep}: segments starting inside the volume, length 1 % of the bbox
 *       diagonal, random direction (a typical gas step).</li>
 *   <li>{@code firstHitGasStepSorted}: the same segments in Morton order of their start points
 *       (spatially coherent, as a sorted particle array would give).</li>
 *   <li>{@code firstHitLong}: segments between two uniform random points of the (10 % enlarged)
 *       bounding box.</li>
 *   <li>{@code bounceGasStep}: the recursive bounce on gas-step segments of 1 % and of 10 % of the
 *       diagonal (the 10 % ones bounce far more often).</li>
 *   <li>{@code contains}: uniform random points of the bounding box.</li>
 * </ul>
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
public class BoundaryBench {

    static final int BATCH = 4096;

    @Param({"hammer"})
    public String mesh;

    Boundary b;
    double[] gas, gasSorted, gas10, lng, pts;
    final double[] out = new double[4];
    final double[] p1 = new double[3], p2 = new double[3];
    boolean[] hit;

    @Setup
    public void setup() throws IOException {
        List<double[]> v = new ArrayList<>();
        List<int[]> f = new ArrayList<>();
        for (String line : Files.readAllLines(Path.of("resources", "meshes", mesh + ".obj"))) {
            String[] t = line.trim().split("\\s+");
            if (t[0].equals("v")) {
                v.add(new double[] {Double.parseDouble(t[1]), Double.parseDouble(t[2]), Double.parseDouble(t[3])});
            } else if (t[0].equals("f")) {
                int[] idx = new int[t.length - 1];
                for (int i = 1; i < t.length; i++) idx[i - 1] = Integer.parseInt(t[i].split("/")[0]) - 1;
                for (int i = 1; i + 1 < idx.length; i++) f.add(new int[] {idx[0], idx[i], idx[i + 1]});
            }
        }
        double[] xyz = new double[3 * v.size()];
        for (int i = 0; i < v.size(); i++) System.arraycopy(v.get(i), 0, xyz, 3 * i, 3);
        int[] tri = new int[3 * f.size()];
        for (int i = 0; i < f.size(); i++) System.arraycopy(f.get(i), 0, tri, 3 * i, 3);
        Aabb box = Aabb.of(xyz);
        b = Boundary.build(xyz, tri, Tolerances.forBounds(box));
        hit = new boolean[b.faceCount()];
        SplittableRandom rnd = new SplittableRandom(7L);
        double diag = box.diagonal();
        gas = new double[6 * BATCH];
        gas10 = new double[6 * BATCH];
        lng = new double[6 * BATCH];
        pts = new double[3 * BATCH];
        for (int i = 0; i < BATCH; i++) {
            double[] p = inside(box, rnd);
            double[] d = unit(rnd);
            for (int k = 0; k < 3; k++) {
                gas[6 * i + k] = p[k];
                gas[6 * i + 3 + k] = p[k] + 0.01 * diag * d[k];
                gas10[6 * i + k] = p[k];
                gas10[6 * i + 3 + k] = p[k] + 0.10 * diag * d[k];
            }
            double[] a = random(box, 0.1, rnd), c = random(box, 0.1, rnd);
            System.arraycopy(a, 0, lng, 6 * i, 3);
            System.arraycopy(c, 0, lng, 6 * i + 3, 3);
            System.arraycopy(random(box, 0, rnd), 0, pts, 3 * i, 3);
        }
        gasSorted = mortonSorted(gas, box);
    }

    /** The segments reordered by the Morton code of their start points (as a spatially sorted particle array would be). */
    private static double[] mortonSorted(double[] seg, Aabb box) {
        int n = seg.length / 6;
        long[] key = new long[n];
        double[] lo = {box.minX(), box.minY(), box.minZ()}, hi = {box.maxX(), box.maxY(), box.maxZ()};
        for (int i = 0; i < n; i++) {
            long code = 0;
            int[] c = new int[3];
            for (int k = 0; k < 3; k++) {
                double u = (seg[6 * i + k] - lo[k]) / (hi[k] - lo[k]);
                c[k] = (int) Math.max(0, Math.min(1023, u * 1024));
            }
            for (int bit = 9; bit >= 0; bit--) {
                for (int k = 0; k < 3; k++) code = code << 1 | ((c[k] >> bit) & 1);
            }
            key[i] = code << 20 | i; // n < 2^20
        }
        java.util.Arrays.sort(key);
        double[] out = new double[seg.length];
        for (int i = 0; i < n; i++) System.arraycopy(seg, 6 * (int) (key[i] & 0xfffff), out, 6 * i, 6);
        return out;
    }

    private double[] inside(Aabb box, SplittableRandom rnd) {
        while (true) {
            double[] p = random(box, 0, rnd);
            if (b.contains(p[0], p[1], p[2])) return p;
        }
    }

    private static double[] random(Aabb box, double m, SplittableRandom rnd) {
        double[] lo = {box.minX(), box.minY(), box.minZ()}, hi = {box.maxX(), box.maxY(), box.maxZ()};
        double[] p = new double[3];
        for (int k = 0; k < 3; k++) {
            double e = hi[k] - lo[k];
            p[k] = lo[k] - m * e + rnd.nextDouble() * e * (1 + 2 * m);
        }
        return p;
    }

    private static double[] unit(SplittableRandom rnd) {
        while (true) {
            double x = 2 * rnd.nextDouble() - 1, y = 2 * rnd.nextDouble() - 1, z = 2 * rnd.nextDouble() - 1;
            double l = x * x + y * y + z * z;
            if (l > 1e-4 && l <= 1) {
                l = Math.sqrt(l);
                return new double[] {x / l, y / l, z / l};
            }
        }
    }

    private int firstHits(double[] s) {
        int acc = 0;
        for (int i = 0; i < BATCH; i++) {
            int o = 6 * i;
            acc += b.firstHit(s[o], s[o + 1], s[o + 2], s[o + 3], s[o + 4], s[o + 5], out);
        }
        return acc;
    }

    private int bounces(double[] s) {
        int acc = 0;
        for (int i = 0; i < BATCH; i++) {
            int o = 6 * i;
            p1[0] = s[o];
            p1[1] = s[o + 1];
            p1[2] = s[o + 2];
            p2[0] = s[o + 3];
            p2[1] = s[o + 4];
            p2[2] = s[o + 5];
            acc += b.bounce(p1, p2, hit);
        }
        return acc;
    }

    @Benchmark
    @OperationsPerInvocation(BATCH)
    public int firstHitGasStep() { return firstHits(gas); }

    @Benchmark
    @OperationsPerInvocation(BATCH)
    public int firstHitGasStepSorted() { return firstHits(gasSorted); }

    @Benchmark
    @OperationsPerInvocation(BATCH)
    public int firstHitLong() { return firstHits(lng); }

    @Benchmark
    @OperationsPerInvocation(BATCH)
    public int bounceGasStep() { return bounces(gas); }

    @Benchmark
    @OperationsPerInvocation(BATCH)
    public int bounceGasStep10() { return bounces(gas10); }

    @Benchmark
    @OperationsPerInvocation(BATCH)
    public void contains(Blackhole bh) {
        for (int i = 0; i < BATCH; i++) bh.consume(b.contains(pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]));
    }
}
