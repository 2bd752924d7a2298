package org.phaseframe.boundary;

/**
 * Per-thread traversal scratch of one {@link Boundary}: the BVH stacks (node and entry parameter
 * or squared distance) and a small result buffer. Sized once from the tree depth; one per thread
 * through the boundary's {@link ThreadLocal}, so queries never allocate after a thread's first.
 */
final class Scratch {
    final int[] stack;
    final double[] tstack;
    final double[] hit = new double[4];

    Scratch(int size) {
        stack = new int[size];
        tstack = new double[size];
    }
}
