package org.phaseframe.sim;

import java.util.Arrays;
import org.phaseframe.boundary.Boundary;
import org.phaseframe.delaunay.AdaptedFrame;
import org.phaseframe.delaunay.Delaunay;
import org.phaseframe.delaunay.DegeneratePointSetException;
import org.phaseframe.delaunay.Topology;
import org.phaseframe.geom.Progress;

/**
 * The particle simulation and its matter states (thesis chapter 3 and Figure 20).
 *
 * <ul>
 * <li><b>Gas</b>: a Brownian force (a random vector of magnitude below 1 times the temperature) on
 * every free particle, a damped Verlet step P2 = P1 + (1 − damping)(P1 − P0) + a·dt², and the
 * recursive bounce off the boundary, which reflects the momentum and marks every face hit.</li>
 * <li><b>Liquid</b>: every step the Delaunay tetrahedralisation of all particles is recomputed (repaired
 * from the last one by {@link Delaunay#update}, the same result as a rebuild); each pair
 * within {@code influenceSteps} steps through its edges repels by the chosen force law of the
 * distance over the spacing ℓ, the part of a connection outside the volume lengthened by the
 * boundary force reduction; the force is scaled by the pair's mean relative force factor; a residual
 * Brownian temperature cools; bounce as in the gas.</li>
 * <li><b>Solid</b> (entered by {@link #freeze()}): the visible members of the adapted DT become springs
 * of rest length equal to their length; nodes carry half their members' mass and gravity; supports
 * (particles fixed "in liquid and solid") stay put, particles fixed "in liquid only" are released,
 * the boundary is released (an optional ground plane stops nodes). Strains, forces and deflections
 * are measured every step.</li>
 * </ul>
 * {@link #thaw()} goes back to the liquid with positions restored from the freeze; freeze-thaw
 * iterations are driven by {@link FreezeThaw}.
 *
 * <p>Units: metres and seconds; gas and liquid particles have unit mass (forces are accelerations,
 * m/s²); solid nodes have real masses (kg) and forces (N). All randomness comes from the one
 * {@link Rng}, in particle order, so a run is reproducible bit for bit. The step methods allocate
 * nothing once their buffers have grown to the particle count. Not thread-safe: one thread drives
 * it (the GUI's simulation thread or a headless run).
 */
public final class Simulation {

    private final Boundary boundary;
    private final Particles particles;
    private final Rng rng;
    private final double volume;
    private final boolean[] faceHit;
    private GasParameters gas;
    private LiquidParameters liquid = LiquidParameters.defaults();
    private SolidParameters solid = SolidParameters.defaults();
    private double allowedCrossing;
    private double minRadiusRatio;
    private State state = State.GAS;
    private long steps;
    private long stateSteps;
    private long bounces;
    private double lastMeanStep;

    /** Does nothing: the checkpoint of a simulation nobody steers while it steps. */
    private static final Runnable NO_CHECKPOINT = () -> {};
    /** Particles of the repulsion loop between two checkpoints. */
    static final int CHECKPOINT_PARTICLES = 256;
    private Runnable checkpoint = NO_CHECKPOINT;
    private long filterChanges;

    private final double[] p1 = new double[3];
    private final double[] p2 = new double[3];
    private final double[] kick = new double[3];

    // Liquid: the DT and its edge graph, rebuilt every step; the adapted filter on demand.
    private final Delaunay dt = new Delaunay();
    private final Topology topo = new Topology();
    private final AdaptedFrame frame = new AdaptedFrame();
    private double[] xyz = new double[0];
    private boolean topologyCurrent;
    private boolean frameCurrent;
    private boolean topologyValid;
    private long dtFailures;
    // Lower bounds of each particle's distance to the surface (m), for skipping crossing tests:
    // a connection i–j can leave the volume only if dist_i + dist_j ≤ |ij|.
    private double[] surfaceDistance = new double[0];
    private double[] slack = new double[0];
    private int surfaceAge = Integer.MAX_VALUE;
    private final double[] closest = new double[3];
    private long crossingTests;
    private double[] odometer = new double[0];
    private CrossingCache crossingCache = new CrossingCache(1 << 16);

    // Copies of the crossing cache's entries for the last repulsion's pair list (value, odometer sum,
    // cache generation; -1 when none), so that a pair still listed reads them in sequence instead of
    // probing the hash table: the same answers, since each pair is looked up once per step and a
    // clear bumps the generation. Derived state, not exported.
    // Write-back: a copy recomputed after going stale is not written to the table at once (that
    // write, a cache miss into the 16 MB table, cost as much as the probe it replaced) but marked
    // dirty; it is written when the pair leaves the copies (no longer listed, or ruled out by the
    // surface distances) and before the table is exported. Its key is always in the table already
    // (a copy is only made from an entry of the table in its generation), so the table's keys, slots
    // and size, hence its clears, are those of writing at once; only values of pairs that are
    // carried along, and so never probed, lag behind.
    private int[] memoStart = new int[1], memoOther = new int[0], memoGen = new int[0];
    private double[] memoValue = new double[0], memoOdometer = new double[0];
    private boolean[] memoDirty = new boolean[0];
    private int[] curGen = new int[0];
    private double[] curValue = new double[0], curOdometer = new double[0];
    private boolean[] curDirty = new boolean[0];
    private int[] where = new int[0], whereStamp = new int[0];
    private int whereClock;
    private CrossingCache memoCache;
    private int memoN = -1;
    /** Whether repulsion reads the copies (false: always probe the table); for the equivalence test. */
    boolean pairMemo = true;
    /** Dirty copies written back into the crossing cache so far (a diagnostic for the equivalence test). */
    long writeBacks;

