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

    public static String toText(Particles p) {
        StringBuilder b = new StringBuilder(48 * p.size() + 16);
        b.append("x,y,z,fixed\n");
        for (int i = 0; i < p.size(); i++) {
            b.append(p.x[i]).append(',').append(p.y[i]).append(',').append(p.z[i]).append(',').append(p.fixed[i] ? '1' : '0').append('\n');
        }
        return b.toString();
    }

    public static void write(Particles p, Path file) throws IOException {
        AtomicFiles.write(file, toText(p).getBytes(StandardCharsets.UTF_8));
    }
}
