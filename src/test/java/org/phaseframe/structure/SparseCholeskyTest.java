package org.phaseframe.structure;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The supernodal factorisation against a dense reference, on random block-sparse SPD matrices. */
class SparseCholeskyTest {

    private static final double TOL = 1e-10;

    /** A random SPD matrix on a random graph with 1..3 unknowns per vertex; dense copy for reference. */
    private static final class Problem {
        int nSv, nDof;
        int[] svDofs, svPtr, svAdj, csrPtr, csrCol;
        double[] values, xyz;
        double[][] dense;

        Problem(long seed, int nSv, int extraEdges, boolean singular) {
            Random rnd = new Random(seed);
            this.nSv = nSv;
            svDofs = new int[nSv];
            xyz = new double[3 * nSv];
            for (int v = 0; v < nSv; v++) {
                svDofs[v] = 1 + rnd.nextInt(3);
                for (int a = 0; a < 3; a++) xyz[3 * v + a] = rnd.nextDouble();
            }
            List<int[]> edges = new ArrayList<>();
            for (int v = 1; v < nSv; v++) edges.add(new int[] {v, rnd.nextInt(v)});   // connected tree
            for (int k = 0; k < extraEdges; k++) {
                int a = rnd.nextInt(nSv), b = rnd.nextInt(nSv);
                if (a != b) edges.add(new int[] {a, b});
            }
            List<List<Integer>> adj = new ArrayList<>();
            for (int v = 0; v < nSv; v++) adj.add(new ArrayList<>());
            for (int[] e : edges) {
                if (!adj.get(e[0]).contains(e[1])) {
                    adj.get(e[0]).add(e[1]);
                    adj.get(e[1]).add(e[0]);
                }
            }
            svPtr = new int[nSv + 1];
            for (int v = 0; v < nSv; v++) svPtr[v + 1] = svPtr[v] + adj.get(v).size();
            svAdj = new int[svPtr[nSv]];
            for (int v = 0; v < nSv; v++) {
                List<Integer> l = adj.get(v);
                java.util.Collections.sort(l);
                for (int i = 0; i < l.size(); i++) svAdj[svPtr[v] + i] = l.get(i);
            }
            int[] start = new int[nSv + 1];
            for (int v = 0; v < nSv; v++) start[v + 1] = start[v] + svDofs[v];
            nDof = start[nSv];
            // K = Σ over edges of w w^T with random w on the two blocks, plus a diagonal shift.
            dense = new double[nDof][nDof];
            for (int v = 0; v < nSv; v++) for (int u : adj.get(v)) {
                if (u < v) continue;
                double[] w = new double[nDof];
                for (int d = 0; d < svDofs[v]; d++) w[start[v] + d] = rnd.nextGaussian();
                for (int d = 0; d < svDofs[u]; d++) w[start[u] + d] = rnd.nextGaussian();
                for (int i = 0; i < nDof; i++) if (w[i] != 0) for (int j = 0; j < nDof; j++) dense[i][j] += w[i] * w[j];
            }
            for (int i = 0; i < nDof; i++) dense[i][i] += singular && i == 0 ? 0 : 0.5 + rnd.nextDouble();
            if (singular) {
                // Make unknown 0 a zero row and column: a rigid-body-like zero pivot.
                for (int j = 0; j < nDof; j++) {
                    dense[0][j] = 0;
                    dense[j][0] = 0;
                }
            }
            // CSR over the supervariable pattern (both triangles, blocks dense).
            csrPtr = new int[nDof + 1];
            List<Integer> cols = new ArrayList<>();
            List<Double> vals = new ArrayList<>();
            for (int v = 0; v < nSv; v++) {
                List<Integer> nbs = new ArrayList<>(adj.get(v));
                nbs.add(v);
                java.util.Collections.sort(nbs);
                for (int d = 0; d < svDofs[v]; d++) {
                    int row = start[v] + d;
                    for (int u : nbs) for (int e = 0; e < svDofs[u]; e++) {
                        cols.add(start[u] + e);
                        vals.add(dense[row][start[u] + e]);
                    }
                    csrPtr[row + 1] = cols.size();
                }
            }
            csrCol = cols.stream().mapToInt(Integer::intValue).toArray();
            values = vals.stream().mapToDouble(Double::doubleValue).toArray();
        }
    }

