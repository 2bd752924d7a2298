package org.phaseframe.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.phaseframe.geom.Tolerances;
import org.phaseframe.io.ObjWriter;

/** The generated meshes in resources/meshes are exactly what {@link Primitives} makes, and every bundled mesh is sound. */
class BundledMeshesTest {

    static Map<String, Mesh> generated() {
        Map<String, Mesh> m = new LinkedHashMap<>();
        m.put("sphere", Primitives.sphere(1.0, 4));
        m.put("tetrahedron", Primitives.tetrahedron(1.0));
        m.put("cube", Primitives.cube(1.0));
        m.put("torus_generated", Primitives.torus(1.0, 0.25, 64, 32));
        m.put("bottleneck", Primitives.bottleneck(0.2, 0.5));
        return m;
    }

    static String header(String name) {
        return "Phaseframe generated primitive '" + name + "' (org.phaseframe.mesh.Primitives), public domain (CC0)";
    }

    @Test
    void generatedFilesMatchTheGenerator() throws Exception {
        for (var e : generated().entrySet()) {
            Path f = Path.of("resources/meshes/" + e.getKey() + ".obj");
            assertTrue(Files.exists(f), f + " missing: run BundledMeshesTest.main to regenerate");
            assertEquals(ObjWriter.toText(e.getValue(), header(e.getKey())), Files.readString(f), f + " differs from its generator");
        }
    }

    @Test
    void everyGeneratedMeshIsWatertight() {
        for (var e : generated().entrySet()) {
            Mesh m = e.getValue();
            MeshValidator.Report r = MeshValidator.check(m, Tolerances.forBounds(m.bounds()));
            assertTrue(r.ok(), e.getKey() + ": " + r.lines());
            assertTrue(r.volume() > 0, e.getKey());
        }
    }

    /** Regenerates the files: {@code java -cp ... org.phaseframe.mesh.BundledMeshesTest}. */
    public static void main(String[] args) throws Exception {
        for (var e : generated().entrySet()) ObjWriter.write(e.getValue(), Path.of("resources/meshes/" + e.getKey() + ".obj"), header(e.getKey()));
    }
}
