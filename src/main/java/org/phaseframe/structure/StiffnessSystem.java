package org.phaseframe.structure;

import java.util.Arrays;
import org.phaseframe.geom.Progress;

/**
 * The global stiffness system {@code K u = f} of a frame by the direct stiffness method: member
 * stiffness {@code (E A / L) c cᵀ} on the free degrees of freedom (supported axes eliminated),
 * assembled into a CSR matrix whose pattern, fill-reducing order ({@link NestedDissection} on node
 * coordinates) and symbolic factorisation ({@link SparseCholesky}) are computed once per topology.
 *
 * <p>Typical use: {@code assemble(areas)}, {@code factor()}, then {@code solve(f, u)} for each load
 * vector; a sizing loop repeats the three with new areas without re-analysing the pattern. Hidden
 * members add no stiffness. Units are those of the frame (any consistent set).
 *
 * <p>Vectors over the whole frame have {@code 3n} entries, node {@code i}'s axis {@code a} at
 * {@code 3i + a}. {@link #assemble}, {@link #factor}, {@link #solve} and the force recovery do not
 * allocate (the factorisation allocates its thread pool when run on several threads). Not
 * thread-safe.
 *
 * <p>Cancellation: the constructor, {@link #assemble}, {@link #factor} and {@link #solve} have
 * overloads taking a {@link Progress}; they ask it whether to go on at a cheap granularity (between
 * the symbolic phases, every {@value #CHECK_MEMBERS} members of the assembly, every few
 * milliseconds of the factorisation and solves, see {@link SparseCholesky}) and throw {@link
 * java.util.concurrent.CancellationException} when it says stop; a cancelled system must be
 * assembled and factored again before it is solved. Without a progress, or when not cancelled, the
 * results are bit for bit those of the plain methods.
 *
 * <p>Failure: {@link #factor} throws {@link UnstableFrameException} naming the nodes of every
 * deficient pivot; {@link #solve} throws {@link IllegalStateException} when the backward error
 * stays above {@link StructuralTolerances#residualRelative()} after one refinement step (an
 * ill-conditioned system, which the pivot test should have caught).
 */
public final class StiffnessSystem {

    private final Frame frame;
    private final int n, m;
    private final int[] dofOf;        // 3n: free unknown index, or -1
    private final int[] nodeOfDof;    // per unknown: node index
    private final int nDof;
    private final int[] csrPtr, csrCol;
    private final double[] values;
    private final int[] memberPos;    // 36 per member: CSR positions of the 6x6 block, or -1
    private final SparseCholesky cholesky;
    private final double[] rhs, sol, res;
    private double normK;
    private boolean factored;
    private final StructuralTolerances tol;
    private double lastBackwardError;

    /** Builds the pattern and symbolic factorisation; O(nnz(L)/9) time. */
    public StiffnessSystem(Frame frame) { this(frame, defaultThreads()); }

    /**
     * @param threads threads for the numeric factorisation (≥ 1)
     */
    public StiffnessSystem(Frame frame, int threads) { this(frame, threads, Progress.NONE); }

    /** Members assembled between two cancellation checks. */
    static final int CHECK_MEMBERS = 8192;