    /** Travel (in spacings) of a pair's two particles after which its cached outside length is recomputed. */
    static final double CROSSING_STALENESS = 0.05;

    /** Steps between exact surface-distance refreshes; in between the bound shrinks by each particle's travel. */
    static final int SURFACE_DISTANCE_REFRESH = 10;

    // Solid: the frozen springs.
    private int springCount;
    private int[] springs = new int[0];
    private double[] rest = new double[0];
    private double[] strain = new double[0];
    private double[] mass = new double[0];
    private double[] frozen = new double[0];
    private double[] particleStrain = new double[0];
    private boolean[] solidFixed = new boolean[0];
    private double solidDt;

    public Simulation(Boundary boundary, Particles particles, GasParameters gas, Rng rng, double volume) {
        if (!(volume > 0)) throw new IllegalArgumentException("volume must be positive, got " + volume);
        this.boundary = boundary;
        this.particles = particles;
        this.gas = gas;
        this.rng = rng;
        this.volume = volume;
        this.faceHit = new boolean[boundary.faceCount()];
    }

    // ---------------------------------------------------------------------------------- accessors

    public Particles particles() { return particles; }

    public Boundary boundary() { return boundary; }

    public Rng rng() { return rng; }

    public State state() { return state; }

    /** Enclosed volume of the boundary (m³). */
    public double volume() { return volume; }

    /**
     * The particle spacing ℓ (m): the nearest-neighbour distance of a face-centred cubic packing of
     * the particles in the volume, (√2·V/N)^(1/3) — the edge of its regular tetrahedra.
     */
    public double spacing() {
        return Math.cbrt(Math.sqrt(2) * volume / Math.max(1, particles.size()));
    }

    public GasParameters gas() { return gas; }

    public void setGas(GasParameters g) { gas = g; }

    public LiquidParameters liquid() { return liquid; }

    public void setLiquid(LiquidParameters l) { liquid = l; }

    public SolidParameters solid() { return solid; }

    public void setSolid(SolidParameters s) { solid = s; }

    /** Allowable intersecting edge length (m). */
    public double allowedCrossing() { return allowedCrossing; }

    /** Minimum r/R of a frame tetrahedron, in [0, 1/3]. */
    public double minRadiusRatio() { return minRadiusRatio; }

    /** Sets the adapted-DT filter: allowable intersecting edge length (m, ≥ 0) and minimum r/R ([0, 1/3]). */
    public void setFilter(double allowedCrossingLength, double minRatio) {
        if (!(allowedCrossingLength >= 0) || !Double.isFinite(allowedCrossingLength)) {
            throw new IllegalArgumentException("allowable intersecting edge length must be ≥ 0 m, got " + allowedCrossingLength);
        }
        if (!(minRatio >= 0 && minRatio <= 1.0 / 3)) throw new IllegalArgumentException("minimum radius ratio r/R must be in [0, 1/3], got " + minRatio);
        allowedCrossing = allowedCrossingLength;
        minRadiusRatio = minRatio;
        frameCurrent = false;
        filterChanges++;
    }

    /** Steps taken so far, in all states. */
    public long steps() { return steps; }

    /** Steps taken in the current state. */
    public long stateSteps() { return stateSteps; }

    /** Boundary bounces so far (each reflection counts). */
    public long bounces() { return bounces; }

    /** Liquid steps whose particles had no tetrahedralisation (fewer than four, or all coplanar). */
    public long tetrahedralisationFailures() { return dtFailures; }

    /** Faces hit at least once (the thesis's face-marking test); the simulation's own array. */
    public boolean[] facesHit() { return faceHit; }

    /** Fraction of faces hit at least once, in [0, 1]. */
    public double facesHitFraction() {
        int n = 0;
        for (boolean b : faceHit) if (b) n++;
        return faceHit.length == 0 ? 0 : (double) n / faceHit.length;
    }

    /** Mean displacement of the free particles in the last step (m). */
    public double meanStep() { return lastMeanStep; }

    /** Whether the current state has settled by its criterion (liquid: mean step; solid: largest step). */
    public boolean settled() {
        return switch (state) {
            case GAS -> false;
            case LIQUID -> stateSteps > 10 && lastMeanStep < liquid.settle() * spacing();
            case SOLID -> stateSteps > 10 && solidSettled;
        };
    }

    private boolean solidSettled;

    // ---------------------------------------------------------------------------------- states

    /** Switches between gas and liquid; the solid is entered with {@link #freeze()} and left with {@link #thaw()}. */
    public void setState(State s) {
        if (s == state) return;
        if (s == State.SOLID) {
            freeze();
            return;
        }
        if (state == State.SOLID) thaw();
        state = s;
        stateSteps = 0;
        liquidTemperature = liquid.temperature();
    }

