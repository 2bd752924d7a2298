package org.phaseframe.mesh;

import java.util.Objects;

/**
 * Polygons as read from a file, before welding and triangulation: the raw input of the mesh doctor.
 *
 * <p>Vertex {@code v} has coordinates {@code xyz[3v..3v+2]} (the file's units, metres by convention)
 * and was read from line {@code vertexLine[v]}; polygon {@code p} has the 0-based vertex indices
 * {@code indices[start[p] .. start[p+1]-1]} in file order (its vertex order fixes its bounce side) and
 * was read from line {@code polygonLine[p]}. Lines are 1-based. Coordinates are finite and indices in
 * range (the reader guarantees both). Immutable by convention: the arrays are not copied.
 *
 * @param source      a name for messages, usually the file path
 */
public record PolygonSoup(String source, double[] xyz, int[] vertexLine, int[] start, int[] indices, int[] polygonLine) {

    public PolygonSoup {
        Objects.requireNonNull(source);
        if (xyz.length != 3 * vertexLine.length) throw new IllegalArgumentException("xyz must hold 3 numbers per vertex");
        if (start.length != polygonLine.length + 1) throw new IllegalArgumentException("start must have polygons + 1 entries");
    }

    public int vertexCount() { return vertexLine.length; }

    public int polygonCount() { return polygonLine.length; }

    /** Number of vertices of polygon {@code p}. */
    public int size(int p) { return start[p + 1] - start[p]; }

    /** The {@code k}-th vertex index of polygon {@code p}. */
    public int index(int p, int k) { return indices[start[p] + k]; }
}