    /**
     * As {@link #StiffnessSystem(Frame, int)}, reporting the symbolic phases done of 3 (pattern,
     * ordering, symbolic factorisation) and stopping between them when {@code progress} says so.
     *
     * @throws java.util.concurrent.CancellationException when {@code progress} returns false
     */
    public StiffnessSystem(Frame frame, int threads, Progress progress) {
        this.frame = frame;
        this.tol = frame.tolerances();
        this.n = frame.nodeCount();
        this.m = frame.memberCount();
        int[] ends = frame.endsArray();
        boolean[] hidden = frame.hiddenArray();
        boolean[] support = frame.supportArray();
        dofOf = new int[3 * n];
        int k = 0;
        int[] svOfNode = new int[n];
        int nSv = 0;
        for (int i = 0; i < n; i++) {
            int before = k;
            for (int a = 0; a < 3; a++) dofOf[3 * i + a] = support[3 * i + a] ? -1 : k++;
            svOfNode[i] = k > before ? nSv++ : -1;
        }
        nDof = k;
        nodeOfDof = new int[nDof];
        for (int i = 0; i < n; i++) for (int a = 0; a < 3; a++) if (dofOf[3 * i + a] >= 0) nodeOfDof[dofOf[3 * i + a]] = i;
        // Node adjacency over active members (both ends free somewhere).
        int[] deg = new int[n + 1];
        for (int e = 0; e < m; e++) {
            if (hidden[e]) continue;
            deg[ends[2 * e]]++;
            deg[ends[2 * e + 1]]++;
        }
        int[] nbPtr = new int[n + 1];
        for (int i = 0; i < n; i++) nbPtr[i + 1] = nbPtr[i] + deg[i];
        int[] nb = new int[nbPtr[n]];
        int[] fill = Arrays.copyOf(nbPtr, n);
        for (int e = 0; e < m; e++) {
            if (hidden[e]) continue;
            int a = ends[2 * e], b = ends[2 * e + 1];
            nb[fill[a]++] = b;
            nb[fill[b]++] = a;
        }
        // Sort and de-duplicate each list (parallel members share an entry).
        int[] uPtr = new int[n + 1];
        int w = 0;
        for (int i = 0; i < n; i++) {
            Arrays.sort(nb, nbPtr[i], nbPtr[i + 1]);
            int start = w;
            for (int p = nbPtr[i]; p < nbPtr[i + 1]; p++) {
                if (w > start && nb[w - 1] == nb[p]) continue;
                nb[w++] = nb[p];
            }
            uPtr[i + 1] = w;
            uPtr[i] = start;
        }
        // Supervariable graph (nodes with free unknowns).
        int[] svNode = new int[nSv];
        int[] svDofs = new int[nSv];
        for (int i = 0; i < n; i++) if (svOfNode[i] >= 0) {
            svNode[svOfNode[i]] = i;
            int c = 0;
            for (int a = 0; a < 3; a++) if (dofOf[3 * i + a] >= 0) c++;
            svDofs[svOfNode[i]] = c;
        }
        int[] svPtr = new int[nSv + 1];
        for (int s = 0; s < nSv; s++) {
            int i = svNode[s], c = 0;
            for (int p = uPtr[i]; p < uPtr[i + 1]; p++) if (svOfNode[nb[p]] >= 0) c++;
            svPtr[s + 1] = svPtr[s] + c;
        }
        int[] svAdj = new int[svPtr[nSv]];
        for (int s = 0; s < nSv; s++) {
            int i = svNode[s], q = svPtr[s];
            for (int p = uPtr[i]; p < uPtr[i + 1]; p++) if (svOfNode[nb[p]] >= 0) svAdj[q++] = svOfNode[nb[p]];
        }
        double[] svXyz = new double[3 * nSv];
        double[] xyz = frame.xyzArray();
        for (int s = 0; s < nSv; s++) System.arraycopy(xyz, 3 * svNode[s], svXyz, 3 * s, 3);
        // CSR over unknowns: row of unknown d lists the free unknowns of its node and neighbours.
        csrPtr = new int[nDof + 1];
        for (int s = 0; s < nSv; s++) {
            int i = svNode[s];
            int cols = svDofs[s];
            for (int p = svPtr[s]; p < svPtr[s + 1]; p++) cols += svDofs[svAdj[p]];
            for (int a = 0; a < 3; a++) {
                int d = dofOf[3 * i + a];
                if (d >= 0) csrPtr[d + 1] = cols;
            }
        }
        for (int d = 0; d < nDof; d++) csrPtr[d + 1] += csrPtr[d];
        csrCol = new int[csrPtr[nDof]];
        int[] rowNodes = new int[64];
        for (int s = 0; s < nSv; s++) {
            int i = svNode[s];
            int cnt = svPtr[s + 1] - svPtr[s] + 1;
            if (rowNodes.length < cnt) rowNodes = new int[2 * cnt];
            rowNodes[0] = i;
            for (int p = svPtr[s], r = 1; p < svPtr[s + 1]; p++, r++) rowNodes[r] = svNode[svAdj[p]];
            Arrays.sort(rowNodes, 0, cnt);
            for (int a = 0; a < 3; a++) {
                int d = dofOf[3 * i + a];
                if (d < 0) continue;
                int q = csrPtr[d];
                for (int r = 0; r < cnt; r++) {
                    int j = rowNodes[r];
                    for (int b = 0; b < 3; b++) if (dofOf[3 * j + b] >= 0) csrCol[q++] = dofOf[3 * j + b];
                }
            }
        }
        values = new double[csrCol.length];
        memberPos = new int[36 * m];
        Arrays.fill(memberPos, -1);
        int[] dofs = new int[6];
        for (int e = 0; e < m; e++) {
            if (hidden[e]) continue;
            int a = ends[2 * e], b = ends[2 * e + 1];
            for (int q = 0; q < 3; q++) {
                dofs[q] = dofOf[3 * a + q];
                dofs[3 + q] = dofOf[3 * b + q];
            }
            for (int r = 0; r < 6; r++) {
                if (dofs[r] < 0) continue;
                int row = dofs[r];
                for (int c = 0; c < 6; c++) {
                    if (dofs[c] < 0) continue;
                    int p = Arrays.binarySearch(csrCol, csrPtr[row], csrPtr[row + 1], dofs[c]);
                    if (p < 0) throw new IllegalStateException("stiffness pattern misses an entry");
                    memberPos[36 * e + 6 * r + c] = p;
                }
            }
        }
        progress.check(1, 3);
        int[] order = NestedDissection.order(nSv, svXyz, svPtr, svAdj);
        progress.check(2, 3);
        cholesky = SparseCholesky.analyse(nSv, svDofs, svPtr, svAdj, order, csrPtr, csrCol, threads);
        progress.check(3, 3);
        rhs = new double[nDof];
        sol = new double[nDof];
        res = new double[nDof];
    }

