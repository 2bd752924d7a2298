package org.phaseframe.structure;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A load combination: a factored sum of load cases, e.g. ULS 1.35 G + 1.5 Q or SLS 1.0 G + 1.0 Q
 * (EN 1990 6.10 and 6.14b with the recommended factors). The analysis is linear, so a
 * combination's displacements, forces and reactions are the same factored sums of the cases'.
 * Immutable.
 *
 * @param name       unique within an analysis
 * @param limitState ULS combinations are checked against member resistances (and give
 *                   {@code maxUtilisation}); SLS combinations against deflection limits
 * @param factors    load-case name → partial factor (insertion order kept)
 */
public record Combination(String name, LimitState limitState, Map<String, Double> factors) {

    /** Ultimate or serviceability limit state. */
    public enum LimitState { ULS, SLS }

    public Combination {
        if (name == null || name.isBlank()) throw new IllegalArgumentException("a combination needs a name");
        if (limitState == null) limitState = LimitState.ULS;
        factors = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(factors));
    }

    /** Checks that every case named exists and every factor is finite; one line per problem. */
    public void validate(List<LoadCase> cases, List<String> problems) {
        if (factors.isEmpty()) problems.add("combination " + name + ": has no factors");
        for (Map.Entry<String, Double> f : factors.entrySet()) {
            boolean found = false;
            for (LoadCase c : cases) found |= c.name().equals(f.getKey());
            if (!found) problems.add("combination " + name + ": load case '" + f.getKey() + "' does not exist");
            if (f.getValue() == null || !Double.isFinite(f.getValue())) problems.add("combination " + name + ": factor of '" + f.getKey() + "' is not finite");
        }
    }
}
