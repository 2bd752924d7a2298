package org.phaseframe.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.phaseframe.sim.Particles;

/**
 * Writes particles as CSV: a header line {@code x,y,z,fixed}, then one particle per line, coordinates
 * in metres in shortest round-trip form, {@code fixed} as 1 or 0. Atomic. Stateless.
 */
public final class ParticlesCsv {

    private ParticlesCsv() {}

    /**
     * The CSV text; with {@code exact}, fixed particles are written at their exact positions (on the
     * boundary, before the inward offset of the adapted Delaunay), as for every export.
     */
    public static String toText(Particles p, boolean exact) {
        StringBuilder b = new StringBuilder(48 * p.size() + 16);
        b.append("x,y,z,fixed\n");
        for (int i = 0; i < p.size(); i++) {
            boolean e = exact && p.fixed[i];
            b.append(e ? p.ex[i] : p.x[i]).append(',').append(e ? p.ey[i] : p.y[i]).append(',').append(e ? p.ez[i] : p.z[i])
                    .append(',').append(p.fixed[i] ? '1' : '0').append('\n');
        }
        return b.toString();
    }

    public static void write(Particles p, Path file, boolean exact) throws IOException {
        AtomicFiles.write(file, toText(p, exact).getBytes(StandardCharsets.UTF_8));
    }
}
