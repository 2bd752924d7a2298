package org.phaseframe.ui;

import com.jogamp.opengl.GLProfile;
import java.util.Arrays;
import javafx.application.Application;
import org.phaseframe.io.BadInputException;

/**
 * Starts the desktop application. Not a JavaFX {@code Application} itself (JavaFX on the class
 * path needs a plain launcher class). Before opening a window it checks for a display and for
 * OpenGL, so that a machine without either gets one clear line on stderr and exit code 1.
 * Bad options: one line and exit code 2.
 */
public final class Launcher {

    private Launcher() {}

    public static void main(String[] args) {
        AppOptions options;
        try {
            options = AppOptions.parse(Arrays.asList(args));
        } catch (BadInputException e) {
            for (String p : e.problems()) System.err.println("phaseframe: " + p);
            System.exit(2);
            return;
        }
        String problem = environmentProblem();
        if (problem != null) {
            System.err.println("phaseframe: " + problem);
            System.exit(1);
        }
        FxApp.options = options;
        try {
            Application.launch(FxApp.class);
        } catch (RuntimeException | Error e) {
            System.err.println("phaseframe: cannot start the window: " + rootMessage(e));
            System.exit(1);
        }
    }

    /** Why the GUI cannot start here, or null: no display, or no OpenGL. */
    static String environmentProblem() {
        String os = System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT);
        boolean unix = !os.contains("win") && !os.contains("mac");
        if (unix && (System.getenv("DISPLAY") == null || System.getenv("DISPLAY").isBlank()) && System.getenv("WAYLAND_DISPLAY") == null) {
            return "no display: DISPLAY is not set (the GUI needs a graphical session; under a headless machine use xvfb-run, or run a command, see 'phaseframe help')";
        }
        try {
            GLProfile.initSingleton();
            GLProfile p = GLProfile.getDefault();
            if (p == null) return "no OpenGL: no OpenGL profile is available on this display";
        } catch (RuntimeException | Error e) {
            return "no OpenGL: " + rootMessage(e);
        }
        return null;
    }

    static String rootMessage(Throwable e) {
        Throwable t = e;
        while (t.getCause() != null && t.getCause() != t) t = t.getCause();
        String m = t.getMessage();
        return (m == null ? t.getClass().getSimpleName() : m).lines().findFirst().orElse("");
    }
}
