package org.phaseframe.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.phaseframe.mesh.PolygonSoup;
import org.phaseframe.structure.Frame;

/**
 * Reads support positions from an OBJ file of points: every {@code v} line is one support (faces,
 * lines and other statements are allowed and ignored; a file of {@code v} lines alone is the usual
 * form). Parsing is {@link ObjReader}'s points mode, so problems are the same one-line,
 * file-and-line messages. Stateless, thread-safe.
 */
public final class SupportsReader {

    private SupportsReader() {}

    /**
     * Support points: point {@code i} at {@code xyz[3i..3i+2]} (m), read from line {@code line[i]}.
     * Arrays owned by the record.
     */
    public record Points(String source, double[] xyz, int[] line) {
        public int count() { return line.length; }
    }

    /** Reads {@code file}; at least one vertex is required. */
    public static Points read(Path file) throws BadInputException {
        PolygonSoup s = ObjReader.readPoints(file);
        return new Points(s.source(), s.xyz(), s.vertexLine());
    }

    /** Parses OBJ text held in {@code bytes}; {@code source} names it in messages. */
    public static Points parse(String source, byte[] bytes) throws BadInputException {
        PolygonSoup s = ObjReader.parsePoints(source, bytes);
        return new Points(s.source(), s.xyz(), s.vertexLine());
    }

    /**
     * The index of the frame node nearest each point. O(points × nodes).
     *
     * @param maxDistance a point farther than this (m) from every node is a problem
     * @throws BadInputException one line per point with no node within {@code maxDistance}, naming
     *                           its file line and the distance to the nearest node
     */
    public static int[] nearestNodes(Frame frame, Points points, double maxDistance) throws BadInputException {
        int[] out = new int[points.count()];
        List<String> problems = new ArrayList<>();
        for (int p = 0; p < points.count(); p++) {
            double best = Double.MAX_VALUE;
            int node = -1;
            for (int i = 0; i < frame.nodeCount(); i++) {
                double dx = frame.coordinate(i, 0) - points.xyz()[3 * p], dy = frame.coordinate(i, 1) - points.xyz()[3 * p + 1];
                double dz = frame.coordinate(i, 2) - points.xyz()[3 * p + 2];
                double d = dx * dx + dy * dy + dz * dz;
                if (d < best) {
                    best = d;
                    node = i;
                }
            }
            out[p] = node;
            if (node < 0 || Math.sqrt(best) > maxDistance) {
                problems.add(String.format(Locale.ROOT, "%s:%d: support point is %.6g m from the nearest frame node (at most %.6g allowed)",
                        points.source(), points.line()[p], node < 0 ? Double.POSITIVE_INFINITY : Math.sqrt(best), maxDistance));
            }
        }
        if (!problems.isEmpty()) throw new BadInputException(problems);
        return out;
    }
}
