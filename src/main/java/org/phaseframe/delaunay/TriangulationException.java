package org.phaseframe.delaunay;

/**
 * An internal failure of the tetrahedralisation that the robust predicates should make
 * impossible (a point that cannot be located, an empty conflict region). Carries the point index
 * and what was being done, like JTS's {@code LocateFailureException}. Seeing one is a bug.
 */
public final class TriangulationException extends IllegalStateException {

    private final int point;

    public TriangulationException(int point, String message) {
        super("point " + point + ": " + message);
        this.point = point;
    }

    /** The input index of the point being inserted. */
    public int point() { return point; }
}
