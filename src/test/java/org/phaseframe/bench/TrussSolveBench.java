package org.phaseframe.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.phaseframe.geom.Progress;
import org.phaseframe.structure.Analysis;
import org.phaseframe.structure.AnalysisResult;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.Lattices;
import org.phaseframe.structure.LoadCase;
import org.phaseframe.structure.Material;
import org.phaseframe.structure.StiffnessSystem;

/**
 * Linear static analysis of a generated octet-truss block supported on its base face
 * (13 × 13 × 13 cells: 9,842 nodes, 54,756 members, 28,431 unknowns), run as
 * {@code bench/run TrussSolveBench -f 1 -wi 2 -i 3}. Figures: docs/benchmarks-structure.md.
 *
 * <ul>
 * <li>{@code analyse}: the whole analysis from a frame — stability check, pattern, nested
 *     dissection, symbolic and numeric factorisation, two load cases (self-weight and top loads).
 * <li>{@code refactorAndSolve}: numeric phase only (what a sizing loop repeats): assemble, factor,
 *     one solve.
 * <li>{@code refactorAndSolveWatched}: the same with a {@link Progress} like the GUI's (a volatile
 *     read per check, never cancelling): what the cancellation checks cost.
 * </ul>
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class TrussSolveBench {

    @Param({"13"})
    public int cells;

    @Param({"1", "2"})
    public int threads;

    private Frame frame;
    private List<LoadCase> cases;
    private StiffnessSystem system;
    private double[] f, u;

    @Setup(Level.Trial)
    public void setUp() {
        frame = Lattices.octetBlock(cells, cells, cells, 1.0, 1e-3, Material.S355);
        List<LoadCase.NodalLoad> top = new ArrayList<>();
        double zmax = frame.bounds().maxZ();
        for (int i = 0; i < frame.nodeCount(); i++) if (frame.coordinate(i, 2) == zmax) top.add(new LoadCase.NodalLoad(i, 500, 0, -2000));
        cases = List.of(new LoadCase("G", true, List.of(), List.of()), LoadCase.ofNodalLoads("Q", top));
        system = new StiffnessSystem(frame, threads);
        f = new double[3 * frame.nodeCount()];
        u = new double[3 * frame.nodeCount()];
        cases.get(1).loadVector(frame, frame.areas(), f);
    }

    @Benchmark
    public AnalysisResult analyse() throws Exception {
        return new Analysis(frame, threads).run(cases, List.of());
    }

    private volatile boolean cancelled;
    private long checks;
    private final Progress watch = (done, total) -> {
        checks++;
        return !cancelled;
    };

    @Benchmark
    public double[] refactorAndSolveWatched() throws Exception {
        system.assemble(frame.areas(), watch);
        system.factor(watch);
        system.solve(f, u, watch);
        return u;
    }

    @Benchmark
    public double[] refactorAndSolve() throws Exception {
        system.assemble(frame.areas());
        system.factor();
        system.solve(f, u);
        return u;
    }
}
