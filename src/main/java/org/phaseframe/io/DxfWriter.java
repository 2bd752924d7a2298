package org.phaseframe.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Map;
import org.phaseframe.structure.Frame;

/**
 * Writes a frame as an ASCII DXF drawing for Rhino, AutoCAD and any DXF reader: DXF R12
 * ({@code $ACADVER AC1009}), the version every reader opens without handles, owners or an OBJECTS
 * section.
 *
 * <p>Content: one {@code LINE} per member on its {@link FrameLayers} layer (hidden members on
 * {@value FrameLayers#HIDDEN}); one {@code POINT} per node on {@value FrameLayers#NODES}, and a
 * second {@code POINT} for each supported node on {@value FrameLayers#SUPPORTS}. A {@code LAYER}
 * table lists layer "0" and every layer with its ACI colour and the {@code CONTINUOUS} line type;
 * layers no entity uses are still listed, so a drawing always has the same layers for a scheme.
 * Entities appear in member order, then node order.
 *
 * <p>Units: the header says metres ({@code $INSUNITS} 6, {@code $MEASUREMENT} 1 metric). These two
 * variables came with later DXF versions; R12 readers skip them, newer ones (ezdxf, Rhino) use them.
 * Coordinates are written exactly ({@link Numbers#shortest}); lines end in CRLF; ASCII only.
 *
 * <p>Stateless, thread-safe; O(nodes + members) time, about 120 bytes per member.
 */
public final class DxfWriter {

    private DxfWriter() {}

    /** The DXF text of {@code frame} with members on the layers of {@code layers}. */
    public static String toText(Frame frame, FrameLayers layers) {
        if (layers.memberCount() != frame.memberCount()) throw new IllegalArgumentException("layers are for another frame");
        Out o = new Out(256 + 140 * frame.memberCount() + 80 * frame.nodeCount());
        o.section("HEADER");
        o.pair(9, "$ACADVER").pair(1, "AC1009");
        o.pair(9, "$INSUNITS").pair(70, "6");
        o.pair(9, "$MEASUREMENT").pair(70, "1");
        if (frame.nodeCount() > 0) {
            double[] lo = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
            double[] hi = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
            for (int i = 0; i < frame.nodeCount(); i++) {
                for (int a = 0; a < 3; a++) {
                    lo[a] = Math.min(lo[a], frame.coordinate(i, a));
                    hi[a] = Math.max(hi[a], frame.coordinate(i, a));
                }
            }
            o.pair(9, "$EXTMIN").point(10, lo[0], lo[1], lo[2]);
            o.pair(9, "$EXTMAX").point(10, hi[0], hi[1], hi[2]);
        }
        o.endsec();

        o.section("TABLES");
        o.pair(0, "TABLE").pair(2, "LTYPE").pair(70, "1");
        o.pair(0, "LTYPE").pair(2, "CONTINUOUS").pair(70, "0").pair(3, "Solid line").pair(72, "65").pair(73, "0").pair(40, "0.0");
        o.pair(0, "ENDTAB");
        Map<String, Integer> colours = layers.colours();
        o.pair(0, "TABLE").pair(2, "LAYER").pair(70, Integer.toString(colours.size() + 1));
        o.layer("0", 7);
        for (Map.Entry<String, Integer> e : colours.entrySet()) o.layer(e.getKey(), e.getValue());
        o.pair(0, "ENDTAB");
        o.endsec();

        o.section("BLOCKS");
        o.endsec();

        o.section("ENTITIES");
        for (int e = 0; e < frame.memberCount(); e++) {
            int s = frame.start(e), t = frame.end(e);
            o.pair(0, "LINE").pair(8, layers.memberLayer(e))
                    .point(10, frame.coordinate(s, 0), frame.coordinate(s, 1), frame.coordinate(s, 2))
                    .point(11, frame.coordinate(t, 0), frame.coordinate(t, 1), frame.coordinate(t, 2));
        }
        for (int i = 0; i < frame.nodeCount(); i++) {
            o.pair(0, "POINT").pair(8, FrameLayers.NODES).point(10, frame.coordinate(i, 0), frame.coordinate(i, 1), frame.coordinate(i, 2));
        }
        for (int i = 0; i < frame.nodeCount(); i++) {
            if (!(frame.supported(i, 0) || frame.supported(i, 1) || frame.supported(i, 2))) continue;
            o.pair(0, "POINT").pair(8, FrameLayers.SUPPORTS).point(10, frame.coordinate(i, 0), frame.coordinate(i, 1), frame.coordinate(i, 2));
        }
        o.endsec();
        o.pair(0, "EOF");
        return o.b.toString();
    }

    /** Writes the DXF of {@code frame} to {@code file} atomically. */
    public static void write(Path file, Frame frame, FrameLayers layers) throws IOException {
        AtomicFiles.write(file, toText(frame, layers).getBytes(StandardCharsets.US_ASCII));
    }

    /** Group code / value pairs: the code right-aligned in three columns, CRLF line ends. */
    private static final class Out {
        final StringBuilder b;

        Out(int capacity) { b = new StringBuilder(capacity); }

        Out pair(int code, String value) {
            if (code < 10) b.append("  ");
            else if (code < 100) b.append(' ');
            b.append(code).append("\r\n").append(value).append("\r\n");
            return this;
        }

        Out point(int code, double x, double y, double z) {
            return pair(code, Numbers.shortest(x)).pair(code + 10, Numbers.shortest(y)).pair(code + 20, Numbers.shortest(z));
        }

        void layer(String name, int colour) {
            pair(0, "LAYER").pair(2, name).pair(70, "0").pair(62, Integer.toString(colour)).pair(6, "CONTINUOUS");
        }

        void section(String name) { pair(0, "SECTION").pair(2, name); }

        void endsec() { pair(0, "ENDSEC"); }
    }
}
