package org.phaseframe.structure;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import org.phaseframe.geom.Aabb;

/**
 * The orthogonal baseline of the thesis's Table 1: a cubic grid of chords (along x and y) and
 * verticals, braced by a diagonal in every face and a body diagonal in every cell, clipped to a
 * volume. Each cubic cell is the Kuhn (Freudenthal) triangulation into six tetrahedra around its
 * diagonal from (i, j, k) to (i+1, j+1, k+1); all cells use the same diagonal directions, so the
 * tetrahedra of neighbouring cells share faces. Per node this gives 6 chord/vertical, 6 face
 * diagonal and 2 body diagonal members; the mean member length in an unclipped grid is
 * {@link #MEAN_LENGTH_FACTOR} × spacing.
 *
 * <p><b>Clipping.</b> A tetrahedron is kept when its four nodes are inside the region and its six
 * edges lie entirely inside it ({@link Region}); of the kept tetrahedra the largest face-connected
 * group is the truss (ties: the one found first). A face-connected group of tetrahedra is rigid —
 * each tetrahedron added across a face fixes its fourth node by three non-coplanar bars — so with
 * three or more non-collinear supported nodes the truss has no mechanism. The clipped grid steps
 * inside sloping boundaries by up to one cell, as a grid truss fitted into an irregular volume does.
 *
 * <p>Members are the kept tetrahedra's edges, nodes the grid points they use (node id = grid index
 * {@code i + (nx+1)(j + (ny+1)k)}, member id = its order). Supports by {@link SupportRegions}. The
 * hull faces of the kept tetrahedra (faces used by one of them) become the frame's faces, oriented
 * outwards. Stateless; O(cells) region queries.
 */
public final class OrthogonalTruss {

    /** Mean member length / grid spacing of an unclipped grid: (3 + 3√2 + √3) / 7 ≈ 1.2825. */
    public static final double MEAN_LENGTH_FACTOR = (3 + 3 * Math.sqrt(2) + Math.sqrt(3)) / 7;

    /** The volume the truss must stay inside. */
    public interface Region {
        /** True when the point (m) is inside the volume. */
        boolean contains(double x, double y, double z);

        /** True when the whole segment between two inside points (m) stays inside the volume. */
        boolean segmentInside(double ax, double ay, double az, double bx, double by, double bz);
    }

    /** The six tetrahedra of a unit cell, as corner offsets (bit 0 = +x, bit 1 = +y, bit 2 = +z). */
    private static final int[][] KUHN = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

    private OrthogonalTruss() {}

