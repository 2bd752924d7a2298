package org.phaseframe.structure;

import java.util.Arrays;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import org.phaseframe.geom.Progress;

/**
 * Supernodal sparse Cholesky factorisation {@code P K Pᵀ = L Lᵀ} of a symmetric positive definite
 * matrix whose unknowns come in small groups ("supervariables", here the free degrees of freedom of
 * one node), with a left-looking supernodal numeric phase (Ng and Peyton 1993; the CHOLMOD
 * supernodal scheme of Chen, Davis, Hager and Rajamanickam 2008) and a rank-revealing pivot test.
 *
 * <p><b>Phases.</b> {@link #analyse} is the symbolic phase, run once per sparsity pattern: it takes
 * a fill-reducing elimination order of the supervariables (e.g. {@link NestedDissection}),
 * post-orders the elimination tree, finds fundamental supernodes from column counts (row-subtree
 * method), amalgamates small supernodes (relaxed supernodes with the CHOLMOD default thresholds),
 * computes each supernode's row structure and the list of updates each supernode receives, and maps
 * every entry of the input CSR matrix to its place in the factor. {@link #factor} is the numeric
 * phase, repeatable for new values on the same pattern (sizing loops re-factor without re-analysing).
 * {@link #solve} does the two triangular solves.
 *
 * <p><b>Storage.</b> Each supernode is a dense row-major block of (rows × columns) doubles in one
 * array; updates and the dense block factorisation are dot products of contiguous rows, computed
 * four by four in registers. Independent subtrees of the supernodal elimination tree are factored
 * on up to {@code threads} threads.
 *
 * <p><b>Failure.</b> A pivot {@code d_jj <= pivotRelative · K_jj} (or NaN) marks unknown {@code j}
 * as deficient (a mechanism or rigid-body mode): its column is replaced by a unit column so that the
 * factorisation can continue and report every deficient unknown, which {@link #factor} returns
 * (original numbering). Solving with a factor that has deficient unknowns gives meaningless values
 * there; callers must check. A factor larger than 2³¹ − 1 doubles throws {@link
 * IllegalStateException}.
 *
 * <p><b>Cancellation.</b> {@link #factor(double[], double, Progress)} and {@link #solve(double[],
 * double[], Progress)} ask their {@link Progress} whether to go on every {@value #CHECK_WORK}
 * multiply-adds of an estimate from the block sizes (which undercounts: one check per ≈ 10⁷ real
 * multiply-adds, a few milliseconds, on the 28,431-unknown benchmark frame; inside large supernodes
 * too, between updates and between panels), always on the calling thread (worker threads only read a flag the caller sets),
 * and throw {@link CancellationException} when it says stop; the factor is then unusable until the
 * next complete {@link #factor}. The checks never change the arithmetic: a factorisation that is not
 * cancelled gives the same bits as one without a progress.
 *
 * <p>Not thread-safe: one factor, one caller. The symbolic phase is O(nnz(L)/9) time; the numeric
 * phase O(Σ_j |L_{*j}|²) flops, see {@link #flops()}.
 */
public final class SparseCholesky {

    private static final int PANEL = 32;

    /** Estimated multiply-adds between two cancellation checks (a few milliseconds on one core). */
    static final long CHECK_WORK = 1L << 22;

    /** How often the caller thread polls its progress while worker threads factor subtrees (ms). */
    private static final long POLL_MS = 20;

    /** Whether {@link Math#fma} is a hardware instruction in this JVM (HotSpot's UseFMA flag). */
    private static final boolean HARDWARE_FMA = hardwareFma();

    private static boolean hardwareFma() {
        try {
            com.sun.management.HotSpotDiagnosticMXBean bean =
                    java.lang.management.ManagementFactory.getPlatformMXBean(com.sun.management.HotSpotDiagnosticMXBean.class);
            return bean != null && "true".equals(bean.getVMOption("UseFMA").getValue());
        } catch (RuntimeException | LinkageError e) {
            return false;
        }
    }

    private final int nDof;
    private final int[] perm;        // perm[newDof] = oldDof
    private final int[] iperm;       // iperm[oldDof] = newDof
    private final int nSuper;
    private final int[] superFirst;  // nSuper + 1: first column (new DOF) of each supernode
    private final int[] rowPtr;      // nSuper + 1: into rowIdx
    private final int[] rowIdx;      // row indices (new DOF), sorted; the first nc are the columns
    private final int[] lOff;        // nSuper: offset of each dense block in lx
    private final double[] lx;
    private final int[] updPtr, updSrc, updP1, updP2;   // per target supernode: (source, first, end row)
    private final int[] aToL;        // per input CSR entry: position in lx, or -1 (upper triangle)
    private final int[] diagPos;     // per new DOF: position of the diagonal entry in lx
    private final double[] origDiag; // per new DOF: K_jj before factorisation
    private final int[] superParent;
    private final long flops;
    private final int threads;
    // Scheduling: supernodes [0, splitEnd) are factored as independent subtrees taskFirst..taskEnd.
    private final int[] taskFirst, taskEnd;
    private final double[] work;     // scratch for solves (nDof)
    private final Workspace mainWorkspace;

