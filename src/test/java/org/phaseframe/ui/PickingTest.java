package org.phaseframe.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** Camera and picking maths, headless. */
class PickingTest {

    private static final double TOL = 1e-9;
    /** The projection matrix is float (it goes to OpenGL): pixels agree to about 1e-5. */
    private static final double PIXEL_TOL = 1e-3;

    @Test
    void rayThroughTheCentreOfTheViewHitsTheTargetAndProjectsBack() throws Exception {
        VolumeModel v = VolumeModel.load(Path.of("resources/meshes/cube.obj"), false, org.phaseframe.geom.Progress.NONE);
        Camera c = new Camera();
        c.fit(v.bounds());
        c.update(800, 600);
        double[] r = c.ray(400, 300);
        double[] f = c.forward();
        assertArrayEquals(f, new double[] {r[3], r[4], r[5]}, 1e-12);
        double[] px = new double[3];
        assertTrue(c.project(0, 0, 0, px));
        assertEquals(400, px[0], PIXEL_TOL);
        assertEquals(300, px[1], PIXEL_TOL);
        // a ray through any pixel projects back onto that pixel
        double[] q = c.ray(123, 456);
        assertTrue(c.project(q[0] + 3 * q[3], q[1] + 3 * q[4], q[2] + 3 * q[5], px));
        assertEquals(123, px[0], PIXEL_TOL);
        assertEquals(456, px[1], PIXEL_TOL);
        // the central ray meets the unit cube's surface at distance 0.5 from its centre along the ray
        double[] hit = Picking.surface(v, r);
        assertNotNull(hit);
        double m = Math.max(Math.abs(hit[0]), Math.max(Math.abs(hit[1]), Math.abs(hit[2])));
        assertEquals(0.5, m, TOL, "the hit lies on the cube's surface");
        assertTrue((hit[0] - r[0]) * r[3] + (hit[1] - r[1]) * r[4] + (hit[2] - r[2]) * r[5] > 0, "in front of the eye");
        assertNull(Picking.surface(v, new double[] {5, 5, 5, 1, 0, 0}), "a ray away from the cube misses it");
    }

    @Test
    void cubeAndPlane() {
        assertTrue(Picking.rayHitsCube(new double[] {-5, 0, 0, 1, 0, 0}, 0, 0, 0, 0.5));
        assertFalse(Picking.rayHitsCube(new double[] {-5, 2, 0, 1, 0, 0}, 0, 0, 0, 0.5));
        assertFalse(Picking.rayHitsCube(new double[] {5, 0, 0, 1, 0, 0}, 0, 0, 0, 0.5), "the cube behind the eye is not hit");
        double[] p = Picking.rayPlane(new double[] {0, 0, 5, 0, 0, -1}, new double[] {0, 0, 1}, 2);
        assertArrayEquals(new double[] {0, 0, 2}, p, TOL);
        assertNull(Picking.rayPlane(new double[] {0, 0, 5, 1, 0, 0}, new double[] {0, 0, 1}, 2));
    }

    @Test
    void selectionEmptiesWhenParticlesChange() {
        Selection s = new Selection();
        s.toggle(3, 1, true);
        s.toggle(5, 1, true);
        assertArrayEquals(new int[] {3, 5}, s.indices(1, 10));
        s.toggle(3, 1, true);
        assertArrayEquals(new int[] {5}, s.indices(1, 10));
        s.toggle(7, 1, false);
        assertArrayEquals(new int[] {7}, s.indices(1, 10));
        assertEquals(0, s.indices(2, 10).length, "a new particle generation invalidates the indices");
    }

    @Test
    void options() throws Exception {
        AppOptions o = AppOptions.parse(java.util.List.of("--two-windows", "--viewport", "1280x800", "--particles", "5000"));
        assertTrue(o.twoWindows());
        assertEquals(1280, o.viewportW());
        assertEquals(800, o.viewportH());
        assertEquals(5000, o.particles());
        org.junit.jupiter.api.Assertions.assertThrows(org.phaseframe.io.BadInputException.class, () -> AppOptions.parse(java.util.List.of("--bogus")));
        org.junit.jupiter.api.Assertions.assertThrows(org.phaseframe.io.BadInputException.class, () -> AppOptions.parse(java.util.List.of("--viewport", "12")));
    }
}
