package org.phaseframe.ui;

import com.sun.jna.Library;
import com.sun.jna.Native;

/**
 * Lowers the scheduling priority of the calling thread, so that the GUI's simulation thread yields
 * the cores to the viewport's drawing and the panel whenever they need them, and takes all the rest.
 *
 * <p>On software OpenGL a 5,000-particle liquid frame costs about 50–60 ms of CPU to draw; on a
 * 2-core machine the simulation thread, at the same priority, takes half of whatever the drawing
 * threads would use, and the view falls to about 12 frames/s. At a lower priority (Linux nice 10:
 * weight 110 against 1,024) the drawing threads get the cores first and the simulation runs in the
 * time they leave; with a still camera the viewport draws only for new snapshots, so the simulation
 * then has the machine. The headless engine is not affected: only the GUI calls this.
 *
 * <p>Linux: {@code setpriority(PRIO_PROCESS, gettid(), nice)} through JNA, which on Linux applies to
 * the one thread (see setpriority(2), "the nice value is a per-thread attribute"). Raising the nice
 * value needs no privilege. Elsewhere {@link Thread#setPriority} with the lowest priority (which
 * Windows honours). Never throws: failure is returned as a one-line reason.
 */
final class ThreadPriority {

    private ThreadPriority() {}

    /** The libc calls used (Linux, glibc 2.30 or later for gettid). */
    interface LibC extends Library {
        int gettid();

        int setpriority(int which, int who, int prio);

        int getpriority(int which, int who);
    }

    private static final int PRIO_PROCESS = 0;

    /**
     * Gives the calling thread the nice value {@code nice} (0..19; higher is lower priority).
     *
     * @return null when applied, else a one-line reason (e.g. the platform's library is missing)
     */
    static String lowerCurrentThread(int nice) {
        if (nice < 0 || nice > 19) throw new IllegalArgumentException("nice value must be in 0..19, got " + nice);
        Thread.currentThread().setPriority(Thread.MIN_PRIORITY);
        if (!System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT).contains("linux")) return null;
        try {
            LibC c = Native.load("c", LibC.class);
            int tid = c.gettid();
            if (c.setpriority(PRIO_PROCESS, tid, nice) != 0) return "setpriority failed (errno " + Native.getLastError() + ")";
            return null;
        } catch (LinkageError | RuntimeException e) {
            return "could not lower the simulation thread's priority: " + e.getMessage();
        }
    }
}
