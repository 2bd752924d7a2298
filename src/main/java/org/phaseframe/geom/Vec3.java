package org.phaseframe.geom;

/**
 * An immutable 3D vector or point, in metres unless a caller documents otherwise.
 *
 * <p>For use outside hot loops (set-up, I/O, tests). Hot loops work on {@code double[]} arrays
 * and never allocate {@code Vec3}s. Thread-safe (immutable).
 */
public record Vec3(double x, double y, double z) {

    /** The origin. */
    public static final Vec3 ZERO = new Vec3(0, 0, 0);

    public Vec3 plus(Vec3 o) { return new Vec3(x + o.x, y + o.y, z + o.z); }

    public Vec3 minus(Vec3 o) { return new Vec3(x - o.x, y - o.y, z - o.z); }

    public Vec3 times(double s) { return new Vec3(x * s, y * s, z * s); }

    public double dot(Vec3 o) { return x * o.x + y * o.y + z * o.z; }

    public Vec3 cross(Vec3 o) { return new Vec3(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x); }

    public double length() { return Math.sqrt(x * x + y * y + z * z); }

    public double distance(Vec3 o) { return minus(o).length(); }

    /** This vector scaled to unit length; the zero vector stays zero. */
    public Vec3 normalized() {
        double l = length();
        return l == 0 ? this : times(1.0 / l);
    }

    /** True when every component is finite (neither NaN nor infinite). */
    public boolean isFinite() { return Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z); }
}
