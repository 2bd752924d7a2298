package org.phaseframe.structure;

import java.util.ArrayList;
import java.util.List;

/**
 * Removes nodes that a designer would not accept as joints: unsupported nodes whose visible members
 * (with their supported axes) brace them only weakly out of a plane or off a line. {@link
 * StabilityCheck} rejects exact mechanisms (its threshold is a round-off tolerance, about 0.06°);
 * a node held by three members a degree or two out of plane passes it, yet deflects by orders of
 * magnitude more than its neighbours and would govern a deflection-limited sizing by itself. Such
 * nodes arise where the adapted Delaunay hides members through a concave boundary.
 *
 * <p>The bracing of a node is {@code det(M) / (tr M / 3)³} with {@code M = Σ d dᵀ} over its unit
 * visible member directions and its supported axes (the measure of {@link StabilityCheck}): 1 for
 * three orthogonal members, about {@code 3.4 sin²θ} for three members with one θ out of the plane
 * of the other two. Nodes below {@code minBracing} are removed with their members, repeatedly (a
 * removal can weaken a neighbour), and faces touching them are dropped. Stateless; O(nodes +
 * members) per round, at most as many rounds as nodes.
 *
 * <p>{@link #stabilise} ends the mechanisms that no node shows by itself (a cluster hinged to the
 * rest): it braces each mechanism mode where the caller's {@link BraceTest} admits a brace, and
 * removes the nodes carrying the mode where not.
 */
public final class WeakNodes {

    /** Default design threshold of the bracing: about a 3° out-of-plane angle. */
    public static final double DEFAULT_MIN_BRACING = 1e-2;

    /** The frame without its weak nodes, and the ids of the nodes removed (ascending removal rounds). */
    public record Pruned(Frame frame, int[] removedNodeIds) {}

    private WeakNodes() {}

    /** The bracing of every node (1 for fully supported nodes), over its visible members. */
    public static double[] bracing(Frame frame) {
        boolean[] alive = new boolean[frame.nodeCount()];
        java.util.Arrays.fill(alive, true);
        return bracing(frame, alive);
    }

    private static double[] bracing(Frame frame, boolean[] alive) {
        double[] mm = StabilityCheck.directionMatrices(frame, alive);
        double[] out = new double[frame.nodeCount()];
        for (int i = 0; i < out.length; i++) {
            if (frame.supported(i, 0) && frame.supported(i, 1) && frame.supported(i, 2)) {
                out[i] = 1;
                continue;
            }
            double det = StabilityCheck.det3(mm, 9 * i), tr3 = StabilityCheck.trace3(mm, 9 * i);
            out[i] = tr3 > 0 ? Math.max(0, det) / (tr3 * tr3 * tr3) : 0;
        }
        return out;
    }

    /**
     * Removes the weak nodes.
     *
     * @param minBracing design threshold in (0, 1), e.g. {@link #DEFAULT_MIN_BRACING}
     * @throws IllegalArgumentException for a threshold outside (0, 1)
     * @throws InvalidFrameException    when nothing supported is left
     */
    public static Pruned prune(Frame frame, double minBracing) throws InvalidFrameException {
        if (!(minBracing > 0 && minBracing < 1)) throw new IllegalArgumentException("minBracing must be in (0, 1), got " + minBracing);
        int n = frame.nodeCount();
        boolean[] alive = new boolean[n];
        java.util.Arrays.fill(alive, true);
        List<Integer> removed = new ArrayList<>();
        for (int round = 0; round < n; round++) {
            double[] b = bracing(frame, alive);
            boolean any = false;
            for (int i = 0; i < n; i++) {
                if (alive[i] && b[i] < minBracing) {
                    alive[i] = false;
                    removed.add(frame.nodeId(i));
                    any = true;
                }
            }
            if (!any) break;
        }
        if (removed.isEmpty()) return new Pruned(frame, new int[0]);
        return new Pruned(rebuilt(frame, alive, new int[0]), ids(removed));
    }

    /**
     * Decides whether a brace may join two nodes (by node id), e.g. whether the segment between them
     * stays inside the volume the frame fills. Called for candidate braces only, best first.
     */
    @FunctionalInterface
    public interface BraceTest {
        boolean admissible(int nodeIdA, int nodeIdB);
    }

    /**
     * Which braces {@link #stabilise} may add: members between two nodes at most {@code maxLength}
     * apart (frame length unit, m in a fill) that no member joins yet and that {@code test} admits.
     * {@link #NONE} adds none (mechanisms are only removed).
     */
    public record Bracing(double maxLength, BraceTest test) {
        public static final Bracing NONE = new Bracing(0, (a, b) -> false);

