package org.phaseframe.boundary;

/**
 * Distance queries of a {@link Boundary}: the closest surface point (BVH traversal by box
 * distance, nearer child first, Ericson's closest point on a triangle) and the generalised
 * winding number (an O(F) loop over every face, the independent containment reference).
 * Stateless; allocation-free after a thread's first query. Package-private: {@link Boundary}
 * documents the contract.
 */
final class ClosestPoint {

    private ClosestPoint() {}

    /**
     * Generalised winding number (Jacobson et al. 2013): the sum over faces of the signed solid
     * angle subtended at the point (Van Oosterom and Strackee 1983), divided by 4 pi. About 1
     * inside the fillable region, 0 outside and 0 inside a void; about 0.5 on the surface. O(F),
     * independent of the BVH and of {@link Boundary#contains}. Allocation-free and thread-safe.
     */
    static double windingNumber(Bvh t, double x, double y, double z) {
        final double[] td = t.td;
        final int faceCount = t.faceCount;
        double sum = 0;
        for (int slot = 0; slot < faceCount; slot++) {
            int o = Bvh.TS * slot + Bvh.TV;
            double ax = td[o] - x, ay = td[o + 1] - y, az = td[o + 2] - z;
            double bx = td[o + 3] - x, by = td[o + 4] - y, bz = td[o + 5] - z;
            double cx = td[o + 6] - x, cy = td[o + 7] - y, cz = td[o + 8] - z;
            double la = Math.sqrt(ax * ax + ay * ay + az * az);
            double lb = Math.sqrt(bx * bx + by * by + bz * bz);
            double lc = Math.sqrt(cx * cx + cy * cy + cz * cz);
            double det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
            double den = la * lb * lc + (ax * bx + ay * by + az * bz) * lc
                    + (ax * cx + ay * cy + az * cz) * lb + (bx * cx + by * cy + bz * cz) * la;
            sum += Math.atan2(det, den);
        }
        return sum / (2 * Math.PI);
    }

    /**
     * The closest point of the surface to (x, y, z).
     *
     * @param out length >= 3; receives the closest point
     * @return the index of a face containing that point (ties broken arbitrarily)
     */
    static int closestPoint(Bvh t, double x, double y, double z, double[] out) {
        Scratch s = t.scratch.get();
        int[] stack = s.stack;
        double[] tstack = s.tstack;
        final int[] bb = t.bb;
        double bestD2 = Double.POSITIVE_INFINITY;
        int best = -1;
        double bx = 0, by = 0, bz = 0;
        double[] cp = s.hit;
        int sp = 0;
        stack[sp] = 0;
        tstack[sp] = 0;
        sp++;
        while (sp > 0) {
            sp--;
            if (tstack[sp] > bestD2) continue;
            int node = stack[sp];
            double d0 = boxDist2(bb, node * Bvh.NS, x, y, z), d1 = boxDist2(bb, node * Bvh.NS + 6, x, y, z);
            int l0 = bb[Bvh.NS * node + 12], l1 = bb[Bvh.NS * node + 13];
            if (d1 < d0) {
                int tl = l0; l0 = l1; l1 = tl;
                double td = d0; d0 = d1; d1 = td;
            }
            // leaves now (near first), internal nodes pushed far first
            for (int c = 0; c < 2; c++) {
                int l = c == 0 ? l0 : l1;
                double dd = c == 0 ? d0 : d1;
                if (l >= 0 || dd > bestD2) continue;
                int code = ~l;
                int start = code >>> 4, end = start + (code & 15);
                for (int slot = start; slot < end; slot++) {
                    closestOnTriangle(t.td, slot, x, y, z, cp);
                    double ex = cp[0] - x, ey = cp[1] - y, ez = cp[2] - z;
                    double d2 = ex * ex + ey * ey + ez * ez;
                    if (d2 < bestD2) {
                        bestD2 = d2;
                        best = slot;
                        bx = cp[0];
                        by = cp[1];
                        bz = cp[2];
                    }
                }
            }
            if (l1 >= 0 && d1 <= bestD2) {
                stack[sp] = l1;
                tstack[sp] = d1;
                sp++;
            }
            if (l0 >= 0 && d0 <= bestD2) {
                stack[sp] = l0;
                tstack[sp] = d0;
                sp++;
            }
        }
        out[0] = bx;
        out[1] = by;
        out[2] = bz;
        return t.faceOf[best];
    }

    private static double boxDist2(int[] bb, int b, double x, double y, double z) {
        double dx = Math.max(Math.max(fl(bb[b]) - x, x - fl(bb[b + 3])), 0);
        double dy = Math.max(Math.max(fl(bb[b + 1]) - y, y - fl(bb[b + 4])), 0);
        double dz = Math.max(Math.max(fl(bb[b + 2]) - z, z - fl(bb[b + 5])), 0);
        return dx * dx + dy * dy + dz * dz; // an empty box gives +inf
    }

    /** Closest point of slot's triangle to p (Ericson, Real-Time Collision Detection, 5.1.5). */
    private static void closestOnTriangle(double[] td, int slot, double px, double py, double pz, double[] out) {
        int o = Bvh.TS * slot + Bvh.TV;
        double ax = td[o], ay = td[o + 1], az = td[o + 2];
        double abx = td[o + 3] - ax, aby = td[o + 4] - ay, abz = td[o + 5] - az;
        double acx = td[o + 6] - ax, acy = td[o + 7] - ay, acz = td[o + 8] - az;
        double apx = px - ax, apy = py - ay, apz = pz - az;
        double d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
        if (d1 <= 0 && d2 <= 0) { set(out, ax, ay, az); return; }
        double bpx = px - td[o + 3], bpy = py - td[o + 4], bpz = pz - td[o + 5];
        double d3 = abx * bpx + aby * bpy + abz * bpz, d4 = acx * bpx + acy * bpy + acz * bpz;
        if (d3 >= 0 && d4 <= d3) { set(out, td[o + 3], td[o + 4], td[o + 5]); return; }
        double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) {
            double v = d1 / (d1 - d3);
            set(out, ax + v * abx, ay + v * aby, az + v * abz);
            return;
        }
        double cpx = px - td[o + 6], cpy = py - td[o + 7], cpz = pz - td[o + 8];
        double d5 = abx * cpx + aby * cpy + abz * cpz, d6 = acx * cpx + acy * cpy + acz * cpz;
        if (d6 >= 0 && d5 <= d6) { set(out, td[o + 6], td[o + 7], td[o + 8]); return; }
        double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            double w = d2 / (d2 - d6);
            set(out, ax + w * acx, ay + w * acy, az + w * acz);
            return;
        }
        double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
            double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            double bx = td[o + 3], by = td[o + 4], bz = td[o + 5];
            set(out, bx + w * (td[o + 6] - bx), by + w * (td[o + 7] - by), bz + w * (td[o + 8] - bz));
            return;
        }
        double sum = va + vb + vc;
        if (!(sum > 0)) { set(out, ax, ay, az); return; } // degenerate triangle: any vertex
        double denom = 1.0 / sum;
        double v = vb * denom, w = vc * denom;
        set(out, ax + abx * v + acx * w, ay + aby * v + acy * w, az + abz * v + acz * w);
    }

    private static void set(double[] out, double x, double y, double z) {
        out[0] = x;
        out[1] = y;
        out[2] = z;
    }

    private static float fl(int bits) { return Float.intBitsToFloat(bits); }
}
