package org.phaseframe.app;

import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.phaseframe.io.BadInputException;
import org.phaseframe.io.StructureJson;
import org.phaseframe.structure.Combination;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.LoadCase;

/** The frame files a fill writes, by format name. */
final class FrameOutputs {

    /** Formats {@code --formats} accepts. */
    static final Set<String> FORMATS = Set.of("json");

    private FrameOutputs() {}

    /** Parses a comma-separated format list; json is always written. */
    static Set<String> parseFormats(String list) throws BadInputException {
        Set<String> out = new LinkedHashSet<>();
        out.add("json");
        for (String f : list.split(",")) {
            String t = f.trim().toLowerCase(java.util.Locale.ROOT);
            if (t.isEmpty()) continue;
            if (!FORMATS.contains(t)) throw new BadInputException("option --formats: unknown format '" + t + "' (known: " + String.join(", ", FORMATS) + ")");
            out.add(t);
        }
        return out;
    }

    /** Writes {@code DIR/frame.json} and the other formats asked for. */
    static void write(Frame frame, List<LoadCase> cases, List<Combination> combos, Set<String> formats, Path dir) throws IOException {
        StructureJson.write(dir.resolve("frame.json"), frame, cases, combos);
    }

    /** Support points from an OBJ file's vertices (x, y, z triples, m). */
    static double[] readSupports(Path file) throws BadInputException {
        throw new BadInputException(file + ": supports files are not read yet");
    }
}
