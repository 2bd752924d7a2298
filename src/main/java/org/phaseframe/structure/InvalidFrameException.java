package org.phaseframe.structure;

import java.util.List;

/**
 * A frame, load or combination that cannot be analysed as given: a non-finite coordinate, a
 * zero-length member, a missing area, no supports, an unknown load-case name. Carries one line per
 * problem, each naming the element ("member 12: zero length (nodes 4 and 7 coincide)"); readers
 * prefix the file name. Checked, so callers decide how to show it.
 */
public final class InvalidFrameException extends Exception {

    private final List<String> problems;

    public InvalidFrameException(List<String> problems) {
        super(problems.isEmpty() ? "invalid frame" : problems.get(0));
        if (problems.isEmpty()) throw new IllegalArgumentException("at least one problem is required");
        this.problems = List.copyOf(problems);
    }

    public InvalidFrameException(String problem) { this(List.of(problem)); }

    /** The problems, one line each, in the order found. */
    public List<String> problems() { return problems; }
}
