package org.phaseframe.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.phaseframe.structure.Combination;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.LoadCase;
import org.phaseframe.structure.Material;

/**
 * Writes a frame and its load cases as a CalculiX / Abaqus input deck ({@code .inp}) of truss
 * elements, ready to run with {@code ccx} (checked against CalculiX 2.20 in the tests).
 *
 * <p><b>Numbering</b>: INP node {@code k} is Phaseframe node index {@code k − 1} (the k-th node of
 * {@code frame.json}); INP element {@code k} is member index {@code k − 1}. Gaps are left where
 * nodes or members are not written. Ids are not used (INP numbers must be positive).
 *
 * <p><b>What is written</b>:
 * <ul>
 * <li>{@code *NODE, NSET=NALL}: nodes with at least one visible member. Nodes with none (only
 *     hidden members, or no members) are left out, since CalculiX would carry them as unconnected
 *     nodes; {@link Deck#omittedNodeIds()} lists them and a comment in the file names them.</li>
 * <li>{@code *ELEMENT, TYPE=T3D2}: one per visible member, in one element set per section group
 *     ({@code G<k>_<designation>}, or {@code G<k>_AREA} for area-only members; a group is a
 *     (section, area) pair, since the analysis uses the area), all in {@code EALL}. Hidden members
 *     (the adapted Delaunay's boundary-crossing edges) carry no load in Phaseframe and are left
 *     out.</li>
 * <li>{@code *MATERIAL} with {@code *ELASTIC} (E and ν = {@value #POISSON}: ν does not change a
 *     truss member's axial stiffness, but CalculiX expands T3D2 elements into C3D20R bricks that
 *     need one) and {@code *DENSITY} (when positive); {@code *SOLID SECTION} per group with the
 *     member area (m²) as its data line, the CalculiX convention for truss elements.</li>
 * <li>{@code *BOUNDARY}: every fixed axis of the written nodes.</li>
 * <li>One {@code *STEP} / {@code *STATIC} per load case, then one per combination (factored sums,
 *     exact by linearity). Each step replaces the loads of the one before ({@code OP=NEW}), so each
 *     is independent. Self-weight as {@code *DLOAD} {@code EALL, GRAV, 9.81, 0, 0, -1} (g of
 *     {@link LoadCase#GRAVITY}; for a combination scaled by the sum of the factors of its
 *     self-weight cases); nodal and area loads as {@code *CLOAD}, area loads converted to nodal
 *     forces exactly as Phaseframe lumps them (a third of a face's resultant on each corner).
 *     Loads on left-out nodes are dropped (such a node is fully supported in any frame Phaseframe
 *     can analyse, so the load would go straight into its reaction) and noted.</li>
 * <li>{@code *NODE PRINT} U and RF, {@code *EL PRINT} S (the expanded element's stress, whose axial
 *     component times the area is the member force) to the {@code .dat} file.</li>
 * </ul>
 * Units SI (m, N, kg, Pa). Numbers are exact ({@link Numbers#shortest}) where that fits the
 * 20-character fields CalculiX reads; longer ones (17 digits with an exponent, e.g.
 * {@code 3.7319999999999996E-4}) are rounded to the most digits that fit, at least 14 for
 * magnitudes between 1e-99 and 1e99 (relative error below 5e-14). Stateless, thread-safe.
 */
public final class InpWriter {

    /** Poisson's ratio written for the material. */
    public static final double POISSON = 0.3;

    private InpWriter() {}

    /**
     * A written deck.
     *
     * @param text           the file's text
     * @param omittedNodeIds ids of nodes left out (no visible member)
     * @param elements       members written
     * @param notes          one line each: left-out nodes, dropped loads
     */
    public record Deck(String text, List<Integer> omittedNodeIds, int elements, List<String> notes) {}

