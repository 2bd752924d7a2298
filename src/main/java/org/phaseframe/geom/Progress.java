package org.phaseframe.geom;

/**
 * Progress and cancellation for long operations (imports, runs, builds): the operation calls
 * {@link #update} now and then; returning false asks it to stop at the next safe point. The CLI
 * prints progress on stderr, the GUI shows a bar with a cancel button.
 */
@FunctionalInterface
public interface Progress {

    /** Ignores progress and never cancels. */
    Progress NONE = (done, total) -> true;

    /**
     * @param done  work done so far (the operation's own unit, e.g. steps)
     * @param total work in all, or -1 if unknown
     * @return false to cancel
     */
    boolean update(long done, long total);
}
