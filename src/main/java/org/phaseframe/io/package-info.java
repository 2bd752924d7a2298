/**
 * Readers and writers: OBJ volumes, CSV particles and points, JSON reports. Readers report every
 * problem with file and line. Uses the model packages.
 */
package org.phaseframe.io;
