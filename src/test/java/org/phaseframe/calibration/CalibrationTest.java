package org.phaseframe.calibration;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.phaseframe.mesh.Primitives;
import org.phaseframe.sim.FreezeThaw;
import org.phaseframe.sim.force.ForceLaw;

/**
 * The thesis's calibration trends that our engine reproduces (docs/calibration.md has the full
 * tables): on the sphere the steep power law (force 5) gives far better tetrahedra than the slow
 * laws 1/x and 1/x²; freeze-thaw with forceFactorPower 4 reduces a cantilever's deflection.
 */
class CalibrationTest {

    @Test
    void powerLawBeatsSlowFalloffOnTheSphere() throws Exception {
        double f5 = Calibration.forceTest(Primitives.sphere(1, 3), 64, ForceLaw.INVERSE_FOURTH, 1, false).equilateralFitness();
        double f2 = Calibration.forceTest(Primitives.sphere(1, 3), 64, ForceLaw.INVERSE, 1, false).equilateralFitness();
        double f3 = Calibration.forceTest(Primitives.sphere(1, 3), 64, ForceLaw.INVERSE_SQUARE, 1, false).equilateralFitness();
        assertTrue(f5 < 0.6 * f2 && f5 < 0.6 * f3, "force 5 eg " + f5 + " vs force 2 " + f2 + ", force 3 " + f3);
        assertTrue(f5 < 0.12, "force 5 eg " + f5);
    }

    @Test
    void freezeThawStiffensACantilever() throws Exception {
        List<FreezeThaw.Iteration> its = Calibration.freezeThaw(Calibration.Supports.CANTILEVER, 200, 4, 3, 7);
        double first = its.get(0).maxDeflection(), last = its.get(2).maxDeflection();
        assertTrue(last < 0.9 * first, "max deflection " + first + " -> " + last);
    }
}
