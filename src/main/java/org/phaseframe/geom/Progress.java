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

    /**
     * Reports {@code done} of {@code total} and stops the operation if asked: the one cancellation
     * point every long operation uses (imports, boundary builds, analyses, sizing).
     *
     * @throws java.util.concurrent.CancellationException when {@link #update} returns false
     */
    default void check(long done, long total) {
        if (!update(done, total)) throw new java.util.concurrent.CancellationException("cancelled");
    }

    /**
     * This progress seen by a part of the operation that covers {@code [from, to]} of {@code total}:
     * the part's own {@code (done, partTotal)} is reported as {@code from + ⌊(to − from) · done /
     * partTotal⌋} of {@code total} ({@code from} while the part's total is unknown). Cancellation
     * passes through unchanged.
     */
    default Progress within(long from, long to, long total) {
        Progress outer = this;
        return (done, partTotal) -> outer.update(
                partTotal > 0 ? from + (long) Math.floor((double) (to - from) * Math.max(0, Math.min(done, partTotal)) / partTotal) : from,
                total);
    }
}
