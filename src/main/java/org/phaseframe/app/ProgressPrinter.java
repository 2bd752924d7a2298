package org.phaseframe.app;

import java.io.PrintStream;
import org.phaseframe.geom.Progress;

/** Prints progress of a long run on stderr at most once a second. Never cancels. */
final class ProgressPrinter implements Progress {

    private final PrintStream err;
    private final String label;
    private long last = System.nanoTime();
    private boolean printed;

    ProgressPrinter(PrintStream err, String label) {
        this.err = err;
        this.label = label;
    }

    @Override
    public boolean update(long done, long total) {
        long now = System.nanoTime();
        if (now - last >= 1_000_000_000L) {
            last = now;
            printed = true;
            err.printf("%s %d/%d (%.0f%%)%n", label, done, total, total > 0 ? 100.0 * done / total : 0.0);
        }
        return true;
    }

    /** Ends the progress report. */
    void done() {
        if (printed) err.println(label + " done");
    }
}
