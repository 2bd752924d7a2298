package org.phaseframe.io;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import org.phaseframe.delaunay.Delaunay;
import org.phaseframe.delaunay.Topology;
import org.phaseframe.structure.ChsSection;
import org.phaseframe.structure.Combination;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.InvalidFrameException;
import org.phaseframe.structure.Lattices;
import org.phaseframe.structure.LoadCase;
import org.phaseframe.structure.Material;
import org.phaseframe.structure.SectionCatalogue;

/** Frames the export tests write: a small octet block and a jittered-grid Delaunay frame (fixed seeds). */
final class ExportFrames {

    private ExportFrames() {}

    /** A frame with its loads, and which members lie on the surface. */
    record Case(Frame frame, List<LoadCase> cases, List<Combination> combinations, boolean[] surface) {}

    static final SectionCatalogue CATALOGUE = StructureJson.bundledCatalogue();

    /**
     * A 2×1×1-cell octet block (cell 2 m), base fully supported, three sections, plus a node joined
     * only by a hidden member (fully supported, as a boundary support would be) and a hidden member
     * between two loaded nodes: the .inp must leave both out.
     */
    static Case octet() {
        Frame lattice = Lattices.octetBlock(2, 1, 1, 2.0, 1e-3, Material.S355);
        Frame.Builder b = Frame.builder(Material.S355);
        for (int i = 0; i < lattice.nodeCount(); i++) {
            b.node(lattice.nodeId(i), lattice.coordinate(i, 0), lattice.coordinate(i, 1), lattice.coordinate(i, 2),
                    lattice.supported(i, 0), lattice.supported(i, 1), lattice.supported(i, 2));
        }
        List<ChsSection> secs = CATALOGUE.sections();
        int nextMember = 0;
        for (int e = 0; e < lattice.memberCount(); e++) {
            ChsSection s = secs.get((7 * e) % secs.size());
            if (e % 5 == 4) b.member(nextMember++, lattice.start(e), lattice.end(e), 2.5e-3, null, false);   // area-only
            else b.member(nextMember++, lattice.start(e), lattice.end(e), Double.NaN, s, false);
        }
        int top = -1;
        for (int i = 0; i < lattice.nodeCount(); i++) if (lattice.coordinate(i, 2) > 1.5 && top < 0) top = i;
        int orphan = b.node(1000, -1.5, 0.25, 0.0, true, true, true);
        b.member(nextMember++, orphan, 0, 1e-3, null, true);
        b.member(nextMember++, top, lattice.nodeCount() - 1, 1e-3, null, true);
        b.face(0, top, lattice.nodeCount() - 1, lattice.nodeCount() - 2);
        Frame f = build(b);
        List<LoadCase> cases = List.of(
                new LoadCase("G", true, List.of(), List.of()),
                new LoadCase("Q", false, List.of(new LoadCase.NodalLoad(top, 1500.0, -250.0, -12000.0),
                        new LoadCase.NodalLoad(lattice.nodeCount() - 1, 0.0, 3000.0, -4000.0)),
                        List.of(new LoadCase.AreaLoad(new int[] {0}, 2500.0, LoadCase.Direction.NORMAL))));
        List<Combination> combos = List.of(
                new Combination("ULS", Combination.LimitState.ULS, Map.of("G", 1.35, "Q", 1.5)),
                new Combination("UPLIFT", Combination.LimitState.ULS, Map.of("G", -1.0, "Q", 0.5)));
        boolean[] surface = new boolean[f.memberCount()];
        for (int e = 0; e < f.memberCount(); e++) surface[e] = f.coordinate(f.start(e), 2) == 0 && f.coordinate(f.end(e), 2) == 0;
        return new Case(f, cases, combos, surface);
    }

    /**
     * The Delaunay frame of a jittered {@code nx × ny × nz} grid (spacing 1 m, jitter ±0.2 m, seeded),
     * nodes of the bottom layer fully supported, random catalogue sections, hidden members where both
     * ends are supported, nodal loads on a few nodes and a plan-area load on the top hull faces.
     */
    static Case delaunay(int nx, int ny, int nz, long seed) {
        SplittableRandom rng = new SplittableRandom(seed);
        int n = nx * ny * nz;
        double[] xyz = new double[3 * n];
        boolean[] base = new boolean[n];
        int p = 0;
        for (int k = 0; k < nz; k++) for (int j = 0; j < ny; j++) for (int i = 0; i < nx; i++) {
            xyz[3 * p] = i + 0.4 * (rng.nextDouble() - 0.5);
            xyz[3 * p + 1] = j + 0.4 * (rng.nextDouble() - 0.5);
            xyz[3 * p + 2] = k == 0 ? 0.0 : k + 0.4 * (rng.nextDouble() - 0.5);
            base[p] = k == 0;
            p++;
        }
        Delaunay d = new Delaunay();
        d.build(xyz, n);
        Topology t = new Topology();
        t.build(d);
        Frame.Builder b = Frame.builder(Material.S355);
        for (int i = 0; i < n; i++) b.node(i, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], base[i], base[i], base[i]);
        int[] edges = t.edges();
        List<ChsSection> secs = CATALOGUE.sections();
        for (int e = 0; e < t.edgeCount(); e++) {
            int a = edges[2 * e], c = edges[2 * e + 1];
            boolean hidden = base[a] && base[c] && rng.nextInt(3) == 0;
            b.member(e, a, c, Double.NaN, secs.get(10 + rng.nextInt(Math.min(30, secs.size() - 10))), hidden);
        }
        int[] hull = d.hullFaces();
        int faces = 0;
        List<Integer> top = new ArrayList<>();
        for (int h = 0; h < d.hullFaceCount(); h++) {
            int a = hull[3 * h], c = hull[3 * h + 1], e = hull[3 * h + 2];
            double zmin = nz - 1.5;
            if (xyz[3 * a + 2] > zmin && xyz[3 * c + 2] > zmin && xyz[3 * e + 2] > zmin) {
                top.add(b.face(faces++, a, c, e));
            }
        }
        Frame f = build(b);
        List<LoadCase.NodalLoad> loads = new ArrayList<>();
        for (int q = 0; q < 8; q++) {
            int node = rng.nextInt(n);
            loads.add(new LoadCase.NodalLoad(node, 2000 * (rng.nextDouble() - 0.5), 2000 * (rng.nextDouble() - 0.5), -5000 * rng.nextDouble()));
        }
        int[] topFaces = top.stream().mapToInt(Integer::intValue).toArray();
        List<LoadCase> cases = List.of(
                new LoadCase("G", true, List.of(), List.of()),
                new LoadCase("S", false, loads, List.of(new LoadCase.AreaLoad(topFaces, 800.0, LoadCase.Direction.GRAVITY_PLAN_AREA))));
        List<Combination> combos = List.of(new Combination("ULS", Combination.LimitState.ULS, Map.of("G", 1.35, "S", 1.5)));
        boolean[] surface = new boolean[f.memberCount()];
        for (int e = 0; e < f.memberCount(); e++) surface[e] = base[f.start(e)] && base[f.end(e)];
        return new Case(f, cases, combos, surface);
    }

    private static Frame build(Frame.Builder b) {
        try {
            return b.build();
        } catch (InvalidFrameException e) {
            throw new IllegalStateException(e.getMessage(), e);
        }
    }
}
