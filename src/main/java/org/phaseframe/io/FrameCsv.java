package org.phaseframe.io;

import java.io.IOException;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.phaseframe.structure.ChsSection;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.InvalidFrameException;
import org.phaseframe.structure.Material;
import org.phaseframe.structure.SectionCatalogue;

/**
 * Node and member tables of a frame as CSV (RFC 4180: comma-separated, a header line, fields
 * holding a comma or quote are quoted, LF line ends), for spreadsheets and scripts.
 *
 * <p>{@code nodes.csv}: {@value #NODES_HEADER} — id, position (m), and per axis {@code true} when
 * fixed. {@code members.csv}: {@value #MEMBERS_HEADER} — start/end are node ids, length (m) and
 * area (m²) as analysed, section the catalogue designation (empty for area-only members),
 * hidden {@code true}/{@code false}, force the axial force (N, tension positive) and utilisation
 * from the {@link MemberResults} given; both empty without results, for hidden members (they are
 * not analysed), and utilisation also when the results have none (SLS). Numbers exact
 * ({@link Numbers#shortest}).
 *
 * <p>{@link #read} takes the two files back (the material is not in them; sections resolve
 * through a catalogue; length is recomputed from the nodes and not read). Every problem is
 * reported with file and line. Stateless, thread-safe.
 */
public final class FrameCsv {

    public static final String NODES_HEADER = "id,x,y,z,supportX,supportY,supportZ";
    public static final String MEMBERS_HEADER = "id,start,end,length,section,area,hidden,force,utilisation";

    private FrameCsv() {}

    /** A frame read back, with the result columns (NaN where empty). */
    public record Table(Frame frame, double[] force, double[] utilisation) {}

    /** The nodes table. */
    public static String nodesText(Frame frame) {
        StringBuilder b = new StringBuilder(NODES_HEADER.length() + 1 + 64 * frame.nodeCount());
        b.append(NODES_HEADER).append('\n');
        for (int i = 0; i < frame.nodeCount(); i++) {
            b.append(frame.nodeId(i));
            for (int a = 0; a < 3; a++) b.append(',').append(Numbers.shortest(frame.coordinate(i, a)));
            for (int a = 0; a < 3; a++) b.append(',').append(frame.supported(i, a));
            b.append('\n');
        }
        return b.toString();
    }

    /** The members table, with result columns from {@code results} (null: empty). */
    public static String membersText(Frame frame, MemberResults results) {
        if (results != null && results.force().length != frame.memberCount()) throw new IllegalArgumentException("results are for another frame");
        StringBuilder b = new StringBuilder(MEMBERS_HEADER.length() + 1 + 96 * frame.memberCount());
        b.append(MEMBERS_HEADER).append('\n');
        for (int e = 0; e < frame.memberCount(); e++) {
            b.append(frame.memberId(e)).append(',').append(frame.nodeId(frame.start(e))).append(',').append(frame.nodeId(frame.end(e)))
                    .append(',').append(Numbers.shortest(frame.length(e))).append(',');
            if (frame.section(e) != null) b.append(quote(frame.section(e).designation()));
            b.append(',').append(Numbers.shortest(frame.area(e))).append(',').append(frame.hidden(e)).append(',');
            if (results != null && !frame.hidden(e)) {
                b.append(Numbers.shortest(results.force()[e]));
                b.append(',');
                if (results.utilisation() != null) b.append(Numbers.shortest(results.utilisation()[e]));
            } else {
                b.append(',');
            }
            b.append('\n');
        }
        return b.toString();
    }

    /** Writes both tables atomically. */
    public static void write(Path nodesFile, Path membersFile, Frame frame, MemberResults results) throws IOException {
        AtomicFiles.write(nodesFile, nodesText(frame).getBytes(StandardCharsets.UTF_8));
        AtomicFiles.write(membersFile, membersText(frame, results).getBytes(StandardCharsets.UTF_8));
    }

    static String quote(String s) {
        if (s.indexOf(',') < 0 && s.indexOf('"') < 0 && s.indexOf('\n') < 0 && s.indexOf('\r') < 0) return s;
        return '"' + s.replace("\"", "\"\"") + '"';
    }

    // ------------------------------------------------------------------ reading

