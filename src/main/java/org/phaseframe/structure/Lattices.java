package org.phaseframe.structure;

import java.util.HashMap;
import java.util.Map;

/**
 * Generated lattice frames for tests, benchmarks and baselines. Stateless.
 *
 * <p>The octet truss is the face-centred cubic lattice with every nearest-neighbour pair joined
 * (Fuller's octet truss; tetrahedra and octahedra, rigid). In doubled integer coordinates its nodes
 * are the points {@code (I, J, K)} with even {@code I + J + K}, and each joins the twelve at offsets
 * that are permutations of {@code (±1, ±1, 0)}.
 */
public final class Lattices {

    private Lattices() {}

    /**
     * An octet-truss block of {@code cellsX × cellsY × cellsZ} cubic cells of edge {@code cell},
     * with its {@code z = 0} face fully supported. Node ids and member ids are their indices.
     * Nodes: about {@code (2cx+1)(2cy+1)(2cz+1)/2}; members about six per node.
     *
     * @param cell edge of a cubic cell (m); the member length is {@code cell/√2}
     * @param area area of every member (m²)
     */
    public static Frame octetBlock(int cellsX, int cellsY, int cellsZ, double cell, double area, Material material) {
        if (cellsX < 1 || cellsY < 1 || cellsZ < 1) throw new IllegalArgumentException("at least one cell each way");
        Frame.Builder b = Frame.builder(material);
        Map<Long, Integer> index = new HashMap<>();
        int nx = 2 * cellsX, ny = 2 * cellsY, nz = 2 * cellsZ;
        double h = cell / 2;
        int id = 0;
        for (int k = 0; k <= nz; k++) {
            for (int j = 0; j <= ny; j++) {
                for (int i = 0; i <= nx; i++) {
                    if (((i + j + k) & 1) != 0) continue;
                    boolean base = k == 0;
                    b.node(id, i * h, j * h, k * h, base, base, base);
                    index.put(key(i, j, k), id++);
                }
            }
        }
        int[][] offsets = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};
        int mid = 0;
        for (int k = 0; k <= nz; k++) {
            for (int j = 0; j <= ny; j++) {
                for (int i = 0; i <= nx; i++) {
                    Integer a = index.get(key(i, j, k));
                    if (a == null) continue;
                    for (int[] o : offsets) {
                        Integer c = index.get(key(i + o[0], j + o[1], k + o[2]));
                        if (c != null) b.member(mid++, a, c, area);
                    }
                }
            }
        }
        try {
            return b.build();
        } catch (InvalidFrameException e) {
            throw new IllegalStateException("generated lattice is invalid: " + e.getMessage(), e);
        }
    }

    private static long key(int i, int j, int k) {
        return ((long) (i + 1) << 42) | ((long) (j + 1) << 21) | (k + 1);
    }
}
