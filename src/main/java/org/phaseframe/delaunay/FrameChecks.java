package org.phaseframe.delaunay;

import java.util.Arrays;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.geom.PointGrid;

/**
 * Independent checks of a finished frame against its volume (PRODUCT.md "Measures"):
 * <ul>
 * <li><b>members outside</b>: visible members whose length outside the volume exceeds the allowable
 * intersecting edge length, measured by sampling point-in-volume along the member — not by the
 * segment queries the adapted filter itself uses. Must be 0.</li>
 * <li><b>surface gap</b>: points sampled uniformly by area on the volume's surface (seeded); for each,
 * the distance to the nearest frame node, divided by the mean member length; p95 and max.</li>
 * </ul>
 * Stateless.
 */
public final class FrameChecks {

    /** Samples per member for the outside-length check. */
    public static final int MEMBER_SAMPLES = 64;

    /** Surface points sampled for the surface gap. */
    public static final int SURFACE_SAMPLES = 20_000;

    private FrameChecks() {}

    /**
     * Visible members (edges of {@code frameTopology} not hidden) whose sampled length outside the
     * volume exceeds {@code allowedCrossing} by more than one sample spacing.
     */
    public static int membersOutside(double[] xyz, Topology frameTopology, Boundary boundary, double allowedCrossing) {
        int[] e = frameTopology.edges();
        int count = 0;
        for (int k = 0; k < frameTopology.edgeCount(); k++) {
            if (frameTopology.isHidden(k)) continue;
            int i = e[2 * k], j = e[2 * k + 1];
            if (outside(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], xyz[3 * j], xyz[3 * j + 1], xyz[3 * j + 2], boundary, allowedCrossing)) count++;
        }
        return count;
    }

    /**
     * Whether the member a–b counts as outside: its length outside the volume, sampled by
     * point-in-volume at {@value #MEMBER_SAMPLES} points, exceeds {@code allowedCrossing} (m) by
     * more than one sample spacing. The test of {@link #membersOutside}.
     */
    public static boolean outside(double ax, double ay, double az, double bx, double by, double bz, Boundary boundary, double allowedCrossing) {
        double dx = bx - ax, dy = by - ay, dz = bz - az;
        double len = Math.sqrt(dx * dx + dy * dy + dz * dz);
        int outside = 0;
        for (int s = 0; s < MEMBER_SAMPLES; s++) {
            double t = (s + 0.5) / MEMBER_SAMPLES;
            if (!boundary.contains(ax + t * dx, ay + t * dy, az + t * dz)) outside++;
        }
        double sampleLength = len / MEMBER_SAMPLES;
        return outside * sampleLength > allowedCrossing + sampleLength;
    }

    /** Surface gap figures, in mean member lengths. */
    public record SurfaceGap(double p95, double max, int samples) {}

    /**
     * The surface gap of the nodes {@code nodes} (x, y, z triples of {@code nodeCount} points) on
     * the surface {@code (meshXyz, tri)}, with a seeded sampler.
     */
    public static SurfaceGap surfaceGap(double[] meshXyz, int[] tri, double[] nodes, int nodeCount, double meanMemberLength, long seed) {
        if (nodeCount == 0 || !(meanMemberLength > 0)) return new SurfaceGap(Double.NaN, Double.NaN, 0);
        int faces = tri.length / 3;
        double[] cumulative = new double[faces];
        double total = 0;
        for (int f = 0; f < faces; f++) {
            total += area(meshXyz, tri, f);
            cumulative[f] = total;
        }
        PointGrid grid = new PointGrid(nodes, nodeCount);
        java.util.SplittableRandom rng = new java.util.SplittableRandom(seed);
        double[] gaps = new double[SURFACE_SAMPLES];
        for (int s = 0; s < SURFACE_SAMPLES; s++) {
            double r = rng.nextDouble() * total;
            int f = Arrays.binarySearch(cumulative, r);
            if (f < 0) f = -f - 1;
            f = Math.min(f, faces - 1);
            double u = rng.nextDouble(), v = rng.nextDouble();
            if (u + v > 1) {
                u = 1 - u;
                v = 1 - v;
            }
            int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], c = 3 * tri[3 * f + 2];
            double x = meshXyz[a] + u * (meshXyz[b] - meshXyz[a]) + v * (meshXyz[c] - meshXyz[a]);
            double y = meshXyz[a + 1] + u * (meshXyz[b + 1] - meshXyz[a + 1]) + v * (meshXyz[c + 1] - meshXyz[a + 1]);
            double z = meshXyz[a + 2] + u * (meshXyz[b + 2] - meshXyz[a + 2]) + v * (meshXyz[c + 2] - meshXyz[a + 2]);
            gaps[s] = grid.nearestDistance(x, y, z) / meanMemberLength;
        }
        Arrays.sort(gaps);
        return new SurfaceGap(gaps[(int) Math.ceil(0.95 * SURFACE_SAMPLES) - 1], gaps[SURFACE_SAMPLES - 1], SURFACE_SAMPLES);
    }

    private static double area(double[] p, int[] t, int f) {
        int a = 3 * t[3 * f], b = 3 * t[3 * f + 1], c = 3 * t[3 * f + 2];
        double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        return 0.5 * Math.sqrt(nx * nx + ny * ny + nz * nz);
    }
}