    private SparseCholesky(int nDof, int[] perm, int nSuper, int[] superFirst, int[] rowPtr, int[] rowIdx,
                           int[] lOff, int lSize, int[] updPtr, int[] updSrc, int[] updP1, int[] updP2,
                           int[] aToL, int[] diagPos, int[] superParent, long flops, int threads) {
        this.nDof = nDof;
        this.perm = perm;
        this.iperm = new int[nDof];
        for (int i = 0; i < nDof; i++) iperm[perm[i]] = i;
        this.nSuper = nSuper;
        this.superFirst = superFirst;
        this.rowPtr = rowPtr;
        this.rowIdx = rowIdx;
        this.lOff = lOff;
        this.lx = new double[lSize];
        this.updPtr = updPtr;
        this.updSrc = updSrc;
        this.updP1 = updP1;
        this.updP2 = updP2;
        this.aToL = aToL;
        this.diagPos = diagPos;
        this.origDiag = new double[nDof];
        this.superParent = superParent;
        this.flops = flops;
        this.threads = Math.max(1, threads);
        this.work = new double[nDof];
        this.mainWorkspace = new Workspace(nDof);
        int[][] tasks = schedule();
        this.taskFirst = tasks[0];
        this.taskEnd = tasks[1];
    }

    /**
     * Scratch of one factoring thread, with its cancellation point: the caller's workspace asks the
     * progress, a worker's reads the stop flag the caller sets.
     */
    private static final class Workspace {
        final int[] relRow;
        final double[] acc = new double[16];
        int deficientCount;
        int[] deficient = new int[8];
        /** The caller's progress (caller thread), or null in a worker. */
        Progress progress;
        /** Set by the caller to stop the workers (worker threads), or null in the caller's workspace. */
        AtomicBoolean stop;
        /** Work since the last check (multiply-adds). */
        long work;
        /** Columns factored, for the progress: the caller's own plus the workers' (shared counter). */
        long columns;
        AtomicLong sharedColumns;
        long total;

        Workspace(int nDof) { relRow = new int[nDof]; }

        /** Counts {@code w} multiply-adds; every {@link #CHECK_WORK} of them, stops if cancelled. */
        void work(long w) {
            work += w;
            if (work >= CHECK_WORK) {
                work = 0;
                check();
            }
        }

        void check() {
            if (stop != null) {
                if (stop.get()) throw new CancellationException("cancelled");
            } else if (progress != null) {
                progress.check(columns + (sharedColumns == null ? 0 : sharedColumns.get()), total);
            }
        }

        void addDeficient(int newDof) {
            if (deficientCount == deficient.length) deficient = Arrays.copyOf(deficient, 2 * deficient.length);
            deficient[deficientCount++] = newDof;
        }
    }

