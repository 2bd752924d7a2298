package org.phaseframe.structure;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** EN 1993-1-1 checks against the worked example in resources/steel (CHS 244.5×10, S355, 4 m). */
class MemberChecksTest {

    private static final double TOL = 1e-6;

    private static final ChsSection CHS_244 = ChsSection.fromDimensions("CHS 244.5x10", 0.2445, 0.010, 7850, 1);

    @Test
    void bucklingReductionOfTheWorkedExample() {
        assertEquals(0.6308444254216213, MemberChecks.relativeSlenderness(CHS_244, 4.0, Material.S355), TOL);
        assertEquals(0.8779, MemberChecks.bucklingReduction(CHS_244, 4.0, Material.S355, MemberChecks.ALPHA_CURVE_A), 5e-5);
        assertEquals(0.8779145434148083, MemberChecks.bucklingReduction(CHS_244, 4.0, Material.S355, MemberChecks.ALPHA_CURVE_A), TOL);
    }

    @Test
    void resistancesAndUtilisation() {
        double a = CHS_244.area();
        assertEquals(a * 355e6, MemberChecks.tensionResistance(a, 355e6), 1e-6);
        double nb = MemberChecks.compressionResistance(CHS_244, 4.0, Material.S355);
        assertEquals(0.8779145434148083 * a * 355e6, nb, 1e-6 * nb);
        // Stocky members do not buckle: χ = 1 at λ̄ ≤ 0.2.
        assertEquals(1.0, MemberChecks.bucklingReduction(CHS_244, 0.5, Material.S355, MemberChecks.ALPHA_CURVE_A), 0);
        double[] u = new double[2];
        assertEquals(0.8, MemberChecks.utilisation(new double[] {8e5, -2e5}, new double[] {1e6, 5e5, 1e6, 5e5}, u), 0);
        assertEquals(0.4, u[1], 1e-15);
    }
}
