package org.phaseframe.io;

import java.util.ArrayList;
import java.util.List;
import org.phaseframe.structure.AnalysisResult;
import org.phaseframe.structure.CaseResult;
import org.phaseframe.structure.Envelope;

/**
 * Per-member results chosen for an export: the axial forces and utilisations of one load case or
 * combination, or of the envelope. Arrays are owned by the record; treat as read-only.
 *
 * @param source      the case or combination name, or "envelope"
 * @param force       per member, axial force (N, tension positive); for the envelope the
 *                    governing one, whichever of the largest and smallest has the larger magnitude
 * @param utilisation per member (EN 1993-1-1, see {@code MemberChecks}), or null when not checked
 *                    (an SLS combination)
 */
public record MemberResults(String source, double[] force, double[] utilisation) {

    /** The name used for the envelope. */
    public static final String ENVELOPE = "envelope";

    /**
     * The results of case or combination {@code name} of {@code r}, or of the envelope when
     * {@code name} is null or {@value #ENVELOPE}.
     *
     * @throws BadInputException naming the cases and combinations there are when {@code name} is not one
     */
    public static MemberResults of(AnalysisResult r, String name) throws BadInputException {
        if (name == null || name.equals(ENVELOPE)) {
            Envelope env = r.envelope();
            double[] mx = env.maxAxialForce(), mn = env.minAxialForce();
            double[] f = new double[mx.length];
            for (int e = 0; e < f.length; e++) f[e] = Math.abs(mn[e]) > Math.abs(mx[e]) ? mn[e] : mx[e];
            return new MemberResults(ENVELOPE, f, env.maxUtilisation() == null ? null : env.maxUtilisation().clone());
        }
        CaseResult c = r.find(name);
        if (c == null) {
            List<String> names = new ArrayList<>();
            for (CaseResult x : r.cases()) names.add(x.name());
            for (CaseResult x : r.combinations()) names.add(x.name());
            throw new BadInputException("results '" + name + "' do not exist (there are: " + String.join(", ", names) + ", " + ENVELOPE + ")");
        }
        return new MemberResults(c.name(), c.axialForces().clone(), c.utilisation() == null ? null : c.utilisation().clone());
    }
}
