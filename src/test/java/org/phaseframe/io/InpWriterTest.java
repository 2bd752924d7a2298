package org.phaseframe.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.structure.Analysis;
import org.phaseframe.structure.AnalysisResult;
import org.phaseframe.structure.CaseResult;
import org.phaseframe.structure.Frame;

/**
 * The .inp deck: its content, and CalculiX ({@code ccx}, skipped when not installed; CI installs
 * it) run on it, against Phaseframe's own analysis, step by step.
 */
class InpWriterTest {

    /**
     * Displacements: |u_ccx − u_pf| ≤ TOL × max |u_pf| over the step (ccx prints 7 significant
     * digits, a rounding of at most 5e-7 of each value).
     */
    static final double TOL = 1e-6;
    /** Member forces from the printed stresses: relative to the step's largest |N| (two roundings of 7 digits). */
    static final double FORCE_TOL = 1e-5;

    @TempDir
    Path dir;

    @Test
    void deckLeavesOutHiddenMembersAndNodesWithoutVisibleMembers() {
        ExportFrames.Case c = ExportFrames.octet();
        Frame f = c.frame();
        InpWriter.Deck d = InpWriter.toDeck(f, c.cases(), c.combinations(), "octet");
        assertEquals(List.of(1000), d.omittedNodeIds());
        assertEquals(f.memberCount() - 2, d.elements());
        String text = d.text();
        int orphan = f.nodeIndex(1000);
        assertFalse(block(text, "*NODE").stream().anyMatch(l -> l.startsWith((orphan + 1) + ", ")), "left-out node is not written");
        assertEquals(f.nodeCount() - 1, block(text, "*NODE").size());
        assertFalse(block(text, "*ELEMENT").stream().anyMatch(l -> l.startsWith(f.memberCount() + ", ")), "hidden member is not written");
        for (String l : text.lines().toList()) {
            if (l.startsWith("*") || l.startsWith("**")) continue;
            for (String field : l.split(",")) assertTrue(field.trim().length() <= InpWriter.FIELD, "field fits CalculiX: " + l);
        }
        assertEquals(4, text.lines().filter(l -> l.equals("*STEP")).count(), "2 cases + 2 combinations");
        assertTrue(text.contains("EALL, GRAV, 9.81, 0, 0, -1"));
        assertTrue(text.contains("EALL, GRAV, 9.81, 0, 0, 1"), "negative self-weight factor flips gravity");
        assertTrue(d.notes().get(0).contains("1000"));
        assertTrue(text.contains("*SOLID SECTION, ELSET=G1_"));
    }

    @Test
    void calculixAgreesOnTheOctetFrame() throws Exception {
        ExportFrames.Case c = ExportFrames.octet();
        compareWithCalculix(c, "octet");
    }

    @Test
    void calculixAgreesOnAJitteredDelaunayFrame() throws Exception {
        ExportFrames.Case c = ExportFrames.delaunay(8, 6, 5, 20240607L);
        assertTrue(c.frame().nodeCount() >= 200, "a few hundred nodes");
        compareWithCalculix(c, "delaunay");
    }

