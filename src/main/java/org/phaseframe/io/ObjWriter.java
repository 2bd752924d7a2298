package org.phaseframe.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Locale;
import org.phaseframe.mesh.Mesh;

/**
 * Writes a triangle mesh as Wavefront OBJ ({@code v} and {@code f} lines, 1-based indices), with
 * coordinates in shortest round-trip form so reading back gives the same doubles. Stateless.
 */
public final class ObjWriter {

    private ObjWriter() {}

    /** The OBJ text of {@code mesh}, headed by {@code comment} lines (each prefixed with "# "). */
    public static String toText(Mesh mesh, String... comment) {
        StringBuilder b = new StringBuilder();
        for (String c : comment) b.append("# ").append(c).append('\n');
        double[] xyz = mesh.xyz();
        for (int v = 0; v < mesh.vertexCount(); v++) {
            b.append("v ").append(num(xyz[3 * v])).append(' ').append(num(xyz[3 * v + 1])).append(' ').append(num(xyz[3 * v + 2])).append('\n');
        }
        int[] t = mesh.triangles();
        for (int f = 0; f < mesh.faceCount(); f++) {
            b.append("f ").append(t[3 * f] + 1).append(' ').append(t[3 * f + 1] + 1).append(' ').append(t[3 * f + 2] + 1).append('\n');
        }
        return b.toString();
    }

    /** Writes {@code mesh} to {@code file} atomically. */
    public static void write(Mesh mesh, Path file, String... comment) throws IOException {
        AtomicFiles.write(file, toText(mesh, comment).getBytes(StandardCharsets.UTF_8));
    }

    static String num(double d) {
        if (d == Math.rint(d) && Math.abs(d) < 1e15) return String.format(Locale.ROOT, "%d", (long) d);
        return Double.toString(d);
    }

}
