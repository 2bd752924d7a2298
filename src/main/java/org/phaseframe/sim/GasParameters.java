package org.phaseframe.sim;

/**
 * Parameters of the gas state (thesis "Brownian motion"), checked when set.
 *
 * @param temperature Brownian temperature: the largest random acceleration given to a particle in a
 *                    step (m/s², on unit mass), the thesis's temperatureFactor; finite, ≥ 0
 * @param damping     fraction of velocity lost per step, in [0, 1): the Verlet step is
 *                    {@code P2 = P1 + (1 − damping)(P1 − P0) + a·dt²}
 * @param timeStep    Verlet time step dt (s); finite, > 0
 */
public record GasParameters(double temperature, double damping, double timeStep) {

    /** Default time step (s). Simulated time is fictitious in the gas state; what matters is the kick per step. */
    public static final double DEFAULT_TIME_STEP = 0.01;

    /** Default damping: velocity keeps its direction for about 1/damping = 50 steps. */
    public static final double DEFAULT_DAMPING = 0.02;

    /**
     * Default largest Brownian displacement kick per step ({@code temperature·dt²}) as a fraction of
     * the volume's length scale (cube root of its volume): small enough that a particle explores narrow
     * features, large enough that 2,000 particles reach every face of the bunny in 20,000 steps.
     */
    public static final double DEFAULT_KICK_FRACTION = 0.004;

    public GasParameters {
        if (!Double.isFinite(temperature) || temperature < 0) throw new IllegalArgumentException("temperature must be finite and ≥ 0 m/s², got " + temperature);
        if (!(damping >= 0 && damping < 1)) throw new IllegalArgumentException("damping must be in [0, 1), got " + damping);
        if (!Double.isFinite(timeStep) || timeStep <= 0) throw new IllegalArgumentException("time step must be finite and > 0 s, got " + timeStep);
    }

    /**
     * Defaults for a volume of {@code volume} m³: the temperature scales with the volume's length
     * scale, so a mesh in millimetres behaves like the same mesh in metres.
     */
    public static GasParameters defaults(double volume) {
        if (!(volume > 0) || !Double.isFinite(volume)) throw new IllegalArgumentException("volume must be positive, got " + volume);
        double length = Math.cbrt(volume);
        double dt = DEFAULT_TIME_STEP;
        return new GasParameters(DEFAULT_KICK_FRACTION * length / (dt * dt), DEFAULT_DAMPING, dt);
    }

    public GasParameters withTemperature(double t) { return new GasParameters(t, damping, timeStep); }

    public GasParameters withDamping(double d) { return new GasParameters(temperature, d, timeStep); }
}
