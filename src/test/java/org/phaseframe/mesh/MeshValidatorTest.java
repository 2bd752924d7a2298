package org.phaseframe.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.phaseframe.geom.Tolerances;
import org.phaseframe.io.ObjReader;
import org.phaseframe.io.ObjWriter;

class MeshValidatorTest {

    private static Mesh obj(String text) throws Exception {
        return MeshBuilder.build(ObjReader.parse("m.obj", text.getBytes(StandardCharsets.UTF_8)));
    }

    private static MeshValidator.Report check(Mesh m) {
        return MeshValidator.check(m, Tolerances.forBounds(m.bounds()));
    }

    /** The OBJ text of a mesh with face {@code drop} removed (0-based) and faces listed from line 1 after the vertices. */
    private static String withoutFace(Mesh m, int drop) {
        String[] lines = ObjWriter.toText(m).split("\n");
        StringBuilder b = new StringBuilder();
        int f = 0;
        for (String l : lines) {
            if (l.startsWith("f ") && f++ == drop) continue;
            b.append(l).append('\n');
        }
        return b.toString();
    }

    @Test
    void primitivesAreWatertightWithTheRightVolumes() {
        Mesh sphere = Primitives.sphere(1, 3);
        MeshValidator.Report r = check(sphere);
        assertTrue(r.ok(), r.lines().toString());
        assertTrue(r.watertight());
        // An inscribed polyhedron of 1280 faces: a little under the sphere, within 1%.
        assertTrue(r.volume() < 4 * Math.PI / 3 && r.volume() > 0.99 * 4 * Math.PI / 3, "volume " + r.volume());
        assertEquals(0, r.shells().get(0).genus());
        Mesh torus = Primitives.torus(1, 0.25, 48, 24);
        MeshValidator.Report t = check(torus);
        assertTrue(t.ok(), t.lines().toString());
        assertEquals(1, t.shells().get(0).genus());
        double exact = 2 * Math.PI * Math.PI * 1 * 0.25 * 0.25;
        assertTrue(t.volume() < exact && t.volume() > 0.98 * exact, "torus volume " + t.volume());
        assertEquals(8.0, check(Primitives.cube(2)).volume(), 1e-12);
        double edge = 2;
        assertEquals(edge * edge * edge / (6 * Math.sqrt(2)), check(Primitives.tetrahedron(edge)).volume(), 1e-12);
        MeshValidator.Report b = check(Primitives.bottleneck(0.2, 0.5));
        assertTrue(b.ok(), b.lines().toString());
        assertEquals(2 + 0.2 * 0.2 * 0.5, b.volume(), 1e-12);
        assertEquals(1, b.shells().size());
    }

    @Test
    void holeIsOneLineNamingTheOpenEdges() throws Exception {
        Mesh cube = Primitives.cube(1);
        MeshValidator.Report r = check(obj(withoutFace(cube, 3)));
        assertEquals(1, r.problems().size(), r.lines().toString());
        String line = r.lines().get(0);
        assertEquals(MeshValidator.Kind.OPEN_EDGES, r.problems().get(0).kind());
        assertTrue(line.startsWith("m.obj: not closed: 3 open edges"), line);
        assertTrue(line.contains("of face at line"), line);
        assertFalse(r.watertight());
    }

    @Test
    void inconsistentOrientationIsReportedAndRepaired() throws Exception {
        Mesh cube = Primitives.cube(1);
        int[] t = cube.triangles().clone();
        int tmp = t[1];
        t[1] = t[2];
        t[2] = tmp;
        Mesh bad = MeshBuilder.fromTriangles("flip", cube.xyz(), t);
        MeshValidator.Report r = check(bad);
        assertTrue(r.has(MeshValidator.Kind.INCONSISTENT_ORIENTATION), r.lines().toString());
        MeshRepair.Result fixed = MeshRepair.repair(bad, Tolerances.forBounds(bad.bounds()));
        MeshValidator.Report after = check(fixed.mesh());
        assertTrue(after.ok(), after.lines().toString());
        assertEquals(1.0, after.volume(), 1e-12);
        assertFalse(fixed.actions().isEmpty());
    }

    @Test
    void inwardShellIsReportedAndFlipped() {
        Mesh cube = Primitives.cube(1);
        int[] t = cube.triangles().clone();
        for (int i = 0; i < t.length; i += 3) {
            int tmp = t[i + 1];
            t[i + 1] = t[i + 2];
            t[i + 2] = tmp;
        }
        Mesh inward = MeshBuilder.fromTriangles("inward", cube.xyz(), t);
        MeshValidator.Report r = check(inward);
        assertEquals(List.of(MeshValidator.Kind.INWARD_SHELL), r.problems().stream().map(MeshValidator.Problem::kind).toList());
        assertTrue(r.lines().get(0).contains("faces inward"));
        MeshValidator.Report after = check(MeshRepair.repair(inward, Tolerances.forBounds(inward.bounds())).mesh());
        assertTrue(after.ok());
        assertEquals(1.0, after.volume(), 1e-12);
    }

