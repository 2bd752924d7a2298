/**
 * Inter-particle force laws and force parameters of the liquid and solid states (thesis "Forces on
 * particles", Figure 27). Pure functions; no simulation state.
 */
package org.phaseframe.sim.force;
