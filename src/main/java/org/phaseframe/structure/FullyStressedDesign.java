package org.phaseframe.structure;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.phaseframe.geom.Progress;

/**
 * Catalogue sizing by iterated fully stressed design, the procedure the thesis describes for the
 * Beijing Watercube (Arup's optimisation of its 22,000 members): analyse, give every member group
 * the lightest catalogue section whose EN 1993-1-1 utilisation ({@link MemberChecks}) is at most
 * the target under every ULS result — up-sizing over-utilised groups and down-sizing under-used
 * ones — and repeat, because the forces of an indeterminate frame follow its stiffness.
 *
 * <p><b>Cycling guard.</b> Every design is remembered; when a design recurs the iteration has
 * entered a cycle, and from then on groups may only grow (each group takes the largest section it
 * had in the cycle), which ends the iteration monotonically.
 *
 * <p><b>Deflection limit.</b> If the largest displacement magnitude over the SLS combinations (over
 * the load cases when there are none) exceeds the limit, the groups whose next larger section
 * reduces that displacement most per kilogram — virtual-work sensitivity {@code −Σ N n L/E ·
 * Δ(1/A)} with the unit load along the critical displacement — are up-sized until the linear
 * prediction meets the limit; then stress sizing resumes with up-sizing only. Both loops are bounded.
 *
 * <p>SI units (the checks use f_y in Pa). Every analysis is a full factorisation of the frame
 * (the symbolic phase is done once). Not thread-safe; deterministic. With a {@link Progress}, it
 * reports the iterations run of {@code maxIterations} and stops soon after the progress says so
 * ({@link java.util.concurrent.CancellationException}), also inside an iteration's factorisation.
 */
public final class FullyStressedDesign {

    /**
     * Settings.
     *
     * @param targetUtilisation largest utilisation accepted (1.0 = the full resistance)
     * @param deflectionLimit   largest SLS displacement magnitude (m), or +∞ for none (e.g. span/250)
     * @param maxIterations     bound on analyses
     * @param groupOf           member → design group (members of a group share a section), or null
     *                          for one group per member; hidden members are ignored
     */
    public record Options(double targetUtilisation, double deflectionLimit, int maxIterations, int[] groupOf) {
        public Options {
            if (!(targetUtilisation > 0)) throw new IllegalArgumentException("targetUtilisation must be positive");
            if (!(deflectionLimit > 0)) throw new IllegalArgumentException("deflectionLimit must be positive (or infinite)");
            if (maxIterations < 1) throw new IllegalArgumentException("maxIterations must be at least 1");
        }

        public static Options stressOnly() { return new Options(1.0, Double.POSITIVE_INFINITY, 100, null); }

        public Options withDeflectionLimit(double limit) { return new Options(targetUtilisation, limit, maxIterations, groupOf); }
    }

    /**
     * The sized design.
     *
     * @param frame           the input frame with the chosen sections (and their areas)
     * @param sections        section per member (hidden members keep the lightest)
     * @param analysis        the analysis of the final design
     * @param mass            its mass (kg)
     * @param maxDisplacement largest SLS displacement magnitude (m)
     * @param maxUtilisation  largest ULS utilisation
     * @param iterations      analyses run
     * @param converged       true when the design satisfies the target and the deflection limit and
     *                        no group wants to change
     * @param cycled          true when the cycling guard switched to up-sizing only
     * @param note            how it ended, one line
     */
    public record Result(Frame frame, ChsSection[] sections, AnalysisResult analysis, double mass, double maxDisplacement,
                         double maxUtilisation, int iterations, boolean converged, boolean cycled, String note) {}

    private FullyStressedDesign() {}

    /** Sizes {@code frame} from the lightest section in every group. */
    public static Result size(Frame frame, SectionCatalogue catalogue, List<LoadCase> cases, List<Combination> combinations,
                              Options options) throws UnstableFrameException, InvalidFrameException {
        return size(frame, catalogue, cases, combinations, options, Progress.NONE);
    }