    @Test
    void voidShellMustFaceIntoTheVoid() {
        Mesh outer = Primitives.cube(2);
        Mesh inner = Primitives.sphere(0.5, 2);
        // Correct: the void's faces point into the void (reversed sphere).
        Mesh good = join(outer, inner, true);
        MeshValidator.Report r = check(good);
        assertTrue(r.ok(), r.lines().toString());
        assertEquals(2, r.shells().size());
        assertTrue(r.shells().get(1).isVoid());
        assertEquals(8 - Math.abs(inner.signedVolume()), r.volume(), 1e-9);
        // Wrong: the void faces outward like a solid; reported and repaired.
        Mesh bad = join(outer, inner, false);
        MeshValidator.Report rb = check(bad);
        assertTrue(rb.has(MeshValidator.Kind.INWARD_SHELL), rb.lines().toString());
        assertTrue(rb.lines().get(0).contains("a void"), rb.lines().get(0));
        MeshValidator.Report fixed = check(MeshRepair.repair(bad, Tolerances.forBounds(bad.bounds())).mesh());
        assertTrue(fixed.ok(), fixed.lines().toString());
        assertEquals(r.volume(), fixed.volume(), 1e-9);
    }

    @Test
    void realMeshesPass() throws Exception {
        for (String name : List.of("bunny", "torus", "cube_with_spherical_void", "hammer")) {
            Mesh m = MeshBuilder.build(ObjReader.read(java.nio.file.Path.of("resources/meshes/" + name + ".obj")));
            MeshValidator.Report r = check(m);
            assertTrue(r.ok(), name + ": " + r.lines());
        }
        Mesh v = MeshBuilder.build(ObjReader.read(java.nio.file.Path.of("resources/meshes/cube_with_spherical_void.obj")));
        MeshValidator.Report r = check(v);
        assertEquals(2, r.shells().size());
        assertEquals(7.48091, r.volume(), 1e-5, "volume as measured independently in MESHES.md");
    }

    @Test
    void nonManifoldEdgeAndVertexAreReported() throws Exception {
        // Three triangles sharing one edge (a fin).
        MeshValidator.Report r = check(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n"));
        assertTrue(r.has(MeshValidator.Kind.NON_MANIFOLD_EDGES), r.lines().toString());
        // Two tetrahedra touching at one vertex: closed, manifold edges, non-manifold vertex.
        Mesh a = Primitives.tetrahedron(1);
        double[] xyz = new double[24];
        System.arraycopy(a.xyz(), 0, xyz, 0, 12);
        for (int i = 0; i < 4; i++) for (int k = 0; k < 3; k++) xyz[12 + 3 * i + k] = 2 * a.xyz()[0 + k] - a.xyz()[3 * i + k];
        int[] t = new int[24];
        int[] ta = a.triangles();
        for (int i = 0; i < 12; i++) {
            t[i] = ta[i];
            t[12 + i] = ta[i] + 4;
        }
        // Vertex 4 (the mirror of vertex 0) coincides with vertex 0: weld it.
        for (int i = 12; i < 24; i++) if (t[i] == 4) t[i] = 0;
        MeshValidator.Report rv = check(MeshBuilder.fromTriangles("bowtie", xyz, t));
        assertTrue(rv.has(MeshValidator.Kind.NON_MANIFOLD_VERTICES), rv.lines().toString());
    }

    @Test
    void degenerateFaceIsReported() throws Exception {
        MeshValidator.Report r = check(obj("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n"));
        assertTrue(r.has(MeshValidator.Kind.DEGENERATE_FACES), r.lines().toString());
        assertTrue(r.lines().stream().anyMatch(l -> l.contains("face at line 5")), r.lines().toString());
    }

    @Test
    void toleranceWeldClosesASeam() {
        Mesh cube = Primitives.cube(1);
        double[] xyz = cube.xyz().clone();
        int nv = cube.vertexCount();
        double[] more = java.util.Arrays.copyOf(xyz, xyz.length + 3);
        more[3 * nv] = xyz[0] + 1e-11;
        more[3 * nv + 1] = xyz[1];
        more[3 * nv + 2] = xyz[2];
        int[] t = cube.triangles().clone();
        for (int i = 0; i < 3; i++) if (t[i] == 0) t[i] = nv; // the first face uses the near-duplicate
        Mesh seam = MeshBuilder.fromTriangles("seam", more, t);
        assertTrue(check(seam).has(MeshValidator.Kind.OPEN_EDGES));
        MeshRepair.Result fixed = MeshRepair.repair(seam, Tolerances.forBounds(seam.bounds()));
        assertTrue(check(fixed.mesh()).ok(), check(fixed.mesh()).lines().toString());
        assertTrue(fixed.actions().get(0).contains("welded 1 vertices"));
    }

    private static Mesh join(Mesh outer, Mesh inner, boolean reverseInner) {
        int no = outer.vertexCount();
        double[] xyz = new double[3 * (no + inner.vertexCount())];
        System.arraycopy(outer.xyz(), 0, xyz, 0, 3 * no);
        System.arraycopy(inner.xyz(), 0, xyz, 3 * no, 3 * inner.vertexCount());
        int[] t = new int[outer.triangles().length + inner.triangles().length];
        System.arraycopy(outer.triangles(), 0, t, 0, outer.triangles().length);
        int[] ti = inner.triangles();
        for (int i = 0; i < ti.length; i += 3) {
            int o = outer.triangles().length + i;
            t[o] = ti[i] + no;
            t[o + 1] = ti[reverseInner ? i + 2 : i + 1] + no;
            t[o + 2] = ti[reverseInner ? i + 1 : i + 2] + no;
        }
        return MeshBuilder.fromTriangles("void", xyz, t);
    }
}