    /** Threads used by default: the available processors, at most 4. */
    public static int defaultThreads() { return Math.max(1, Math.min(4, Runtime.getRuntime().availableProcessors())); }

    public Frame frame() { return frame; }

    /** Number of free unknowns. */
    public int unknowns() { return nDof; }

    /** The Cholesky factor (sizes, flop count). */
    public SparseCholesky cholesky() { return cholesky; }

    /** Backward error of the last {@link #solve}. */
    public double lastBackwardError() { return lastBackwardError; }

    /** Assembles K for the given member areas (one per member; hidden members ignored). */
    public void assemble(double[] areas) { assemble(areas, Progress.NONE); }

    /**
     * As {@link #assemble(double[])}, reporting the members done of all and asking {@code progress}
     * every {@value #CHECK_MEMBERS} members whether to go on.
     *
     * @throws java.util.concurrent.CancellationException when {@code progress} returns false (K is
     *         then incomplete: assemble again)
     */
    public void assemble(double[] areas, Progress progress) {
        factored = false;
        if (areas.length != m) throw new IllegalArgumentException("need " + m + " areas, got " + areas.length);
        Arrays.fill(values, 0.0);
        int[] ends = frame.endsArray();
        double[] xyz = frame.xyzArray();
        double[] len = frame.lengthArray();
        boolean[] hidden = frame.hiddenArray();
        double youngs = frame.material().youngsModulus();
        for (int e = 0; e < m; e++) {
            if (e % CHECK_MEMBERS == 0) progress.check(e, m);
            if (hidden[e]) continue;
            int a = ends[2 * e], b = ends[2 * e + 1];
            double l = len[e];
            double cx = (xyz[3 * b] - xyz[3 * a]) / l, cy = (xyz[3 * b + 1] - xyz[3 * a + 1]) / l, cz = (xyz[3 * b + 2] - xyz[3 * a + 2]) / l;
            double k = youngs * areas[e] / l;
            int base = 36 * e;
            for (int r = 0; r < 6; r++) {
                double cr = (r % 3 == 0 ? cx : r % 3 == 1 ? cy : cz) * (r < 3 ? -1 : 1);
                for (int c = 0; c < 6; c++) {
                    int p = memberPos[base + 6 * r + c];
                    if (p < 0) continue;
                    double cc = (c % 3 == 0 ? cx : c % 3 == 1 ? cy : cz) * (c < 3 ? -1 : 1);
                    values[p] += k * cr * cc;
                }
            }
        }
        double norm = 0;
        for (int d = 0; d < nDof; d++) {
            double s = 0;
            for (int p = csrPtr[d]; p < csrPtr[d + 1]; p++) s += Math.abs(values[p]);
            norm = Math.max(norm, s);
        }
        normK = norm;
        factored = false;
    }

