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
        return new Pruned(without(frame, alive), ids(removed));
    }

    /**
     * Removes the nodes that make the frame a mechanism, round by round: each round factorises the
     * stiffness ({@link Analysis}, which runs {@link StabilityCheck} and the pivot test of {@link
     * SparseCholesky}) and removes the nodes it reports, with their members; a removal can leave a
     * neighbour loose or flat, which the next round finds. Meant for generated frames, where a few
     * particles end up hinged to the rest (for example a cluster held across a concave boundary whose
     * members the adapted Delaunay hid); a frame whose mechanism involves more than {@code
     * maxRemovedFraction} of its nodes (missing supports, say) is left to the caller.
     *
     * @param maxRounds          factorisations at most (≥ 1)
     * @param maxRemovedFraction largest share of the nodes that may be removed, in (0, 1)
     * @return the stable frame and the ids of the nodes removed (in removal order); the frame itself
     *         when it is stable
     * @throws UnstableFrameException when the frame is still unstable after {@code maxRounds}, or
     *                                removing the reported nodes would exceed the share (the last report)
     * @throws InvalidFrameException  when nothing supported is left
     */
    public static Pruned removeMechanisms(Frame frame, int maxRounds, double maxRemovedFraction)
            throws UnstableFrameException, InvalidFrameException {
        if (maxRounds < 1) throw new IllegalArgumentException("maxRounds must be at least 1, got " + maxRounds);
        if (!(maxRemovedFraction > 0 && maxRemovedFraction < 1)) throw new IllegalArgumentException("maxRemovedFraction must be in (0, 1), got " + maxRemovedFraction);
        int limit = (int) Math.floor(maxRemovedFraction * frame.nodeCount());
        List<Integer> removed = new ArrayList<>();
        Frame f = frame;
        for (int round = 1; ; round++) {
            try {
                StiffnessSystem system = new Analysis(f, 1).system();
                system.assemble(f.areas());
                system.factor();
                return new Pruned(f, ids(removed));
            } catch (UnstableFrameException e) {
                int[] bad = e.nodeIds();
                if (round >= maxRounds || removed.size() + bad.length > limit) throw e;
                java.util.Map<Integer, Integer> index = new java.util.HashMap<>();
                for (int i = 0; i < f.nodeCount(); i++) index.put(f.nodeId(i), i);
                boolean[] alive = new boolean[f.nodeCount()];
                java.util.Arrays.fill(alive, true);
                for (int id : bad) {
                    Integer i = index.get(id);
                    if (i == null) throw e; // a report about a node the frame does not have: leave it to the caller
                    alive[i] = false;
                    removed.add(id);
                }
                f = without(f, alive);
            }
        }
    }

    private static int[] ids(List<Integer> list) {
        int[] ids = new int[list.size()];
        for (int k = 0; k < ids.length; k++) ids[k] = list.get(k);
        return ids;
    }

    /** The frame with only the {@code alive} nodes, the members between them and the faces on them. */
    private static Frame without(Frame frame, boolean[] alive) throws InvalidFrameException {
        int n = frame.nodeCount();
        Frame.Builder bld = Frame.builder(frame.material());
        int[] index = new int[n];
        for (int i = 0; i < n; i++) {
            index[i] = -1;
            if (!alive[i]) continue;
            index[i] = bld.node(frame.nodeId(i), frame.coordinate(i, 0), frame.coordinate(i, 1), frame.coordinate(i, 2),
                    frame.supported(i, 0), frame.supported(i, 1), frame.supported(i, 2));
        }
        for (int e = 0; e < frame.memberCount(); e++) {
            int a = frame.start(e), c = frame.end(e);
            if (alive[a] && alive[c]) bld.member(frame.memberId(e), index[a], index[c], frame.area(e), frame.section(e), frame.hidden(e));
        }
        for (int f = 0; f < frame.faceCount(); f++) {
            int a = frame.faceNode(f, 0), c = frame.faceNode(f, 1), d = frame.faceNode(f, 2);
            if (alive[a] && alive[c] && alive[d]) bld.face(frame.faceId(f), index[a], index[c], index[d]);
        }
        return bld.build();
    }
}
