package org.phaseframe.io;

import org.phaseframe.sim.Simulation;

/**
 * A saved or loaded run: the volume it fills (mesh arrays, so a session file is self-contained) and
 * the simulation with its particles, generator and whole state. See {@link SessionFile}.
 *
 * @param volumeName    where the volume came from (informational, e.g. the OBJ file name)
 * @param meshXyz       the volume's vertices, x, y, z triples (m) — the mesh the boundary was built from
 * @param meshTriangles its triangles, 3 vertex indices each
 * @param seed          the run's original seed (informational: the generator's state is what continues)
 * @param simulation    the simulation; its boundary was built from the mesh with its own tolerances
 */
public record Session(String volumeName, double[] meshXyz, int[] meshTriangles, long seed, Simulation simulation) {

    public Session {
        if (volumeName == null) volumeName = "";
        if (meshXyz == null || meshTriangles == null || simulation == null) throw new IllegalArgumentException("mesh and simulation are required");
        if (meshTriangles.length / 3 != simulation.boundary().faceCount()) {
            throw new IllegalArgumentException("the mesh has " + meshTriangles.length / 3 + " triangles but the boundary " + simulation.boundary().faceCount() + " faces");
        }
    }
}