    /**
     * Reads the two tables back into a frame of {@code material}.
     *
     * @throws BadInputException every problem, one line each naming file and line
     */
    public static Table read(Path nodesFile, Path membersFile, Material material, SectionCatalogue catalogue) throws BadInputException {
        List<String> problems = new ArrayList<>();
        List<List<String>> nodeRows = rows(nodesFile, NODES_HEADER, problems);
        List<List<String>> memberRows = rows(membersFile, MEMBERS_HEADER, problems);
        if (!problems.isEmpty()) throw new BadInputException(problems);
        String nf = nodesFile.toString(), mf = membersFile.toString();
        Frame.Builder b = Frame.builder(material);
        Map<Integer, Integer> nodeIndex = new HashMap<>();
        for (List<String> r : nodeRows) {
            String at = nf + ":" + r.get(r.size() - 1) + ": ";
            int before = problems.size();
            Integer id = integer(r.get(0), at + "id", problems);
            double x = number(r.get(1), at + "x", problems), y = number(r.get(2), at + "y", problems), z = number(r.get(3), at + "z", problems);
            boolean[] s = new boolean[3];
            for (int a = 0; a < 3; a++) s[a] = bool(r.get(4 + a), at + NODES_HEADER.split(",")[4 + a], problems);
            if (problems.size() > before) continue;
            if (nodeIndex.containsKey(id)) {
                problems.add(at + "node id " + id + " used twice");
                continue;
            }
            nodeIndex.put(id, b.node(id, x, y, z, s[0], s[1], s[2]));
        }
        int m = memberRows.size();
        double[] force = new double[m], util = new double[m];
        int k = 0;
        for (List<String> r : memberRows) {
            String at = mf + ":" + r.get(r.size() - 1) + ": ";
            int before = problems.size();
            Integer id = integer(r.get(0), at + "id", problems);
            Integer s = integer(r.get(1), at + "start", problems), t = integer(r.get(2), at + "end", problems);
            String sec = r.get(4);
            double area = number(r.get(5), at + "area", problems);
            boolean hidden = bool(r.get(6), at + "hidden", problems);
            force[k] = r.get(7).isEmpty() ? Double.NaN : number(r.get(7), at + "force", problems);
            util[k] = r.get(8).isEmpty() ? Double.NaN : number(r.get(8), at + "utilisation", problems);
            ChsSection section = null;
            if (!sec.isEmpty()) {
                section = catalogue.find(sec).orElse(null);
                if (section == null) problems.add(at + "section '" + sec + "' is not in the catalogue");
            }
            if (s != null && !nodeIndex.containsKey(s)) problems.add(at + "start node " + s + " does not exist");
            if (t != null && !nodeIndex.containsKey(t)) problems.add(at + "end node " + t + " does not exist");
            if (problems.size() > before) continue;
            b.member(id, nodeIndex.get(s), nodeIndex.get(t), area, section, hidden);
            k++;
        }
        if (!problems.isEmpty()) throw new BadInputException(problems);
        try {
            return new Table(b.build(), force, util);
        } catch (InvalidFrameException e) {
            List<String> lines = new ArrayList<>();
            for (String p : e.problems()) lines.add(mf + ": " + p);
            throw new BadInputException(lines);
        }
    }

    /** Data rows (fields, then the line number as the last element) after checking the header. */
    private static List<List<String>> rows(Path file, String header, List<String> problems) {
        String name = file.toString();
        String text;
        try {
            text = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .decode(java.nio.ByteBuffer.wrap(Files.readAllBytes(file))).toString();
        } catch (NoSuchFileException e) {
            problems.add(name + ": file not found");
            return List.of();
        } catch (CharacterCodingException e) {
            problems.add(name + ": not a UTF-8 text file");
            return List.of();
        } catch (IOException e) {
            problems.add(name + ": cannot read (" + e.getMessage() + ")");
            return List.of();
        }
        if (text.startsWith("\uFEFF")) text = text.substring(1);
        String[] lines = text.split("\r?\n", -1);
        int columns = header.split(",").length;
        List<List<String>> out = new ArrayList<>();
        boolean sawHeader = false;
        for (int i = 0; i < lines.length; i++) {
            if (lines[i].isBlank()) continue;
            List<String> f = split(lines[i]);
            if (f == null) {
                problems.add(name + ":" + (i + 1) + ": unbalanced quotes");
                continue;
            }
            if (!sawHeader) {
                sawHeader = true;
                if (!String.join(",", f).equals(header)) {
                    problems.add(name + ":" + (i + 1) + ": header must be " + header);
                    return List.of();
                }
                continue;
            }
            if (f.size() != columns) {
                problems.add(name + ":" + (i + 1) + ": expected " + columns + " columns (" + header + "), got " + f.size());
                continue;
            }
            f.add(Integer.toString(i + 1));
            out.add(f);
        }
        if (!sawHeader) problems.add(name + ": empty file (expected the header " + header + ")");
        return out;
    }

    /** Splits one CSV line (RFC 4180 quotes); null when a quote is not closed. */
    static List<String> split(String line) {
        List<String> out = new ArrayList<>();
        StringBuilder cur = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < line.length(); i++) {
            char c = line.charAt(i);
            if (quoted) {
                if (c == '"') {
                    if (i + 1 < line.length() && line.charAt(i + 1) == '"') {
                        cur.append('"');
                        i++;
                    } else {
                        quoted = false;
                    }
                } else {
                    cur.append(c);
                }
            } else if (c == '"') {
                quoted = true;
            } else if (c == ',') {
                out.add(cur.toString().trim());
                cur.setLength(0);
            } else {
                cur.append(c);
            }
        }
        if (quoted) return null;
        out.add(cur.toString().trim());
        return out;
    }

    private static Integer integer(String s, String what, List<String> problems) {
        try {
            return Integer.parseInt(s);
        } catch (NumberFormatException e) {
            problems.add(what + " is not a whole number: '" + s + "'");
            return null;
        }
    }

    private static double number(String s, String what, List<String> problems) {
        try {
            double d = Double.parseDouble(s);
            if (Double.isFinite(d)) return d;
            problems.add(what + " is not finite: '" + s + "'");
        } catch (NumberFormatException e) {
            problems.add(what + " is not a number: '" + s + "'");
        }
        return Double.NaN;
    }

    private static boolean bool(String s, String what, List<String> problems) {
        if (s.equalsIgnoreCase("true")) return true;
        if (s.equalsIgnoreCase("false")) return false;
        problems.add(what + " must be true or false, got '" + s + "'");
        return false;
    }
}
