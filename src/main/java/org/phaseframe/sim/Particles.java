package org.phaseframe.sim;

import java.util.Arrays;

/**
 * Particle state as structure of arrays (thesis "Development of the physics simulation sandbox").
 *
 * <p>Particle {@code i} is at P1 = ({@code x[i], y[i], z[i]}) (m), was at P0 = ({@code px[i], py[i],
 * pz[i]}) one step earlier, and accumulates the force of the current step in {@code fx, fy, fz}
 * (N, on unit mass, so numerically an acceleration in m/s²). {@code fixed[i]} particles are never moved
 * by the integrator in the gas and liquid states; {@code support[i]} ones stay fixed in the solid state
 * too (the thesis's "liquid and solid" fixed particles; "liquid only" ones are released when frozen).
 * A fixed particle on the boundary sits slightly inside it (thesis "Adapted Delaunay"); its exact
 * position is kept in {@code ex, ey, ez} and restored on export (for other particles these equal
 * the position at the time they were added). {@code forceFactor[i]} is the thesis's
 * relativeForceFactor (1 until freeze-thaw).
 * Arrays grow by doubling; valid entries are {@code [0, size())}. Not thread-safe: owned by the
 * simulation thread.
 */
public final class Particles {

    public double[] x, y, z, px, py, pz, fx, fy, fz, ex, ey, ez, forceFactor;
    public boolean[] fixed, support;
    private int size;

    public Particles(int capacity) {
        int c = Math.max(4, capacity);
        x = new double[c];
        y = new double[c];
        z = new double[c];
        px = new double[c];
        py = new double[c];
        pz = new double[c];
        fx = new double[c];
        fy = new double[c];
        fz = new double[c];
        ex = new double[c];
        ey = new double[c];
        ez = new double[c];
        forceFactor = new double[c];
        fixed = new boolean[c];
        support = new boolean[c];
    }

    /** Number of particles. */
    public int size() { return size; }

    /** Number of fixed particles. */
    public int fixedCount() {
        int n = 0;
        for (int i = 0; i < size; i++) if (fixed[i]) n++;
        return n;
    }

    /** Adds a free particle at rest at (x, y, z) (m), or one fixed in gas and liquid only; returns its index. */
    public int add(double x0, double y0, double z0, boolean isFixed) {
        return add(x0, y0, z0, isFixed, false, x0, y0, z0);
    }

    /**
     * Adds a particle at rest at (x, y, z) (m).
     *
     * @param isFixed   fixed in the gas and liquid states
     * @param isSupport fixed in the solid state too (a structural support); implies fixed
     * @param exactX    exact position to restore on export (m), e.g. on the boundary before the inward offset
     */
    public int add(double x0, double y0, double z0, boolean isFixed, boolean isSupport, double exactX, double exactY, double exactZ) {
        if (!Double.isFinite(x0) || !Double.isFinite(y0) || !Double.isFinite(z0)) {
            throw new IllegalArgumentException("particle position must be finite: " + x0 + ", " + y0 + ", " + z0);
        }
        if (size == x.length) grow(2 * size);
        int i = size++;
        x[i] = px[i] = x0;
        y[i] = py[i] = y0;
        z[i] = pz[i] = z0;
        fx[i] = fy[i] = fz[i] = 0;
        ex[i] = exactX;
        ey[i] = exactY;
        ez[i] = exactZ;
        forceFactor[i] = 1;
        fixed[i] = isFixed || isSupport;
        support[i] = isSupport;
        return i;
    }

    /** Removes particle {@code i}; the last particle takes its index. */
    public void remove(int i) {
        if (i < 0 || i >= size) throw new IndexOutOfBoundsException("no particle " + i + " (of " + size + ")");
        int last = --size;
        x[i] = x[last];
        y[i] = y[last];
        z[i] = z[last];
        px[i] = px[last];
        py[i] = py[last];
        pz[i] = pz[last];
        fx[i] = fx[last];
        fy[i] = fy[last];
        fz[i] = fz[last];
        ex[i] = ex[last];
        ey[i] = ey[last];
        ez[i] = ez[last];
        forceFactor[i] = forceFactor[last];
        fixed[i] = fixed[last];
        support[i] = support[last];
    }

    /** Number of supports (fixed in the solid state). */
    public int supportCount() {
        int n = 0;
        for (int i = 0; i < size; i++) if (support[i]) n++;
        return n;
    }

    /** Copies positions into {@code dest} as x, y, z triples (m), growing it if needed; returns the array used. */
    public double[] copyPositions(double[] dest) {
        double[] out = dest != null && dest.length >= 3 * size ? dest : new double[3 * Math.max(size, 4) + 3 * (size / 4)];
        for (int i = 0; i < size; i++) {
            out[3 * i] = x[i];
            out[3 * i + 1] = y[i];
            out[3 * i + 2] = z[i];
        }
        return out;
    }

    /** Exact positions for export (m): fixed particles at their exact place, others where they are. A new array. */
    public double[] exportPositions() {
        double[] out = positions();
        for (int i = 0; i < size; i++) {
            if (fixed[i]) {
                out[3 * i] = ex[i];
                out[3 * i + 1] = ey[i];
                out[3 * i + 2] = ez[i];
            }
        }
        return out;
    }

    /** Positions as x, y, z triples (m), a new array. */
    public double[] positions() {
        double[] out = new double[3 * size];
        for (int i = 0; i < size; i++) {
            out[3 * i] = x[i];
            out[3 * i + 1] = y[i];
            out[3 * i + 2] = z[i];
        }
        return out;
    }

    private void grow(int c) {
        x = Arrays.copyOf(x, c);
        y = Arrays.copyOf(y, c);
        z = Arrays.copyOf(z, c);
        px = Arrays.copyOf(px, c);
        py = Arrays.copyOf(py, c);
        pz = Arrays.copyOf(pz, c);
        fx = Arrays.copyOf(fx, c);
        fy = Arrays.copyOf(fy, c);
        fz = Arrays.copyOf(fz, c);
        ex = Arrays.copyOf(ex, c);
        ey = Arrays.copyOf(ey, c);
        ez = Arrays.copyOf(ez, c);
        forceFactor = Arrays.copyOf(forceFactor, c);
        fixed = Arrays.copyOf(fixed, c);
        support = Arrays.copyOf(support, c);
    }
}
