package org.phaseframe.sim;

/**
 * Parameters of the solid state (thesis "Solid state"): the frozen Delaunay members become springs
 * with rest length equal to their length at freezing, loaded by gravity on node masses. Checked
 * when set. Defaults describe a steel CHS 88.9×5.0 (EN 10210) frame, so deflections are real ones.
 *
 * @param axialStiffness    spring stiffness EA (N): a member's force is EA · strain, positive in tension
 * @param weightPerLength   mass per metre of member (kg/m); a node's mass is half its members' rest
 *                          length times this
 * @param gravity           gravitational acceleration (m/s², acting along −z), ≥ 0
 * @param damping           fraction of velocity lost per step, in [0, 1), on top of the kinetic damping
 *                          that takes the solid to its static state (dynamic relaxation)
 * @param groundPlane       height of a ground plane the nodes collide with (m), or NaN for none
 * @param settle            the solid is settled when the largest node displacement in a step falls
 *                          below {@code settle} times the largest deflection so far (> 0)
 */
public record SolidParameters(double axialStiffness, double weightPerLength, double gravity, double damping,
                              double groundPlane, double settle) {

    /** EA of CHS 88.9×5.0 in S355: E = 210 GPa, A = 1.318e-3 m². */
    public static final double DEFAULT_EA = 2.1e11 * 1.3180e-3;
    /** Mass per metre of CHS 88.9×5.0 (kg/m). */
    public static final double DEFAULT_WEIGHT = 10.3;

    public SolidParameters {
        if (!(axialStiffness > 0) || !Double.isFinite(axialStiffness)) throw new IllegalArgumentException("stiffness must be positive, got " + axialStiffness);
        if (!(weightPerLength > 0) || !Double.isFinite(weightPerLength)) throw new IllegalArgumentException("weight per length must be positive, got " + weightPerLength);
        if (!(gravity >= 0) || !Double.isFinite(gravity)) throw new IllegalArgumentException("gravity must be ≥ 0, got " + gravity);
        if (!(damping >= 0 && damping < 1)) throw new IllegalArgumentException("damping must be in [0, 1), got " + damping);
        if (Double.isInfinite(groundPlane)) throw new IllegalArgumentException("ground plane must be finite or NaN");
        if (!(settle > 0) || !Double.isFinite(settle)) throw new IllegalArgumentException("settling criterion must be positive, got " + settle);
    }

    public static SolidParameters defaults() {
        return new SolidParameters(DEFAULT_EA, DEFAULT_WEIGHT, 9.81, 0.0, Double.NaN, 1e-5);
    }

    public SolidParameters withStiffness(double ea) { return new SolidParameters(ea, weightPerLength, gravity, damping, groundPlane, settle); }

    public SolidParameters withGravity(double g) { return new SolidParameters(axialStiffness, weightPerLength, g, damping, groundPlane, settle); }

    public SolidParameters withGroundPlane(double z) { return new SolidParameters(axialStiffness, weightPerLength, gravity, damping, z, settle); }

    public SolidParameters withSettle(double s) { return new SolidParameters(axialStiffness, weightPerLength, gravity, damping, groundPlane, s); }

    public SolidParameters withDamping(double d) { return new SolidParameters(axialStiffness, weightPerLength, gravity, d, groundPlane, settle); }
}
