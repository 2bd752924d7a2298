/**
 * Readers and writers: OBJ volumes and support points, CSV particles and points, JSON reports and
 * structure files, and the frame exports ({@link org.phaseframe.io.FrameExport}: DXF R12 and OBJ
 * for Rhino, CSV tables, CalculiX/Abaqus {@code .inp}). Readers report every problem with file and
 * line; writers write atomically. Uses the model packages.
 */
package org.phaseframe.io;
