package org.phaseframe.io;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermissions;

/**
 * Atomic file writes: the bytes go to a temporary file beside the target, which is then renamed over
 * it, so a crash never leaves a half-written file. Stateless.
 */
public final class AtomicFiles {

    private AtomicFiles() {}

    /**
     * Writes several files all or nothing, as far as a file system allows: every file's bytes go
     * to a temporary file beside its target first; only when all are written are they renamed over
     * their targets, in order. If any write fails, every temporary file is deleted and no target
     * is touched. (A rename failing midway, which needs the directory to change under us, leaves
     * the earlier targets renamed.)
     */
    public static void writeAll(java.util.Map<Path, byte[]> files) throws IOException {
        java.util.List<Path[]> staged = new java.util.ArrayList<>();
        try {
            for (java.util.Map.Entry<Path, byte[]> f : files.entrySet()) {
                Path abs = f.getKey().toAbsolutePath();
                Files.createDirectories(abs.getParent());
                Path tmp = Files.createTempFile(abs.getParent(), "." + abs.getFileName(), ".tmp");
                staged.add(new Path[] {tmp, abs});
                Files.write(tmp, f.getValue());
                try {
                    Files.setPosixFilePermissions(tmp, PosixFilePermissions.fromString("rw-r--r--"));
                } catch (UnsupportedOperationException e) {
                    // Not a POSIX file system: keep its default permissions.
                }
            }
            for (Path[] s : staged) {
                try {
                    Files.move(s[0], s[1], StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
                } catch (AtomicMoveNotSupportedException e) {
                    Files.move(s[0], s[1], StandardCopyOption.REPLACE_EXISTING);
                }
            }
        } finally {
            for (Path[] s : staged) Files.deleteIfExists(s[0]);
        }
    }

    /** Writes {@code bytes} to {@code file}, creating parent directories. */
    public static void write(Path file, byte[] bytes) throws IOException {
        Path abs = file.toAbsolutePath();
        Path dir = abs.getParent();
        Files.createDirectories(dir);
        Path tmp = Files.createTempFile(dir, "." + abs.getFileName(), ".tmp");
        try {
            Files.write(tmp, bytes);
            try {
                // Temporary files are created private; the result is an ordinary user file.
                Files.setPosixFilePermissions(tmp, PosixFilePermissions.fromString("rw-r--r--"));
            } catch (UnsupportedOperationException e) {
                // Not a POSIX file system: keep its default permissions.
            }
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
        } finally {
            Files.deleteIfExists(tmp);
        }
    }
}
