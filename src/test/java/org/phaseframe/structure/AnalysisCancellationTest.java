package org.phaseframe.structure;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CancellationException;
import org.junit.jupiter.api.Test;
import org.phaseframe.geom.Progress;
import org.phaseframe.sim.Rng;

/**
 * Cancellation of the analysis (the GUI's Analyse): a progress that says stop ends the factorisation
 * part way with {@link CancellationException}, on one thread and on two; a progress that never stops
 * changes no bit of the factor, the displacements or the forces; a cancelled {@link Analysis} runs
 * again to the same bits; sizing stops between and inside its iterations.
 */
class AnalysisCancellationTest {

    private static final long SEED = 20261213L;

    /** An 8 × 8 × 6-cell octet block (≈ 2,000 nodes, ≈ 6,000 unknowns), supported at z = 0. */
    private static Frame block() {
        return Lattices.octetBlock(8, 8, 6, 1.0, 1e-3, Material.S355);
    }

    /** Self-weight and a case of seeded random nodal loads (N), with a ULS and an SLS combination. */
    private static List<LoadCase> cases(Frame f) {
        Rng rng = new Rng(SEED);
        List<LoadCase.NodalLoad> loads = new ArrayList<>();
        for (int i = 0; i < f.nodeCount(); i += 7) {
            loads.add(new LoadCase.NodalLoad(f.nodeId(i), 1e3 * rng.nextSigned(), 1e3 * rng.nextSigned(), -1e3 * rng.nextDouble()));
        }
        return List.of(new LoadCase("G", true, List.of(), List.of()), LoadCase.ofNodalLoads("Q", loads));
    }

    private static List<Combination> combinations() {
        return List.of(new Combination("ULS", Combination.LimitState.ULS, Map.of("G", 1.35, "Q", 1.5)),
                new Combination("SLS", Combination.LimitState.SLS, Map.of("G", 1.0, "Q", 1.0)));
    }

    /** Counts its calls, remembers the last (done, total) and says stop from call {@code stopAt} on (never if ≤ 0). */
    private static final class Counting implements Progress {
        final int stopAt;
        int calls, callsAfterStop;
        long lastDone = -1, lastTotal = -1;
        boolean stopped;

        Counting(int stopAt) { this.stopAt = stopAt; }

        @Override
        public boolean update(long done, long total) {
            if (stopped) callsAfterStop++;
            calls++;
            lastDone = done;
            lastTotal = total;
            if (stopAt > 0 && calls >= stopAt) stopped = true;
            return !stopped;
        }
    }

    private static long[] bits(double[] a) {
        long[] b = new long[a.length];
        for (int i = 0; i < a.length; i++) b[i] = Double.doubleToRawLongBits(a[i]);
        return b;
    }

    @Test
    void aCancelledFactorisationStopsPartWayOnOneThread() throws Exception {
        StiffnessSystem sys = new StiffnessSystem(block(), 1);
        sys.assemble(block().areas());
        Counting all = new Counting(0);
        sys.factor(all);
        // The factorisation asks often enough to stop in the middle: at least a handful of checks.
        assertTrue(all.calls >= 5, "checks during a full factorisation: " + all.calls);
        assertEquals(sys.unknowns(), all.lastDone, "the last report is every column");
        assertEquals(sys.unknowns(), all.lastTotal, "the total is the unknowns");

        Counting stop = new Counting(3);
        assertThrows(CancellationException.class, () -> sys.factor(stop));
        assertEquals(3, stop.calls, "no more checks once it said stop");
        assertTrue(stop.lastDone < sys.unknowns(), "stopped part way: " + stop.lastDone + " of " + sys.unknowns() + " columns");
        double[] f = new double[3 * block().nodeCount()], u = new double[f.length];
        assertThrows(IllegalStateException.class, () -> sys.solve(f, u), "a cancelled factor cannot be solved with");
    }

    @Test
    void aCancelledFactorisationStopsOnTwoThreads() throws Exception {
        Frame frame = block();
        StiffnessSystem sys = new StiffnessSystem(frame, 2);
        sys.assemble(frame.areas());
        Counting stop = new Counting(2);
        assertThrows(CancellationException.class, () -> sys.factor(stop));
        assertEquals(2, stop.calls, "no more checks once it said stop");
        // The system is still usable: factored again it matches the one-thread factor bit for bit.
        sys.assemble(frame.areas());
        sys.factor();
        StiffnessSystem one = new StiffnessSystem(frame, 1);
        one.assemble(frame.areas());
        one.factor();
        double[] f = new double[3 * frame.nodeCount()], u2 = new double[f.length], u1 = new double[f.length];
        cases(frame).get(1).loadVector(frame, frame.areas(), f);
        sys.solve(f, u2);
        one.solve(f, u1);
        assertArrayEquals(bits(u1), bits(u2), "the same factor after a cancelled one");
    }

