package org.phaseframe.ui;

import org.phaseframe.sim.Emitter;
import org.phaseframe.sim.GasParameters;
import org.phaseframe.sim.LiquidParameters;
import org.phaseframe.sim.SolidParameters;
import org.phaseframe.sim.State;

/**
 * What the viewport and the panel see of the simulation at one moment: arrays copied by the
 * simulation thread and never written again, so any thread may read them without locks.
 * Arrays that did not change since the previous snapshot are shared with it (same reference),
 * which lets the viewport skip re-uploading them.
 *
 * @param serial        increases with every snapshot
 * @param generation    changes whenever particles are added or deleted (indices then change)
 * @param volume        the volume being filled, or null before one is loaded
 * @param n             number of particles
 * @param xyz           positions, 3 floats per particle (m)
 * @param kind          per particle: {@link #FREE}, {@link #FIXED} (liquid only) or {@link #SUPPORT} (liquid and solid)
 * @param members       visible frame members, index pairs (from the last classification of the adapted DT)
 * @param hidden        DT edges hidden because they cross the boundary, index pairs
 * @param others        DT edges of rejected (flat or outside) tetrahedra, index pairs
 * @param springs       solid members, index pairs (empty outside the solid)
 * @param strain        strain of each spring (positive in tension)
 * @param nodeStrain    summed absolute member strain at each particle (solid), or null
 * @param facesHit      faces hit at least once by a particle
 * @param facesHitCount number of true entries of {@code facesHit}
 * @param stats         the figures shown in the status bar and charts
 * @param utilisation   the last structural analysis of the solid's members (the Analyse button), or null
 *                      when none was run since the springs were last frozen
 */
record Snapshot(long serial, int generation, VolumeModel volume, int n, float[] xyz, byte[] kind,
                int[] members, int[] hidden, int[] others, int[] springs, float[] strain, float[] nodeStrain,
                boolean[] facesHit, int facesHitCount, Emitter emitter, Stats stats, Utilisation utilisation) {

    static final byte FREE = 0, FIXED = 1, SUPPORT = 2;

    /**
     * Figures of one snapshot.
     *
     * @param stepsPerSecond   simulation steps per second over the last second
     * @param tetrahedra       tetrahedra of the last Delaunay build (0 when none)
     * @param meanStep         mean free-particle displacement in the last step (m)
     * @param kineticEnergy    mean kinetic energy per free particle (J/kg; particles have unit mass)
     * @param maxDeflection    largest node deflection in the solid (m)
     * @param lastCommandMs    time from sending the last panel command to its application (ms)
     * @param maxCommandMs     largest such time since the start (ms)
     * @param freezeThawLeft   freeze-thaw iterations still to run (0 when none are running)
     */
    record Stats(State state, boolean running, long steps, double stepsPerSecond, int tetrahedra, double spacing,
                 double meanStep, double kineticEnergy, double maxDeflection, double facesHitFraction,
                 double lastCommandMs, double maxCommandMs, int stepsPerFrame, int freezeThawLeft, int freezeThawDone,
                 GasParameters gas, LiquidParameters liquid, SolidParameters solid, double allowedCrossing,
                 double minRadiusRatio, String message) {}

    /**
     * A linear analysis of the solid's frame (self-weight, ULS 1.35 G and SLS 1.0 G, as {@code fill}).
     *
     * @param perSpring       largest ULS utilisation of each spring (member k = spring k), ≥ 0, unitless
     * @param max             the largest of them
     * @param maxDisplacement largest node displacement over the combinations (m)
     */
    record Utilisation(float[] perSpring, double max, double maxDisplacement) {}

    static final int[] NO_INTS = new int[0];
    static final float[] NO_FLOATS = new float[0];
}