    /**
     * As {@link #size(Frame, SectionCatalogue, List, List, Options)}, reporting the iterations done of
     * {@code options.maxIterations()} (an iteration's analysis in between) and stopping when
     * {@code progress} says so.
     *
     * @throws java.util.concurrent.CancellationException when {@code progress} returns false
     */
    public static Result size(Frame frame, SectionCatalogue catalogue, List<LoadCase> cases, List<Combination> combinations,
                              Options options, Progress progress) throws UnstableFrameException, InvalidFrameException {
        int m = frame.memberCount();
        int[] groupOf = options.groupOf();
        if (groupOf == null) {
            groupOf = new int[m];
            for (int e = 0; e < m; e++) groupOf[e] = e;
        }
        if (groupOf.length != m) throw new IllegalArgumentException("groupOf needs one entry per member");
        int ng = 0;
        for (int g : groupOf) ng = Math.max(ng, g + 1);
        int[][] members = groupMembers(groupOf, ng, frame);
        int[] design = new int[ng];          // catalogue index per group
        int[] floor = new int[ng];           // lower bound (cycling guard / deflection up-sizing)
        long iterations = options.maxIterations();
        Analysis analysis = new Analysis(frame, StiffnessSystem.defaultThreads(), progress.within(0, 0, iterations));
        Set<String> seen = new HashSet<>();
        List<int[]> history = new ArrayList<>();
        boolean cycled = false, converged = false;
        String note = "iteration limit reached";
        int it = 0;
        AnalysisResult r = null;
        Frame sized = null;
        while (it < options.maxIterations()) {
            it++;
            sized = frame.withSections(sections(design, groupOf, catalogue, m));
            r = analysis.run(sized, cases, combinations, progress.within(it - 1, it, iterations));
            List<CaseResult> uls = limitState(r, Combination.LimitState.ULS);
            int[] next = new int[ng];
            boolean inadequate = false;
            for (int g = 0; g < ng; g++) {
                int want = lightestAdequate(members[g], uls, frame, catalogue, options.targetUtilisation());
                if (want >= catalogue.size()) {
                    inadequate = true;
                    want = catalogue.size() - 1;
                }
                next[g] = Math.max(floor[g], want);
            }
            if (Arrays.equals(next, design)) {
                if (inadequate) {
                    note = "the largest catalogue section is not enough for some group";
                    break;
                }
                double disp = maxDisplacement(r);
                if (disp <= options.deflectionLimit()) {
                    converged = true;
                    note = cycled ? "converged (after the cycling guard switched to up-sizing only)" : "converged";
                    break;
                }
                // Deflection: up-size the most effective groups.
                int[] up = deflectionStep(analysis, sized, r, design, members, catalogue, options.deflectionLimit());
                if (up == null) {
                    note = "deflection limit not reachable with the catalogue";
                    break;
                }
                for (int g = 0; g < ng; g++) floor[g] = Math.max(floor[g], up[g]);
                design = up;
                continue;
            }
            String key = Arrays.toString(next);
            if (!seen.add(key) && !cycled) {
                cycled = true;
                // Take, per group, the largest section seen since the design first occurred.
                int first = 0;
                for (int h = 0; h < history.size(); h++) if (Arrays.toString(history.get(h)).equals(key)) first = h;
                for (int h = first; h < history.size(); h++) for (int g = 0; g < ng; g++) floor[g] = Math.max(floor[g], history.get(h)[g]);
                for (int g = 0; g < ng; g++) next[g] = Math.max(next[g], floor[g]);
            }
            if (cycled) for (int g = 0; g < ng; g++) floor[g] = Math.max(floor[g], next[g]);
            history.add(next.clone());
            design = next;
        }
        ChsSection[] chosen = new ChsSection[m];
        for (int e = 0; e < m; e++) chosen[e] = sized.section(e);
        return new Result(sized, chosen, r, sized.mass(), maxDisplacement(r), r.maxUtilisation(), it, converged, cycled, note);
    }

    private static int[][] groupMembers(int[] groupOf, int ng, Frame frame) {
        int[] count = new int[ng];
        for (int e = 0; e < groupOf.length; e++) if (!frame.hidden(e)) count[groupOf[e]]++;
        int[][] out = new int[ng][];
        for (int g = 0; g < ng; g++) out[g] = new int[count[g]];
        int[] fill = new int[ng];
        for (int e = 0; e < groupOf.length; e++) if (!frame.hidden(e)) out[groupOf[e]][fill[groupOf[e]]++] = e;
        return out;
    }