    @Test
    void anUncancelledProgressChangesNoBit() throws Exception {
        Frame frame = block();
        for (int threads = 1; threads <= 2; threads++) {
            AnalysisResult plain = new Analysis(frame, threads).run(cases(frame), combinations());
            Counting watch = new Counting(0);
            Analysis a = new Analysis(frame, threads, watch);
            AnalysisResult watched = a.run(cases(frame), combinations(), watch);
            assertTrue(watch.calls > 5, "the progress was asked: " + watch.calls);
            assertEquals(a.system().unknowns() + 2L, watch.lastDone, "factor columns, then one per load case");
            assertSame(plain, watched, "threads " + threads);
        }
    }

    @Test
    void aCancelledAnalysisRunsAgainToTheSameBits() throws Exception {
        Frame frame = block();
        Analysis a = new Analysis(frame, 1);
        // Stop once a quarter of the unknowns are factored.
        long quarter = a.system().unknowns() / 4;
        long[] seen = {0};
        Progress stopLate = (done, total) -> {
            seen[0] = Math.max(seen[0], done);
            return done < quarter;
        };
        assertThrows(CancellationException.class, () -> a.run(cases(frame), combinations(), stopLate));
        assertTrue(seen[0] >= quarter && seen[0] < a.system().unknowns(), "stopped in the factorisation: " + seen[0]);
        assertSame(new Analysis(frame, 1).run(cases(frame), combinations()), a.run(cases(frame), combinations()), "rerun");
    }

    private static SectionCatalogue catalogue() {
        List<ChsSection> s = new ArrayList<>();
        double[][] dt = {{33.7, 3.2}, {48.3, 3.2}, {76.1, 4}, {114.3, 5}, {168.3, 8}, {273, 12.5}};
        for (double[] d : dt) s.add(ChsSection.fromDimensions("CHS " + d[0] + "x" + d[1], d[0] / 1000, d[1] / 1000, 7850, 1));
        return new SectionCatalogue(s);
    }

    @Test
    void sizingStopsWhenAsked() throws Exception {
        Frame frame = Lattices.octetBlock(4, 4, 3, 1.0, 1e-3, Material.S355);
        Counting stop = new Counting(4);
        assertThrows(CancellationException.class, () -> FullyStressedDesign.size(frame, catalogue(), cases(frame),
                combinations(), FullyStressedDesign.Options.stressOnly(), stop));
        assertEquals(4, stop.calls, "no more checks once it said stop");
        Counting watch = new Counting(0);
        FullyStressedDesign.Result watched = FullyStressedDesign.size(frame, catalogue(), cases(frame), combinations(),
                FullyStressedDesign.Options.stressOnly(), watch);
        FullyStressedDesign.Result plain = FullyStressedDesign.size(frame, catalogue(), cases(frame), combinations(),
                FullyStressedDesign.Options.stressOnly());
        assertEquals(plain.iterations(), watched.iterations(), "iterations");
        assertEquals(plain.mass(), watched.mass(), 0.0, "the same design");
        assertSame(plain.analysis(), watched.analysis(), "the final analysis");
    }

    /** Bit-for-bit equality of displacements, axial forces and reactions of every case and combination. */
    private static void assertSame(AnalysisResult expected, AnalysisResult actual, String what) {
        List<CaseResult> e = new ArrayList<>(expected.cases()), a = new ArrayList<>(actual.cases());
        e.addAll(expected.combinations());
        a.addAll(actual.combinations());
        assertEquals(e.size(), a.size(), what + ": results");
        for (int k = 0; k < e.size(); k++) {
            String n = what + ", " + e.get(k).name();
            assertArrayEquals(bits(e.get(k).displacements()), bits(a.get(k).displacements()), n + ": displacements");
            assertArrayEquals(bits(e.get(k).axialForces()), bits(a.get(k).axialForces()), n + ": axial forces");
            assertArrayEquals(bits(e.get(k).reactions()), bits(a.get(k).reactions()), n + ": reactions");
        }
    }
}
