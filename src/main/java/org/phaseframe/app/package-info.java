/**
 * The command line and headless runs ({@code ./phaseframe fill}, {@code tetrahedralize}, ...).
 * Uses everything but {@code ui}.
 */
package org.phaseframe.app;
