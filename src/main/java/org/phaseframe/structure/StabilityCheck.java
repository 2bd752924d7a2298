package org.phaseframe.structure;

import java.util.ArrayList;
import java.util.List;

/**
 * Node-by-node stability test run before factorisation: every node that is not fixed on all three
 * axes must be held in three independent directions by its visible members together with its
 * supported axes. Finds, by node id, nodes joined to no member, nodes joined only through hidden
 * members, and nodes whose members (and supports) lie in a plane or on a line. Global mechanisms
 * that no single node shows (a cube of six bars) are found by the pivot test of {@link
 * SparseCholesky}. Stateless; O(nodes + members).
 */
public final class StabilityCheck {

    private StabilityCheck() {}

    /** @throws UnstableFrameException listing the nodes found, one reason per kind */
    public static void check(Frame frame) throws UnstableFrameException {
        int n = frame.nodeCount();
        double[] mm = directionMatrices(frame, null);
        int[] visible = new int[n], hiddenOnly = new int[n];
        for (int e = 0; e < frame.memberCount(); e++) {
            int a = frame.start(e), b = frame.end(e);
            if (frame.hidden(e)) {
                hiddenOnly[a]++;
                hiddenOnly[b]++;
            } else {
                visible[a]++;
                visible[b]++;
            }
        }
        List<Integer> loose = new ArrayList<>(), hiddenNodes = new ArrayList<>(), flat = new ArrayList<>();
        double tol = frame.tolerances().coplanarRelative();
        for (int i = 0; i < n; i++) {
            int fixed = 0;
            for (int a = 0; a < 3; a++) if (frame.supported(i, a)) fixed++;
            if (fixed == 3) continue;
            if (visible[i] == 0) {
                if (hiddenOnly[i] > 0) hiddenNodes.add(frame.nodeId(i)); else loose.add(frame.nodeId(i));
                continue;
            }
            double det = det3(mm, 9 * i), tr3 = trace3(mm, 9 * i);
            if (!(det > tol * tr3 * tr3 * tr3)) flat.add(frame.nodeId(i));
        }
        List<String> reasons = new ArrayList<>();
        List<Integer> all = new ArrayList<>();
        if (!loose.isEmpty()) {
            reasons.add(UnstableFrameException.nodeList(ids(loose), 20) + ": not joined to any member and not fully supported");
            all.addAll(loose);
        }
        if (!hiddenNodes.isEmpty()) {
            reasons.add(UnstableFrameException.nodeList(ids(hiddenNodes), 20) + ": joined only through hidden members");
            all.addAll(hiddenNodes);
        }
        if (!flat.isEmpty()) {
            reasons.add(UnstableFrameException.nodeList(ids(flat), 20)
                    + ": fewer than three non-coplanar members (with supports), free to move out of their plane");
            all.addAll(flat);
        }
        if (!reasons.isEmpty()) {
            int[] sorted = ids(all);
            java.util.Arrays.sort(sorted);
            throw new UnstableFrameException(sorted, reasons);
        }
    }

    private static int[] ids(List<Integer> l) {
        int[] a = new int[l.size()];
        for (int i = 0; i < a.length; i++) a[i] = l.get(i);
        java.util.Arrays.sort(a);
        return a;
    }

    /**
     * Per node, the 3×3 matrix {@code Σ d dᵀ} over the unit directions d of its visible members
     * (between {@code alive} nodes; null for all), plus 1 on the diagonal of each supported axis,
     * row-major at {@code 9·node}: the bracing measure of this check and of {@link WeakNodes}.
     */
    static double[] directionMatrices(Frame frame, boolean[] alive) {
        double[] mm = new double[9 * frame.nodeCount()];
        double[] d = new double[3];
        for (int e = 0; e < frame.memberCount(); e++) {
            int a = frame.start(e), b = frame.end(e);
            if (frame.hidden(e) || alive != null && (!alive[a] || !alive[b])) continue;
            double l = frame.length(e);
            for (int q = 0; q < 3; q++) d[q] = (frame.coordinate(b, q) - frame.coordinate(a, q)) / l;
            for (int r = 0; r < 3; r++) for (int c = 0; c < 3; c++) {
                mm[9 * a + 3 * r + c] += d[r] * d[c];
                mm[9 * b + 3 * r + c] += d[r] * d[c];
            }
        }
        for (int i = 0; i < frame.nodeCount(); i++) {
            for (int ax = 0; ax < 3; ax++) if (frame.supported(i, ax)) mm[9 * i + 4 * ax] += 1.0;
        }
        return mm;
    }

    /** Determinant of the 3×3 matrix at {@code m[o..o+9)}. */
    static double det3(double[] m, int o) {
        return m[o] * (m[o + 4] * m[o + 8] - m[o + 5] * m[o + 7])
                - m[o + 1] * (m[o + 3] * m[o + 8] - m[o + 5] * m[o + 6])
                + m[o + 2] * (m[o + 3] * m[o + 7] - m[o + 4] * m[o + 6]);
    }

    /** A third of the trace of the 3×3 matrix at {@code m[o..o+9)}. */
    static double trace3(double[] m, int o) { return (m[o] + m[o + 4] + m[o + 8]) / 3; }
}
