package org.phaseframe.structure;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.phaseframe.geom.Progress;

/**
 * Linear static analysis of a pin-jointed frame by the direct stiffness method: load cases solved
 * with one sparse factorisation, combinations by superposition, envelopes, EN 1993-1-1
 * utilisations and the mass.
 *
 * <p>Construction runs the node {@link StabilityCheck} and the symbolic phase (pattern, ordering);
 * {@link #run} assembles, factors (with the pivot test for mechanisms), solves every case and
 * verifies each solve's backward error. One {@code Analysis} can be run many times with different
 * areas (sizing loops). Not thread-safe.
 *
 * <p>Units: unit-agnostic for displacements and forces (consistent units in, the same out);
 * self-weight uses g = 9.81 m/s² and member checks use Pa, so a frame using them must be SI.
 *
 * <p>Failure: {@link UnstableFrameException} for mechanisms (by node), {@link InvalidFrameException}
 * for bad load cases or combinations (unknown names, non-finite values).
 *
 * <p>Cancellation: the overloads taking a {@link Progress} (the GUI's Analyse; the CLI passes none)
 * report how far they are and throw {@link java.util.concurrent.CancellationException} soon after it
 * says stop, also in the middle of the factorisation ({@link StiffnessSystem}); the results of a run
 * that is not cancelled are bit for bit those of the plain methods. After a cancelled run the
 * {@code Analysis} can be run again.
 */
public final class Analysis {

    private final Frame frame;
    private final StiffnessSystem system;

    /** Checks stability node by node and prepares the solver, using {@link StiffnessSystem#defaultThreads()}. */
    public Analysis(Frame frame) throws UnstableFrameException { this(frame, StiffnessSystem.defaultThreads()); }

    public Analysis(Frame frame, int threads) throws UnstableFrameException { this(frame, threads, Progress.NONE); }

    /**
     * As {@link #Analysis(Frame, int)}, reporting the symbolic phases to {@code progress} and
     * stopping between them when it says so.
     *
     * @throws java.util.concurrent.CancellationException when {@code progress} returns false
     */
    public Analysis(Frame frame, int threads, Progress progress) throws UnstableFrameException {
        StabilityCheck.check(frame);
        progress.check(0, 3);
        this.frame = frame;
        this.system = new StiffnessSystem(frame, threads, progress);
    }

    /** One-shot analysis with the frame's own areas. */
    public static AnalysisResult analyse(Frame frame, List<LoadCase> cases, List<Combination> combinations)
            throws UnstableFrameException, InvalidFrameException {
        return new Analysis(frame).run(cases, combinations);
    }

    public Frame frame() { return frame; }

    public StiffnessSystem system() { return system; }

    /** Runs with the frame's own areas and sections. */
    public AnalysisResult run(List<LoadCase> cases, List<Combination> combinations) throws UnstableFrameException, InvalidFrameException {
        return run(frame, cases, combinations, Progress.NONE);
    }

    /** As {@link #run(List, List)}, with progress and cancellation as {@link #run(Frame, List, List, Progress)}. */
    public AnalysisResult run(List<LoadCase> cases, List<Combination> combinations, Progress progress)
            throws UnstableFrameException, InvalidFrameException {
        return run(frame, cases, combinations, progress);
    }

    /**
     * Runs with the areas and sections of {@code sized}, a frame of the same topology (e.g. from
     * {@link Frame#withAreas} or {@link Frame#withSections}).
     */
    public AnalysisResult run(Frame sized, List<LoadCase> cases, List<Combination> combinations)
            throws UnstableFrameException, InvalidFrameException {
        return run(sized, cases, combinations, Progress.NONE);
    }