    /**
     * Generates the clipped grid truss.
     *
     * @param box           the volume's bounding box (m); the grid is centred in it with a margin
     *                      of at most half a spacing on each side (nodes never on the box's faces)
     * @param spacing       grid spacing (m), positive
     * @param region        the volume
     * @param section       every member's section
     * @param supportPoints support points for {@link SupportRegions#select} (m)
     * @param supportRadius their radius (m)
     * @throws IllegalArgumentException when no tetrahedron of the grid fits inside the region
     */
    public static Frame generate(Aabb box, double spacing, Region region, ChsSection section, Material material,
                                 double[] supportPoints, double supportRadius) {
        if (!(spacing > 0) || !Double.isFinite(spacing)) throw new IllegalArgumentException("spacing must be positive, got " + spacing);
        double[] lo = {box.minX(), box.minY(), box.minZ()}, ext = {box.maxX() - box.minX(), box.maxY() - box.minY(), box.maxZ() - box.minZ()};
        int[] cells = new int[3];
        double[] origin = new double[3];
        for (int a = 0; a < 3; a++) {
            cells[a] = Math.max(1, (int) Math.ceil(ext[a] / spacing) - 1);
            origin[a] = lo[a] + (ext[a] - cells[a] * spacing) / 2;
        }
        int nx = cells[0] + 1, ny = cells[1] + 1, nz = cells[2] + 1;
        int points = nx * ny * nz;
        if ((long) nx * ny * nz >= 1 << 21) throw new IllegalArgumentException("a " + spacing + " m grid has too many points (" + (long) nx * ny * nz + ") for this volume");
        // Inside test per grid point, once.
        byte[] inside = new byte[points];
        for (int k = 0; k < nz; k++) for (int j = 0; j < ny; j++) for (int i = 0; i < nx; i++) {
            int g = i + nx * (j + ny * k);
            inside[g] = (byte) (region.contains(origin[0] + i * spacing, origin[1] + j * spacing, origin[2] + k * spacing) ? 1 : 0);
        }
        // Segment test per grid edge (cached by its endpoints).
        Map<Long, Boolean> edgeInside = new HashMap<>();
        int nt = 6 * cells[0] * cells[1] * cells[2];
        int[] tet = new int[4 * nt];
        boolean[] kept = new boolean[nt];
        for (int k = 0; k < cells[2]; k++) for (int j = 0; j < cells[1]; j++) for (int i = 0; i < cells[0]; i++) {
            int c = i + cells[0] * (j + cells[1] * k);
            for (int t = 0; t < 6; t++) {
                int id = 6 * c + t;
                boolean ok = true;
                for (int v = 0; v < 4; v++) {
                    int corner = KUHN[t][v];
                    int g = (i + (corner & 1)) + nx * ((j + ((corner >> 1) & 1)) + ny * (k + ((corner >> 2) & 1)));
                    tet[4 * id + v] = g;
                    ok &= inside[g] == 1;
                }
                for (int a = 0; a < 4 && ok; a++) for (int b = a + 1; b < 4 && ok; b++) {
                    int ga = tet[4 * id + a], gb = tet[4 * id + b];
                    long key = ((long) Math.min(ga, gb) << 32) | Math.max(ga, gb);
                    Boolean in = edgeInside.get(key);
                    if (in == null) {
                        in = region.segmentInside(px(ga, nx, origin, spacing), py(ga, nx, ny, origin, spacing), pz(ga, nx, ny, origin, spacing),
                                px(gb, nx, origin, spacing), py(gb, nx, ny, origin, spacing), pz(gb, nx, ny, origin, spacing));
                        edgeInside.put(key, in);
                    }
                    ok = in;
                }
                kept[id] = ok;
            }
        }
        boolean[] truss = largestFaceConnected(tet, kept, nt);
        // Nodes, members and hull faces of the kept group.
        int[] node = new int[points];
        Arrays.fill(node, -1);
        int nodeCount = 0;
        for (int t = 0; t < nt; t++) if (truss[t]) for (int v = 0; v < 4; v++) if (node[tet[4 * t + v]] < 0) node[tet[4 * t + v]] = nodeCount++;
        if (nodeCount == 0) throw new IllegalArgumentException("no cell of a " + spacing + " m grid fits inside the volume");
        double[] xyz = new double[3 * nodeCount];
        int[] gridOf = new int[nodeCount];
        for (int g = 0; g < points; g++) {
            if (node[g] < 0) continue;
            gridOf[node[g]] = g;
            xyz[3 * node[g]] = px(g, nx, origin, spacing);
            xyz[3 * node[g] + 1] = py(g, nx, ny, origin, spacing);
            xyz[3 * node[g] + 2] = pz(g, nx, ny, origin, spacing);
        }
        boolean[] support = SupportRegions.select(xyz, supportPoints, supportRadius);
        Frame.Builder b = Frame.builder(material);
        for (int i = 0; i < nodeCount; i++) b.node(gridOf[i], xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], support[3 * i], support[3 * i + 1], support[3 * i + 2]);
        Map<Long, Integer> members = new HashMap<>();
        Map<Long, int[]> faceUse = new java.util.LinkedHashMap<>();
        for (int t = 0; t < nt; t++) {
            if (!truss[t]) continue;
            for (int a = 0; a < 4; a++) for (int c = a + 1; c < 4; c++) {
                int na = node[tet[4 * t + a]], nb = node[tet[4 * t + c]];
                long key = ((long) Math.min(na, nb) << 32) | Math.max(na, nb);
                if (!members.containsKey(key)) members.put(key, b.member(members.size(), Math.min(na, nb), Math.max(na, nb), section.area(), section, false));
            }
            for (int skip = 0; skip < 4; skip++) {
                int[] f = new int[3];
                for (int v = 0, q = 0; v < 4; v++) if (v != skip) f[q++] = node[tet[4 * t + v]];
                int[] sorted = f.clone();
                Arrays.sort(sorted);
                long key = ((long) sorted[0] << 42) | ((long) sorted[1] << 21) | sorted[2];
                int[] use = faceUse.get(key);
                if (use == null) faceUse.put(key, new int[] {f[0], f[1], f[2], node[tet[4 * t + skip]], 1});
                else use[4]++;
            }
        }
        int fid = 0;
        for (int[] u : faceUse.values()) {
            if (u[4] != 1) continue;
            // Orient away from the tetrahedron's fourth node.
            double[] nrm = new double[3];
            Frame.faceAreaVector(xyz, u[0], u[1], u[2], nrm);
            double d = 0;
            for (int a = 0; a < 3; a++) d += nrm[a] * (xyz[3 * u[0] + a] - xyz[3 * u[3] + a]);
            if (d > 0) b.face(fid++, u[0], u[1], u[2]); else b.face(fid++, u[0], u[2], u[1]);
        }
        try {
            return b.build();
        } catch (InvalidFrameException e) {
            throw new IllegalStateException("generated grid truss is invalid: " + e.problems().get(0), e);
        }
    }

    private static double px(int g, int nx, double[] o, double s) { return o[0] + (g % nx) * s; }

    private static double py(int g, int nx, int ny, double[] o, double s) { return o[1] + ((g / nx) % ny) * s; }

    private static double pz(int g, int nx, int ny, double[] o, double s) { return o[2] + (g / (nx * ny)) * s; }

    /** The largest group of kept tetrahedra connected through shared faces. */
    private static boolean[] largestFaceConnected(int[] tet, boolean[] kept, int nt) {
        Map<Long, Integer> firstByFace = new HashMap<>();
        int[] parent = new int[nt];
        for (int t = 0; t < nt; t++) parent[t] = t;
        for (int t = 0; t < nt; t++) {
            if (!kept[t]) continue;
            for (int skip = 0; skip < 4; skip++) {
                int[] f = new int[3];
                for (int v = 0, q = 0; v < 4; v++) if (v != skip) f[q++] = tet[4 * t + v];
                Arrays.sort(f);
                long key = ((long) f[0] << 42) | ((long) f[1] << 21) | f[2];
                Integer other = firstByFace.putIfAbsent(key, t);
                if (other != null) union(parent, t, other);
            }
        }
        int[] size = new int[nt];
        int best = -1;
        for (int t = 0; t < nt; t++) {
            if (!kept[t]) continue;
            int r = find(parent, t);
            size[r]++;
            if (best < 0 || size[r] > size[best]) best = r;
        }
        boolean[] out = new boolean[nt];
        if (best < 0) return out;
        for (int t = 0; t < nt; t++) out[t] = kept[t] && find(parent, t) == best;
        return out;
    }

    private static int find(int[] parent, int x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    }

    private static void union(int[] parent, int a, int b) {
        int ra = find(parent, a), rb = find(parent, b);
        if (ra != rb) parent[Math.max(ra, rb)] = Math.min(ra, rb);
    }
}
