package org.phaseframe.app;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.phaseframe.structure.Analysis;
import org.phaseframe.structure.AnalysisResult;
import org.phaseframe.structure.Combination;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.LoadCase;
import org.phaseframe.structure.Material;

/** The strain the analysis-driven freeze-thaw feeds to Equation 2, on a hand-checkable tripod. */
class AnalysisStrainsTest {

    /** Hand calculation against a direct solve: round-off. */
    private static final double TOL = 1e-9;

    @Test
    void particleStrainIsTheSumOfMemberStrainsOfTheGoverningCombination() throws Exception {
        // Symmetric tripod: apex (id 7) at height h over three supports at radius r; vertical load P.
        double r = 3, h = 4, p = 90e3, area = 2e-3;
        Frame.Builder b = Frame.builder(Material.S355);
        int apex = b.node(7, 0, 0, h);
        for (int k = 0; k < 3; k++) {
            double phi = 2 * Math.PI * k / 3;
            b.member(k, b.node(10 + k, r * Math.cos(phi), r * Math.sin(phi), 0, true, true, true), apex, area);
        }
        Frame f = b.build();
        List<LoadCase> cases = List.of(LoadCase.ofNodalLoads("Q", List.of(new LoadCase.NodalLoad(apex, 0, 0, -p))));
        // Two ULS combinations: the larger factor governs.
        List<Combination> combos = List.of(new Combination("ULS-a", Combination.LimitState.ULS, Map.of("Q", 1.0)),
                new Combination("ULS-b", Combination.LimitState.ULS, Map.of("Q", 1.5)),
                new Combination("SLS", Combination.LimitState.SLS, Map.of("Q", 3.0)));
        AnalysisResult res = new Analysis(f, 1).run(cases, combos);
        assertEquals("ULS-b", AnalysisStrains.governing(res).name());
        // Each leg carries N = −1.5 P L / (3 h) (compression); strain N / (E A).
        double l = Math.hypot(r, h), n = 1.5 * p * l / (3 * h), eps = n / (Material.S355.youngsModulus() * area);
        double[] s = new double[20];
        AnalysisStrains.strains(f, AnalysisStrains.governing(res), s);
        assertEquals(3 * eps, s[7], TOL * eps, "apex: three legs");
        for (int k = 0; k < 3; k++) assertEquals(eps, s[10 + k], TOL * eps, "support " + k + ": one leg");
        assertEquals(0, s[0], 0, "ids without nodes get nothing");
    }
}
