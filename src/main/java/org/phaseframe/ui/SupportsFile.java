package org.phaseframe.ui;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.phaseframe.io.BadInputException;

/**
 * Reads a supports file (thesis "Fixed particles": an imported OBJ of points): every {@code v x y z}
 * line is one point (m); faces, lines and other statements are ignored. Problems are collected, one
 * line each with file and line number. Stateless.
 */
final class SupportsFile {

    private SupportsFile() {}

    /** The points, x, y, z per point. */
    static double[] read(Path file) throws BadInputException {
        List<String> lines;
        try {
            lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new BadInputException(file + ": file not found");
        } catch (IOException e) {
            throw new BadInputException(file + ": cannot read (" + e.getMessage() + ")");
        }
        List<String> problems = new ArrayList<>();
        double[] out = new double[3 * 64];
        int n = 0;
        for (int ln = 0; ln < lines.size(); ln++) {
            String s = lines.get(ln).strip();
            if (!s.startsWith("v ") && !s.startsWith("v\t")) continue;
            String[] w = s.substring(1).strip().split("\\s+");
            if (w.length < 3) {
                problems.add(file + ":" + (ln + 1) + ": a vertex needs three coordinates");
                continue;
            }
            try {
                double x = Double.parseDouble(w[0]), y = Double.parseDouble(w[1]), z = Double.parseDouble(w[2]);
                if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(z)) throw new NumberFormatException();
                if (3 * n + 3 > out.length) out = java.util.Arrays.copyOf(out, 2 * out.length);
                out[3 * n] = x;
                out[3 * n + 1] = y;
                out[3 * n + 2] = z;
                n++;
            } catch (NumberFormatException e) {
                problems.add(file + ":" + (ln + 1) + ": not three finite numbers: " + s);
            }
        }
        if (!problems.isEmpty()) throw new BadInputException(problems.size() > 20 ? problems.subList(0, 20) : problems);
        if (n == 0) throw new BadInputException(file + ": no points (v lines) found");
        return java.util.Arrays.copyOf(out, 3 * n);
    }
}
