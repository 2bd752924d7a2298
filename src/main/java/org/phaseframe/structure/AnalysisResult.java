package org.phaseframe.structure;

import java.util.List;

/**
 * Everything a linear static analysis found.
 *
 * @param cases          per load case, in input order
 * @param combinations   per combination, in input order
 * @param envelope       extremes over the combinations (over the cases when there are none)
 * @param mass           Σ ρ A L of the visible members (kg)
 * @param maxUtilisation largest member utilisation over the ULS combinations (over the cases when
 *                       there are no combinations); 0 when nothing is checked
 * @param warnings       one line each: things analysed but worth a look (area-only members checked
 *                       for yield only, area differing from its section, class 4 sections)
 */
public record AnalysisResult(List<CaseResult> cases, List<CaseResult> combinations, Envelope envelope, double mass,
                             double maxUtilisation, List<String> warnings) {

    public AnalysisResult {
        cases = List.copyOf(cases);
        combinations = List.copyOf(combinations);
        warnings = List.copyOf(warnings);
    }

    /** The load case or combination of this name, or null. */
    public CaseResult find(String name) {
        for (CaseResult c : cases) if (c.name().equals(name)) return c;
        for (CaseResult c : combinations) if (c.name().equals(name)) return c;
        return null;
    }
}
