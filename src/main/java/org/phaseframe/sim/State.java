package org.phaseframe.sim;

/** The matter states of the simulation (thesis Figure 20; PRODUCT.md's state chart). */
public enum State {
    /** Brownian motion only; particles bounce off the boundary. */
    GAS,
    /** Repulsion over the k-step Delaunay neighbourhood, recomputed every step; bounce. */
    LIQUID,
    /** Springs on the frozen visible members under gravity; the boundary released. */
    SOLID
}