    private double liquidTemperature;

    /**
     * Sets the checkpoint: a hook the stepping thread calls at the start of every step, between the
     * sub-phases of a liquid step (after the Delaunay rebuild, before the Brownian kick and the
     * integration), every {@value #CHECKPOINT_PARTICLES} particles of its repulsion loop, and every
     * {@value AdaptedFrame#CHECKPOINT_EDGES} edges of {@link #updateFrame}'s boundary tests. A GUI
     * uses it to apply parameter changes within a long step instead of after it. The hook runs on the
     * stepping thread and may call {@link #setGas}, {@link #setLiquid}, {@link #setSolid} and
     * {@link #setFilter} only (a liquid parameter set mid-loop applies to the particles not yet done;
     * a boundary force reduction switched on mid-loop waits for the next step); it must not add or
     * delete particles or change the state. It should be cheap (a volatile read when nothing
     * changed). With no hook (the default, or {@code null}) stepping is unchanged and reproducible.
     */
    public void setCheckpoint(Runnable hook) {
        checkpoint = hook == null ? NO_CHECKPOINT : hook;
        frame.setCheckpoint(hook);
    }

    /** One step of the current state. */
    public void step() {
        checkpoint.run();
        switch (state) {
            case GAS -> gasStep();
            case LIQUID -> liquidStep();
            case SOLID -> solidStep();
        }
        steps++;
        stateSteps++;
    }

    /** Runs {@code count} steps, reporting progress; returns the steps run (fewer if cancelled). */
    public long run(long count, Progress progress) {
        long every = Math.max(1, Math.min(1000, count / 100));
        for (long s = 0; s < count; s++) {
            step();
            if ((s + 1) % every == 0 && !progress.update(s + 1, count)) return s + 1;
        }
        return count;
    }

    /**
     * Runs the current state until it settles or {@code maxSteps} have run; returns the steps run.
     */
    public long runUntilSettled(long maxSteps, Progress progress) {
        long every = Math.max(1, Math.min(1000, maxSteps / 100));
        for (long s = 0; s < maxSteps; s++) {
            step();
            if (settled()) return s + 1;
            if ((s + 1) % every == 0 && !progress.update(s + 1, maxSteps)) return s + 1;
        }
        return maxSteps;
    }

    // ---------------------------------------------------------------------------------- gas

    private void gasStep() {
        clearForces();
        brownian(gas.temperature());
        integrate(1 - gas.damping(), gas.timeStep());
    }

    private void clearForces() {
        Particles p = particles;
        int n = p.size();
        Arrays.fill(p.fx, 0, n, 0);
        Arrays.fill(p.fy, 0, n, 0);
        Arrays.fill(p.fz, 0, n, 0);
    }

    private void brownian(double t) {
        if (t <= 0) return;
        Particles p = particles;
        for (int i = 0, n = p.size(); i < n; i++) {
            if (p.fixed[i]) continue;
            rng.inUnitBall(kick);
            p.fx[i] += kick[0] * t;
            p.fy[i] += kick[1] * t;
            p.fz[i] += kick[2] * t;
        }
    }

    /** Verlet with bounce for the free particles; forces are accelerations (unit mass). */
    private void integrate(double keep, double timeStep) {
        Particles p = particles;
        double dt2 = timeStep * timeStep;
        double moved = 0;
        int free = 0;
        for (int i = 0, n = p.size(); i < n; i++) {
            if (p.fixed[i]) continue;
            double x = p.x[i], y = p.y[i], z = p.z[i];
            p1[0] = x;
            p1[1] = y;
            p1[2] = z;
            p2[0] = x + keep * (x - p.px[i]) + p.fx[i] * dt2;
            p2[1] = y + keep * (y - p.py[i]) + p.fy[i] * dt2;
            p2[2] = z + keep * (z - p.pz[i]) + p.fz[i] * dt2;
            bounces += boundary.bounce(p1, p2, faceHit);
            p.px[i] = p1[0];
            p.py[i] = p1[1];
            p.pz[i] = p1[2];
            p.x[i] = p2[0];
            p.y[i] = p2[1];
            p.z[i] = p2[2];
            double dx = p2[0] - x, dy = p2[1] - y, dz = p2[2] - z;
            double step = Math.sqrt(dx * dx + dy * dy + dz * dz);
            moved += step;
            if (i < slack.length) slack[i] += step;
            if (i < odometer.length) odometer[i] += step;
            free++;
        }
        lastMeanStep = free == 0 ? 0 : moved / free;
        topologyCurrent = false;
        frameCurrent = false;
    }

    // ---------------------------------------------------------------------------------- liquid

    /**
     * Recomputes the Delaunay tetrahedralisation (repairing the last one, {@link Delaunay#update}) and
     * the edge graph of the current positions, if they moved.
     * Returns false when the particles have none (fewer than four, or all coplanar).
     */
    public boolean updateTopology() {
        if (topologyCurrent) return topologyValid;
        int n = particles.size();
        xyz = particles.copyPositions(xyz);
        topologyCurrent = true;
        frameCurrent = false;
        try {
            dt.update(xyz, n);
            topo.build(dt);
            topologyValid = true;
        } catch (DegeneratePointSetException e) {
            topologyValid = false;
        }
        return topologyValid;
    }

