package org.phaseframe.sim;

/**
 * Everything a {@link Simulation} holds besides its boundary, particles and generator: parameters,
 * state and counters, and the hidden history that shapes the next steps — for saving a session and
 * continuing it bit for bit ({@link Simulation#exportState()}, {@link Simulation#importState}).
 *
 * <p>History captured (see {@code Simulation}):
 * <ul>
 * <li>liquid: the residual temperature {@code liquidTemperature} (cooled every step); the
 * surface-distance lower bounds {@code surfaceDistance}, their {@code slack} (travel since the last
 * exact refresh) and {@code surfaceAge} (steps since it; {@code Integer.MAX_VALUE} forces a
 * refresh); each particle's {@code odometer}; the crossing cache — its capacity and every occupied
 * slot with its pair key, outside length and odometer sum, so that probing, staleness and the
 * clear-when-full point are the same;</li>
 * <li>solid: springs, rest lengths, strains, node masses, frozen positions, solid-fixed flags,
 * particle strains, the time step, {@code lastKinetic} (kinetic damping) and the settled flag;</li>
 * <li>all states: steps, state steps, bounces, faces hit, last mean step, statistics counters.</li>
 * </ul>
 * Arrays keep their exact lengths (capacities decide when buffers and the cache are reallocated).
 * Not kept: the Delaunay tetrahedralisation, edge graph and adapted frame, which every step rebuilds
 * from the positions (deterministically), and scratch buffers. A plain mutable carrier; not
 * thread-safe.
 */
public final class SimulationState {

    public GasParameters gas;
    public LiquidParameters liquid;
    public SolidParameters solid;
    public double allowedCrossing, minRadiusRatio;
    public State state;
    public long steps, stateSteps, bounces, tetrahedralisationFailures, crossingTests;
    public double lastMeanStep, liquidTemperature;
    public boolean solidSettled;
    public boolean[] faceHit;

    // liquid history
    public double[] surfaceDistance, slack, odometer;
    public int surfaceAge;
    /** Crossing cache: capacity (a power of two), and per occupied slot its index, key, value, odometer sum. */
    public int cacheCapacity;
    public int[] cacheSlots;
    public long[] cacheKeys;
    public double[] cacheValues, cacheOdometers;
    public long cacheHits, cacheMisses;

    // solid
    public int springCount;
    public int[] springs;
    public double[] rest, strain, mass, frozen, particleStrain;
    public boolean[] solidFixed;
    public double solidDt, maxDeflection, lastKinetic;
}