    private static double[] denseSolve(double[][] a, double[] b) {
        int n = b.length;
        double[][] m = new double[n][];
        for (int i = 0; i < n; i++) m[i] = a[i].clone();
        double[] x = b.clone();
        for (int k = 0; k < n; k++) {
            int p = k;
            for (int i = k + 1; i < n; i++) if (Math.abs(m[i][k]) > Math.abs(m[p][k])) p = i;
            double[] t = m[k]; m[k] = m[p]; m[p] = t;
            double tx = x[k]; x[k] = x[p]; x[p] = tx;
            for (int i = k + 1; i < n; i++) {
                double f = m[i][k] / m[k][k];
                for (int j = k; j < n; j++) m[i][j] -= f * m[k][j];
                x[i] -= f * x[k];
            }
        }
        for (int k = n - 1; k >= 0; k--) {
            double s = x[k];
            for (int j = k + 1; j < n; j++) s -= m[k][j] * x[j];
            x[k] = s / m[k][k];
        }
        return x;
    }

    @Test
    void solvesRandomBlockSparseSystemsLikeDenseElimination() {
        for (long seed = 1; seed <= 12; seed++) {
            Problem p = new Problem(seed, 20 + (int) (seed * 17), (int) (seed * 25), false);
            int[] order = seed % 2 == 0 ? NestedDissection.order(p.nSv, p.xyz, p.svPtr, p.svAdj) : identity(p.nSv);
            for (int threads : new int[] {1, 2}) {
                SparseCholesky c = SparseCholesky.analyse(p.nSv, p.svDofs, p.svPtr, p.svAdj, order, p.csrPtr, p.csrCol, threads);
                assertEquals(0, c.factor(p.values, StructuralTolerances.PIVOT_RELATIVE).length, "seed " + seed);
                Random rnd = new Random(seed);
                double[] b = new double[p.nDof];
                for (int i = 0; i < b.length; i++) b[i] = rnd.nextGaussian();
                double[] x = new double[p.nDof];
                c.solve(b, x);
                double[] ref = denseSolve(p.dense, b);
                double scale = Arrays.stream(ref).map(Math::abs).max().orElse(1);
                for (int i = 0; i < x.length; i++) assertEquals(ref[i], x[i], TOL * scale, "seed " + seed + " unknown " + i);
            }
        }
    }

    @Test
    void reportsAZeroPivotInsteadOfSolving() {
        Problem p = new Problem(7, 60, 80, true);
        SparseCholesky c = SparseCholesky.analyse(p.nSv, p.svDofs, p.svPtr, p.svAdj,
                NestedDissection.order(p.nSv, p.xyz, p.svPtr, p.svAdj), p.csrPtr, p.csrCol, 1);
        assertArrayEquals(new int[] {0}, c.factor(p.values, StructuralTolerances.PIVOT_RELATIVE));
    }

    @Test
    void nestedDissectionIsAPermutationAndCutsFillOnALattice() {
        Frame f = Lattices.octetBlock(6, 6, 6, 1.0, 1e-3, Material.S355);
        int n = f.nodeCount();
        List<java.util.TreeSet<Integer>> adj = new ArrayList<>();
        for (int i = 0; i < n; i++) adj.add(new java.util.TreeSet<>());
        for (int e = 0; e < f.memberCount(); e++) {
            adj.get(f.start(e)).add(f.end(e));
            adj.get(f.end(e)).add(f.start(e));
        }
        int[] ptr = new int[n + 1];
        for (int i = 0; i < n; i++) ptr[i + 1] = ptr[i] + adj.get(i).size();
        int[] a = new int[ptr[n]];
        for (int i = 0, k = 0; i < n; i++) for (int j : adj.get(i)) a[k++] = j;
        // Pattern over 3 unknowns per node.
        int[] dofs = new int[n];
        Arrays.fill(dofs, 3);
        int[] csrPtr = new int[3 * n + 1];
        List<Integer> cols = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            java.util.TreeSet<Integer> row = new java.util.TreeSet<>(adj.get(i));
            row.add(i);
            for (int d = 0; d < 3; d++) {
                for (int j : row) for (int e = 0; e < 3; e++) cols.add(3 * j + e);
                csrPtr[3 * i + d + 1] = cols.size();
            }
        }
        int[] csrCol = cols.stream().mapToInt(Integer::intValue).toArray();
        int[] order = NestedDissection.order(n, f.positions(), ptr, a);
        boolean[] seen = new boolean[n];
        for (int v : order) {
            assertTrue(!seen[v], "vertex " + v + " twice");
            seen[v] = true;
        }
        long nd = SparseCholesky.analyse(n, dofs, ptr, a, order, csrPtr, csrCol, 1).factorEntries();
        long natural = SparseCholesky.analyse(n, dofs, ptr, a, identity(n), csrPtr, csrCol, 1).factorEntries();
        assertTrue(nd < 0.7 * natural, "nested dissection fill " + nd + " vs natural " + natural);
    }

    private static int[] identity(int n) {
        int[] o = new int[n];
        for (int i = 0; i < n; i++) o[i] = i;
        return o;
    }
}
