package org.phaseframe.calibration;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.phaseframe.mesh.Primitives;
import org.phaseframe.sim.FreezeThaw;
import org.phaseframe.sim.force.ForceLaw;

/**
 * Runs the calibration experiments and writes their tables ({@code target/calibration/tables.md})
 * and plots ({@code docs/images/calibration-*.png}, drawn with Java2D, headless). Run with
 * {@code java -Djava.awt.headless=true -cp target/test-classes:target/classes:$(cat target/test.classpath)
 * org.phaseframe.calibration.CalibrationReport}. Test code: the engine never draws.
 */
public final class CalibrationReport {

    static final long[] SEEDS = {1, 2, 3};

    public static void main(String[] args) throws Exception {
        StringBuilder md = new StringBuilder();
        Path images = Path.of("docs/images");
        Files.createDirectories(images);

        // Figure 28: sphere, 64 particles, each force law, three seeds.
        md.append("### Sphere, 64 particles (Figure 28)\n\n| force | εg (mean of 3 seeds) | εg per seed | edge-length std (m) | edge CV |\n|---|---|---|---|---|\n");
        List<double[]> fig28 = new ArrayList<>();
        for (ForceLaw law : ForceLaw.values()) {
            double eg = 0, std = 0, cv = 0;
            StringBuilder per = new StringBuilder();
            for (long s : SEEDS) {
                Calibration.Quality q = Calibration.forceTest(Primitives.sphere(1, 3), 64, law, s, false);
                eg += q.equilateralFitness() / SEEDS.length;
                std += q.edgeLengthStd() / SEEDS.length;
                cv += q.edgeLengthCV() / SEEDS.length;
                per.append(String.format(Locale.ROOT, "%.3f ", q.equilateralFitness()));
            }
            fig28.add(new double[] {law.number, eg, std});
            md.append(String.format(Locale.ROOT, "| %d (%s) | %.4f | %s| %.4f | %.3f |%n", law.number, law.formula, eg, per, std, cv));
            System.err.println("sphere force " + law.number + " eg " + eg);
        }
        bars(images.resolve("calibration-sphere.png"), "Sphere, 64 particles: εg (bars) and edge-length std (line) by force law", fig28);

        // Figure 29: tetrahedron with fixed vertices, force 1 against force 5.
        md.append("\n### Tetrahedron, 64 particles, vertices fixed (Figure 29)\n\n| force | εg (mean of 3 seeds) | edge-length std (m) | edge CV |\n|---|---|---|---|\n");
        for (ForceLaw law : new ForceLaw[] {ForceLaw.LINEAR, ForceLaw.INVERSE_FOURTH}) {
            double eg = 0, std = 0, cv = 0;
            for (long s : SEEDS) {
                Calibration.Quality q = Calibration.forceTest(Primitives.tetrahedron(2), 64, law, s, true);
                eg += q.equilateralFitness() / SEEDS.length;
                std += q.edgeLengthStd() / SEEDS.length;
                cv += q.edgeLengthCV() / SEEDS.length;
            }
            md.append(String.format(Locale.ROOT, "| %d (%s) | %.4f | %.4f | %.3f |%n", law.number, law.formula, eg, std, cv));
            System.err.println("tetrahedron force " + law.number + " eg " + eg);
        }

        // Figure 35: freeze-thaw on a cuboid, powers 1..6, 6 iterations, three support conditions.
        int iterations = 6;
        for (Calibration.Supports s : Calibration.Supports.values()) {
            md.append("\n### Freeze-thaw, ").append(s.name().toLowerCase(Locale.ROOT).replace('_', ' '))
                    .append(" (Figure 35): maximum deflection (mm) per iteration\n\n| power | ");
            for (int it = 1; it <= iterations; it++) md.append("it ").append(it).append(" | ");
            md.append("change 1→6 |\n|---|");
            for (int it = 0; it <= iterations; it++) md.append("---|");
            md.append('\n');
            List<double[]> curves = new ArrayList<>();
            for (int power = 1; power <= 6; power++) {
                List<FreezeThaw.Iteration> its = Calibration.freezeThaw(s, 200, power, iterations, 7);
                double[] c = new double[iterations];
                md.append("| ").append(power).append(" | ");
                for (int it = 0; it < iterations; it++) {
                    c[it] = its.get(it).maxDeflection() * 1000;
                    md.append(String.format(Locale.ROOT, "%.4f | ", c[it]));
                }
                md.append(String.format(Locale.ROOT, "%+.1f%% |%n", 100 * (c[iterations - 1] / c[0] - 1)));
                curves.add(c);
                System.err.println(s + " power " + power + " done");
            }
            lines(images.resolve("calibration-freeze-thaw-" + s.name().toLowerCase(Locale.ROOT).replace('_', '-') + ".png"),
                    "Freeze-thaw, " + s.name().toLowerCase(Locale.ROOT).replace('_', ' ') + ": max deflection (mm) by iteration, power 1..6", curves);
        }
        Path out = Path.of("target/calibration/tables.md");
        Files.createDirectories(out.getParent());
        Files.writeString(out, md);
        System.out.print(md);
    }

