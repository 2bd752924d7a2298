package org.phaseframe.ui;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import processing.opengl.PGraphicsOpenGL;

/**
 * The viewport draws straight to the window: Processing's FBO layer (a full-window texture copy on
 * every tick once a tick skips its clear) stays off while ticks with nothing new are skipped, and
 * the picture is still drawn on demand.
 */
class ViewportLayerTest {

    @Test
    void skippedTicksDoNotTurnOnTheFboLayer() throws Exception {
        MainWindow w = UiHarness.openSample();
        Viewport v = w.viewport();
        w.driver().setRunning(false);
        UiHarness.await("the simulation is paused", () -> !w.driver().latest().stats().running(), 30);
        Thread.sleep(1500);
        int ticks0 = v.frameCount;
        long drawn0 = v.framesDrawn();
        Thread.sleep(2500);
        int ticks = v.frameCount - ticks0;
        long drawn = v.framesDrawn() - drawn0;
        assertTrue(ticks > 2 * drawn + 10, "the still sample skips most ticks (ticks " + ticks + ", drawn " + drawn + ")");
        SingleSampleGraphics.NoLayerPGL pgl = (SingleSampleGraphics.NoLayerPGL) ((PGraphicsOpenGL) v.g).pgl;
        assertFalse(pgl.layerEnabled(), "Processing's FBO layer stays off");
        Viewport.Image shot = v.requestShot().get(10, java.util.concurrent.TimeUnit.SECONDS);
        int first = shot.argb()[0], other = 0;
        for (int p : shot.argb()) if (p != first) other++;
        assertTrue(other > shot.argb().length / 200, "a picture is drawn on request after the skipped ticks (" + other + " pixels differ from the corner)");
    }
}
