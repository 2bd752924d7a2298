package org.phaseframe.app;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.phaseframe.mesh.Mesh;
import org.phaseframe.mesh.MeshValidator;
import org.phaseframe.structure.Combination;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.LoadCase;

/**
 * The loads a fill's frame is analysed and sized for ({@code fill --loads}). Immutable.
 *
 * <p>{@link #selfWeight()}: the fill's default, the members' self-weight G with ULS 1.35 G and SLS
 * 1.0 G. {@link #roof}: the case study's loads (thesis chapter 6: dead, super-dead, live and wind)
 * on the volume's roof (outer-shell faces whose outward normal has n_z ≥ {@link #FACING}) and
 * soffit (n_z ≤ −{@link #FACING}, the mirror), characteristic values in Pa:
 * <ul>
 *   <li>G1 dead: the steel's self-weight (ρ g A L of the members);</li>
 *   <li>G2 super-dead: roof build-up {@link #ROOF_FINISHES} on the roof's true area, mirror
 *       cladding {@link #MIRROR_CLADDING} on the soffit's true area, both downwards;</li>
 *   <li>Q live (snow and maintenance, EN 1991-1-3/-1-1): {@link #LIVE} on the roof's plan area;</li>
 *   <li>W wind (EN 1991-1-4, a monopitch-like roof): {@link #WIND_PRESSURE} pressure normal to the
 *       roof faces steeper than {@link #STEEP_DEGREES}°, {@link #WIND_SUCTION} suction normal to the
 *       flatter ones.</li>
 * </ul>
 * Combinations (EN 1990 6.10, Table A1.2(B) recommended factors: γG = 1.35 unfavourable, 1.0
 * favourable, γQ = 1.5; ψ0 = {@link #PSI0_SNOW} for snow, taking the Nordic value, and
 * {@link #PSI0_WIND} for wind): ULS-Q 1.35 G + 1.5 Q + 0.9 W, ULS-Q0 1.35 G + 1.5 Q (wind
 * favourable), ULS-W 1.35 G + 1.5 W + 1.05 Q, ULS-uplift 1.0 G + 1.5 W; SLS 1.0 G + 1.0 Q (6.14b,
 * characteristic) for the deflection limit. G = G1 + G2.
 *
 * <p><b>Tributary loads.</b> Each loaded mesh triangle is cut into congruent sub-triangles no
 * longer than {@link #SAMPLE_LENGTH} m; each sub-triangle's force (pressure × its true or plan area,
 * along −z or the inward normal) goes to the frame node nearest its centroid — as cladding spanning
 * to the nearest node would carry it. The total force is therefore the same for every frame in
 * the volume (to round-off), whatever its node layout.
 */
public final class LoadModel {

    /** Roof faces: outward unit normal n_z at least this; soffit faces at most minus this. */
    static final double FACING = 0.3;
    /** Sub-triangle edge bound of the tributary sampling (m). */
    static final double SAMPLE_LENGTH = 0.4;
    /** Characteristic values (Pa). */
    static final double ROOF_FINISHES = 1.2e3, MIRROR_CLADDING = 0.8e3, LIVE = 1.2e3, WIND_PRESSURE = 0.5e3, WIND_SUCTION = -0.7e3;
    /** Roof faces steeper than this take wind pressure, flatter ones suction (degrees). */
    static final double STEEP_DEGREES = 25;
    static final double PSI0_SNOW = 0.7, PSI0_WIND = 0.6;

    private final String name;
    /** Samples: centroid (3), then force per case G2, Q, W (3 each): 12 values per sample (m, N). */
    private final double[] samples;
    private final int count;

    private LoadModel(String name, double[] samples, int count) {
        this.name = name;
        this.samples = samples;
        this.count = count;
    }

    /** Self-weight only (today's fill). */
    public static LoadModel selfWeight() { return new LoadModel("self-weight", new double[0], 0); }

    /** The roof loads on {@code mesh}, whose shells the doctor's {@code report} describes. */
    static LoadModel roof(Mesh mesh, MeshValidator.Report report) {
        java.util.Set<Integer> outer = new java.util.HashSet<>();
        for (MeshValidator.Shell s : report.shells()) if (!s.isVoid()) outer.add(s.index());
        List<double[]> out = new ArrayList<>();
        double[] xyz = mesh.xyz();
        int[] tri = mesh.triangles();
        double cosSteep = Math.cos(Math.toRadians(STEEP_DEGREES));
        for (int f = 0; f < mesh.faceCount(); f++) {
            if (!outer.contains(mesh.shell(f))) continue;
            int a = tri[3 * f], b = tri[3 * f + 1], c = tri[3 * f + 2];
            double[] u = new double[3], v = new double[3];
            for (int k = 0; k < 3; k++) {
                u[k] = xyz[3 * b + k] - xyz[3 * a + k];
                v[k] = xyz[3 * c + k] - xyz[3 * a + k];
            }
            double nx = u[1] * v[2] - u[2] * v[1], ny = u[2] * v[0] - u[0] * v[2], nz = u[0] * v[1] - u[1] * v[0];
            double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
            if (!(len > 0)) continue;
            nx /= len;
            ny /= len;
            nz /= len;
            boolean roof = nz >= FACING, soffit = nz <= -FACING;
            if (!roof && !soffit) continue;
            double longest = 0;
            for (int k = 0; k < 3; k++) {
                int p = tri[3 * f + k], q = tri[3 * f + (k + 1) % 3];
                longest = Math.max(longest, Math.sqrt(sq(xyz[3 * q] - xyz[3 * p]) + sq(xyz[3 * q + 1] - xyz[3 * p + 1]) + sq(xyz[3 * q + 2] - xyz[3 * p + 2])));
            }
            int n = Math.max(1, (int) Math.ceil(longest / SAMPLE_LENGTH));
            double subArea = 0.5 * len / ((double) n * n);
            double g2 = roof ? ROOF_FINISHES : MIRROR_CLADDING;
            double wind = roof ? (nz < cosSteep ? WIND_PRESSURE : WIND_SUCTION) : 0;
            // n² sub-triangles: (i, j) upright and (i, j) inverted, in barycentric steps of 1/n.
            for (int i = 0; i < n; i++) {
                for (int j = 0; i + j < n; j++) {
                    addSample(out, xyz, a, b, c, (i + 1.0 / 3) / n, (j + 1.0 / 3) / n, subArea, g2, roof, nx, ny, nz, wind);
                    if (i + j < n - 1) addSample(out, xyz, a, b, c, (i + 2.0 / 3) / n, (j + 2.0 / 3) / n, subArea, g2, roof, nx, ny, nz, wind);
                }
            }
        }
        double[] s = new double[12 * out.size()];
        for (int k = 0; k < out.size(); k++) System.arraycopy(out.get(k), 0, s, 12 * k, 12);
        return new LoadModel("roof", s, out.size());
    }