    /**
     * The deck of {@code frame} under {@code cases} (at least one) and {@code combinations}.
     *
     * @throws IllegalArgumentException when a case or combination does not fit the frame (see
     *                                  {@link LoadCase#validate}, {@link Combination#validate})
     */
    public static Deck toDeck(Frame frame, List<LoadCase> cases, List<Combination> combinations, String heading) {
        List<String> problems = new ArrayList<>();
        if (cases.isEmpty()) problems.add("an .inp deck needs at least one load case");
        for (LoadCase c : cases) c.validate(frame, problems);
        for (Combination c : combinations) c.validate(cases, problems);
        if (!problems.isEmpty()) throw new IllegalArgumentException(String.join("; ", problems));
        int n = frame.nodeCount(), m = frame.memberCount();
        boolean[] used = new boolean[n];
        int elements = 0;
        for (int e = 0; e < m; e++) {
            if (frame.hidden(e)) continue;
            used[frame.start(e)] = used[frame.end(e)] = true;
            elements++;
        }
        if (elements == 0) throw new IllegalArgumentException("an .inp deck needs at least one visible member");
        List<Integer> omitted = new ArrayList<>();
        for (int i = 0; i < n; i++) if (!used[i]) omitted.add(frame.nodeId(i));
        List<String> notes = new ArrayList<>();
        if (!omitted.isEmpty()) notes.add(omitted.size() + " node(s) without visible members left out: ids " + list(omitted, 20));

        StringBuilder b = new StringBuilder(1024 + 48 * n + 40 * m);
        b.append("*HEADING\n").append(ascii(heading == null || heading.isBlank() ? "Phaseframe frame" : heading)).append('\n');
        b.append("** Phaseframe truss deck: SI units (m, N, kg, Pa).\n");
        b.append("** INP node k = Phaseframe node index k-1; INP element k = member index k-1.\n");
        int hiddenCount = m - elements;
        if (hiddenCount > 0) b.append("** ").append(hiddenCount).append(" hidden member(s) (boundary-crossing, no load) left out.\n");
        if (!omitted.isEmpty()) b.append("** Left out, no visible member: node ids ").append(list(omitted, Integer.MAX_VALUE)).append('\n');

        b.append("*NODE, NSET=NALL\n");
        for (int i = 0; i < n; i++) {
            if (!used[i]) continue;
            b.append(i + 1);
            for (int a = 0; a < 3; a++) b.append(", ").append(num(frame.coordinate(i, a)));
            b.append('\n');
        }

        // Section groups: (designation or none, area) in order of first appearance.
        Map<String, List<Integer>> groups = new LinkedHashMap<>();
        Map<String, Double> groupArea = new LinkedHashMap<>();
        Map<String, String> groupName = new LinkedHashMap<>();
        for (int e = 0; e < m; e++) {
            if (frame.hidden(e)) continue;
            String des = frame.section(e) == null ? "" : frame.section(e).designation();
            String key = des + "\u0000" + Double.doubleToLongBits(frame.area(e));
            if (!groups.containsKey(key)) {
                groups.put(key, new ArrayList<>());
                groupArea.put(key, frame.area(e));
                groupName.put(key, "G" + groups.size() + "_" + (des.isEmpty() ? "AREA" : setName(des)));
            }
            groups.get(key).add(e);
        }
        for (Map.Entry<String, List<Integer>> g : groups.entrySet()) {
            b.append("*ELEMENT, TYPE=T3D2, ELSET=").append(groupName.get(g.getKey())).append('\n');
            for (int e : g.getValue()) b.append(e + 1).append(", ").append(frame.start(e) + 1).append(", ").append(frame.end(e) + 1).append('\n');
        }
        b.append("*ELSET, ELSET=EALL\n");
        int col = 0;
        for (int e = 0; e < m; e++) {
            if (frame.hidden(e)) continue;
            if (col == 16) {
                b.append(",\n");
                col = 0;
            }
            b.append(col++ == 0 ? "" : ", ").append(e + 1);
        }
        b.append('\n');

        Material mat = frame.material();
        String matName = setName(mat.name());
        b.append("*MATERIAL, NAME=").append(matName).append('\n');
        b.append("*ELASTIC\n").append(num(mat.youngsModulus())).append(", ").append(num(POISSON)).append('\n');
        if (mat.density() > 0) b.append("*DENSITY\n").append(num(mat.density())).append('\n');
        for (String key : groups.keySet()) {
            b.append("*SOLID SECTION, ELSET=").append(groupName.get(key)).append(", MATERIAL=").append(matName).append('\n');
            b.append(num(groupArea.get(key))).append('\n');
        }

        boolean anyBoundary = false;
        for (int i = 0; i < n; i++) {
            if (!used[i]) continue;
            for (int a = 0; a < 3; a++) {
                if (!frame.supported(i, a)) continue;
                if (!anyBoundary) b.append("*BOUNDARY\n");
                anyBoundary = true;
                b.append(i + 1).append(", ").append(a + 1).append(", ").append(a + 1).append('\n');
            }
        }

        double[] areas = frame.areas();
        Map<String, double[]> caseLoads = new LinkedHashMap<>();
        for (LoadCase c : cases) {
            double[] f = new double[3 * n];
            new LoadCase(c.name(), false, c.nodalLoads(), c.areaLoads()).loadVector(frame, areas, f);
            caseLoads.put(c.name(), f);
            int dropped = 0;
            for (int i = 0; i < n; i++) if (!used[i] && (f[3 * i] != 0 || f[3 * i + 1] != 0 || f[3 * i + 2] != 0)) dropped++;
            if (dropped > 0) notes.add("load case " + c.name() + ": loads on " + dropped + " left-out node(s) dropped");
        }
        int stepNo = 0;
        for (LoadCase c : cases) {
            step(b, ++stepNo, "load case " + c.name(), caseLoads.get(c.name()), c.selfWeight() ? 1.0 : 0.0, used);
        }
        for (Combination c : combinations) {
            double[] f = new double[3 * n];
            double g = 0;
            for (Map.Entry<String, Double> fac : c.factors().entrySet()) {
                double k = fac.getValue();
                double[] cf = caseLoads.get(fac.getKey());
                for (int i = 0; i < 3 * n; i++) f[i] += k * cf[i];
                for (LoadCase lc : cases) if (lc.name().equals(fac.getKey()) && lc.selfWeight()) g += k;
            }
            step(b, ++stepNo, "combination " + c.name() + " (" + c.limitState() + ")", f, g, used);
        }
        return new Deck(b.toString(), List.copyOf(omitted), elements, List.copyOf(notes));
    }

