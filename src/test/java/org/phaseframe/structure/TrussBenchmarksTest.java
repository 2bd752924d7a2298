package org.phaseframe.structure;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The solver against the published 10-bar and 25-bar truss benchmarks (resources/benchmarks,
 * inches/lbf/psi, solved unit-agnostically).
 */
class TrussBenchmarksTest {

    /** Published figures have four or five significant digits. */
    private static final double PUBLISHED_REL = 2e-4;

    private static double largestComponent(CaseResult r) {
        double m = 0;
        for (double v : r.displacements()) m = Math.max(m, Math.abs(v));
        return m;
    }

    @Test
    void tenBarWithUnitAreasDeflects39_40Inches() throws Exception {
        TrussBenchmark b = TrussBenchmark.tenBar();
        AnalysisResult r = Analysis.analyse(b.frame, b.cases, List.of());
        assertEquals(39.40, largestComponent(r.cases().get(0)), PUBLISHED_REL * 39.40);
    }

    @Test
    void twentyFiveBarWithUnitAreasDeflects0_7772And0_7603Inches() throws Exception {
        TrussBenchmark b = TrussBenchmark.twentyFiveBar();
        AnalysisResult r = Analysis.analyse(b.frame, b.cases, List.of());
        assertEquals(0.7772, largestComponent(r.cases().get(0)), PUBLISHED_REL * 0.7772);
        assertEquals(0.7603, largestComponent(r.cases().get(1)), PUBLISHED_REL * 0.7603);
    }

    @Test
    void publishedOptimaReEvaluateToTheirWeights() throws Exception {
        TrussBenchmark ten = TrussBenchmark.tenBar();
        double[] stressOnly = ten.json.get("published_results").get(0).get("areas").traverse(new com.fasterxml.jackson.databind.ObjectMapper()).readValueAs(double[].class);
        double[] withDisp = ten.json.get("published_results").get(1).get("areas").traverse(new com.fasterxml.jackson.databind.ObjectMapper()).readValueAs(double[].class);
        assertEquals(1593.1, ten.frame.mass(ten.memberAreas(stressOnly)), 0.05);
        assertEquals(5061.0, ten.frame.mass(ten.memberAreas(withDisp)), 0.05);
        TrussBenchmark tf = TrussBenchmark.twentyFiveBar();
        double[] g = tf.json.get("published_results").get(0).get("areas_group").traverse(new com.fasterxml.jackson.databind.ObjectMapper()).readValueAs(double[].class);
        assertEquals(544.36, tf.frame.mass(tf.memberAreas(g)), 0.005);
    }
}