    private static void addSample(List<double[]> out, double[] xyz, int a, int b, int c, double wb, double wc, double area,
                                  double g2, boolean roof, double nx, double ny, double nz, double wind) {
        double wa = 1 - wb - wc;
        double[] s = new double[12];
        for (int k = 0; k < 3; k++) s[k] = wa * xyz[3 * a + k] + wb * xyz[3 * b + k] + wc * xyz[3 * c + k];
        s[5] = -g2 * area;                               // G2 along −z, true area
        if (roof) s[8] = -LIVE * area * Math.abs(nz);    // Q along −z, plan area
        // W: positive pressure pushes against the outward normal.
        s[9] = -wind * area * nx;
        s[10] = -wind * area * ny;
        s[11] = -wind * area * nz;
        out.add(s);
    }

    private static double sq(double d) { return d * d; }

    String name() { return name; }

    /** True for the self-weight-only model. */
    boolean selfWeightOnly() { return count == 0; }

    /** The load cases for a frame: G (self-weight only), or G1, G2, Q, W. */
    public List<LoadCase> cases(Frame frame) {
        if (selfWeightOnly()) return List.of(new LoadCase("G", true, List.of(), List.of()));
        int n = frame.nodeCount();
        double[] xyz = frame.positions();
        double[][] force = new double[3][3 * n];
        for (int k = 0; k < count; k++) {
            int o = 12 * k;
            int best = nearest(xyz, n, samples[o], samples[o + 1], samples[o + 2]);
            for (int c = 0; c < 3; c++) for (int a = 0; a < 3; a++) force[c][3 * best + a] += samples[o + 3 + 3 * c + a];
        }
        String[] names = {"G2", "Q", "W"};
        List<LoadCase> out = new ArrayList<>();
        out.add(new LoadCase("G1", true, List.of(), List.of()));
        for (int c = 0; c < 3; c++) {
            List<LoadCase.NodalLoad> loads = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                double fx = force[c][3 * i], fy = force[c][3 * i + 1], fz = force[c][3 * i + 2];
                if (fx != 0 || fy != 0 || fz != 0) loads.add(new LoadCase.NodalLoad(i, fx, fy, fz));
            }
            out.add(LoadCase.ofNodalLoads(names[c], loads));
        }
        return out;
    }

    /** The combinations of {@link #cases}. */
    public List<Combination> combinations() {
        if (selfWeightOnly()) {
            return List.of(new Combination("ULS", Combination.LimitState.ULS, Map.of("G", 1.35)),
                    new Combination("SLS", Combination.LimitState.SLS, Map.of("G", 1.0)));
        }
        double q = 1.5, w = 1.5;
        return List.of(
                combo("ULS-Q", Combination.LimitState.ULS, 1.35, q, w * PSI0_WIND),
                combo("ULS-Q0", Combination.LimitState.ULS, 1.35, q, 0),
                combo("ULS-W", Combination.LimitState.ULS, 1.35, q * PSI0_SNOW, w),
                combo("ULS-uplift", Combination.LimitState.ULS, 1.0, 0, w),
                combo("SLS", Combination.LimitState.SLS, 1.0, 1.0, 0));
    }

    private static Combination combo(String name, Combination.LimitState ls, double g, double q, double w) {
        Map<String, Double> f = new java.util.LinkedHashMap<>();
        f.put("G1", g);
        f.put("G2", g);
        if (q != 0) f.put("Q", q);
        if (w != 0) f.put("W", w);
        return new Combination(name, ls, f);
    }

    /** Total characteristic force of each surface case G2, Q, W (N, 3 components each): the same for every frame. */
    double[][] totals() {
        double[][] t = new double[3][3];
        for (int k = 0; k < count; k++) for (int c = 0; c < 3; c++) for (int a = 0; a < 3; a++) t[c][a] += samples[12 * k + 3 + 3 * c + a];
        return t;
    }

    private static int nearest(double[] xyz, int n, double x, double y, double z) {
        int best = 0;
        double bd = Double.POSITIVE_INFINITY;
        for (int i = 0; i < n; i++) {
            double dx = xyz[3 * i] - x, dy = xyz[3 * i + 1] - y, dz = xyz[3 * i + 2] - z;
            double d = dx * dx + dy * dy + dz * dz;
            if (d < bd) {
                bd = d;
                best = i;
            }
        }
        return best;
    }
}
