package org.phaseframe.boundary;

import java.util.concurrent.atomic.AtomicLong;

/**
 * The recursive bounce of the thesis (Figure 15) over a {@link Bvh}: see
 * {@link Boundary#bounce}. Stateless; allocation-free after a thread's first query.
 */
final class Bounce {

    private Bounce() {}

    /**
     * The recursive bounce of the thesis (Figure 15). The segment p1 -> p2 is tested; at the first
     * face crossed from inside, p2 is reflected in the face plane and the bounce vector (hit point
     * -> reflected p2) is tested again, until a bounce vector crosses nothing. The displacement
     * p2 - p1 is reflected in every hit face plane as well, so that on return p1 = p2' - v' carries
     * the reflected Verlet momentum; in-plane motion is kept, so particles slide along faces.
     *
     * <p>Robustness: segments are tested extended by {@code tol.nudge()} at both ends (so an end
     * point within nudge of a face is treated as a hit); each reflected end point is kept at least
     * nudge behind the hit face; each restart point is moved nudge toward the hit face's centroid
     * and nudge into the volume (the thesis's nudge off shared edges and vertices). After
     * {@value Boundary#MAX_BOUNCES} bounces the particle is put back at its start p1 with zero velocity
     * (p1 = p2 = start) and {@link Boundary#bounceLimitHits()} is incremented.
     *
     * @param p1      in: start position, which must be inside; out: effective previous position
     * @param p2      in: proposed end position; out: corrected end position, inside
     * @param faceHit if not null, {@code faceHit[f]} is set true for every face hit (length >= faceCount)
     * @return the number of bounces (0: the segment crossed nothing and p1, p2 are unchanged)
     */
    static int bounce(Bvh tree, double nudge, AtomicLong limitHits, double[] p1, double[] p2, boolean[] faceHit) {
        final double[] td = tree.td, cen = tree.cen;
        final int[] faceOf = tree.faceOf;
        double sx = p1[0], sy = p1[1], sz = p1[2];
        double ex = p2[0], ey = p2[1], ez = p2[2];
        double dx = ex - sx, dy = ey - sy, dz = ez - sz;
        double len2 = dx * dx + dy * dy + dz * dz;
        if (len2 == 0) return 0;
        double vx = dx, vy = dy, vz = dz;
        Scratch s = tree.scratch.get();
        int n = 0;
        while (true) {
            double len = Math.sqrt(len2);
            double et = nudge / len;
            int slot = tree.hit(sx, sy, sz, dx, dy, dz, -et, 1 + et, false, s);
            if (slot < 0) break;
            if (n == Boundary.MAX_BOUNCES) {
                limitHits.incrementAndGet();
                double ox = p1[0], oy = p1[1], oz = p1[2];
                p2[0] = ox;
                p2[1] = oy;
                p2[2] = oz;
                return n;
            }
            n++;
            if (faceHit != null) faceHit[faceOf[slot]] = true;
            double t = Watertight.clamp01(s.hit[0]);
            double hx = sx + t * dx, hy = sy + t * dy, hz = sz + t * dz;
            double nx = td[Bvh.TS * slot], ny = td[Bvh.TS * slot + 1], nz = td[Bvh.TS * slot + 2];
            double d = td[Bvh.TS * slot + 3];
            // reflect the end point in the face plane, then keep it at least nudge behind the face
            double dist = nx * ex + ny * ey + nz * ez - d;
            ex -= 2 * dist * nx;
            ey -= 2 * dist * ny;
            ez -= 2 * dist * nz;
            double de = nx * ex + ny * ey + nz * ez - d;
            if (de > -nudge) {
                double k = de + nudge;
                ex -= k * nx;
                ey -= k * ny;
                ez -= k * nz;
            }
            double vn = vx * nx + vy * ny + vz * nz;
            vx -= 2 * vn * nx;
            vy -= 2 * vn * ny;
            vz -= 2 * vn * nz;
            // restart point: nudge toward the face centroid (off shared edges/vertices) and into the volume
            double gx = cen[3 * slot] - hx, gy = cen[3 * slot + 1] - hy, gz = cen[3 * slot + 2] - hz;
            double gl = Math.sqrt(gx * gx + gy * gy + gz * gz);
            if (gl > 0) {
                double k = gl > nudge ? nudge / gl : 1;
                hx += k * gx;
                hy += k * gy;
                hz += k * gz;
            }
            sx = hx - nudge * nx;
            sy = hy - nudge * ny;
            sz = hz - nudge * nz;
            dx = ex - sx;
            dy = ey - sy;
            dz = ez - sz;
            len2 = dx * dx + dy * dy + dz * dz;
            if (len2 == 0) break;
        }
        if (n == 0) return 0;
        p2[0] = ex;
        p2[1] = ey;
        p2[2] = ez;
        p1[0] = ex - vx;
        p1[1] = ey - vy;
        p1[2] = ez - vz;
        return n;
    }
}