    /** Rebuilds the adapted frame (hidden edges, peeled tetrahedra) of the current positions. */
    public boolean updateFrame() {
        if (!updateTopology()) return false;
        if (!frameCurrent) {
            long filter = filterChanges;
            frame.build(dt, topo, boundary, allowedCrossing, minRadiusRatio, particles.support);
            // A filter set from the checkpoint during the build leaves this frame stale: the next call rebuilds it.
            frameCurrent = filter == filterChanges;
        }
        return true;
    }

    /** The current Delaunay tetrahedralisation (valid after {@link #updateTopology()} returned true). */
    public Delaunay delaunay() { return dt; }

    /** The current edge graph (valid after {@link #updateTopology()} returned true). */
    public Topology topology() { return topo; }

    /** The current adapted frame (valid after {@link #updateFrame()} returned true). */
    public AdaptedFrame frame() { return frame; }

    private void liquidStep() {
        clearForces();
        if (updateTopology()) {
            checkpoint.run();
            repulsion();
        } else {
            dtFailures++;
        }
        checkpoint.run();
        brownian(liquidTemperature);
        liquidTemperature *= liquid.cooling();
        integrate(1 - liquid.damping(), gas.timeStep());
    }

    /**
     * Adds the k-step repulsion, with the boundary force reduction, to the forces (m/s², unit mass).
     * Needs a current topology. Package-private for the differential test against a plain reference.
     */
    void repulsion() {
        Particles p = particles;
        int n = p.size();
        double ell = spacing();
        double inv = 1 / ell;
        double dt0 = gas.timeStep();
        LiquidParameters lp = liquid;
        double scale = lp.forceFactor() * ell / (dt0 * dt0);
        double cutoff = lp.cutoff();
        double extra = lp.boundaryReduction() - 1;
        int k = lp.influenceSteps();
        var law = lp.forceLaw();
        double[] ff = p.forceFactor;
        if (extra > 0) refreshSurfaceDistances();
        if (odometer.length < n) {
            odometer = new double[n + n / 4];
            // About 40 k-step pairs per particle; room for all of them at under 3/4 load.
            crossingCache = new CrossingCache(Integer.highestOneBit(Math.max(1, 64 * odometer.length)) * 2);
        }
        double[] sd = surfaceDistance, sl = slack, od = odometer;
        double staleness = CROSSING_STALENESS * ell;
        // every k-step pair once, under its lower index, in the order of i's neighbourhood
        int pairs = topo.buildPairs(k, false);
        final int[] start = topo.pairStart(), other = topo.pairOther();
        final double[] x = p.x, y = p.y, z = p.z, fx = p.fx, fy = p.fy, fz = p.fz;
        if (curGen.length < pairs || curValue.length < pairs || curOdometer.length < pairs || curDirty.length < pairs) {
            int cap = pairs + pairs / 4;
            curGen = new int[cap];
            curValue = new double[cap];
            curOdometer = new double[cap];
            curDirty = new boolean[cap];
        }
        if (where.length < n) {
            where = new int[n];
            whereStamp = new int[n];
            whereClock = 0;
        }
        final CrossingCache cache = crossingCache;
        boolean memo = pairMemo && extra > 0 && memoCache == cache && memoN == n;
        if (!memo) writeBackCopies(); // the table must hold every value it is probed for
        for (int i = 0; i < n; i++) {
            if (i % CHECKPOINT_PARTICLES == CHECKPOINT_PARTICLES - 1) {
                checkpoint.run();
                if (liquid != lp) {
                    // Set by the checkpoint: applies from this particle on (the surface distances exist
                    // only if the reduction was on; the pair list was built for this step's k).
                    lp = liquid;
                    scale = lp.forceFactor() * ell / (dt0 * dt0);
                    cutoff = lp.cutoff();
                    extra = extra > 0 ? lp.boundaryReduction() - 1 : 0;
                    law = lp.forceLaw();
                }
            }
            double xi = x[i], yi = y[i], zi = z[i];
            int stamp = 0;
            if (memo) { // where last step's pair (i, j) sits in the copies
                if (++whereClock == Integer.MAX_VALUE) {
                    Arrays.fill(whereStamp, 0);
                    whereClock = 1;
                }
                stamp = whereClock;
                for (int q = memoStart[i], end = memoStart[i + 1]; q < end; q++) {
                    int j = memoOther[q];
                    where[j] = q;
                    whereStamp[j] = stamp;
                }
            }
            for (int q = start[i], end = start[i + 1]; q < end; q++) {
                int j = other[q];
                curGen[q] = -1;
                double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
                double d = Math.sqrt(dx * dx + dy * dy + dz * dz);
                if (d == 0) continue;
                double eff = d;
                if (extra > 0 && (sd[i] - sl[i]) + (sd[j] - sl[j]) <= d) {
                    double travel = od[i] + od[j];
                    int gen = cache.generation();
                    double out;
                    int m = memo && whereStamp[j] == stamp ? where[j] : -1;
                    if (m >= 0 && memoGen[m] == gen) {
                        out = cache.getCopy(memoValue[m], memoOdometer[m], travel, staleness);
                        if (Double.isNaN(out)) { // stale: recomputed, kept in the copy only (written back later)
                            crossingTests++;
                            out = frame.outsideLength(boundary, xyz, i, j);
                            curValue[q] = out;
                            curOdometer[q] = travel;
                            curDirty[q] = true;
                        } else {
                            curValue[q] = out;
                            curOdometer[q] = memoOdometer[m];
                            curDirty[q] = memoDirty[m];
                        }
                        curGen[q] = gen;
                        memoDirty[m] = false; // carried: its value now lives in the new copy
                    } else {
                        int slot = cache.find(i, j);
                        out = cache.get(slot, travel, staleness);
                        if (!Double.isNaN(out)) {
                            curValue[q] = out;
                            curOdometer[q] = cache.odometerAt(slot);
                            curGen[q] = gen;
                        } else {
                            crossingTests++;
                            out = frame.outsideLength(boundary, xyz, i, j);
                            cache.put(slot, i, j, out, travel);
                            curValue[q] = out;
                            curOdometer[q] = travel;
                            curGen[q] = cache.generation();
                        }
                        curDirty[q] = false;
                    }
                    eff += extra * out;
                }
                double a = scale * law.magnitude(eff * inv, cutoff) * 0.5 * (ff[i] + ff[j]);
                if (a == 0) continue;
                double s = a / d;
                fx[i] += s * dx;
                fy[i] += s * dy;
                fz[i] += s * dz;
                fx[j] -= s * dx;
                fy[j] -= s * dy;
                fz[j] -= s * dz;
            }
        }
        if (memo) writeBackCopies(); // the copies not carried into this step's
        // keep this step's pair list and copies for the next step
        if (memoStart.length < n + 1) memoStart = new int[n + 1];
        System.arraycopy(start, 0, memoStart, 0, n + 1);
        if (memoOther.length < pairs) memoOther = new int[curGen.length];
        System.arraycopy(other, 0, memoOther, 0, pairs);
        int[] g = memoGen; memoGen = curGen; curGen = g; // swapped; regrown above when too short
        double[] v = memoValue; memoValue = curValue; curValue = v;
        double[] o = memoOdometer; memoOdometer = curOdometer; curOdometer = o;
        boolean[] w = memoDirty; memoDirty = curDirty; curDirty = w;
        memoCache = cache;
        memoN = n;
    }

