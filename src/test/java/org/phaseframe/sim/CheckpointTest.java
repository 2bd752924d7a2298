package org.phaseframe.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.geom.Progress;
import org.phaseframe.io.VolumeLoader;
import org.phaseframe.mesh.Primitives;

/**
 * {@link Simulation#setCheckpoint}: the hook through which the GUI applies parameter changes within
 * a long liquid step. A hook that changes nothing leaves the run bit for bit as it was; a change made
 * at a checkpoint applies from that point of the step on.
 */
class CheckpointTest {

    private static final int N = 1000;

    private static Simulation liquid(long seed) throws Exception {
        VolumeLoader.Loaded v = VolumeLoader.judge(Primitives.torus(1, 0.35, 32, 16), null, false);
        Boundary b = Boundary.build(v.mesh().xyz(), v.mesh().triangles(), v.tolerances());
        Rng rng = new Rng(seed);
        double vol = v.report().volume();
        Particles p = new Particles(N);
        Emitter.defaultFor(b, v.mesh().bounds(), vol, rng).emit(N, p, b, rng);
        Simulation s = new Simulation(b, p, GasParameters.defaults(vol), rng, vol);
        s.run(100, Progress.NONE);
        s.setState(State.LIQUID);
        s.run(5, Progress.NONE);
        return s;
    }

    /** Counts the calls and, at call number {@code at} (1-based) of the next step, sets {@code change}. */
    private static final class Hook implements Runnable {
        final Simulation sim;
        final LiquidParameters change;
        final int at;
        int calls;

        Hook(Simulation sim, LiquidParameters change, int at) {
            this.sim = sim;
            this.change = change;
            this.at = at;
        }

        @Override
        public void run() {
            if (++calls == at) sim.setLiquid(change);
        }
    }

    @Test
    void aHookThatChangesNothingLeavesTheRunUnchanged() throws Exception {
        Simulation plain = liquid(5), hooked = liquid(5);
        Hook h = new Hook(hooked, null, -1);
        hooked.setCheckpoint(h);
        plain.run(5, Progress.NONE);
        hooked.run(5, Progress.NONE);
        assertArrayEquals(plain.particles().positions(), hooked.particles().positions());
        // start of step, after the rebuild, every 256 particles of the repulsion, before the integration
        assertEquals(5 * (3 + N / Simulation.CHECKPOINT_PARTICLES), h.calls);
    }

    @Test
    void aChangeAtTheStartOrAfterTheRebuildActsOnTheWholeStep() throws Exception {
        LiquidParameters stronger = LiquidParameters.defaults().withForceFactor(0.01);
        Simulation before = liquid(6);
        before.setLiquid(stronger);
        before.step();
        for (int at : new int[] {1, 2}) {
            Simulation s = liquid(6);
            s.setCheckpoint(new Hook(s, stronger, at));
            s.step();
            assertArrayEquals(before.particles().positions(), s.particles().positions(), "change at checkpoint " + at);
        }
    }

    @Test
    void aChangeMidRepulsionActsOnTheParticlesNotYetDone() throws Exception {
        LiquidParameters stronger = LiquidParameters.defaults().withForceFactor(0.01);
        Simulation old = liquid(7), changedBefore = liquid(7), mid = liquid(7);
        changedBefore.setLiquid(stronger);
        mid.setCheckpoint(new Hook(mid, stronger, 3)); // after particle 255 of the repulsion loop
        old.step();
        changedBefore.step();
        mid.step();
        assertEquals(stronger, mid.liquid());
        double[] a = old.particles().positions(), b = changedBefore.particles().positions(), m = mid.particles().positions();
        assertFalse(Arrays.equals(a, m), "the change acted within the step");
        assertFalse(Arrays.equals(b, m), "but not on the first particles' pairs");
        int differFromOld = 0;
        for (int i = 0; i < a.length; i++) if (a[i] != m[i]) differFromOld++;
        assertTrue(differFromOld > a.length / 2, "most particles feel the stronger force: " + differFromOld + " of " + a.length);
    }

    private static int hiddenEdges(Simulation s) {
        int h = 0;
        for (int k = 0; k < s.topology().edgeCount(); k++) if (s.topology().isHidden(k)) h++;
        return h;
    }

    @Test
    void theFrameBuildCallsTheCheckpointAndAFilterSetDuringItIsUsedByTheNextBuild() throws Exception {
        double allowed = 0.25; // m, about twice the spacing: some boundary-crossing edges become visible
        Simulation fresh = liquid(8), a = liquid(8);
        fresh.setFilter(allowed, 0.02);
        assertTrue(fresh.updateFrame());
        int[] calls = {0};
        a.setCheckpoint(() -> {
            if (++calls[0] == 1) a.setFilter(allowed, 0.02);
        });
        assertTrue(a.updateFrame());
        assertTrue(calls[0] >= a.topology().edgeCount() / org.phaseframe.delaunay.AdaptedFrame.CHECKPOINT_EDGES,
                calls[0] + " checkpoints for " + a.topology().edgeCount() + " edges");
        int stale = hiddenEdges(a);
        assertTrue(a.updateFrame());
        assertEquals(hiddenEdges(fresh), hiddenEdges(a), "the next build uses the filter set during the previous one");
        assertTrue(stale > hiddenEdges(a), "the build in progress kept the old filter: " + stale + " hidden, then " + hiddenEdges(a));
    }
}