    private static ChsSection[] sections(int[] design, int[] groupOf, SectionCatalogue catalogue, int m) {
        ChsSection[] s = new ChsSection[m];
        for (int e = 0; e < m; e++) s[e] = catalogue.get(Math.min(design[groupOf[e]], catalogue.size() - 1));
        return s;
    }

    private static List<CaseResult> limitState(AnalysisResult r, Combination.LimitState ls) {
        if (r.combinations().isEmpty()) return r.cases();
        List<CaseResult> out = new ArrayList<>();
        for (CaseResult c : r.combinations()) if (c.limitState() == ls) out.add(c);
        return out.isEmpty() && ls == Combination.LimitState.SLS ? r.cases() : out;
    }

    private static double maxDisplacement(AnalysisResult r) {
        if (r == null) return Double.NaN;
        double d = 0;
        for (CaseResult c : limitState(r, Combination.LimitState.SLS)) d = Math.max(d, c.maxDisplacement());
        return d;
    }

    /** Lightest catalogue index adequate for every member of the group (size() if none is). */
    static int lightestAdequate(int[] members, List<CaseResult> uls, Frame frame, SectionCatalogue cat, double target) {
        double[] tension = new double[members.length], compression = new double[members.length];
        for (int i = 0; i < members.length; i++) {
            for (CaseResult c : uls) {
                double n = c.axialForces()[members[i]];
                tension[i] = Math.max(tension[i], n);
                compression[i] = Math.max(compression[i], -n);
            }
        }
        Material mat = frame.material();
        for (int s = 0; s < cat.size(); s++) {
            ChsSection sec = cat.get(s);
            double nt = target * MemberChecks.tensionResistance(sec.area(), mat.yieldStrength());
            boolean ok = true;
            for (int i = 0; i < members.length && ok; i++) {
                if (tension[i] > nt) ok = false;
                else if (compression[i] > 0 && compression[i] > target * MemberChecks.compressionResistance(sec, frame.length(members[i]), mat)) ok = false;
            }
            if (ok) return s;
        }
        return cat.size();
    }

    /**
     * One deflection step: the design with the most effective groups up-sized one catalogue step
     * until the virtual-work prediction meets the limit; null when no group can grow.
     */
    private static int[] deflectionStep(Analysis analysis, Frame sized, AnalysisResult r, int[] design, int[][] members,
                                        SectionCatalogue cat, double limit) {
        CaseResult worst = null;
        for (CaseResult c : limitState(r, Combination.LimitState.SLS)) if (worst == null || c.maxDisplacement() > worst.maxDisplacement()) worst = c;
        int node = worst.maxDisplacementNode();
        int nn = sized.nodeCount(), m = sized.memberCount();
        double[] unit = new double[3 * nn], v = new double[3 * nn], nv = new double[m];
        double mag = worst.maxDisplacement();
        for (int a = 0; a < 3; a++) unit[3 * node + a] = worst.displacements()[3 * node + a] / mag;
        // The system holds the factor of the last run (the sized design).
        analysis.system().solve(unit, v);
        analysis.system().axialForces(v, sized.areas(), nv);
        double youngs = sized.material().youngsModulus();
        int ng = design.length;
        double[] gain = new double[ng], cost = new double[ng];
        Integer[] order = new Integer[ng];
        for (int g = 0; g < ng; g++) {
            order[g] = g;
            if (design[g] + 1 >= cat.size()) {
                gain[g] = 0;
                cost[g] = 1;
                continue;
            }
            double a0 = cat.get(design[g]).area(), a1 = cat.get(design[g] + 1).area();
            for (int e : members[g]) {
                double l = sized.length(e);
                gain[g] += worst.axialForces()[e] * nv[e] * l / youngs * (1 / a0 - 1 / a1);
                cost[g] += sized.material().density() * l * (a1 - a0);
            }
        }
        Arrays.sort(order, (x, y) -> Double.compare(gain[y] / Math.max(cost[y], 1e-300), gain[x] / Math.max(cost[x], 1e-300)));
        int[] next = design.clone();
        double predicted = mag;
        boolean any = false;
        for (int g : order) {
            if (gain[g] <= 0) break;
            next[g]++;
            any = true;
            predicted -= gain[g];
            if (predicted <= limit) break;
        }
        return any ? next : null;
    }
}