    /**
     * Writes the dirty copies of the last repulsion that are still valid (their generation is the
     * cache's) into the crossing cache and marks them clean. Their keys are in the table, so this
     * changes values only, never the table's keys, size or slots.
     */
    private void writeBackCopies() {
        CrossingCache cache = crossingCache;
        if (memoCache != cache) return; // the copies belong to a cache that is gone
        int gen = cache.generation();
        for (int i = 0; i < memoN; i++) {
            for (int q = memoStart[i], end = memoStart[i + 1]; q < end; q++) {
                if (!memoDirty[q]) continue;
                memoDirty[q] = false;
                if (memoGen[q] != gen) continue;
                cache.put(cache.find(i, memoOther[q]), i, memoOther[q], memoValue[q], memoOdometer[q]);
                writeBacks++;
            }
        }
    }

    private void refreshSurfaceDistances() {
        Particles p = particles;
        int n = p.size();
        if (surfaceDistance.length < n || surfaceAge >= SURFACE_DISTANCE_REFRESH) {
            if (surfaceDistance.length < n) {
                surfaceDistance = new double[n + n / 4];
                slack = new double[surfaceDistance.length];
            }
            for (int i = 0; i < n; i++) {
                boundary.closestPoint(p.x[i], p.y[i], p.z[i], closest);
                double dx = closest[0] - p.x[i], dy = closest[1] - p.y[i], dz = closest[2] - p.z[i];
                surfaceDistance[i] = Math.sqrt(dx * dx + dy * dy + dz * dz);
                slack[i] = 0;
            }
            surfaceAge = 0;
        }
        surfaceAge++;
    }

    /** Segment tests made for the boundary force reduction so far (the rest were ruled out by distance). */
    public long crossingTests() { return crossingTests; }

    // ---------------------------------------------------------------------------------- solid

