package org.phaseframe.structure;

/**
 * One support rule for every frame of a comparison: given the support points (where the
 * surrounding structure meets the volume, m), a node is supported on all three axes when it is the
 * node nearest to some support point, or lies within {@code radius} (m) of one. The same points and
 * radius applied to two frames give them the same support regions, whatever their node layout.
 * Stateless; O(nodes × points).
 */
public final class SupportRegions {

    private SupportRegions() {}

    /**
     * Per-axis support flags ({@code 3n}) for nodes at {@code xyz} (3 per node).
     *
     * @param points support points, x, y, z triples (m); at least one
     * @param radius nodes within this distance (m, ≥ 0) of a point are supported too
     * @throws IllegalArgumentException with no nodes, no points, or a negative radius
     */
    public static boolean[] select(double[] xyz, double[] points, double radius) {
        int n = xyz.length / 3, np = points.length / 3;
        if (n == 0 || np == 0) throw new IllegalArgumentException("need nodes and support points");
        if (!(radius >= 0)) throw new IllegalArgumentException("radius must be non-negative, got " + radius);
        boolean[] out = new boolean[3 * n];
        double r2 = radius * radius;
        for (int p = 0; p < np; p++) {
            double px = points[3 * p], py = points[3 * p + 1], pz = points[3 * p + 2];
            int best = -1;
            double bestD = Double.POSITIVE_INFINITY;
            for (int i = 0; i < n; i++) {
                double dx = xyz[3 * i] - px, dy = xyz[3 * i + 1] - py, dz = xyz[3 * i + 2] - pz;
                double d = dx * dx + dy * dy + dz * dz;
                if (d < bestD) {
                    bestD = d;
                    best = i;
                }
                if (d <= r2) out[3 * i] = out[3 * i + 1] = out[3 * i + 2] = true;
            }
            out[3 * best] = out[3 * best + 1] = out[3 * best + 2] = true;
        }
        return out;
    }

    /** The largest distance (m) from a support point to its nearest node: how far the rule had to reach. */
    public static double largestReach(double[] xyz, double[] points) {
        double worst = 0;
        for (int p = 0; p < points.length / 3; p++) {
            double best = Double.POSITIVE_INFINITY;
            for (int i = 0; i < xyz.length / 3; i++) {
                double dx = xyz[3 * i] - points[3 * p], dy = xyz[3 * i + 1] - points[3 * p + 1], dz = xyz[3 * i + 2] - points[3 * p + 2];
                best = Math.min(best, dx * dx + dy * dy + dz * dz);
            }
            worst = Math.max(worst, Math.sqrt(best));
        }
        return worst;
    }
}
