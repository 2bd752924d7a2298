package org.phaseframe.geom;

import java.math.BigDecimal;

/**
 * Robust geometric predicates: a floating-point filter first, an exact fallback when the filter
 * cannot decide the sign.
 *
 * <p>The filter uses Shewchuk's static error bound for orient3d ("Adaptive Precision
 * Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997); the exact path evaluates
 * the determinant in {@link BigDecimal}, which is exact for double inputs. Results are exact signs
 * for any finite double input. Thread-safe (stateless apart from a statistics counter).
 */
public final class Predicates {

    private static final double EPS = 0x1p-53;
    private static final double O3D_ERRBOUND = (7.0 + 56.0 * EPS) * EPS;

    private static long exactCalls;

    private Predicates() {}

    /**
     * Sign of the orientation of d with respect to the plane through a, b, c: positive when d lies
     * below the plane, i.e. a, b, c appear counter-clockwise seen from d's side negated; equivalently
     * the sign of det[a-d, b-d, c-d] (Shewchuk's convention). Zero when the four points are coplanar.
     */
    public static double orient3d(double ax, double ay, double az, double bx, double by, double bz,
                                  double cx, double cy, double cz, double dx, double dy, double dz) {
        double adx = ax - dx, bdx = bx - dx, cdx = cx - dx;
        double ady = ay - dy, bdy = by - dy, cdy = cy - dy;
        double adz = az - dz, bdz = bz - dz, cdz = cz - dz;
        double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
        double cdxady = cdx * ady, adxcdy = adx * cdy;
        double adxbdy = adx * bdy, bdxady = bdx * ady;
        double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
        double permanent = (Math.abs(bdxcdy) + Math.abs(cdxbdy)) * Math.abs(adz)
                + (Math.abs(cdxady) + Math.abs(adxcdy)) * Math.abs(bdz)
                + (Math.abs(adxbdy) + Math.abs(bdxady)) * Math.abs(cdz);
        double bound = O3D_ERRBOUND * permanent;
        if (det > bound || -det > bound) return det;
        return orient3dExact(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz);
    }

    /** The exact sign (-1, 0, 1) of {@link #orient3d}, always computed in exact arithmetic. */
    public static double orient3dExact(double ax, double ay, double az, double bx, double by, double bz,
                                       double cx, double cy, double cz, double dx, double dy, double dz) {
        exactCalls++;
        BigDecimal dX = new BigDecimal(dx), dY = new BigDecimal(dy), dZ = new BigDecimal(dz);
        BigDecimal adx = new BigDecimal(ax).subtract(dX), ady = new BigDecimal(ay).subtract(dY), adz = new BigDecimal(az).subtract(dZ);
        BigDecimal bdx = new BigDecimal(bx).subtract(dX), bdy = new BigDecimal(by).subtract(dY), bdz = new BigDecimal(bz).subtract(dZ);
        BigDecimal cdx = new BigDecimal(cx).subtract(dX), cdy = new BigDecimal(cy).subtract(dY), cdz = new BigDecimal(cz).subtract(dZ);
        BigDecimal det = adz.multiply(bdx.multiply(cdy).subtract(cdx.multiply(bdy)))
                .add(bdz.multiply(cdx.multiply(ady).subtract(adx.multiply(cdy))))
                .add(cdz.multiply(adx.multiply(bdy).subtract(bdx.multiply(ady))));
        return det.signum();
    }

    /** How many times an exact fallback has run since start-up (all threads, approximate). */
    public static long exactCalls() { return exactCalls; }
}