    /**
     * Freezes the liquid into the solid: the visible members of the adapted frame become springs of
     * their current length; positions are stored for {@link #thaw()}. Throws IllegalStateException
     * when the particles have no tetrahedralisation.
     */
    public void freeze() {
        if (state == State.SOLID) return;
        frameCurrent = false; // supports may have been re-selected
        if (!updateFrame()) throw new IllegalStateException("cannot freeze: the particles have no tetrahedralisation (fewer than four, or all coplanar)");
        Particles p = particles;
        int n = p.size();
        int[] e = topo.edges();
        int ec = topo.edgeCount();
        if (springs.length < 2 * ec) {
            springs = new int[2 * ec];
            rest = new double[ec];
            strain = new double[ec];
        }
        springCount = 0;
        for (int k = 0; k < ec; k++) {
            if (!frame.isMember(k) || topo.isHidden(k)) continue;
            int i = e[2 * k], j = e[2 * k + 1];
            springs[2 * springCount] = i;
            springs[2 * springCount + 1] = j;
            rest[springCount] = dist(i, j);
            springCount++;
        }
        if (mass.length < n) {
            mass = new double[n];
            particleStrain = new double[n];
            solidFixed = new boolean[n];
        }
        if (frozen.length < 3 * n) frozen = new double[3 * n];
        Arrays.fill(mass, 0, n, 0);
        double w = solid.weightPerLength();
        for (int s = 0; s < springCount; s++) {
            double half = 0.5 * rest[s] * w;
            mass[springs[2 * s]] += half;
            mass[springs[2 * s + 1]] += half;
        }
        double stiffest = 0;
        double[] kSum = new double[n];
        for (int s = 0; s < springCount; s++) {
            double kk = solid.axialStiffness() / rest[s];
            kSum[springs[2 * s]] += kk;
            kSum[springs[2 * s + 1]] += kk;
        }
        for (int i = 0; i < n; i++) {
            frozen[3 * i] = p.x[i];
            frozen[3 * i + 1] = p.y[i];
            frozen[3 * i + 2] = p.z[i];
            p.px[i] = p.x[i];
            p.py[i] = p.y[i];
            p.pz[i] = p.z[i];
            solidFixed[i] = p.support[i] || mass[i] == 0;
            if (!solidFixed[i]) stiffest = Math.max(stiffest, 4 * kSum[i] / mass[i]);
        }
        // Explicit integration is stable for dt < 2/ω_max; ω_max² ≤ max 4Σ(EA/L)/m (Gershgorin).
        solidDt = stiffest > 0 ? 0.9 * 2 / Math.sqrt(stiffest) : gas.timeStep();
        Arrays.fill(strain, 0, springCount, 0);
        Arrays.fill(particleStrain, 0, n, 0);
        maxDeflection = 0;
        lastKinetic = 0;
        solidSettled = false;
        state = State.SOLID;
        stateSteps = 0;
    }

    private double maxDeflection;
    private double lastKinetic;

    private void solidStep() {
        Particles p = particles;
        int n = p.size();
        clearForces();
        double ea = solid.axialStiffness();
        for (int s = 0; s < springCount; s++) {
            int i = springs[2 * s], j = springs[2 * s + 1];
            double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
            double len = Math.sqrt(dx * dx + dy * dy + dz * dz);
            double eps = (len - rest[s]) / rest[s];
            strain[s] = eps;
            double f = ea * eps / len; // tension pulls i towards j
            p.fx[i] += f * dx;
            p.fy[i] += f * dy;
            p.fz[i] += f * dz;
            p.fx[j] -= f * dx;
            p.fy[j] -= f * dy;
            p.fz[j] -= f * dz;
        }
        double g = solid.gravity();
        double keep = 1 - solid.damping();
        double dt2 = solidDt * solidDt;
        double ground = solid.groundPlane();
        double largestStep = 0;
        double largestDeflection = 0;
        double kinetic = 0;
        for (int i = 0; i < n; i++) {
            if (solidFixed[i]) continue;
            double m = mass[i];
            double x = p.x[i], y = p.y[i], z = p.z[i];
            double nx = x + keep * (x - p.px[i]) + p.fx[i] / m * dt2;
            double ny = y + keep * (y - p.py[i]) + p.fy[i] / m * dt2;
            double nz = z + keep * (z - p.pz[i]) + (p.fz[i] / m - g) * dt2;
            if (!Double.isNaN(ground) && nz < ground) nz = ground;
            p.px[i] = x;
            p.py[i] = y;
            p.pz[i] = z;
            p.x[i] = nx;
            p.y[i] = ny;
            p.z[i] = nz;
            double sx = nx - x, sy = ny - y, sz = nz - z;
            double s2 = sx * sx + sy * sy + sz * sz;
            kinetic += m * s2;
            largestStep = Math.max(largestStep, Math.sqrt(s2));
            double ux = nx - frozen[3 * i], uy = ny - frozen[3 * i + 1], uz = nz - frozen[3 * i + 2];
            largestDeflection = Math.max(largestDeflection, Math.sqrt(ux * ux + uy * uy + uz * uz));
        }
        // Kinetic damping (dynamic relaxation, Day 1965; Barnes 1999): when the kinetic energy passes a
        // peak, the frame is near a static state along its motion, so every velocity is zeroed there.
        if (kinetic < lastKinetic) {
            for (int i = 0; i < n; i++) {
                if (solidFixed[i]) continue;
                p.px[i] = p.x[i];
                p.py[i] = p.y[i];
                p.pz[i] = p.z[i];
            }
            kinetic = 0;
        }
        lastKinetic = kinetic;
        maxDeflection = largestDeflection;
        solidSettled = largestDeflection > 0 ? largestStep < solid.settle() * largestDeflection : stateSteps > 10;
        Arrays.fill(particleStrain, 0, n, 0);
        for (int s = 0; s < springCount; s++) {
            double a = Math.abs(strain[s]);
            particleStrain[springs[2 * s]] += a;
            particleStrain[springs[2 * s + 1]] += a;
        }
        topologyCurrent = false;
        frameCurrent = false;
    }