    /**
     * The symbolic phase.
     *
     * @param nSv      number of supervariables
     * @param svDofs   unknowns per supervariable (each ≥ 1); in the original numbering supervariable
     *                 {@code v}'s unknowns are contiguous, in supervariable order
     * @param svAdjPtr CSR pointers of the supervariable adjacency (symmetric; self-loops ignored)
     * @param svAdj    neighbour lists
     * @param order    elimination order of the supervariables, {@code order[k]} = k-th eliminated
     * @param csrPtr   CSR pointers of the full symmetric matrix over the unknowns (both triangles,
     *                 original numbering); its pattern must lie within the supervariable pattern
     * @param csrCol   CSR column indices
     * @param threads  threads for the numeric phase (1 = sequential)
     */
    public static SparseCholesky analyse(int nSv, int[] svDofs, int[] svAdjPtr, int[] svAdj, int[] order,
                                         int[] csrPtr, int[] csrCol, int threads) {
        int[] pos = new int[nSv];
        Arrays.fill(pos, -1);
        for (int k = 0; k < nSv; k++) {
            if (pos[order[k]] != -1) throw new IllegalArgumentException("order is not a permutation");
            pos[order[k]] = k;
        }
        // Elimination tree in the given order (Liu 1986, with path compression).
        int[] parent = new int[nSv];
        int[] anc = new int[nSv];
        for (int k = 0; k < nSv; k++) {
            parent[k] = -1;
            anc[k] = -1;
            int v = order[k];
            for (int p = svAdjPtr[v]; p < svAdjPtr[v + 1]; p++) {
                int r = pos[svAdj[p]];
                if (r >= k) continue;
                while (anc[r] != -1 && anc[r] != k) {
                    int t = anc[r];
                    anc[r] = k;
                    r = t;
                }
                if (anc[r] == -1) {
                    anc[r] = k;
                    parent[r] = k;
                }
            }
        }
        // Post-order.
        int[] post = postorder(parent, nSv);          // post[i] = old position of the i-th in post-order
        int[] newPosOfOld = new int[nSv];
        for (int i = 0; i < nSv; i++) newPosOfOld[post[i]] = i;
        int[] ord = new int[nSv];                     // ord[k] = supervariable at post-ordered position k
        int[] par = new int[nSv];
        for (int i = 0; i < nSv; i++) {
            ord[i] = order[post[i]];
            int op = parent[post[i]];
            par[i] = op < 0 ? -1 : newPosOfOld[op];
        }
        for (int k = 0; k < nSv; k++) pos[ord[k]] = k;
        int[] dofOf = new int[nSv];                   // unknowns at position k
        for (int k = 0; k < nSv; k++) dofOf[k] = svDofs[ord[k]];
        // Column counts (supervariables and unknowns), row-subtree method.
        int[] count = new int[nSv];
        long[] wcount = new long[nSv];
        int[] mark = new int[nSv];
        Arrays.fill(mark, -1);
        for (int k = 0; k < nSv; k++) {
            count[k] = 1;
            wcount[k] = dofOf[k];
        }
        for (int k = 0; k < nSv; k++) {
            mark[k] = k;
            int v = ord[k];
            for (int p = svAdjPtr[v]; p < svAdjPtr[v + 1]; p++) {
                int j = pos[svAdj[p]];
                if (j >= k) continue;
                while (mark[j] != k) {
                    count[j]++;
                    wcount[j] += dofOf[k];
                    mark[j] = k;
                    j = par[j];
                }
            }
        }
        // Fundamental supernodes.
        int[] fsFirst = new int[nSv + 1];
        int nFs = 0;
        for (int k = 0; k < nSv; k++) {
            boolean extend = k > 0 && par[k - 1] == k && count[k - 1] == count[k] + 1;
            if (!extend) fsFirst[nFs++] = k;
        }
        fsFirst[nFs] = nSv;
        int[] svSuper = new int[nSv];
        for (int s = 0; s < nFs; s++) for (int k = fsFirst[s]; k < fsFirst[s + 1]; k++) svSuper[k] = s;
        // Relaxed amalgamation (CHOLMOD defaults), in post-order.
        int[] first = new int[nFs], last = new int[nFs], rep = new int[nFs], spar = new int[nFs];
        long[] ncol = new long[nFs], nrow = new long[nFs], zeros = new long[nFs];
        for (int s = 0; s < nFs; s++) {
            first[s] = fsFirst[s];
            last[s] = fsFirst[s + 1] - 1;
            rep[s] = s;
            long nc = 0;
            for (int k = first[s]; k <= last[s]; k++) nc += dofOf[k];
            ncol[s] = nc;
            nrow[s] = wcount[first[s]];
            int pk = par[last[s]];
            spar[s] = pk < 0 ? -1 : svSuper[pk];
        }
        for (int s = 0; s < nFs; s++) {
            int p = spar[s];
            if (p < 0) continue;
            p = find(rep, p);
            if (last[s] + 1 != first[p]) continue;
            long nc = ncol[s] + ncol[p], nr = ncol[s] + nrow[p];
            long total = stored(nc, nr);
            long z = total - (stored(ncol[s], nrow[s]) - zeros[s]) - (stored(ncol[p], nrow[p]) - zeros[p]);
            double frac = total == 0 ? 0 : (double) z / total;
            boolean merge = nc <= 4 || (nc <= 16 && frac < 0.8) || (nc <= 48 && frac < 0.1) || frac < 0.05;
            if (!merge) continue;
            first[p] = first[s];
            ncol[p] = nc;
            nrow[p] = nr;
            zeros[p] = z;
            rep[s] = p;
        }
        // Final supernodes in post-order.
        int nS = 0;
        int[] finalOf = new int[nFs];
        for (int s = 0; s < nFs; s++) if (rep[s] == s) finalOf[s] = nS++;
        int[] sFirstSv = new int[nS], sLastSv = new int[nS];
        for (int s = 0; s < nFs; s++) if (rep[s] == s) {
            sFirstSv[finalOf[s]] = first[s];
            sLastSv[finalOf[s]] = last[s];
        }
        int[] svFinal = new int[nSv];
        for (int t = 0; t < nS; t++) for (int k = sFirstSv[t]; k <= sLastSv[t]; k++) svFinal[k] = t;
        int[] sParent = new int[nS];
        for (int t = 0; t < nS; t++) {
            int pk = par[sLastSv[t]];
            sParent[t] = pk < 0 ? -1 : svFinal[pk];
        }
        // Children lists.
        int[] childHead = new int[nS], childNext = new int[nS];
        Arrays.fill(childHead, -1);
        for (int t = nS - 1; t >= 0; t--) {
            int p = sParent[t];
            if (p >= 0) {
                childNext[t] = childHead[p];
                childHead[p] = t;
            }
        }
        // Row structures at supervariable level.
        int[] svRowPtr = new int[nS + 1];
        int[] svRows = new int[Math.max(16, nSv)];
        Arrays.fill(mark, -1);
        int used = 0;
        for (int t = 0; t < nS; t++) {
            int lastK = sLastSv[t];
            int start = used;
            for (int k = sFirstSv[t]; k <= lastK; k++) {
                svRows = ensure(svRows, used + 1);
                svRows[used++] = k;
                mark[k] = t;
            }
            int offStart = used;
            for (int k = sFirstSv[t]; k <= lastK; k++) {
                int v = ord[k];
                for (int p = svAdjPtr[v]; p < svAdjPtr[v + 1]; p++) {
                    int r = pos[svAdj[p]];
                    if (r > lastK && mark[r] != t) {
                        mark[r] = t;
                        svRows = ensure(svRows, used + 1);
                        svRows[used++] = r;
                    }
                }
            }
            for (int c = childHead[t]; c >= 0; c = childNext[c]) {
                for (int q = svRowPtr[c]; q < svRowPtr[c + 1]; q++) {
                    int r = svRows[q];
                    if (r > lastK && mark[r] != t) {
                        mark[r] = t;
                        svRows = ensure(svRows, used + 1);
                        svRows[used++] = r;
                    }
                }
            }
            Arrays.sort(svRows, offStart, used);
            svRowPtr[t] = start;
            svRowPtr[t + 1] = used;
        }
        // Unknown numbering after the permutation.
        int[] newDofStart = new int[nSv + 1];
        for (int k = 0; k < nSv; k++) newDofStart[k + 1] = newDofStart[k] + dofOf[k];
        int nDof = newDofStart[nSv];
        int[] oldStart = new int[nSv + 1];
        for (int v = 0; v < nSv; v++) oldStart[v + 1] = oldStart[v] + svDofs[v];
        if (oldStart[nSv] != nDof) throw new IllegalStateException("unknown count mismatch");
        int[] perm = new int[nDof];
        for (int k = 0; k < nSv; k++) for (int d = 0; d < dofOf[k]; d++) perm[newDofStart[k] + d] = oldStart[ord[k]] + d;
        // Supernodes over unknowns.
        int[] superFirst = new int[nS + 1];
        int[] rowPtr = new int[nS + 1];
        int[] lOff = new int[nS];
        long lSize = 0, rowsTotal = 0, flops = 0;
        for (int t = 0; t < nS; t++) {
            superFirst[t] = newDofStart[sFirstSv[t]];
            long nr = 0;
            for (int q = svRowPtr[t]; q < svRowPtr[t + 1]; q++) nr += dofOf[svRows[q]];
            long nc = newDofStart[sLastSv[t] + 1] - newDofStart[sFirstSv[t]];
            rowPtr[t] = (int) rowsTotal;
            rowsTotal += nr;
            if (lSize > Integer.MAX_VALUE - 8) throw new IllegalStateException("Cholesky factor too large (" + lSize + " doubles)");
            lOff[t] = (int) lSize;
            lSize += nr * nc;
            for (long c = 0; c < nc; c++) {
                long m = nr - c;
                flops += m * m;
            }
        }
        superFirst[nS] = nDof;
        if (lSize > Integer.MAX_VALUE - 8 || rowsTotal > Integer.MAX_VALUE - 8) {
            throw new IllegalStateException("Cholesky factor too large (" + lSize + " doubles)");
        }
        rowPtr[nS] = (int) rowsTotal;
        int[] rowIdx = new int[(int) rowsTotal];
        int[] superOfDof = new int[nDof];
        for (int t = 0; t < nS; t++) {
            int w = rowPtr[t];
            for (int q = svRowPtr[t]; q < svRowPtr[t + 1]; q++) {
                int k = svRows[q];
                for (int d = 0; d < dofOf[k]; d++) rowIdx[w++] = newDofStart[k] + d;
            }
            for (int j = superFirst[t]; j < superFirst[t + 1]; j++) superOfDof[j] = t;
        }
        // Update lists: source supernode D updates target T with its rows [p1, p2).
        int[] updCount = new int[nS + 1];
        for (int d = 0; d < nS; d++) {
            int nc = superFirst[d + 1] - superFirst[d];
            int prev = -1;
            for (int q = rowPtr[d] + nc; q < rowPtr[d + 1]; q++) {
                int t = superOfDof[rowIdx[q]];
                if (t != prev) {
                    updCount[t]++;
                    prev = t;
                }
            }
        }
        int[] updPtr = new int[nS + 1];
        for (int t = 0; t < nS; t++) updPtr[t + 1] = updPtr[t] + updCount[t];
        int nu = updPtr[nS];
        int[] updSrc = new int[nu], updP1 = new int[nu], updP2 = new int[nu];
        int[] fillAt = Arrays.copyOf(updPtr, nS);
        for (int d = 0; d < nS; d++) {
            int nc = superFirst[d + 1] - superFirst[d];
            int base = rowPtr[d];
            int q = base + nc, end = rowPtr[d + 1];
            while (q < end) {
                int t = superOfDof[rowIdx[q]];
                int q2 = q + 1;
                while (q2 < end && superOfDof[rowIdx[q2]] == t) q2++;
                int at = fillAt[t]++;
                updSrc[at] = d;
                updP1[at] = q - base;
                updP2[at] = q2 - base;
                q = q2;
            }
        }
        // Map input entries to the factor.
        int[] iperm = new int[nDof];
        for (int i = 0; i < nDof; i++) iperm[perm[i]] = i;
        int[] aToL = new int[csrPtr[nDof]];
        for (int i = 0; i < nDof; i++) {
            int ni = iperm[i];
            for (int p = csrPtr[i]; p < csrPtr[i + 1]; p++) {
                int nj = iperm[csrCol[p]];
                if (ni < nj) {
                    aToL[p] = -1;
                    continue;
                }
                int t = superOfDof[nj];
                int nc = superFirst[t + 1] - superFirst[t];
                int local = Arrays.binarySearch(rowIdx, rowPtr[t], rowPtr[t + 1], ni);
                if (local < 0) throw new IllegalArgumentException("matrix entry outside the supervariable pattern at (" + i + ", " + csrCol[p] + ")");
                aToL[p] = lOff[t] + (local - rowPtr[t]) * nc + (nj - superFirst[t]);
            }
        }
        int[] diagPos = new int[nDof];
        for (int j = 0; j < nDof; j++) {
            int t = superOfDof[j];
            int nc = superFirst[t + 1] - superFirst[t];
            int c = j - superFirst[t];
            diagPos[j] = lOff[t] + c * nc + c;
        }
        return new SparseCholesky(nDof, perm, nS, superFirst, rowPtr, rowIdx, lOff, (int) lSize,
                updPtr, updSrc, updP1, updP2, aToL, diagPos, sParent, flops, threads);
    }