    private static final Color[] PALETTE = {new Color(0x1f77b4), new Color(0xff7f0e), new Color(0x2ca02c), new Color(0xd62728),
        new Color(0x9467bd), new Color(0x8c564b)};

    static void bars(Path file, String title, List<double[]> rows) throws IOException {
        int w = 900, h = 500, l = 70, r = 70, t = 50, b = 60;
        BufferedImage img = canvas(w, h, title);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        double maxEg = 0, maxStd = 0;
        for (double[] row : rows) {
            maxEg = Math.max(maxEg, row[1]);
            maxStd = Math.max(maxStd, row[2]);
        }
        maxEg *= 1.15;
        maxStd *= 1.15;
        axes(g, l, t, w - r, h - b, maxEg, "εg", true);
        int n = rows.size();
        double slot = (w - l - r) / (double) n;
        int prevX = -1, prevY = -1;
        for (int i = 0; i < n; i++) {
            double[] row = rows.get(i);
            int x0 = (int) (l + i * slot + slot * 0.2), bw = (int) (slot * 0.6);
            int y = (int) (h - b - (h - t - b) * row[1] / maxEg);
            g.setColor(PALETTE[0]);
            g.fillRect(x0, y, bw, h - b - y);
            g.setColor(Color.BLACK);
            g.drawString("force " + (int) row[0], x0, h - b + 18);
            int cx = x0 + bw / 2, cy = (int) (h - b - (h - t - b) * row[2] / maxStd);
            g.setColor(PALETTE[3]);
            g.fillOval(cx - 4, cy - 4, 8, 8);
            if (prevX >= 0) g.drawLine(prevX, prevY, cx, cy);
            prevX = cx;
            prevY = cy;
        }
        g.setColor(PALETTE[3]);
        for (int k = 0; k <= 5; k++) {
            int y = (int) (h - b - (h - t - b) * k / 5.0);
            g.drawString(String.format(Locale.ROOT, "%.3f", maxStd * k / 5), w - r + 6, y + 4);
        }
        g.drawString("std (m)", w - r + 6, t - 8);
        g.dispose();
        ImageIO.write(img, "png", file.toFile());
    }

    static void lines(Path file, String title, List<double[]> curves) throws IOException {
        int w = 900, h = 500, l = 80, r = 120, t = 50, b = 60;
        BufferedImage img = canvas(w, h, title);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        double max = 0;
        for (double[] c : curves) for (double v : c) max = Math.max(max, v);
        // Runaway iterations (a frame gone slack) would flatten the rest: the axis stops at three
        // times the first iteration's deflection and clipped points sit on the top edge.
        double cap = 3 * curves.get(0)[0];
        boolean clipped = max > cap;
        max = Math.min(max, cap) * 1.15;
        axes(g, l, t, w - r, h - b, max, clipped ? "mm (clipped)" : "mm", false);
        int n = curves.get(0).length;
        for (int k = 0; k < n; k++) {
            int x = (int) (l + (w - l - r) * k / (double) (n - 1));
            g.setColor(Color.BLACK);
            g.drawString("it " + (k + 1), x - 10, h - b + 18);
        }
        g.setStroke(new BasicStroke(2f));
        for (int c = 0; c < curves.size(); c++) {
            g.setColor(PALETTE[c % PALETTE.length]);
            double[] v = curves.get(c);
            for (int k = 0; k < n; k++) {
                int x = (int) (l + (w - l - r) * k / (double) (n - 1)), y = (int) (h - b - (h - t - b) * Math.min(v[k], max) / max);
                g.fillOval(x - 3, y - 3, 6, 6);
                if (k > 0) {
                    int px = (int) (l + (w - l - r) * (k - 1) / (double) (n - 1)), py = (int) (h - b - (h - t - b) * Math.min(v[k - 1], max) / max);
                    g.drawLine(px, py, x, y);
                }
            }
            g.drawString("power " + (c + 1), w - r + 10, t + 20 + 18 * c);
        }
        g.dispose();
        ImageIO.write(img, "png", file.toFile());
    }

    static BufferedImage canvas(int w, int h, String title) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, w, h);
        g.setColor(Color.BLACK);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 15));
        g.drawString(title, 20, 25);
        g.dispose();
        return img;
    }

    static void axes(Graphics2D g, int x0, int y0, int x1, int y1, double max, String unit, boolean left) {
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        g.setColor(new Color(0xdddddd));
        for (int k = 0; k <= 5; k++) {
            int y = (int) (y1 - (y1 - y0) * k / 5.0);
            g.drawLine(x0, y, x1, y);
        }
        g.setColor(Color.BLACK);
        g.drawLine(x0, y1, x1, y1);
        g.drawLine(x0, y0, x0, y1);
        for (int k = 0; k <= 5; k++) {
            int y = (int) (y1 - (y1 - y0) * k / 5.0);
            g.drawString(String.format(Locale.ROOT, max < 0.1 ? "%.4f" : "%.3f", max * k / 5), 8, y + 4);
        }
        g.drawString(unit, 8, y0 - 8);
    }
}
