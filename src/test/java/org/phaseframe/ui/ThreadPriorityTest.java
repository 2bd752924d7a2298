package org.phaseframe.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;

class ThreadPriorityTest {

    /** The nice value of the calling thread, from /proc/thread-self/stat (field 19). */
    private static int niceOfThisThread() throws Exception {
        String st = Files.readString(Path.of("/proc/thread-self/stat"));
        return Integer.parseInt(st.substring(st.lastIndexOf(')') + 2).split(" ")[16]);
    }

    @Test
    void lowersOnlyTheCallingThread() throws Exception {
        assumeTrue(Files.exists(Path.of("/proc/thread-self/stat")), "Linux /proc needed");
        int before = niceOfThisThread();
        int target = Math.min(19, before + 7);
        AtomicReference<Object> seen = new AtomicReference<>();
        Thread t = new Thread(() -> {
            try {
                String why = ThreadPriority.lowerCurrentThread(target);
                seen.set(why != null ? why : niceOfThisThread());
            } catch (Exception e) {
                seen.set(e);
            }
        });
        t.start();
        t.join();
        assertEquals(target, seen.get(), "the thread's own nice value");
        assertEquals(before, niceOfThisThread(), "other threads keep theirs");
    }

    @Test
    void rejectsValuesOutsideTheNiceRange() {
        assertThrows(IllegalArgumentException.class, () -> ThreadPriority.lowerCurrentThread(20));
        assertThrows(IllegalArgumentException.class, () -> ThreadPriority.lowerCurrentThread(-1));
    }

    @Test
    void theGuiDefaultIsBackgroundPriority() {
        assumeTrue(System.getProperty("phaseframe.simulationNice") == null);
        assertEquals(10, SimDriver.SIMULATION_NICE);
    }
}