        public Bracing {
            if (!(maxLength >= 0)) throw new IllegalArgumentException("maxLength must be ≥ 0, got " + maxLength);
            if (test == null) throw new IllegalArgumentException("test is required");
        }
    }

    /**
     * A stable frame and how it was made stable.
     *
     * @param frame          the stable frame (the input itself when it was stable)
     * @param removedNodeIds the ids of the nodes removed, in removal order
     * @param addedBraces    the braces added, as node-id pairs {@code [a0, b0, a1, b1, …]} in the
     *                       order added; in the frame they are visible members with ids above every
     *                       original member id
     */
    public record Stabilised(Frame frame, int[] removedNodeIds, int[] addedBraces) {
        /** Number of braces added. */
        public int braceCount() { return addedBraces.length / 2; }
    }

    /**
     * Smallest relative elongation, {@code |d · (u_b − u_a)|} over the largest displacement of a
     * mode, for a brace to count as restraining that mode (dimensionless): a brace across a hinge
     * at a tenth of the largest motion's lever arm gives 0.1.
     */
    public static final double MIN_BRACE_ELONGATION = 1e-2;

    /** Candidate braces tested against the {@link BraceTest} per mode at most, best first. */
    static final int MAX_BRACE_TESTS = 4096;

    /**
     * Makes a frame whose mechanism no single node shows stable, round by round; each round runs
     * the node check {@link StabilityCheck} and factorises the stiffness ({@link
     * StiffnessSystem#mechanismModes}):
     * <ul>
     * <li>each mechanism mode the factorisation finds gets a brace where it can: among the node
     * pairs at most {@code bracing.maxLength()} apart and not yet joined, the one with the largest
     * {@code e² / L} (e the mode's elongation of the pair, {@code d · (u_b − u_a)} with d the unit
     * direction, over the mode's largest displacement; L its length: the stiffness the brace adds to
     * the mode) with e at least {@link #MIN_BRACE_ELONGATION}, that {@code bracing.test()} admits.
     * The later modes are first reduced by the earlier braces (eliminated so that the braces chosen
     * do not stretch them), so each brace takes one dimension off the null space. A brace takes the
     * area and section of the largest visible member at either end. Bracing keeps every node;</li>
     * <li>when no mode can be braced, the nodes that carry the first mode (displacement above {@link
     * StructuralTolerances#MODE_NODE_RELATIVE} of its largest) are removed with their members, which
     * ends that mode; when the node check fails (a node loose, or flat after a removal), the nodes it
     * reports are removed.</li>
     * </ul>
     * Meant for generated frames, where a cluster of particles ends up hinged to the rest across a
     * concave boundary whose members the adapted Delaunay hid. A frame that needs more than {@code
     * maxShare} of its nodes removed, or more than {@code maxShare} of its member count in braces, is
     * left to the caller; so is a rigid-body mode (missing supports), which no brace stretches. Cost per round: a factorisation, a back-substitution per mode and a pass over the
     * node pairs within {@code maxLength} per mode; deterministic.
     *
     * @param maxRounds factorisations at most (≥ 1)
     * @param maxShare  largest share of the nodes that may be removed, and of the member count that
     *                  may be added as braces, in (0, 1)
     * @param bracing   the braces allowed; {@link Bracing#NONE} to only remove nodes
     * @throws UnstableFrameException when the frame is still unstable after {@code maxRounds}, or
     *                                the removals or braces would exceed the share (the last report
     *                                by node)
     * @throws InvalidFrameException  when nothing supported is left
     */
    public static Stabilised stabilise(Frame frame, int maxRounds, double maxShare, Bracing bracing)
            throws UnstableFrameException, InvalidFrameException {
        if (maxRounds < 1) throw new IllegalArgumentException("maxRounds must be at least 1, got " + maxRounds);
        if (!(maxShare > 0 && maxShare < 1)) throw new IllegalArgumentException("maxShare must be in (0, 1), got " + maxShare);
        if (bracing == null) throw new IllegalArgumentException("bracing is required (Bracing.NONE for none)");
        int limit = (int) Math.floor(maxShare * frame.nodeCount());
        int braceLimit = (int) Math.floor(maxShare * frame.memberCount());
        List<Integer> removed = new ArrayList<>();
        List<Integer> braces = new ArrayList<>();
        Frame f = frame;
        for (int round = 1; ; round++) {
            int[] bad;
            UnstableFrameException problem;
            try {
                StiffnessSystem system = new Analysis(f, 1).system();
                system.assemble(f.areas());
                double[][] modes = system.mechanismModes();
                if (modes.length == 0) return new Stabilised(f, ids(removed), ids(braces));
                try {
                    system.factor(); // the same deficient pivots: the report by node
                    throw new IllegalStateException("mechanism modes found but the factorisation reports none");
                } catch (UnstableFrameException e) {
                    problem = e;
                }
                if (round >= maxRounds) throw problem;
                int[] pairs = braces(f, modes, bracing);
                if (pairs.length > 0) {
                    if (braces.size() / 2 + pairs.length / 2 > braceLimit) throw problem;
                    for (int p : pairs) braces.add(f.nodeId(p));
                    f = rebuilt(f, null, pairs);
                    continue;
                }
                bad = carriers(f, modes[0]);
            } catch (UnstableFrameException e) { // the node check
                problem = e;
                if (round >= maxRounds) throw problem;
                bad = problem.nodeIds();
            }
            if (removed.size() + bad.length > limit) throw problem;
            boolean[] alive = new boolean[f.nodeCount()];
            java.util.Arrays.fill(alive, true);
            for (int id : bad) {
                int i = f.nodeIndex(id);
                if (i < 0) throw problem; // a report about a node the frame does not have: leave it to the caller
                alive[i] = false;
                removed.add(id);
            }
            f = rebuilt(f, alive, new int[0]);
        }
    }

