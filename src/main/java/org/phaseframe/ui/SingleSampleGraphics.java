package org.phaseframe.ui;

import com.jogamp.opengl.GLCapabilities;
import processing.core.PGraphics;
import processing.core.PSurface;
import processing.opengl.PGL;
import processing.opengl.PGraphics3D;
import processing.opengl.PGraphicsOpenGL;
import processing.opengl.PJOGL;
import processing.opengl.PSurfaceJOGL;

/**
 * Processing's P3D renderer on a window without multisampling. Processing always asks JOGL for
 * sample buffers, and Mesa's llvmpipe then gives a 4× multisampled framebuffer even with
 * {@code smooth(0)}: every clear, line and swap then costs four samples per pixel on the CPU
 * (measured: about 35 ms of rasteriser time per 1280×811 frame with nothing drawn). This renderer
 * asks for a single-sampled window instead.
 *
 * <p>It also never turns on Processing's "FBO layer". Processing renders into an offscreen
 * framebuffer, and copies it to the window with a full-window textured quad on every tick, from the
 * first tick whose {@code draw()} did not clear the screen; the viewport skips unchanged ticks
 * without clearing (and without swapping), so Processing turned the layer on at once and the skipped
 * ticks, 60 a second, each cost a clear and a 1280×811 texture copy on the CPU. The viewport redraws
 * the whole picture whenever it draws, so it needs no layer. ({@code filter()} and {@code copy()},
 * which the viewport does not use, would need it.) Everything else is P3D. Public with a public
 * constructor because Processing creates renderers by class name ({@code size(w, h, NAME)}).
 */
public final class SingleSampleGraphics extends PGraphics3D {

    public SingleSampleGraphics() {}

    @Override
    public PSurface createSurface() {
        return surface = new Surface(this);
    }

    @Override
    protected PGL createPGL(PGraphicsOpenGL pg) {
        return new NoLayerPGL(pg);
    }

    /** Processing's JOGL binding with the FBO layer kept off (see the class comment). */
    static final class NoLayerPGL extends PJOGL {

        NoLayerPGL(PGraphicsOpenGL pg) { super(pg); }

        @Override
        public void enableFBOLayer() {
            // never: every drawn frame repaints the whole window, skipped ticks keep the last one
        }

        /** Whether Processing renders through its FBO layer (for tests). */
        boolean layerEnabled() { return fboLayerEnabled; }
    }

    /** The JOGL surface with single-sampled capabilities. */
    static final class Surface extends PSurfaceJOGL {

        Surface(PGraphics g) { super(g); }

        @Override
        protected void initGL() {
            super.initGL();
            GLCapabilities caps = (GLCapabilities) pgl.getCaps().cloneMutable();
            caps.setSampleBuffers(false);
            caps.setNumSamples(1);
            pgl.setCaps(caps);
        }
    }
}