    private static long stored(long nc, long nr) { return nc * nr - nc * (nc - 1) / 2; }

    private static int find(int[] rep, int s) {
        while (rep[s] != s) {
            rep[s] = rep[rep[s]];
            s = rep[s];
        }
        return s;
    }

    private static int[] ensure(int[] a, int size) {
        return size <= a.length ? a : Arrays.copyOf(a, Math.max(size, 2 * a.length));
    }

    /** Post-order of a forest given by parent pointers (parent[i] > i or -1). */
    private static int[] postorder(int[] parent, int n) {
        int[] head = new int[n], next = new int[n], stack = new int[n], post = new int[n];
        Arrays.fill(head, -1);
        for (int j = n - 1; j >= 0; j--) {
            if (parent[j] >= 0) {
                next[j] = head[parent[j]];
                head[parent[j]] = j;
            }
        }
        int k = 0;
        for (int root = 0; root < n; root++) {
            if (parent[root] != -1) continue;
            int top = 0;
            stack[0] = root;
            while (top >= 0) {
                int p = stack[top];
                int c = head[p];
                if (c == -1) {
                    top--;
                    post[k++] = p;
                } else {
                    head[p] = next[c];
                    stack[++top] = c;
                }
            }
        }
        return post;
    }

    /** Splits the supernodal tree into independent subtrees for the threads. */
    private int[][] schedule() {
        if (threads == 1 || nSuper < 64) return new int[][] {new int[0], new int[0]};
        // Work per supernode, subtree work, subtree first index (post-order makes subtrees contiguous).
        double[] sub = new double[nSuper];
        int[] subFirst = new int[nSuper];
        for (int t = 0; t < nSuper; t++) subFirst[t] = t;
        for (int t = 0; t < nSuper; t++) {
            long nc = superFirst[t + 1] - superFirst[t], nr = rowPtr[t + 1] - rowPtr[t];
            sub[t] += (double) nc * nr * nr;
            int p = superParent[t];
            if (p >= 0) {
                sub[p] += sub[t];
                subFirst[p] = Math.min(subFirst[p], subFirst[t]);
            }
        }
        // Expand the largest task until there are enough tasks to balance.
        java.util.ArrayList<Integer> tasks = new java.util.ArrayList<>();
        for (int t = 0; t < nSuper; t++) if (superParent[t] < 0) tasks.add(t);
        for (int round = 0; round < 8 * threads && tasks.size() < 4 * threads; round++) {
            int best = -1;
            for (int i = 0; i < tasks.size(); i++) if (best < 0 || sub[tasks.get(i)] > sub[tasks.get(best)]) best = i;
            int t = tasks.remove(best);
            boolean any = false;
            for (int c = 0; c < t; c++) if (superParent[c] == t) { tasks.add(c); any = true; }
            if (!any) { tasks.add(t); break; }
        }
        int[] f = new int[tasks.size()], e = new int[tasks.size()];
        for (int i = 0; i < tasks.size(); i++) {
            f[i] = subFirst[tasks.get(i)];
            e[i] = tasks.get(i) + 1;
        }
        return new int[][] {f, e};
    }