    /** Ids of the nodes that move in {@code mode} (above {@link StructuralTolerances#MODE_NODE_RELATIVE} of its largest component), ascending. */
    private static int[] carriers(Frame f, double[] mode) {
        double max = 0;
        for (double v : mode) max = Math.max(max, Math.abs(v));
        List<Integer> out = new ArrayList<>();
        for (int i = 0; i < f.nodeCount(); i++) {
            double m = Math.max(Math.abs(mode[3 * i]), Math.max(Math.abs(mode[3 * i + 1]), Math.abs(mode[3 * i + 2])));
            if (m > StructuralTolerances.MODE_NODE_RELATIVE * max) out.add(f.nodeId(i));
        }
        int[] a = ids(out);
        java.util.Arrays.sort(a);
        return a;
    }

    /**
     * Braces for the modes, as node index pairs (empty when none can be braced). Modes are taken in
     * turn: after mode k's brace (with elongation row g), every later mode u_j becomes {@code u_j −
     * (g·u_j / g·u_k) u_k}, which that brace does not stretch; a mode without an admissible brace is
     * skipped (the next round finds it again).
     */
    private static int[] braces(Frame f, double[][] modes, Bracing bracing) {
        if (!(bracing.maxLength() > 0)) return new int[0];
        int n = f.nodeCount();
        double[] xyz = f.xyzArray();
        java.util.Set<Long> joined = new java.util.HashSet<>();
        for (int e = 0; e < f.memberCount(); e++) joined.add(pairKey(f.start(e), f.end(e)));
        org.phaseframe.geom.PointGrid grid = new org.phaseframe.geom.PointGrid(xyz, n);
        double[][] u = new double[modes.length][];
        for (int k = 0; k < modes.length; k++) u[k] = modes[k].clone();
        int[] out = new int[2 * modes.length];
        int count = 0;
        double[] d = new double[3];
        List<double[]> cand = new ArrayList<>();
        for (int k = 0; k < u.length; k++) {
            double[] uk = u[k];
            double max = 0;
            for (double v : uk) max = Math.max(max, Math.abs(v));
            if (!(max > 0)) continue;
            for (int i = 0; i < uk.length; i++) uk[i] /= max;
            // Candidates (score, a, b): the pairs within reach, not joined yet, that the mode stretches.
            cand.clear();
            for (int a = 0; a < n; a++) {
                final int fa = a;
                grid.forEachWithin(xyz[3 * a], xyz[3 * a + 1], xyz[3 * a + 2], bracing.maxLength(), b -> {
                    if (b <= fa || joined.contains(pairKey(fa, b))) return;
                    double l = 0;
                    for (int q = 0; q < 3; q++) l += (xyz[3 * b + q] - xyz[3 * fa + q]) * (xyz[3 * b + q] - xyz[3 * fa + q]);
                    l = Math.sqrt(l);
                    if (!(l > 0)) return;
                    double e = 0;
                    for (int q = 0; q < 3; q++) e += (xyz[3 * b + q] - xyz[3 * fa + q]) / l * (uk[3 * b + q] - uk[3 * fa + q]);
                    if (Math.abs(e) >= MIN_BRACE_ELONGATION) cand.add(new double[] {e * e / l, fa, b});
                });
            }
            cand.sort((x, y) -> x[0] != y[0] ? Double.compare(y[0], x[0]) : x[1] != y[1] ? Double.compare(x[1], y[1]) : Double.compare(x[2], y[2]));
            int pa = -1, pb = -1;
            for (int c = 0; c < cand.size() && c < MAX_BRACE_TESTS; c++) {
                int a = (int) cand.get(c)[1], b = (int) cand.get(c)[2];
                if (bracing.test().admissible(f.nodeId(a), f.nodeId(b))) {
                    pa = a;
                    pb = b;
                    break;
                }
            }
            if (pa < 0) continue;
            out[count++] = pa;
            out[count++] = pb;
            joined.add(pairKey(pa, pb));
            double l = 0;
            for (int q = 0; q < 3; q++) {
                d[q] = xyz[3 * pb + q] - xyz[3 * pa + q];
                l += d[q] * d[q];
            }
            l = Math.sqrt(l);
            double ek = elongation(d, l, uk, pa, pb);
            for (int j = k + 1; j < u.length; j++) {
                double r = elongation(d, l, u[j], pa, pb) / ek;
                for (int i = 0; i < uk.length; i++) u[j][i] -= r * uk[i];
            }
        }
        return java.util.Arrays.copyOf(out, count);
    }

