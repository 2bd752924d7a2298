package org.phaseframe.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.phaseframe.structure.ChsSection;
import org.phaseframe.structure.Frame;

/**
 * Writes a frame as Wavefront OBJ, in one of two forms.
 *
 * <p><b>Lines</b> (the default): one {@code v} per node in node order (so OBJ vertex {@code k} is
 * node index {@code k − 1}), then for each member layer of {@link FrameLayers} that has members a
 * {@code g <layer>} group with one {@code l a b} per member, then {@code g supports} with one
 * {@code p} per supported node. Rhino imports each group as a named object.
 *
 * <p><b>Tubes</b> ({@link Tubes}): each visible member as a closed, capped prism of
 * {@link Tubes#sides()} sides on a circle of the CHS outer diameter (or
 * {@link Tubes#defaultDiameter()} for area-only members), for rendering and 3D printing. Each tube
 * has its own {@code 2·sides} vertices, {@code sides} outward quads and two n-gon caps, so each is
 * a watertight, consistently outward-oriented shell on its own. Tubes meeting at a node overlap
 * and are not unioned (slicers and renderers union overlapping shells); collinear neighbours
 * touch cap to cap. Hidden members carry no load and are left out. Grouped by layer as above.
 *
 * <p>Coordinates exact ({@link Numbers#shortest}). Stateless, thread-safe, O(nodes + members·sides).
 */
public final class FrameObjWriter {

    private FrameObjWriter() {}

    /**
     * Tube geometry options.
     *
     * @param sides           polygon sides, 3..64
     * @param defaultDiameter outer diameter (m) of members without a section; positive, finite
     */
    public record Tubes(int sides, double defaultDiameter) {
        /** 12 sides, 50 mm for area-only members. */
        public static final Tubes DEFAULT = new Tubes(12, 0.05);

        public Tubes {
            if (sides < 3 || sides > 64) throw new IllegalArgumentException("tube sides must be 3..64, got " + sides);
            if (!(defaultDiameter > 0) || !Double.isFinite(defaultDiameter)) {
                throw new IllegalArgumentException("tube default diameter must be positive, got " + defaultDiameter);
            }
        }

        /** The diameter of a member with this section (null: the default). */
        public double diameter(ChsSection s) { return s == null ? defaultDiameter : s.outerDiameter(); }
    }

    /** The OBJ text of {@code frame}: lines, or tubes when {@code tubes} is not null. */
    public static String toText(Frame frame, FrameLayers layers, Tubes tubes) {
        if (layers.memberCount() != frame.memberCount()) throw new IllegalArgumentException("layers are for another frame");
        StringBuilder b = new StringBuilder(64 + 40 * frame.nodeCount() + (tubes == null ? 16 : 60 * tubes.sides()) * frame.memberCount());
        b.append("# Phaseframe frame: ").append(frame.nodeCount()).append(" nodes, ").append(frame.memberCount())
                .append(" members; units m").append(tubes == null ? "" : "; tubes of " + tubes.sides() + " sides").append('\n');
        if (tubes == null) {
            for (int i = 0; i < frame.nodeCount(); i++) vertex(b, frame.coordinate(i, 0), frame.coordinate(i, 1), frame.coordinate(i, 2));
            for (String layer : layers.memberLayers()) {
                boolean started = false;
                for (int e = 0; e < frame.memberCount(); e++) {
                    if (!layers.memberLayer(e).equals(layer)) continue;
                    if (!started) b.append("g ").append(layer).append('\n');
                    started = true;
                    b.append("l ").append(frame.start(e) + 1).append(' ').append(frame.end(e) + 1).append('\n');
                }
            }
            boolean started = false;
            for (int i = 0; i < frame.nodeCount(); i++) {
                if (!(frame.supported(i, 0) || frame.supported(i, 1) || frame.supported(i, 2))) continue;
                if (!started) b.append("g ").append(FrameLayers.SUPPORTS).append('\n');
                started = true;
                b.append("p ").append(i + 1).append('\n');
            }
            return b.toString();
        }
        int n = tubes.sides();
        int base = 0;                         // vertices written so far
        double[] ring = new double[6 * n];    // scratch: start ring then end ring
        for (String layer : layers.memberLayers()) {
            if (layer.equals(FrameLayers.HIDDEN)) continue;
            boolean started = false;
            for (int e = 0; e < frame.memberCount(); e++) {
                if (frame.hidden(e) || !layers.memberLayer(e).equals(layer)) continue;
                if (!started) b.append("g ").append(layer).append('\n');
                started = true;
                tubeRings(frame, e, 0.5 * tubes.diameter(frame.section(e)), n, ring);
                for (int k = 0; k < 2 * n; k++) vertex(b, ring[3 * k], ring[3 * k + 1], ring[3 * k + 2]);
                for (int k = 0; k < n; k++) {
                    int k1 = (k + 1) % n;
                    b.append("f ").append(base + k + 1).append(' ').append(base + k1 + 1).append(' ')
                            .append(base + n + k1 + 1).append(' ').append(base + n + k + 1).append('\n');
                }
                b.append('f');
                for (int k = n - 1; k >= 0; k--) b.append(' ').append(base + k + 1);
                b.append("\nf");
                for (int k = 0; k < n; k++) b.append(' ').append(base + n + k + 1);
                b.append('\n');
                base += 2 * n;
            }
        }
        return b.toString();
    }