    /**
     * As {@link #run(Frame, List, List)}, reporting to {@code progress} the unknowns factored, then
     * one more per load case solved, of {@code unknowns + cases}, and stopping soon after it says so
     * (during the assembly, the factorisation and the solves).
     *
     * @throws java.util.concurrent.CancellationException when {@code progress} returns false
     */
    public AnalysisResult run(Frame sized, List<LoadCase> cases, List<Combination> combinations, Progress progress)
            throws UnstableFrameException, InvalidFrameException {
        if (sized.memberCount() != frame.memberCount() || sized.nodeCount() != frame.nodeCount()) {
            throw new IllegalArgumentException("the sized frame must have the analysed frame's topology");
        }
        List<String> problems = new ArrayList<>();
        Set<String> names = new HashSet<>();
        for (LoadCase c : cases) {
            if (!names.add(c.name())) problems.add("load case " + c.name() + ": name used twice");
            c.validate(sized, problems);
        }
        for (Combination c : combinations) {
            if (!names.add(c.name())) problems.add("combination " + c.name() + ": name used twice (by a case or combination)");
            c.validate(cases, problems);
        }
        if (cases.isEmpty()) problems.add("no load cases");
        if (!problems.isEmpty()) throw new InvalidFrameException(problems);

        int n = frame.nodeCount(), m = frame.memberCount();
        double[] areas = sized.areas();
        long nu = system.unknowns(), total = nu + cases.size();
        system.assemble(areas, progress.within(0, 0, total));
        system.factor(progress.within(0, nu, total));
        double[] res = new double[2 * m];
        MemberChecks.resistances(sized, res);
        List<CaseResult> caseResults = new ArrayList<>();
        double[] f = new double[3 * n];
        for (LoadCase c : cases) {
            c.loadVector(sized, areas, f);
            double[] u = new double[3 * n], axial = new double[m], reactions = new double[3 * n];
            long k = nu + caseResults.size();
            system.solve(f, u, progress.within(k, k + 1, total));
            progress.check(k + 1, total);
            system.axialForces(u, areas, axial);
            system.reactions(f, axial, reactions);
            caseResults.add(result(c.name(), null, u, axial, reactions, res));
        }
        List<CaseResult> comboResults = new ArrayList<>();
        for (Combination c : combinations) {
            double[] u = new double[3 * n], axial = new double[m], reactions = new double[3 * n];
            for (Map.Entry<String, Double> e : c.factors().entrySet()) {
                CaseResult r = null;
                for (CaseResult cr : caseResults) if (cr.name().equals(e.getKey())) r = cr;
                double k = e.getValue();
                for (int i = 0; i < 3 * n; i++) {
                    u[i] += k * r.displacements()[i];
                    reactions[i] += k * r.reactions()[i];
                }
                for (int i = 0; i < m; i++) axial[i] += k * r.axialForces()[i];
            }
            comboResults.add(result(c.name(), c.limitState(), u, axial, reactions, res));
        }
        List<CaseResult> over = comboResults.isEmpty() ? caseResults : comboResults;
        Envelope env = envelope(over, m);
        double maxUtil = 0;
        for (CaseResult r : over) if (r.limitState() != Combination.LimitState.SLS) maxUtil = Math.max(maxUtil, r.maxUtilisation());
        return new AnalysisResult(caseResults, comboResults, env, sized.mass(areas), maxUtil, warnings(sized));
    }

    private CaseResult result(String name, Combination.LimitState ls, double[] u, double[] axial, double[] reactions, double[] res) {
        double[] md = CaseResult.maxDisplacement(u);
        double[] util = new double[axial.length];
        double maxU = MemberChecks.utilisation(axial, res, util);
        return new CaseResult(name, ls, u, axial, reactions, md[0], (int) md[1], util, maxU);
    }

    private static Envelope envelope(List<CaseResult> over, int m) {
        double[] mx = new double[m], mn = new double[m], mu = new double[m];
        java.util.Arrays.fill(mx, -Double.MAX_VALUE);
        java.util.Arrays.fill(mn, Double.MAX_VALUE);
        double best = -1;
        String of = null;
        int node = -1;
        List<String> names = new ArrayList<>();
        for (CaseResult r : over) {
            names.add(r.name());
            for (int e = 0; e < m; e++) {
                mx[e] = Math.max(mx[e], r.axialForces()[e]);
                mn[e] = Math.min(mn[e], r.axialForces()[e]);
                if (r.limitState() != Combination.LimitState.SLS) mu[e] = Math.max(mu[e], r.utilisation()[e]);
            }
            if (r.maxDisplacement() > best) {
                best = r.maxDisplacement();
                of = r.name();
                node = r.maxDisplacementNode();
            }
        }
        return new Envelope(names, mx, mn, mu, Math.max(best, 0), of, node);
    }

    private static List<String> warnings(Frame f) {
        List<String> w = new ArrayList<>();
        int areaOnly = 0;
        for (int e = 0; e < f.memberCount(); e++) {
            if (f.hidden(e)) continue;
            ChsSection s = f.section(e);
            if (s == null) {
                areaOnly++;
                continue;
            }
            if (Math.abs(f.area(e) - s.area()) > 0.01 * s.area()) {
                w.add("member " + f.memberId(e) + ": area " + f.area(e) + " m² differs from " + s.designation() + " ("
                        + s.area() + " m²); the analysis uses the area, the checks the section");
            }
            if (s.compressionClass() == 4) w.add("member " + f.memberId(e) + ": " + s.designation() + " is class 4; checked with gross properties");
        }
        if (areaOnly > 0) w.add(areaOnly + " visible member(s) have no catalogue section: checked for yield only, not buckling");
        return w;
    }
}