    private static double elongation(double[] d, double l, double[] u, int a, int b) {
        double e = 0;
        for (int q = 0; q < 3; q++) e += d[q] / l * (u[3 * b + q] - u[3 * a + q]);
        return e;
    }

    private static long pairKey(int a, int b) { return ((long) Math.min(a, b) << 32) | Math.max(a, b); }

    private static int[] ids(List<Integer> list) {
        int[] ids = new int[list.size()];
        for (int k = 0; k < ids.length; k++) ids[k] = list.get(k);
        return ids;
    }

    /**
     * The frame with only the {@code alive} nodes (null: all), the members between them and the
     * faces on them, plus visible braces between the node index pairs {@code braces} (ids above
     * every member id; area and section of the largest visible member at either end).
     */
    private static Frame rebuilt(Frame frame, boolean[] alive, int[] braces) throws InvalidFrameException {
        int n = frame.nodeCount();
        Frame.Builder bld = Frame.builder(frame.material());
        int[] index = new int[n];
        for (int i = 0; i < n; i++) {
            index[i] = -1;
            if (alive != null && !alive[i]) continue;
            index[i] = bld.node(frame.nodeId(i), frame.coordinate(i, 0), frame.coordinate(i, 1), frame.coordinate(i, 2),
                    frame.supported(i, 0), frame.supported(i, 1), frame.supported(i, 2));
        }
        int maxId = -1;
        int[] widest = new int[n]; // per node, its visible member of largest area, or -1
        java.util.Arrays.fill(widest, -1);
        for (int e = 0; e < frame.memberCount(); e++) {
            int a = frame.start(e), c = frame.end(e);
            maxId = Math.max(maxId, frame.memberId(e));
            if (!frame.hidden(e)) {
                if (widest[a] < 0 || frame.area(e) > frame.area(widest[a])) widest[a] = e;
                if (widest[c] < 0 || frame.area(e) > frame.area(widest[c])) widest[c] = e;
            }
            if (index[a] >= 0 && index[c] >= 0) bld.member(frame.memberId(e), index[a], index[c], frame.area(e), frame.section(e), frame.hidden(e));
        }
        for (int k = 0; k < braces.length / 2; k++) {
            int a = braces[2 * k], c = braces[2 * k + 1];
            int like = widest[a] < 0 ? widest[c] : widest[c] < 0 || frame.area(widest[a]) >= frame.area(widest[c]) ? widest[a] : widest[c];
            if (like < 0) throw new IllegalArgumentException("brace " + frame.nodeId(a) + "–" + frame.nodeId(c) + ": neither node has a visible member");
            bld.member(maxId + 1 + k, index[a], index[c], frame.area(like), frame.section(like), false);
        }
        for (int f = 0; f < frame.faceCount(); f++) {
            int a = frame.faceNode(f, 0), c = frame.faceNode(f, 1), d = frame.faceNode(f, 2);
            if (index[a] >= 0 && index[c] >= 0 && index[d] >= 0) bld.face(frame.faceId(f), index[a], index[c], index[d]);
        }
        return bld.build();
    }
}
