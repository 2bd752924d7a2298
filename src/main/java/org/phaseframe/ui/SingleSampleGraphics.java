package org.phaseframe.ui;

import com.jogamp.opengl.GLCapabilities;
import processing.core.PGraphics;
import processing.core.PSurface;
import processing.opengl.PGraphics3D;
import processing.opengl.PSurfaceJOGL;

/**
 * Processing's P3D renderer on a window without multisampling. Processing always asks JOGL for
 * sample buffers, and Mesa's llvmpipe then gives a 4× multisampled framebuffer even with
 * {@code smooth(0)}: every clear, line and swap then costs four samples per pixel on the CPU
 * (measured: about 35 ms of rasteriser time per 1280×811 frame with nothing drawn). This renderer
 * asks for a single-sampled window instead; everything else is P3D. Public with a public
 * constructor because Processing creates renderers by class name ({@code size(w, h, NAME)}).
 */
public final class SingleSampleGraphics extends PGraphics3D {

    public SingleSampleGraphics() {}

    @Override
    public PSurface createSurface() {
        return surface = new Surface(this);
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
