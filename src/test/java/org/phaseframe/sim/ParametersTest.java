package org.phaseframe.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import org.phaseframe.sim.force.ForceLaw;

/** The with…() builders the panel uses: each changes its own component only, and is checked when set. */
class ParametersTest {

    @Test
    void liquidBuildersChangeOneComponent() {
        LiquidParameters d = LiquidParameters.defaults();
        assertEquals(new LiquidParameters(d.forceLaw(), d.forceFactor(), d.influenceSteps(), d.boundaryReduction(), 0.35, d.temperature(),
                d.cooling(), d.damping(), d.settle()), d.withCutoff(0.35));
        assertEquals(new LiquidParameters(d.forceLaw(), d.forceFactor(), d.influenceSteps(), d.boundaryReduction(), d.cutoff(), d.temperature(),
                0.5, d.damping(), d.settle()), d.withCooling(0.5));
        assertEquals(new LiquidParameters(d.forceLaw(), d.forceFactor(), d.influenceSteps(), d.boundaryReduction(), d.cutoff(), d.temperature(),
                d.cooling(), d.damping(), 7e-4), d.withSettle(7e-4));
        LiquidParameters all = d.withForceLaw(ForceLaw.values()[0]).withForceFactor(0.01).withInfluenceSteps(3).withBoundaryReduction(4)
                .withCutoff(0.1).withTemperature(2).withCooling(0.9).withDamping(0.3).withSettle(1e-3);
        assertEquals(new LiquidParameters(ForceLaw.values()[0], 0.01, 3, 4, 0.1, 2, 0.9, 0.3, 1e-3), all);
    }

    @Test
    void liquidBuildersAreChecked() {
        LiquidParameters d = LiquidParameters.defaults();
        assertThrows(IllegalArgumentException.class, () -> d.withCutoff(0));
        assertThrows(IllegalArgumentException.class, () -> d.withCutoff(1));
        assertThrows(IllegalArgumentException.class, () -> d.withCooling(1.01));
        assertThrows(IllegalArgumentException.class, () -> d.withCooling(-0.1));
        assertThrows(IllegalArgumentException.class, () -> d.withSettle(0));
        assertThrows(IllegalArgumentException.class, () -> d.withSettle(Double.NaN));
    }

    @Test
    void solidDampingAndSettleBuilders() {
        SolidParameters d = SolidParameters.defaults();
        assertEquals(new SolidParameters(d.axialStiffness(), d.weightPerLength(), d.gravity(), 0.25, d.groundPlane(), d.settle()), d.withDamping(0.25));
        assertThrows(IllegalArgumentException.class, () -> d.withDamping(1));
        assertThrows(IllegalArgumentException.class, () -> d.withDamping(-0.01));
        assertEquals(new SolidParameters(d.axialStiffness(), d.weightPerLength(), d.gravity(), d.damping(), d.groundPlane(), 3e-4), d.withSettle(3e-4));
        assertThrows(IllegalArgumentException.class, () -> d.withSettle(0));
    }
}
