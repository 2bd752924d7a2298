package org.phaseframe.ui;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.phaseframe.io.AtomicFiles;

/**
 * Frame export from the GUI. OBJ: the nodes as {@code v} lines (m, exact positions of fixed
 * particles restored) and the members as {@code l} lines (1-based), readable by Rhino. DXF is the
 * single place where {@code io.DxfWriter} (issue 7) will plug in; until it exists the menu item is
 * disabled with {@link #DXF_PENDING} as its tooltip. Stateless.
 */
final class FrameExport {

    static final String DXF_PENDING = "DXF export arrives with io.DxfWriter (issue 7)";

    private FrameExport() {}

    /** Whether DXF export is available (flip when io.DxfWriter lands, and call it in SimDriver.write). */
    static boolean dxfAvailable() { return false; }

    /** OBJ text of {@code n} nodes {@code xyz} and {@code m} members {@code pairs}, headed by comment lines. */
    static String objText(double[] xyz, int n, int[] pairs, int m, String... comments) {
        StringBuilder b = new StringBuilder(40 * n + 16 * m + 64);
        for (String c : comments) b.append("# ").append(c).append('\n');
        for (int i = 0; i < n; i++) {
            b.append("v ").append(xyz[3 * i]).append(' ').append(xyz[3 * i + 1]).append(' ').append(xyz[3 * i + 2]).append('\n');
        }
        for (int k = 0; k < m; k++) b.append("l ").append(pairs[2 * k] + 1).append(' ').append(pairs[2 * k + 1] + 1).append('\n');
        return b.toString();
    }

    /** Writes the OBJ atomically. */
    static void writeObj(Path file, double[] xyz, int n, int[] pairs, int m, String... comments) throws IOException {
        AtomicFiles.write(file, objText(xyz, n, pairs, m, comments).getBytes(StandardCharsets.UTF_8));
    }
}
