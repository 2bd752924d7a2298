package org.phaseframe.structure;

/**
 * Extremes over a set of results (the combinations, or the load cases when there are none).
 * Arrays are owned by the envelope; treat as read-only.
 *
 * @param over             names of the results enveloped
 * @param maxAxialForce    per member, the largest axial force (N, tension positive)
 * @param minAxialForce    per member, the smallest axial force (N)
 * @param maxUtilisation   per member, the largest utilisation over the ULS results (null if unchecked)
 * @param maxDisplacement  the largest displacement magnitude (m)
 * @param maxDisplacementOf the result in which it occurs
 * @param maxDisplacementNode the node index where it occurs
 */
public record Envelope(java.util.List<String> over, double[] maxAxialForce, double[] minAxialForce, double[] maxUtilisation,
                       double maxDisplacement, String maxDisplacementOf, int maxDisplacementNode) {}
