package org.phaseframe.mesh;

/**
 * Splits a planar (or nearly planar) polygon into triangles by ear clipping in its best-fit plane.
 *
 * <p>The polygon's vertex order is kept in every triangle, so each triangle has the polygon's
 * bounce side. Convex or concave simple polygons are triangulated exactly; a self-intersecting
 * polygon still yields {@code n-2} triangles (by falling back to a fan once no ear is found), which
 * the mesh doctor then reports if they are degenerate. O(n²) per polygon. Stateless, thread-safe.
 */
public final class Triangulator {

    private Triangulator() {}

    /**
     * Triangulates the polygon with vertices {@code poly[0..n-1]} (indices into {@code xyz}) and
     * writes {@code 3(n-2)} indices into {@code out} from {@code offset}. Returns the new offset.
     */
    public static int triangulate(double[] xyz, int[] poly, int n, int[] out, int offset) {
        if (n == 3) {
            out[offset] = poly[0];
            out[offset + 1] = poly[1];
            out[offset + 2] = poly[2];
            return offset + 3;
        }
        // Newell normal: robust best-fit plane orientation of the polygon.
        double nx = 0, ny = 0, nz = 0;
        for (int i = 0; i < n; i++) {
            int a = 3 * poly[i], b = 3 * poly[(i + 1) % n];
            nx += (xyz[a + 1] - xyz[b + 1]) * (xyz[a + 2] + xyz[b + 2]);
            ny += (xyz[a + 2] - xyz[b + 2]) * (xyz[a] + xyz[b]);
            nz += (xyz[a] - xyz[b]) * (xyz[a + 1] + xyz[b + 1]);
        }
        // Project onto the plane whose axis is the normal's largest component.
        int drop = Math.abs(nx) >= Math.abs(ny) && Math.abs(nx) >= Math.abs(nz) ? 0 : Math.abs(ny) >= Math.abs(nz) ? 1 : 2;
        double sign = (drop == 0 ? nx : drop == 1 ? ny : nz) >= 0 ? 1 : -1;
        int u = (drop + 1) % 3, v = (drop + 2) % 3;
        double[] pu = new double[n], pv = new double[n];
        for (int i = 0; i < n; i++) {
            pu[i] = xyz[3 * poly[i] + u];
            pv[i] = sign * xyz[3 * poly[i] + v];
        }
        int[] ring = new int[n];
        for (int i = 0; i < n; i++) ring[i] = i;
        int m = n;
        int guard = 0;
        int i = 0;
        while (m > 3) {
            int ip = ring[(i + m - 1) % m], ic = ring[i % m], in = ring[(i + 1) % m];
            if (isEar(pu, pv, ring, m, ip, ic, in)) {
                out[offset++] = poly[ip];
                out[offset++] = poly[ic];
                out[offset++] = poly[in];
                int at = i % m;
                System.arraycopy(ring, at + 1, ring, at, m - at - 1);
                m--;
                guard = 0;
                if (i >= m) i = 0;
            } else {
                i = (i + 1) % m;
                if (++guard > m) {
                    // No ear: not a simple polygon. Fan the rest; the doctor reports what degenerates.
                    for (int k = 1; k + 1 < m; k++) {
                        out[offset++] = poly[ring[0]];
                        out[offset++] = poly[ring[k]];
                        out[offset++] = poly[ring[k + 1]];
                    }
                    return offset;
                }
            }
        }
        out[offset++] = poly[ring[0]];
        out[offset++] = poly[ring[1]];
        out[offset++] = poly[ring[2]];
        return offset;
    }

    private static boolean isEar(double[] pu, double[] pv, int[] ring, int m, int a, int b, int c) {
        double cross = (pu[b] - pu[a]) * (pv[c] - pv[a]) - (pv[b] - pv[a]) * (pu[c] - pu[a]);
        if (cross <= 0) return false; // reflex or collinear corner
        for (int k = 0; k < m; k++) {
            int p = ring[k];
            if (p == a || p == b || p == c) continue;
            if (inTriangle(pu[p], pv[p], pu[a], pv[a], pu[b], pv[b], pu[c], pv[c])) return false;
        }
        return true;
    }

    private static boolean inTriangle(double x, double y, double ax, double ay, double bx, double by, double cx, double cy) {
        double d1 = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
        double d2 = (cx - bx) * (y - by) - (cy - by) * (x - bx);
        double d3 = (ax - cx) * (y - cy) - (ay - cy) * (x - cx);
        return d1 >= 0 && d2 >= 0 && d3 >= 0;
    }
}