    /**
     * Factors the assembled K.
     *
     * @throws UnstableFrameException naming the nodes of every near-zero pivot
     */
    public void factor() throws UnstableFrameException { factor(Progress.NONE); }

    /**
     * As {@link #factor()}, reporting the columns factored of {@link #unknowns()} to {@code progress}
     * and stopping when it says so ({@link SparseCholesky#factor(double[], double, Progress)}).
     *
     * @throws UnstableFrameException naming the nodes of every near-zero pivot
     * @throws java.util.concurrent.CancellationException when {@code progress} returns false (factor
     *         again before solving)
     */
    public void factor(Progress progress) throws UnstableFrameException {
        factored = false;
        int[] deficient = cholesky.factor(values, tol.pivotRelative(), progress);
        if (deficient.length > 0) {
            int[] ids = new int[deficient.length];
            int c = 0;
            for (int d : deficient) {
                int id = frame.nodeId(nodeOfDof[d]);
                ids[c++] = id;
            }
            Arrays.sort(ids);
            int u = 0;
            for (int i = 0; i < ids.length; i++) if (i == 0 || ids[i] != ids[i - 1]) ids[u++] = ids[i];
            ids = Arrays.copyOf(ids, u);
            throw new UnstableFrameException(ids, java.util.List.of(UnstableFrameException.nodeList(ids, 20)
                    + ": mechanism or unrestrained rigid-body motion (zero stiffness pivot; add members or supports)"));
        }
        factored = true;
    }

    /**
     * The mechanism modes of the assembled K: a basis of its null space (to the pivot tolerance),
     * one displacement vector per deficient pivot, for bracing a mechanism rather than only naming
     * its nodes. Factors K itself (as {@link #factor} does, leaving the factor usable for {@link
     * #solve} when there is no mode) and does not change {@link #factor}.
     *
     * <p>Method: the factorisation replaces each deficient pivot's column by a unit column, so its
     * factor is that of {@code K' = K + P Pᵀ} with P the unit columns of the deficient unknowns
     * (exactly so where the pivot is exactly zero, since a zero pivot of a positive semi-definite
     * matrix has a zero Schur-complement column). For a null vector v of K, {@code K' v = P Pᵀ v},
     * so {@code v = K'⁻¹ P (Pᵀ v)}: the null space lies in the span of {@code K'⁻¹ e_j}, and as it
     * has one dimension per deficient pivot, each of these back-substitutions is a null vector.
     *
     * @return per mode a {@code 3n} displacement vector (node {@code i}'s axis {@code a} at {@code
     *         3i + a}, 0 on supported axes), scaled to a largest component of 1 (dimensionless);
     *         empty when K is positive definite to {@link StructuralTolerances#pivotRelative()}.
     *         Allocates the vectors; O(modes · nnz(L)) after the factorisation.
     */
    public double[][] mechanismModes() {
        int[] deficient = cholesky.factor(values, tol.pivotRelative());
        factored = deficient.length == 0;
        double[][] modes = new double[deficient.length][];
        for (int k = 0; k < deficient.length; k++) {
            Arrays.fill(rhs, 0.0);
            rhs[deficient[k]] = 1.0;
            cholesky.solve(rhs, sol);
            double max = 0;
            for (int d = 0; d < nDof; d++) max = Math.max(max, Math.abs(sol[d]));
            double[] u = new double[3 * n];
            for (int i = 0; i < 3 * n; i++) u[i] = dofOf[i] >= 0 ? sol[dofOf[i]] / max : 0.0;
            modes[k] = u;
        }
        return modes;
    }

    /**
     * Solves for the displacements under nodal loads {@code f} ({@code 3n}; loads on supported
     * axes are ignored, they go straight into the reactions). Writes {@code u} ({@code 3n}; zero on
     * supported axes). One step of iterative refinement; checks the backward error.
     */
    public void solve(double[] f, double[] u) { solve(f, u, Progress.NONE); }

