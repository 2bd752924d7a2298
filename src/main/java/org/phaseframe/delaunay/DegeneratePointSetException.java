package org.phaseframe.delaunay;

/**
 * The point set has no tetrahedralisation: fewer than four distinct points, or all of them
 * collinear or coplanar (exactly, or once points closer than the merge distance are merged).
 *
 * <p>Thrown by {@link Delaunay#build}; the CLI turns it into a one-line bad-input message.
 */
public final class DegeneratePointSetException extends IllegalArgumentException {

    /** Why the set is degenerate. */
    public enum Reason { TOO_FEW_POINTS, ALL_COINCIDENT, ALL_COLLINEAR, ALL_COPLANAR }

    private final Reason reason;

    public DegeneratePointSetException(Reason reason, String message) {
        super(message);
        this.reason = reason;
    }

    public Reason reason() { return reason; }
}
