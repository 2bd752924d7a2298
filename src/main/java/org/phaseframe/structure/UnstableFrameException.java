package org.phaseframe.structure;

import java.util.List;

/**
 * The frame is not stable: a mechanism or an unrestrained rigid-body mode, so the linear analysis
 * has no unique answer. Thrown before any result is produced — never a silent wrong answer.
 *
 * <p>{@link #nodeIds()} lists every node found free to move (ascending ids); {@link #reasons()}
 * gives one line per kind of problem ("nodes 3, 9: connected only through hidden members");
 * {@link #getMessage()} is the single-line summary the command line prints.
 */
public final class UnstableFrameException extends Exception {

    private final int[] nodeIds;
    private final List<String> reasons;

    public UnstableFrameException(int[] nodeIds, List<String> reasons) {
        super("frame is unstable: " + String.join("; ", reasons));
        if (reasons.isEmpty()) throw new IllegalArgumentException("at least one reason is required");
        this.nodeIds = nodeIds.clone();
        this.reasons = List.copyOf(reasons);
    }

    /** Ids of the nodes found free to move, ascending (a copy). */
    public int[] nodeIds() { return nodeIds.clone(); }

    /** One line per kind of problem, each naming its nodes. */
    public List<String> reasons() { return reasons; }

    /** Formats "node 3" or "nodes 3, 4, 7" (at most {@code limit} ids, then "and N more"). */
    static String nodeList(int[] ids, int limit) {
        StringBuilder b = new StringBuilder(ids.length == 1 ? "node " : "nodes ");
        for (int i = 0; i < ids.length && i < limit; i++) {
            if (i > 0) b.append(", ");
            b.append(ids[i]);
        }
        if (ids.length > limit) b.append(" and ").append(ids.length - limit).append(" more");
        return b.toString();
    }
}