    /**
     * As {@link #solve(double[], double[])}, asking {@code progress} whether to go on during the
     * triangular solves ({@link SparseCholesky#solve(double[], double[], Progress)}).
     *
     * @throws java.util.concurrent.CancellationException when {@code progress} returns false
     *         ({@code u} is then untouched)
     */
    public void solve(double[] f, double[] u, Progress progress) {
        if (!factored) throw new IllegalStateException("factor() must succeed before solve()");
        for (int i = 0; i < 3 * n; i++) if (dofOf[i] >= 0) rhs[dofOf[i]] = f[i];
        cholesky.solve(rhs, sol, progress);
        double err = backwardError();
        if (err > 1e-3 * tol.residualRelative()) {
            cholesky.solve(res, res, progress);
            for (int d = 0; d < nDof; d++) sol[d] += res[d];
            err = backwardError();
        }
        lastBackwardError = err;
        if (!(err <= tol.residualRelative())) {
            throw new IllegalStateException("stiffness solve is inaccurate: backward error " + err + " (ill-conditioned frame)");
        }
        for (int i = 0; i < 3 * n; i++) u[i] = dofOf[i] >= 0 ? sol[dofOf[i]] : 0.0;
    }

    /** res = rhs − K sol; returns ‖res‖∞ / (‖K‖∞ ‖sol‖∞ + ‖rhs‖∞) (0 for a zero system). */
    private double backwardError() {
        double rn = 0, un = 0, fn = 0;
        for (int d = 0; d < nDof; d++) {
            double s = rhs[d];
            for (int p = csrPtr[d]; p < csrPtr[d + 1]; p++) s -= values[p] * sol[csrCol[p]];
            res[d] = s;
            rn = Math.max(rn, Math.abs(s));
            un = Math.max(un, Math.abs(sol[d]));
            fn = Math.max(fn, Math.abs(rhs[d]));
        }
        double den = normK * un + fn;
        return den == 0 ? 0 : rn / den;
    }

    /** Axial forces N = (E A / L) c · (u_end − u_start), positive in tension; 0 for hidden members. */
    public void axialForces(double[] u, double[] areas, double[] dest) {
        int[] ends = frame.endsArray();
        double[] xyz = frame.xyzArray();
        double[] len = frame.lengthArray();
        boolean[] hidden = frame.hiddenArray();
        double youngs = frame.material().youngsModulus();
        for (int e = 0; e < m; e++) {
            if (hidden[e]) {
                dest[e] = 0;
                continue;
            }
            int a = ends[2 * e], b = ends[2 * e + 1];
            double l = len[e];
            double ext = 0;
            for (int q = 0; q < 3; q++) ext += (xyz[3 * b + q] - xyz[3 * a + q]) / l * (u[3 * b + q] - u[3 * a + q]);
            dest[e] = youngs * areas[e] / l * ext;
        }
    }

    /** Member elongations {@code c · (u_end − u_start)} (length unit); 0 for hidden members. */
    public void elongations(double[] u, double[] dest) {
        int[] ends = frame.endsArray();
        double[] xyz = frame.xyzArray();
        double[] len = frame.lengthArray();
        boolean[] hidden = frame.hiddenArray();
        for (int e = 0; e < m; e++) {
            if (hidden[e]) {
                dest[e] = 0;
                continue;
            }
            int a = ends[2 * e], b = ends[2 * e + 1];
            double ext = 0;
            for (int q = 0; q < 3; q++) ext += (xyz[3 * b + q] - xyz[3 * a + q]) / len[e] * (u[3 * b + q] - u[3 * a + q]);
            dest[e] = ext;
        }
    }

    /**
     * Reactions on the supported axes, {@code R = −(f + Σ member end forces)}, so that loads and
     * reactions balance; 0 on free axes.
     */
    public void reactions(double[] f, double[] axial, double[] dest) {
        int[] ends = frame.endsArray();
        double[] xyz = frame.xyzArray();
        double[] len = frame.lengthArray();
        boolean[] support = frame.supportArray();
        Arrays.fill(dest, 0.0);
        for (int e = 0; e < m; e++) {
            if (axial[e] == 0) continue;
            int a = ends[2 * e], b = ends[2 * e + 1];
            double l = len[e];
            for (int q = 0; q < 3; q++) {
                double c = (xyz[3 * b + q] - xyz[3 * a + q]) / l;
                // A tension member pulls its start towards its end and its end towards its start.
                dest[3 * a + q] += axial[e] * c;
                dest[3 * b + q] -= axial[e] * c;
            }
        }
        for (int i = 0; i < 3 * n; i++) dest[i] = support[i] ? -(f[i] + dest[i]) : 0.0;
    }
}