    /** Writes the OBJ of {@code frame} to {@code file} atomically. */
    public static void write(Path file, Frame frame, FrameLayers layers, Tubes tubes) throws IOException {
        AtomicFiles.write(file, toText(frame, layers, tubes).getBytes(StandardCharsets.UTF_8));
    }

    /**
     * The {@code 2n} ring vertices of member {@code e}'s tube of radius {@code r}: start ring then
     * end ring, vertex {@code k} at angle {@code 2πk/n} about the member axis {@code d}, in a basis
     * {@code (u, v, d)} that is right-handed, so the ring runs anticlockwise seen from the end.
     */
    static void tubeRings(Frame frame, int e, double r, int n, double[] dest) {
        int s = frame.start(e), t = frame.end(e);
        double ax = frame.coordinate(s, 0), ay = frame.coordinate(s, 1), az = frame.coordinate(s, 2);
        double dx = frame.coordinate(t, 0) - ax, dy = frame.coordinate(t, 1) - ay, dz = frame.coordinate(t, 2) - az;
        double len = Math.sqrt(dx * dx + dy * dy + dz * dz);
        dx /= len;
        dy /= len;
        dz /= len;
        // u: d crossed with the coordinate axis least aligned with d.
        double ex = 0, ey = 0, ez = 0;
        double adx = Math.abs(dx), ady = Math.abs(dy), adz = Math.abs(dz);
        if (adx <= ady && adx <= adz) ex = 1;
        else if (ady <= adz) ey = 1;
        else ez = 1;
        double ux = dy * ez - dz * ey, uy = dz * ex - dx * ez, uz = dx * ey - dy * ex;
        double ul = Math.sqrt(ux * ux + uy * uy + uz * uz);
        ux /= ul;
        uy /= ul;
        uz /= ul;
        double vx = dy * uz - dz * uy, vy = dz * ux - dx * uz, vz = dx * uy - dy * ux;   // v = d × u, so u × v = d
        for (int k = 0; k < n; k++) {
            double th = 2 * Math.PI * k / n;
            double c = r * Math.cos(th), sn = r * Math.sin(th);
            double ox = c * ux + sn * vx, oy = c * uy + sn * vy, oz = c * uz + sn * vz;
            dest[3 * k] = ax + ox;
            dest[3 * k + 1] = ay + oy;
            dest[3 * k + 2] = az + oz;
            dest[3 * (n + k)] = frame.coordinate(t, 0) + ox;
            dest[3 * (n + k) + 1] = frame.coordinate(t, 1) + oy;
            dest[3 * (n + k) + 2] = frame.coordinate(t, 2) + oz;
        }
    }

    private static void vertex(StringBuilder b, double x, double y, double z) {
        b.append("v ").append(Numbers.shortest(x)).append(' ').append(Numbers.shortest(y)).append(' ').append(Numbers.shortest(z)).append('\n');
    }
}
