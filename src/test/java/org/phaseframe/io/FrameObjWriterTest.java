package org.phaseframe.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.phaseframe.geom.Tolerances;
import org.phaseframe.mesh.Mesh;
import org.phaseframe.mesh.MeshBuilder;
import org.phaseframe.mesh.MeshValidator;
import org.phaseframe.mesh.PolygonSoup;
import org.phaseframe.structure.Frame;

/** Frame OBJ: lines read back (vertices exact, one l per member in its layer's group) and tubes that are each watertight. */
class FrameObjWriterTest {

    /** Relative tolerance on tube volumes (floating-point sums of a few dozen terms). */
    static final double VOLUME_TOL = 1e-9;

    @Test
    void linesRoundTrip() throws Exception {
        ExportFrames.Case c = ExportFrames.octet();
        Frame f = c.frame();
        FrameLayers layers = FrameLayers.of(f, c.surface(), FrameLayers.Scheme.GEOMETRY, null);
        String text = FrameObjWriter.toText(f, layers, null);
        PolygonSoup soup = ObjReader.parsePoints("frame.obj", text.getBytes(StandardCharsets.UTF_8));
        assertEquals(f.nodeCount(), soup.vertexCount());
        assertEquals(0, soup.polygonCount());
        for (int i = 0; i < f.nodeCount(); i++) {
            for (int a = 0; a < 3; a++) assertEquals(f.coordinate(i, a), soup.xyz()[3 * i + a], 0.0);
        }
        // Lines and groups, parsed here (ObjReader ignores l and p statements).
        String group = null;
        List<int[]> lines = new ArrayList<>();
        Map<String, Integer> perGroup = new HashMap<>();
        List<Integer> points = new ArrayList<>();
        for (String l : text.lines().toList()) {
            String[] t = l.split(" ");
            switch (t[0]) {
                case "g" -> {
                    assertFalse(perGroup.containsKey(t[1]), "group " + t[1] + " appears once");
                    group = t[1];
                    perGroup.put(group, 0);
                }
                case "l" -> {
                    lines.add(new int[] {Integer.parseInt(t[1]) - 1, Integer.parseInt(t[2]) - 1, lines.size()});
                    perGroup.merge(group, 1, Integer::sum);
                    assertTrue(group != null);
                }
                case "p" -> {
                    assertEquals(FrameLayers.SUPPORTS, group);
                    points.add(Integer.parseInt(t[1]) - 1);
                }
                default -> { }
            }
        }
        assertEquals(f.memberCount(), lines.size());
        Map<String, Integer> want = new HashMap<>();
        for (int e = 0; e < f.memberCount(); e++) want.merge(layers.memberLayer(e), 1, Integer::sum);
        want.put(FrameLayers.SUPPORTS, 0);
        assertEquals(want, perGroup);
        // Every member appears once, with its ends.
        boolean[] found = new boolean[f.memberCount()];
        for (int[] l : lines) {
            for (int e = 0; e < f.memberCount(); e++) {
                if (!found[e] && f.start(e) == l[0] && f.end(e) == l[1]) {
                    found[e] = true;
                    break;
                }
            }
        }
        for (int e = 0; e < f.memberCount(); e++) assertTrue(found[e], "member " + e);
        int supported = 0;
        for (int i = 0; i < f.nodeCount(); i++) if (f.supported(i, 0) || f.supported(i, 1) || f.supported(i, 2)) supported++;
        assertEquals(supported, points.size());
    }

    @Test
    void tubesAreEachWatertightAndOutward() throws Exception {
        ExportFrames.Case c = ExportFrames.delaunay(5, 4, 4, 3L);
        Frame f = c.frame();
        FrameObjWriter.Tubes tubes = new FrameObjWriter.Tubes(8, 0.05);
        FrameLayers layers = FrameLayers.of(f, c.surface(), FrameLayers.Scheme.SECTION, null);
        String text = FrameObjWriter.toText(f, layers, tubes);
        PolygonSoup soup = ObjReader.parse("tubes.obj", text.getBytes(StandardCharsets.UTF_8));
        int visible = 0;
        for (int e = 0; e < f.memberCount(); e++) if (!f.hidden(e)) visible++;
        int per = tubes.sides() + 2;
        assertEquals(visible * per, soup.polygonCount(), "sides + 2 caps per visible member");
        assertEquals(visible * 2 * tubes.sides(), soup.vertexCount());
        // Tubes are written by layer, then member order: recover which member each tube is.
        List<Integer> order = new ArrayList<>();
        for (String layer : layers.memberLayers()) {
            for (int e = 0; e < f.memberCount(); e++) if (!f.hidden(e) && layers.memberLayer(e).equals(layer)) order.add(e);
        }
        Tolerances tol = Tolerances.forBounds(f.bounds());
        for (int t = 0; t < visible; t++) {
            int e = order.get(t);
            int[] start = new int[per + 1];
            int[] idx = Arrays.copyOfRange(soup.indices(), soup.start()[t * per], soup.start()[(t + 1) * per]);
            for (int k = 0; k <= per; k++) start[k] = soup.start()[t * per + k] - soup.start()[t * per];
            PolygonSoup one = new PolygonSoup("tube " + e, soup.xyz(), soup.vertexLine(), start, idx,
                    Arrays.copyOfRange(soup.polygonLine(), t * per, (t + 1) * per));
            Mesh mesh = MeshBuilder.build(one);
            MeshValidator.Report r = MeshValidator.check(mesh, tol);
            assertTrue(r.watertight() && r.ok(), "tube of member " + e + ": " + r.lines());
            assertEquals(1, r.shells().size());
            double rad = 0.5 * tubes.diameter(f.section(e));
            double want = 0.5 * tubes.sides() * rad * rad * Math.sin(2 * Math.PI / tubes.sides()) * f.length(e);
            assertEquals(want, r.volume(), VOLUME_TOL * want, "prism volume, outward (positive) orientation");
            assertEquals(want, r.shells().get(0).signedVolume(), VOLUME_TOL * want);
        }
    }

    @Test
    void tubeOptionsAreChecked() {
        assertEquals(12, FrameObjWriter.Tubes.DEFAULT.sides());
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> new FrameObjWriter.Tubes(2, 0.05));
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> new FrameObjWriter.Tubes(8, 0));
    }
}