    /** Time step of the solid's dynamic relaxation (s), set at freezing from the stiffest node. */
    public double solidTimeStep() { return solidDt; }

    /** Springs (members) of the solid: pairs of particle indices; valid in the solid state. */
    public int springCount() { return springCount; }

    public int[] springs() { return springs; }

    /** Strain of each spring (positive in tension). */
    public double[] springStrains() { return strain; }

    /** Axial force of spring {@code s} (N, positive in tension). */
    public double springForce(int s) { return solid.axialStiffness() * strain[s]; }

    /** Rest length of each spring (m). */
    public double[] restLengths() { return rest; }

    /** Summed absolute strain of the members at each particle (thesis particleStrain). */
    public double[] particleStrains() { return particleStrain; }

    /** Node masses (kg) of the solid. */
    public double[] nodeMasses() { return mass; }

    /** Largest node deflection from the frozen position (m), in the solid state. */
    public double maxDeflection() { return maxDeflection; }

    /** Sum of node deflections from the frozen positions (m). */
    public double sumDeflection() {
        Particles p = particles;
        double sum = 0;
        for (int i = 0; i < p.size(); i++) {
            double ux = p.x[i] - frozen[3 * i], uy = p.y[i] - frozen[3 * i + 1], uz = p.z[i] - frozen[3 * i + 2];
            sum += Math.sqrt(ux * ux + uy * uy + uz * uz);
        }
        return sum;
    }

    /** Deflection of particle {@code i} from its frozen position (m), in the solid state. */
    public double deflection(int i) {
        Particles p = particles;
        double ux = p.x[i] - frozen[3 * i], uy = p.y[i] - frozen[3 * i + 1], uz = p.z[i] - frozen[3 * i + 2];
        return Math.sqrt(ux * ux + uy * uy + uz * uz);
    }

    /** Thaws the solid back into the liquid: positions restored from the freeze, velocities zero. */
    public void thaw() {
        if (state != State.SOLID) return;
        Particles p = particles;
        for (int i = 0; i < p.size(); i++) {
            p.x[i] = p.px[i] = frozen[3 * i];
            p.y[i] = p.py[i] = frozen[3 * i + 1];
            p.z[i] = p.pz[i] = frozen[3 * i + 2];
        }
        state = State.LIQUID;
        stateSteps = 0;
        liquidTemperature = liquid.temperature();
        topologyCurrent = false;
        frameCurrent = false;
    }

    /** Frozen position of particle {@code i} (valid after a freeze), into {@code out}. */
    public void frozenPosition(int i, double[] out) {
        out[0] = frozen[3 * i];
        out[1] = frozen[3 * i + 1];
        out[2] = frozen[3 * i + 2];
    }

