package org.phaseframe.structure;

/**
 * The response of the frame to one load case or combination. Arrays are owned by the result and
 * must be treated as read-only.
 *
 * @param name                the case or combination name
 * @param limitState          the combination's limit state, or null for a load case
 * @param displacements       {@code 3n}: node {@code i}'s displacement along axis {@code a} at {@code 3i+a} (m)
 * @param axialForces         per member, positive in tension (N); 0 for hidden members
 * @param reactions           {@code 3n}: support reactions on the fixed axes, 0 elsewhere (N)
 * @param maxDisplacement     largest displacement magnitude |u| over the nodes (m)
 * @param maxDisplacementNode index of that node (-1 if the frame has no nodes)
 * @param utilisation         per member (see {@link MemberChecks}); null when not checked
 * @param maxUtilisation      largest utilisation (0 when not checked)
 */
public record CaseResult(String name, Combination.LimitState limitState, double[] displacements, double[] axialForces,
                         double[] reactions, double maxDisplacement, int maxDisplacementNode, double[] utilisation,
                         double maxUtilisation) {

    /** Largest |u| over the nodes and its node (-1 when empty): returns {magnitude, node}. */
    static double[] maxDisplacement(double[] u) {
        double best = 0;
        int node = u.length >= 3 ? 0 : -1;
        for (int i = 0; 3 * i + 2 < u.length; i++) {
            double d = Math.sqrt(u[3 * i] * u[3 * i] + u[3 * i + 1] * u[3 * i + 1] + u[3 * i + 2] * u[3 * i + 2]);
            if (d > best) {
                best = d;
                node = i;
            }
        }
        return new double[] {best, node};
    }
}