    /** A summary of the largest supernodes (columns × rows) and their share of the work, for tuning. */
    public String describe(int top) {
        Integer[] idx = new Integer[nSuper];
        double[] w = new double[nSuper];
        for (int t = 0; t < nSuper; t++) {
            idx[t] = t;
            long nc = superFirst[t + 1] - superFirst[t], nr = rowPtr[t + 1] - rowPtr[t];
            double s = 0;
            for (long c = 0; c < nc; c++) s += (double) (nr - c) * (nr - c);
            w[t] = s;
        }
        Arrays.sort(idx, (a, b) -> Double.compare(w[b], w[a]));
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < Math.min(top, nSuper); i++) {
            int t = idx[i];
            b.append(String.format(java.util.Locale.ROOT, "%d: %d cols x %d rows, %.1f%%%n", t, superFirst[t + 1] - superFirst[t],
                    rowPtr[t + 1] - rowPtr[t], 100 * w[t] / flops));
        }
        return b.toString();
    }

    /** Number of unknowns. */
    public int size() { return nDof; }

    /** Number of supernodes. */
    public int supernodes() { return nSuper; }

    /** Stored entries of L (including explicit zeros of relaxed supernodes). */
    public long factorEntries() { return lx.length; }

    /** Floating-point multiply-adds of one numeric factorisation (estimate from the structure). */
    public long flops() { return flops; }

    /**
     * The numeric phase: factors the matrix with the given CSR values (same pattern as in {@link
     * #analyse}). Thread-unsafe; re-usable.
     *
     * @param values        CSR values, both triangles (only the lower triangle in the permuted
     *                      order is read, so the matrix must be symmetric)
     * @param pivotRelative pivot threshold relative to the original diagonal entry
     * @return the deficient unknowns (original numbering, ascending); empty when the matrix is
     *         positive definite to the tolerance
     */
    public int[] factor(double[] values, double pivotRelative) { return factor(values, pivotRelative, Progress.NONE); }

    /**
     * As {@link #factor(double[], double)}, reporting the columns factored of {@link #size()} to
     * {@code progress} (on the calling thread) and stopping when it says so.
     *
     * @throws CancellationException when {@code progress} returns false; the factor is then
     *         unusable until the next complete factorisation
     */
    public int[] factor(double[] values, double pivotRelative, Progress progress) {
        Workspace main = mainWorkspace;
        main.progress = progress;
        main.total = nDof;
        main.columns = 0;
        main.work = 0;
        main.sharedColumns = null;
        main.check();
        Arrays.fill(lx, 0.0);
        for (int p = 0; p < aToL.length; p++) {
            int q = aToL[p];
            if (q >= 0) lx[q] += values[p];
        }
        for (int j = 0; j < nDof; j++) origDiag[j] = lx[diagPos[j]];
        mainWorkspace.deficientCount = 0;
        int done = 0;
        if (taskFirst.length > 0) {
            ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
                Thread th = new Thread(r, "phaseframe-cholesky");
                th.setDaemon(true);
                return th;
            });
            AtomicBoolean stop = new AtomicBoolean();
            AtomicLong shared = new AtomicLong();
            main.sharedColumns = shared;
            try {
                java.util.List<Future<Workspace>> fs = new java.util.ArrayList<>();
                for (int i = 0; i < taskFirst.length; i++) {
                    final int f = taskFirst[i], e = taskEnd[i];
                    fs.add(pool.submit(() -> {
                        Workspace w = new Workspace(nDof);
                        w.stop = stop;
                        for (int t = f; t < e; t++) {
                            factorSupernode(t, w, pivotRelative);
                            shared.addAndGet(superFirst[t + 1] - superFirst[t]);
                        }
                        return w;
                    }));
                }
                for (Future<Workspace> fu : fs) {
                    Workspace w;
                    while (true) {
                        try {
                            w = fu.get(POLL_MS, TimeUnit.MILLISECONDS);
                            break;
                        } catch (TimeoutException slow) {
                            main.check();
                        }
                    }
                    for (int i = 0; i < w.deficientCount; i++) mainWorkspace.addDeficient(w.deficient[i]);
                }
            } catch (InterruptedException ex) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("factorisation interrupted", ex);
            } catch (java.util.concurrent.ExecutionException ex) {
                if (ex.getCause() instanceof CancellationException c) throw c;
                throw new IllegalStateException("factorisation failed", ex.getCause());
            } finally {
                // Workers still running (after a cancel or a failure) stop at their next check; wait for
                // them, so that none writes into the factor after this call has returned.
                stop.set(true);
                pool.shutdownNow();
                awaitWorkers(pool);
            }
            main.columns = shared.get();
            main.sharedColumns = null;
            boolean[] doneSet = new boolean[nSuper];
            for (int i = 0; i < taskFirst.length; i++) for (int t = taskFirst[i]; t < taskEnd[i]; t++) doneSet[t] = true;
            for (int t = 0; t < nSuper; t++) if (!doneSet[t]) factorSupernodeCounted(t, main, pivotRelative);
            done = nSuper;
        }
        for (int t = done; t < nSuper; t++) factorSupernodeCounted(t, main, pivotRelative);
        main.check();
        int[] out = new int[mainWorkspace.deficientCount];
        for (int i = 0; i < out.length; i++) out[i] = perm[mainWorkspace.deficient[i]];
        Arrays.sort(out);
        return out;
    }

    /** Waits until every worker of {@code pool} has ended (each ends within one check of the stop flag). */
    private static void awaitWorkers(ExecutorService pool) {
        boolean interrupted = false;
        while (true) {
            try {
                if (pool.awaitTermination(1, TimeUnit.SECONDS)) break;
            } catch (InterruptedException e) {
                interrupted = true;
            }
        }
        if (interrupted) Thread.currentThread().interrupt();
    }

    private void factorSupernodeCounted(int t, Workspace w, double pivotRelative) {
        factorSupernode(t, w, pivotRelative);
        w.columns += superFirst[t + 1] - superFirst[t];
    }

    private void factorSupernode(int t, Workspace w, double pivotRelative) {
        int[] relRow = w.relRow;
        int base = rowPtr[t];
        int nr = rowPtr[t + 1] - base;
        for (int r = 0; r < nr; r++) relRow[rowIdx[base + r]] = r;
        for (int u = updPtr[t]; u < updPtr[t + 1]; u++) {
            int d = updSrc[u];
            applyUpdate(d, updP1[u], updP2[u], t, w);
            w.work((long) (rowPtr[d + 1] - rowPtr[d] - updP1[u]) * (updP2[u] - updP1[u]) * (superFirst[d + 1] - superFirst[d]));
        }
        factorDense(t, w, pivotRelative);
    }

    /** L_T -= L_D[p1:, :] · L_D[p1:p2, :]ᵀ, scattered through the relative row map. */
    private void applyUpdate(int d, int p1, int p2, int t, Workspace w) {
        final double[] x = lx;
        final double[] acc = w.acc;
        final int[] relRow = w.relRow;
        int ncD = superFirst[d + 1] - superFirst[d];
        int nrD = rowPtr[d + 1] - rowPtr[d];
        int baseD = rowPtr[d];
        int offD = lOff[d];
        int ncT = superFirst[t + 1] - superFirst[t];
        int offT = lOff[t];
        int firstT = superFirst[t];
        for (int b0 = p1; b0 < p2; b0 += 4) {
            int bn = Math.min(4, p2 - b0);
            for (int a0 = b0; a0 < nrD; a0 += 4) {
                int an = Math.min(4, nrD - a0);
                if (an == 4 && bn == 4) {
                    dot44(x, offD + a0 * ncD, offD + b0 * ncD, ncD, ncD, acc);
                } else {
                    dotGeneral(x, offD + a0 * ncD, an, offD + b0 * ncD, bn, ncD, ncD, acc);
                }
                for (int ia = 0; ia < an; ia++) {
                    int a = a0 + ia;
                    int dst = offT + relRow[rowIdx[baseD + a]] * ncT - firstT;
                    int ibMax = Math.min(bn, a - b0 + 1);
                    for (int ib = 0; ib < ibMax; ib++) {
                        x[dst + rowIdx[baseD + b0 + ib]] -= acc[4 * ia + ib];
                    }
                }
            }
        }
    }

    /** Dense factorisation of one supernode's block (rows × nc), panel by panel. */
    private void factorDense(int t, Workspace w, double pivotRelative) {
        final double[] x = lx;
        final double[] acc = w.acc;
        int nc = superFirst[t + 1] - superFirst[t];
        int nr = rowPtr[t + 1] - rowPtr[t];
        int off = lOff[t];
        int first = superFirst[t];
        for (int j0 = 0; j0 < nc; j0 += PANEL) {
            int j1 = Math.min(j0 + PANEL, nc);
            w.work((long) (nr - j0) * (j1 - j0) * (j0 + PANEL));
            if (j0 > 0) {
                for (int jb = j0; jb < j1; jb += 4) {
                    int bn = Math.min(4, j1 - jb);
                    for (int ib = jb; ib < nr; ib += 4) {
                        int an = Math.min(4, nr - ib);
                        if (an == 4 && bn == 4) {
                            dot44(x, off + ib * nc, off + jb * nc, nc, j0, acc);
                        } else {
                            dotGeneral(x, off + ib * nc, an, off + jb * nc, bn, nc, j0, acc);
                        }
                        for (int ia = 0; ia < an; ia++) {
                            int row = off + (ib + ia) * nc + jb;
                            for (int q = 0; q < bn; q++) x[row + q] -= acc[4 * ia + q];
                        }
                    }
                }
            }
            for (int j = j0; j < j1; j++) {
                int rj = off + j * nc;
                double d = x[rj + j];
                for (int k = j0; k < j; k++) d -= x[rj + k] * x[rj + k];
                double a = origDiag[first + j];
                boolean deficient = !(d > pivotRelative * Math.abs(a)) || !(a > 0);
                if (deficient) {
                    w.addDeficient(first + j);
                    x[rj + j] = 1.0;
                    for (int i = j + 1; i < nr; i++) x[off + i * nc + j] = 0.0;
                    continue;
                }
                double ljj = Math.sqrt(d);
                x[rj + j] = ljj;
                double inv = 1.0 / ljj;
                for (int i = j + 1; i < nr; i++) {
                    int ri = off + i * nc;
                    double s = x[ri + j];
                    for (int k = j0; k < j; k++) s -= x[ri + k] * x[rj + k];
                    x[ri + j] = s * inv;
                }
            }
        }
    }

    /** acc[4i + j] = Σ_k x[a + i·ld + k] · x[b + j·ld + k], k < len, for a 4 × 4 block. */
    private static void dot44Plain(double[] x, int a, int b, int ld, int len, double[] acc) {
        double s00 = 0, s01 = 0, s02 = 0, s03 = 0, s10 = 0, s11 = 0, s12 = 0, s13 = 0;
        double s20 = 0, s21 = 0, s22 = 0, s23 = 0, s30 = 0, s31 = 0, s32 = 0, s33 = 0;
        int a0 = a, a1 = a + ld, a2 = a + 2 * ld, a3 = a + 3 * ld;
        int b0 = b, b1 = b + ld, b2 = b + 2 * ld, b3 = b + 3 * ld;
        for (int k = 0; k < len; k++) {
            double x0 = x[a0 + k], x1 = x[a1 + k], x2 = x[a2 + k], x3 = x[a3 + k];
            double y0 = x[b0 + k], y1 = x[b1 + k], y2 = x[b2 + k], y3 = x[b3 + k];
            s00 += x0 * y0; s01 += x0 * y1; s02 += x0 * y2; s03 += x0 * y3;
            s10 += x1 * y0; s11 += x1 * y1; s12 += x1 * y2; s13 += x1 * y3;
            s20 += x2 * y0; s21 += x2 * y1; s22 += x2 * y2; s23 += x2 * y3;
            s30 += x3 * y0; s31 += x3 * y1; s32 += x3 * y2; s33 += x3 * y3;
        }
        acc[0] = s00; acc[1] = s01; acc[2] = s02; acc[3] = s03;
        acc[4] = s10; acc[5] = s11; acc[6] = s12; acc[7] = s13;
        acc[8] = s20; acc[9] = s21; acc[10] = s22; acc[11] = s23;
        acc[12] = s30; acc[13] = s31; acc[14] = s32; acc[15] = s33;
    }

    /**
     * acc[4i + j] = Σ_k x[a + i·ld + k] · x[b + j·ld + k] for a 4 × 4 block: fused multiply-adds
     * where the JVM compiles {@link Math#fma} to the hardware instruction (about 15 % faster here),
     * plain multiply-adds otherwise (a software {@code fma} would be very slow).
     */
    private static void dot44(double[] x, int a, int b, int ld, int len, double[] acc) {
        if (HARDWARE_FMA) dot44Fused(x, a, b, ld, len, acc); else dot44Plain(x, a, b, ld, len, acc);
    }

    /** As {@link #dot44Plain}, with {@link Math#fma}. */
    private static void dot44Fused(double[] x, int a, int b, int ld, int len, double[] acc) {
        double s00 = 0, s01 = 0, s02 = 0, s03 = 0, s10 = 0, s11 = 0, s12 = 0, s13 = 0;
        double s20 = 0, s21 = 0, s22 = 0, s23 = 0, s30 = 0, s31 = 0, s32 = 0, s33 = 0;
        int a0 = a, a1 = a + ld, a2 = a + 2 * ld, a3 = a + 3 * ld;
        int b0 = b, b1 = b + ld, b2 = b + 2 * ld, b3 = b + 3 * ld;
        for (int k = 0; k < len; k++) {
            double x0 = x[a0 + k], x1 = x[a1 + k], x2 = x[a2 + k], x3 = x[a3 + k];
            double y = x[b0 + k];
            s00 = Math.fma(x0, y, s00); s10 = Math.fma(x1, y, s10); s20 = Math.fma(x2, y, s20); s30 = Math.fma(x3, y, s30);
            y = x[b1 + k];
            s01 = Math.fma(x0, y, s01); s11 = Math.fma(x1, y, s11); s21 = Math.fma(x2, y, s21); s31 = Math.fma(x3, y, s31);
            y = x[b2 + k];
            s02 = Math.fma(x0, y, s02); s12 = Math.fma(x1, y, s12); s22 = Math.fma(x2, y, s22); s32 = Math.fma(x3, y, s32);
            y = x[b3 + k];
            s03 = Math.fma(x0, y, s03); s13 = Math.fma(x1, y, s13); s23 = Math.fma(x2, y, s23); s33 = Math.fma(x3, y, s33);
        }
        acc[0] = s00; acc[1] = s01; acc[2] = s02; acc[3] = s03;
        acc[4] = s10; acc[5] = s11; acc[6] = s12; acc[7] = s13;
        acc[8] = s20; acc[9] = s21; acc[10] = s22; acc[11] = s23;
        acc[12] = s30; acc[13] = s31; acc[14] = s32; acc[15] = s33;
    }

    /** As {@link #dot44} for a partial an × bn block. */
    private static void dotGeneral(double[] x, int a, int an, int b, int bn, int ld, int len, double[] acc) {
        for (int i = 0; i < an; i++) {
            int ai = a + i * ld;
            for (int j = 0; j < bn; j++) {
                int bj = b + j * ld;
                double s = 0;
                for (int k = 0; k < len; k++) s += x[ai + k] * x[bj + k];
                acc[4 * i + j] = s;
            }
        }
    }

    /**
     * Solves {@code K x = b} with the current factor (original numbering). {@code b} and {@code x}
     * may be the same array. Allocation-free.
     */
    public void solve(double[] b, double[] xOut) { solve(b, xOut, Progress.NONE); }

    /**
     * As {@link #solve(double[], double[])}, asking {@code progress} whether to go on about every
     * {@value #CHECK_WORK} multiply-adds; it sees the supernodes swept of {@code 2 × supernodes()}
     * (forward, then backward).
     * Allocation-free.
     *
     * @throws CancellationException when {@code progress} returns false ({@code xOut} is then undefined)
     */
    public void solve(double[] b, double[] xOut, Progress progress) {
        final double[] y = work;
        final double[] l = lx;
        long since = 0;
        for (int i = 0; i < nDof; i++) y[i] = b[perm[i]];
        for (int t = 0; t < nSuper; t++) {
            int f = superFirst[t], nc = superFirst[t + 1] - f, base = rowPtr[t], nr = rowPtr[t + 1] - base, off = lOff[t];
            since += (long) nr * nc;
            if (since >= CHECK_WORK) {
                since = 0;
                progress.check(t, 2L * nSuper);
            }
            for (int c = 0; c < nc; c++) {
                int rc = off + c * nc;
                double s = y[f + c];
                for (int k = 0; k < c; k++) s -= l[rc + k] * y[f + k];
                y[f + c] = s / l[rc + c];
            }
            for (int r = nc; r < nr; r++) {
                int rr = off + r * nc;
                double s = 0;
                for (int k = 0; k < nc; k++) s += l[rr + k] * y[f + k];
                y[rowIdx[base + r]] -= s;
            }
        }
        for (int t = nSuper - 1; t >= 0; t--) {
            int f = superFirst[t], nc = superFirst[t + 1] - f, base = rowPtr[t], nr = rowPtr[t + 1] - base, off = lOff[t];
            since += (long) nr * nc;
            if (since >= CHECK_WORK) {
                since = 0;
                progress.check(2L * nSuper - t, 2L * nSuper);
            }
            for (int r = nc; r < nr; r++) {
                int rr = off + r * nc;
                double yr = y[rowIdx[base + r]];
                if (yr == 0) continue;
                for (int k = 0; k < nc; k++) y[f + k] -= l[rr + k] * yr;
            }
            for (int c = nc - 1; c >= 0; c--) {
                int rc = off + c * nc;
                double yc = y[f + c] / l[rc + c];
                y[f + c] = yc;
                for (int k = 0; k < c; k++) y[f + k] -= l[rc + k] * yc;
            }
        }
        for (int i = 0; i < nDof; i++) xOut[perm[i]] = y[i];
    }
}