    private void compareWithCalculix(ExportFrames.Case c, String name) throws Exception {
        assumeTrue(onPath("ccx"), "ccx (CalculiX) is not installed");
        Frame f = c.frame();
        AnalysisResult pf = new Analysis(f).run(c.cases(), c.combinations());
        InpWriter.write(dir.resolve(name + ".inp"), f, c.cases(), c.combinations(), name);
        Process p = new ProcessBuilder("ccx", name).directory(dir.toFile()).redirectErrorStream(true)
                .redirectOutput(dir.resolve(name + ".log").toFile()).start();
        assertTrue(p.waitFor(300, TimeUnit.SECONDS), "ccx finished");
        String log = Files.readString(dir.resolve(name + ".log"));
        assertEquals(0, p.exitValue(), "ccx exit code; log:\n" + tail(log));
        assertTrue(log.contains("Job finished"), tail(log));
        String lower = log.toLowerCase(Locale.ROOT);
        assertFalse(lower.contains("warning"), "ccx warned:\n" + tail(log));
        assertFalse(lower.contains("error"), "ccx error:\n" + tail(log));
        assertFalse(lower.contains("connect"), "ccx reported unconnected nodes:\n" + tail(log));

        Dat dat = Dat.read(dir.resolve(name + ".dat"));
        List<CaseResult> steps = new ArrayList<>(pf.cases());
        steps.addAll(pf.combinations());
        assertEquals(steps.size(), dat.displacements.size(), "one displacement block per step");
        double worstU = 0, worstN = 0;
        boolean[] used = new boolean[f.nodeCount()];
        for (int e = 0; e < f.memberCount(); e++) if (!f.hidden(e)) used[f.start(e)] = used[f.end(e)] = true;
        for (int s = 0; s < steps.size(); s++) {
            CaseResult r = steps.get(s);
            double[] u = r.displacements();
            double umax = r.maxDisplacement();
            assertTrue(umax > 0, "step " + r.name() + " moves");
            double[][] cu = dat.displacements.get(s);
            int compared = 0;
            for (int i = 0; i < f.nodeCount(); i++) {
                if (!used[i]) {
                    assertEquals(null, at(cu, i + 1), "node index " + i + " was left out");
                    continue;
                }
                for (int a = 0; a < 3; a++) {
                    worstU = Math.max(worstU, Math.abs(u[3 * i + a] - cu[i + 1][a]) / umax);
                    assertEquals(u[3 * i + a], cu[i + 1][a], TOL * umax, name + " step " + r.name() + " node " + f.nodeId(i) + " axis " + a);
                }
                compared++;
            }
            assertTrue(compared > 0);
            double nmax = 0;
            for (double v : r.axialForces()) nmax = Math.max(nmax, Math.abs(v));
            double[][] st = dat.stresses.get(s);
            for (int e = 0; e < f.memberCount(); e++) {
                if (f.hidden(e)) {
                    assertEquals(null, at(st, e + 1), "hidden member " + f.memberId(e) + " was left out");
                    continue;
                }
                double[] sg = st[e + 1];
                double l = f.length(e);
                double[] n = new double[3];
                for (int a = 0; a < 3; a++) n[a] = (f.coordinate(f.end(e), a) - f.coordinate(f.start(e), a)) / l;
                // sxx syy szz sxy sxz syz
                double axial = sg[0] * n[0] * n[0] + sg[1] * n[1] * n[1] + sg[2] * n[2] * n[2]
                        + 2 * (sg[3] * n[0] * n[1] + sg[4] * n[0] * n[2] + sg[5] * n[1] * n[2]);
                worstN = Math.max(worstN, Math.abs(r.axialForces()[e] - axial * f.area(e)) / nmax);
                assertEquals(r.axialForces()[e], axial * f.area(e), FORCE_TOL * nmax, name + " step " + r.name() + " member " + f.memberId(e));
            }
        }
        System.out.printf(Locale.ROOT, "ccx vs Phaseframe, %s (%d nodes, %d steps): max |du|/max|u| = %.2e, max |dN|/max|N| = %.2e%n",
                name, f.nodeCount(), steps.size(), worstU, worstN);
    }

    /** Data lines of every keyword block starting with {@code keyword} (e.g. all *ELEMENT blocks). */
    static List<String> block(String text, String keyword) {
        List<String> out = new ArrayList<>();
        boolean in = false;
        for (String l : text.lines().toList()) {
            if (l.startsWith("*")) {
                in = l.equals(keyword) || l.startsWith(keyword + ",");
                continue;
            }
            if (in) out.add(l);
        }
        return out;
    }

    /** Displacement and stress blocks of a CalculiX .dat file, in step order, indexed by INP number. */
    static final class Dat {
        final List<double[][]> displacements = new ArrayList<>();
        final List<double[][]> stresses = new ArrayList<>();

        static Dat read(Path file) throws IOException {
            Dat d = new Dat();
            List<String> lines = Files.readAllLines(file, StandardCharsets.US_ASCII);
            int i = 0;
            while (i < lines.size()) {
                String l = lines.get(i).trim();
                boolean disp = l.startsWith("displacements (vx,vy,vz)");
                boolean stress = l.startsWith("stresses (elem, integ.pnt.");
                i++;
                if (!disp && !stress) continue;
                List<double[]> rows = new ArrayList<>();
                int maxId = 0;
                while (i < lines.size() && lines.get(i).isBlank()) i++;
                while (i < lines.size() && !lines.get(i).isBlank()) {
                    String[] t = lines.get(i).trim().split("\\s+");
                    double[] row = new double[t.length];
                    for (int k = 0; k < t.length; k++) row[k] = Double.parseDouble(t[k]);
                    rows.add(row);
                    maxId = Math.max(maxId, (int) row[0]);
                    i++;
                }
                double[][] byId = new double[maxId + 1][];
                for (double[] row : rows) {
                    int id = (int) row[0];
                    if (disp) byId[id] = new double[] {row[1], row[2], row[3]};
                    else if (row[1] == 1) byId[id] = java.util.Arrays.copyOfRange(row, 2, 8);   // first integration point
                }
                (disp ? d.displacements : d.stresses).add(byId);
            }
            return d;
        }
    }

    private static double[] at(double[][] byId, int id) { return id < byId.length ? byId[id] : null; }

    static boolean onPath(String exe) {
        String path = System.getenv("PATH");
        if (path == null) return false;
        for (String dir : path.split(File.pathSeparator)) if (Files.isExecutable(Path.of(dir, exe))) return true;
        return false;
    }

    private static String tail(String log) {
        return log.length() <= 3000 ? log : log.substring(log.length() - 3000);
    }
}