    /** Writes the deck to {@code file} atomically and returns it. */
    public static Deck write(Path file, Frame frame, List<LoadCase> cases, List<Combination> combinations, String heading) throws IOException {
        Deck d = toDeck(frame, cases, combinations, heading);
        AtomicFiles.write(file, d.text().getBytes(StandardCharsets.US_ASCII));
        return d;
    }

    private static void step(StringBuilder b, int no, String what, double[] f, double gravityFactor, boolean[] used) {
        b.append("** Step ").append(no).append(": ").append(ascii(what)).append('\n');
        b.append("*STEP\n*STATIC\n*CLOAD, OP=NEW\n");
        for (int i = 0; i < used.length; i++) {
            if (!used[i]) continue;
            for (int a = 0; a < 3; a++) {
                double v = f[3 * i + a];
                if (v != 0) b.append(i + 1).append(", ").append(a + 1).append(", ").append(num(v)).append('\n');
            }
        }
        b.append("*DLOAD, OP=NEW\n");
        if (gravityFactor != 0) {
            b.append("EALL, GRAV, ").append(num(Math.abs(gravityFactor) * LoadCase.GRAVITY))
                    .append(gravityFactor > 0 ? ", 0, 0, -1\n" : ", 0, 0, 1\n");
        }
        b.append("*NODE PRINT, NSET=NALL\nU, RF\n");
        b.append("*EL PRINT, ELSET=EALL\nS\n");
        b.append("*END STEP\n");
    }

    /** An INP set name: letters, digits and '_' (others become '_'), starting with a letter, upper case. */
    static String setName(String s) {
        StringBuilder b = new StringBuilder();
        for (char c : s.toCharArray()) {
            b.append((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ? Character.toUpperCase(c) : '_');
        }
        if (b.length() == 0 || !Character.isLetter(b.charAt(0))) b.insert(0, 'M');
        if (b.length() > 70) b.setLength(70);
        return b.toString();
    }

    /** CalculiX reads numbers from 20-character fields. */
    static final int FIELD = 20;

    private static String num(double d) { return Numbers.shortest(d, FIELD); }

    private static String ascii(String s) {
        StringBuilder b = new StringBuilder();
        for (char c : s.toCharArray()) b.append(c >= 32 && c < 127 ? c : '?');
        return b.toString();
    }

    private static String list(List<Integer> ids, int limit) {
        StringBuilder b = new StringBuilder();
        for (int k = 0; k < ids.size() && k < limit; k++) b.append(k == 0 ? "" : ", ").append(ids.get(k));
        if (ids.size() > limit) b.append(", ... (").append(ids.size() - limit).append(" more)");
        return b.toString();
    }
}
