package org.phaseframe.ui;

import java.nio.file.Path;
import java.util.List;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.boundary.SurfaceContact;
import org.phaseframe.geom.Aabb;
import org.phaseframe.geom.Tolerances;
import org.phaseframe.io.BadInputException;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.mesh.Mesh;
import org.phaseframe.mesh.MeshValidator;

/**
 * A volume ready to fill: the checked mesh, its boundary and surface-contact helper, with the
 * mesh doctor's report. Immutable after construction and shared by all threads (the engine's
 * {@link Boundary} queries are thread-safe; the mesh arrays are never modified).
 *
 * @param file    where it was read from
 * @param volume  enclosed volume (m³)
 * @param normals unit face normals (the bounce directions), 3 per face
 */
record VolumeModel(Path file, Mesh mesh, Boundary boundary, SurfaceContact contact, Tolerances tolerances,
                   MeshValidator.Report report, List<String> repairs, double volume, double[] normals) {

    /** Loads and checks {@code file} (the mesh doctor; with {@code repair}, its repairs) and builds the boundary. */
    static VolumeModel load(Path file, boolean repair) throws BadInputException {
        VolumeLoader.Loaded v = VolumeLoader.load(file, repair);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        return new VolumeModel(file, v.mesh(), b, new SurfaceContact(v.mesh(), b), v.tolerances(), v.report(),
                v.actions(), v.report().volume(), b.faceNormals());
    }

    Aabb bounds() { return mesh.bounds(); }

    /** The doctor's report as lines for a dialog. */
    List<String> summary() {
        var r = report;
        var lines = new java.util.ArrayList<String>();
        lines.add(file.getFileName() + ": " + mesh.vertexCount() + " vertices, " + mesh.faceCount() + " faces, "
                + mesh.shellCount() + " shell(s)");
        lines.add(String.format(java.util.Locale.ROOT, "volume %.6g m³, watertight: %s", r.volume(), r.watertight() ? "yes" : "no"));
        for (MeshValidator.Shell s : r.shells()) {
            lines.add(String.format(java.util.Locale.ROOT, "shell %d: %d faces, %s, genus %d, volume %.6g m³", s.index(), s.faces(),
                    s.isVoid() ? "void" : "solid", s.genus(), Math.abs(s.signedVolume())));
        }
        if (repairs.isEmpty()) lines.add("no repairs needed");
        else for (String a : repairs) lines.add("repaired: " + a);
        return lines;
    }
}
