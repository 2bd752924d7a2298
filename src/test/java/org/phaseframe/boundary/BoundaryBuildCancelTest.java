package org.phaseframe.boundary;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.CancellationException;
import org.junit.jupiter.api.Test;
import org.phaseframe.geom.Aabb;
import org.phaseframe.geom.Progress;
import org.phaseframe.sim.Rng;

/**
 * Cancelling a boundary build (the import's longest stage): the build asks its progress many times
 * within each of its stages (BVH, grid, cell classification), stops at the first refusal with
 * {@link CancellationException}, and a build that is never refused answers exactly as the plain one.
 */
class BoundaryBuildCancelTest {

    private static final long SEED = 77L;

    /** Records every (done, total) report as a fraction of the build's stages; refuses from call {@code stopAt} on (never if ≤ 0). */
    private static final class Recorder implements Progress {
        final int stopAt;
        int calls, callsAfterRefusal;
        long lastDone = -1, lastTotal = -1;
        final int[] perStage = new int[Boundary.BUILD_STAGES + 1];
        boolean refused;

        Recorder(int stopAt) { this.stopAt = stopAt; }

        @Override
        public boolean update(long done, long total) {
            if (refused) callsAfterRefusal++;
            calls++;
            lastDone = done;
            lastTotal = total;
            perStage[(int) done]++;
            if (stopAt > 0 && calls >= stopAt) refused = true;
            return !refused;
        }
    }

    @Test
    void theBuildAsksOftenInEveryStageAndStopsWhenRefused() {
        TestMeshes.Flat hammer = TestMeshes.obj("hammer");
        Recorder all = new Recorder(0);
        Boundary.build(hammer.xyz(), hammer.tri(), hammer.tolerances(), all);
        assertEquals(Boundary.BUILD_STAGES, all.lastTotal, "stages");
        assertEquals(Boundary.BUILD_STAGES, all.lastDone, "every stage done");
        for (int s = 0; s < Boundary.BUILD_STAGES; s++) {
            assertTrue(all.perStage[s] >= 5, "checks within stage " + s + ": " + all.perStage[s] + " (" + hammer.faces() + " faces)");
        }
        // Refuse in the middle of each stage: the build stops there, and asks no more.
        int at = 0;
        for (int s = 0; s < Boundary.BUILD_STAGES; s++) {
            at += all.perStage[s];
            int stopAt = at - all.perStage[s] / 2;
            Recorder r = new Recorder(stopAt);
            assertThrows(CancellationException.class, () -> Boundary.build(hammer.xyz(), hammer.tri(), hammer.tolerances(), r));
            assertEquals(stopAt, r.calls, "stage " + s + ": no more questions after the refusal");
            assertEquals(s, r.lastDone, "stopped within stage " + s);
        }
    }

    @Test
    void anUnrefusedProgressChangesNothing() {
        TestMeshes.Flat bunny = TestMeshes.obj("bunny");
        Boundary plain = Boundary.build(bunny.xyz(), bunny.tri(), bunny.tolerances());
        Boundary watched = Boundary.build(bunny.xyz(), bunny.tri(), bunny.tolerances(), new Recorder(0));
        assertEquals(plain.volume(), watched.volume(), 0.0, "volume");
        assertArrayEquals(plain.faceNormals(), watched.faceNormals(), "normals");
        assertEquals(plain.bvhNodeCount(), watched.bvhNodeCount(), "BVH nodes");
        Aabb box = Aabb.of(bunny.xyz());
        Rng rng = new Rng(SEED);
        double[] h1 = new double[4], h2 = new double[4];
        for (int k = 0; k < 2000; k++) {
            double x = box.minX() + rng.nextDouble() * (box.maxX() - box.minX());
            double y = box.minY() + rng.nextDouble() * (box.maxY() - box.minY());
            double z = box.minZ() + rng.nextDouble() * (box.maxZ() - box.minZ());
            assertEquals(plain.contains(x, y, z), watched.contains(x, y, z), "contains at point " + k);
            double qx = x + 0.05 * box.diagonal() * rng.nextSigned(), qy = y + 0.05 * box.diagonal() * rng.nextSigned();
            double qz = z + 0.05 * box.diagonal() * rng.nextSigned();
            assertEquals(plain.firstHit(x, y, z, qx, qy, qz, h1), watched.firstHit(x, y, z, qx, qy, qz, h2), "first hit " + k);
            assertArrayEquals(h1, h2, "hit point " + k);
        }
    }
}