    private double dist(int i, int j) {
        Particles p = particles;
        double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    // ---------------------------------------------------------------------------------- particle management

    /** Deletes particle {@code i} (the last particle takes its index). */
    public void delete(int i) {
        if (state == State.SOLID) throw new IllegalStateException("particles cannot be deleted in the solid state");
        particles.remove(i);
        surfaceAge = Integer.MAX_VALUE;
        crossingCache.clear();
        topologyCurrent = false;
        frameCurrent = false;
    }

    /** Deletes {@code count} free particles chosen at random (never fixed ones); returns how many were deleted. */
    public int deleteRandom(int count) {
        if (state == State.SOLID) throw new IllegalStateException("particles cannot be deleted in the solid state");
        int deleted = 0;
        while (deleted < count) {
            int free = particles.size() - particles.fixedCount();
            if (free == 0) break;
            int pick = rng.nextInt(free);
            for (int i = 0; i < particles.size(); i++) {
                if (particles.fixed[i]) continue;
                if (pick-- == 0) {
                    particles.remove(i);
                    break;
                }
            }
            deleted++;
        }
        surfaceAge = Integer.MAX_VALUE;
        crossingCache.clear();
        topologyCurrent = false;
        frameCurrent = false;
        return deleted;
    }

    /** Tells the simulation that particles were added or changed from outside (emitter, fixed particles). */
    public void particlesChanged() {
        surfaceAge = Integer.MAX_VALUE;
        crossingCache.clear();
        topologyCurrent = false;
        frameCurrent = false;
    }

    // ---------------------------------------------------------------------------------- sessions

    /**
     * A deep copy of this simulation's parameters, state, counters and hidden history (everything
     * but the boundary, particles, generator and volume, which the caller saves itself; see
     * {@link SimulationState} for the list). A simulation built on copies of those four, given this
     * state with {@link #importState}, continues exactly as this one would: the same steps, bit for
     * bit. Call between steps.
     */
    public SimulationState exportState() {
        SimulationState s = new SimulationState();
        s.gas = gas;
        s.liquid = liquid;
        s.solid = solid;
        s.allowedCrossing = allowedCrossing;
        s.minRadiusRatio = minRadiusRatio;
        s.state = state;
        s.steps = steps;
        s.stateSteps = stateSteps;
        s.bounces = bounces;
        s.tetrahedralisationFailures = dtFailures;
        s.crossingTests = crossingTests;
        s.lastMeanStep = lastMeanStep;
        s.liquidTemperature = liquidTemperature;
        s.solidSettled = solidSettled;
        s.faceHit = faceHit.clone();
        s.surfaceDistance = surfaceDistance.clone();
        s.slack = slack.clone();
        s.surfaceAge = surfaceAge;
        s.odometer = odometer.clone();
        writeBackCopies();
        crossingCache.exportTo(s);
        s.springCount = springCount;
        s.springs = springs.clone();
        s.rest = rest.clone();
        s.strain = strain.clone();
        s.mass = mass.clone();
        s.frozen = frozen.clone();
        s.particleStrain = particleStrain.clone();
        s.solidFixed = solidFixed.clone();
        s.solidDt = solidDt;
        s.maxDeflection = maxDeflection;
        s.lastKinetic = lastKinetic;
        return s;
    }

    /**
     * Replaces this simulation's parameters, state, counters and history with copies of {@code s}
     * (from {@link #exportState()}, typically of a saved session), for the current particles.
     * Everything is checked first: on an IllegalArgumentException (a null field, an array of the
     * wrong length, a spring naming no particle, an inconsistent cache) nothing has changed. The
     * tetrahedralisation and frame are rebuilt on demand from the positions.
     */
    public void importState(SimulationState s) {
        int n = particles.size();
        if (s.gas == null || s.liquid == null || s.solid == null || s.state == null) throw new IllegalArgumentException("parameters and state are required");
        if (!(s.allowedCrossing >= 0) || !Double.isFinite(s.allowedCrossing) || !(s.minRadiusRatio >= 0 && s.minRadiusRatio <= 1.0 / 3)) {
            throw new IllegalArgumentException("invalid filter: allowed crossing " + s.allowedCrossing + ", minimum r/R " + s.minRadiusRatio);
        }
        if (s.steps < 0 || s.stateSteps < 0 || s.bounces < 0) throw new IllegalArgumentException("negative step or bounce count");
        if (s.faceHit == null || s.faceHit.length != faceHit.length) {
            throw new IllegalArgumentException("faces hit: " + (s.faceHit == null ? "missing" : s.faceHit.length + " flags") + " for " + faceHit.length + " faces");
        }
        if (s.surfaceDistance == null || s.slack == null || s.odometer == null) throw new IllegalArgumentException("liquid history arrays are required");
        if (s.surfaceDistance.length != s.slack.length) throw new IllegalArgumentException("surface distances and slack differ in length");
        if (s.cacheSlots == null || s.cacheKeys == null || s.cacheValues == null || s.cacheOdometers == null) throw new IllegalArgumentException("crossing cache arrays are required");
        CrossingCache cache = CrossingCache.restore(s);
        if (s.springs == null || s.rest == null || s.strain == null || s.mass == null || s.frozen == null || s.particleStrain == null || s.solidFixed == null) {
            throw new IllegalArgumentException("solid arrays are required");
        }
        if (s.springCount < 0 || s.springs.length < 2L * s.springCount || s.rest.length < s.springCount || s.strain.length < s.springCount) {
            throw new IllegalArgumentException("spring arrays too short for " + s.springCount + " springs");
        }
        if (s.mass.length != s.particleStrain.length || s.mass.length != s.solidFixed.length) throw new IllegalArgumentException("node arrays differ in length");
        if (s.state == State.SOLID) {
            if (s.mass.length < n || s.frozen.length < 3L * n) throw new IllegalArgumentException("solid node arrays too short for " + n + " particles");
            for (int k = 0; k < 2 * s.springCount; k++) {
                if (s.springs[k] < 0 || s.springs[k] >= n) throw new IllegalArgumentException("spring " + k / 2 + " names particle " + s.springs[k] + " of " + n);
            }
            if (!(s.solidDt > 0)) throw new IllegalArgumentException("solid time step must be positive, got " + s.solidDt);
        }
        gas = s.gas;
        liquid = s.liquid;
        solid = s.solid;
        allowedCrossing = s.allowedCrossing;
        minRadiusRatio = s.minRadiusRatio;
        state = s.state;
        steps = s.steps;
        stateSteps = s.stateSteps;
        bounces = s.bounces;
        dtFailures = s.tetrahedralisationFailures;
        crossingTests = s.crossingTests;
        lastMeanStep = s.lastMeanStep;
        liquidTemperature = s.liquidTemperature;
        solidSettled = s.solidSettled;
        System.arraycopy(s.faceHit, 0, faceHit, 0, faceHit.length);
        surfaceDistance = s.surfaceDistance.clone();
        slack = s.slack.clone();
        surfaceAge = s.surfaceAge;
        odometer = s.odometer.clone();
        crossingCache = cache;
        springCount = s.springCount;
        springs = s.springs.clone();
        rest = s.rest.clone();
        strain = s.strain.clone();
        mass = s.mass.clone();
        frozen = s.frozen.clone();
        particleStrain = s.particleStrain.clone();
        solidFixed = s.solidFixed.clone();
        solidDt = s.solidDt;
        maxDeflection = s.maxDeflection;
        lastKinetic = s.lastKinetic;
        topologyCurrent = false;
        frameCurrent = false;
    }
}
