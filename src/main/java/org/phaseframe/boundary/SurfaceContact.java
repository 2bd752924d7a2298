package org.phaseframe.boundary;

import org.phaseframe.mesh.Mesh;

/**
 * How a point touches the boundary, and the direction that leads from it into the volume (thesis
 * "Adapted Delaunay tetrahedralisation": fixed particles on the boundary are offset a small
 * distance inward, their exact positions kept for export).
 *
 * <p>The four contact cases of the thesis: the point touches no face ({@link Contact#NONE}); one
 * face (inward direction: the face normal reversed); an edge between two faces (the two normals
 * averaged, reversed); a vertex shared by three or more faces (the angle-weighted vertex normal of
 * Jin et al. 2005, reversed — each face's normal weighted by its angle at the vertex, so a dense fan on
 * one side cannot outvote a single large face). "Touches" means within {@code Tolerances.contact()}.
 * Immutable, thread-safe; O(log F) per query plus the vertex fan.
 */
public final class SurfaceContact {

    /** The thesis's contact cases 1–4. */
    public enum Contact { NONE, FACE, EDGE, VERTEX }

    /** Halvings of the offset tried before a point is judged impossible to move inside. */
    public static final int MAX_SHRINK = 20;

    private final Mesh mesh;
    private final Boundary boundary;
    private final double[] normals;

    public SurfaceContact(Mesh mesh, Boundary boundary) {
        if (mesh.faceCount() != boundary.faceCount()) throw new IllegalArgumentException("mesh and boundary differ");
        this.mesh = mesh;
        this.boundary = boundary;
        this.normals = boundary.faceNormals();
    }

    /**
     * Classifies the contact of (x, y, z) and writes the unit inward direction into {@code dir}
     * (zeros for {@link Contact#NONE}).
     */
    public Contact inwardDirection(double x, double y, double z, double[] dir) {
        double[] c = new double[3];
        int f = boundary.closestPoint(x, y, z, c);
        double tol = boundary.tolerances().contact();
        double d = Math.sqrt(sq(c[0] - x) + sq(c[1] - y) + sq(c[2] - z));
        dir[0] = dir[1] = dir[2] = 0;
        if (f < 0 || d > tol) return Contact.NONE;
        int[] t = mesh.triangles();
        double[] p = mesh.xyz();
        for (int k = 0; k < 3; k++) {
            int v = t[3 * f + k];
            if (Math.sqrt(sq(p[3 * v] - c[0]) + sq(p[3 * v + 1] - c[1]) + sq(p[3 * v + 2] - c[2])) <= tol) {
                vertexInward(v, dir);
                return Contact.VERTEX;
            }
        }
        for (int k = 0; k < 3; k++) {
            int h = 3 * f + k;
            int a = t[h], b = t[Mesh.next(h)];
            if (distanceToSegment(c, p, a, b) <= tol) {
                int g = mesh.twin(h) >= 0 ? mesh.twin(h) / 3 : f;
                for (int i = 0; i < 3; i++) dir[i] = -(normals[3 * f + i] + normals[3 * g + i]);
                normalise(dir);
                return Contact.EDGE;
            }
        }
        for (int i = 0; i < 3; i++) dir[i] = -normals[3 * f + i];
        return Contact.FACE;
    }

    /** The reversed angle-weighted normal of mesh vertex {@code v}, unit length, into {@code dir}. */
    public void vertexInward(int v, double[] dir) {
        double[] p = mesh.xyz();
        int[] t = mesh.triangles();
        dir[0] = dir[1] = dir[2] = 0;
        int h0 = mesh.outgoing(v);
        int h = h0;
        int guard = 0;
        do {
            int f = h / 3;
            int a = t[Mesh.next(h)], b = t[Mesh.prev(h)];
            double ux = p[3 * a] - p[3 * v], uy = p[3 * a + 1] - p[3 * v + 1], uz = p[3 * a + 2] - p[3 * v + 2];
            double wx = p[3 * b] - p[3 * v], wy = p[3 * b + 1] - p[3 * v + 1], wz = p[3 * b + 2] - p[3 * v + 2];
            double cross = Math.sqrt(sq(uy * wz - uz * wy) + sq(uz * wx - ux * wz) + sq(ux * wy - uy * wx));
            double angle = Math.atan2(cross, ux * wx + uy * wy + uz * wz);
            for (int i = 0; i < 3; i++) dir[i] -= angle * normals[3 * f + i];
            int tw = mesh.twin(Mesh.prev(h));
            if (tw < 0) break;
            h = tw;
        } while (h != h0 && ++guard < 10_000);
        normalise(dir);
    }

    /**
     * Moves (x, y, z) into the volume by {@code distance} along its inward direction, shrinking the
     * step while the result would fall outside; writes the moved point into {@code out} and returns
     * the contact case. A point that touches nothing is copied unchanged. Throws
     * {@link IllegalArgumentException} if no inside point is found (the point is outside the volume).
     */
    public Contact offsetInward(double x, double y, double z, double distance, double[] out) {
        double[] dir = new double[3];
        Contact c = inwardDirection(x, y, z, dir);
        return move(c, x, y, z, dir, distance, out);
    }

    /** As {@link #offsetInward} for a point known to be mesh vertex {@code v} (case 4). */
    public Contact offsetVertexInward(int v, double distance, double[] out) {
        double[] dir = new double[3];
        vertexInward(v, dir);
        return move(Contact.VERTEX, mesh.x(v), mesh.y(v), mesh.z(v), dir, distance, out);
    }

    private Contact move(Contact c, double x, double y, double z, double[] dir, double distance, double[] out) {
        double step = c == Contact.NONE ? 0 : distance;
        for (int k = 0; k <= MAX_SHRINK; k++) {
            out[0] = x + step * dir[0];
            out[1] = y + step * dir[1];
            out[2] = z + step * dir[2];
            if (boundary.contains(out[0], out[1], out[2])) return c;
            if (c == Contact.NONE) break;
            step *= 0.5;
        }
        throw new IllegalArgumentException("point (" + x + ", " + y + ", " + z + ") is outside the volume");
    }

    private static double distanceToSegment(double[] c, double[] p, int a, int b) {
        double ex = p[3 * b] - p[3 * a], ey = p[3 * b + 1] - p[3 * a + 1], ez = p[3 * b + 2] - p[3 * a + 2];
        double wx = c[0] - p[3 * a], wy = c[1] - p[3 * a + 1], wz = c[2] - p[3 * a + 2];
        double len2 = ex * ex + ey * ey + ez * ez;
        double s = len2 > 0 ? Math.max(0, Math.min(1, (wx * ex + wy * ey + wz * ez) / len2)) : 0;
        return Math.sqrt(sq(wx - s * ex) + sq(wy - s * ey) + sq(wz - s * ez));
    }

    private static void normalise(double[] d) {
        double l = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (l > 0) {
            d[0] /= l;
            d[1] /= l;
            d[2] /= l;
        }
    }

    private static double sq(double v) { return v * v; }
}
