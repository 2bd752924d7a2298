package org.phaseframe.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * The utilisation ramp members are drawn in after Analyse ({@link GlRenderer#utilisationColour}): green
 * at 0, yellow at 1, red above 1 and for NaN (a member whose check failed must not look safe), and
 * in between a blend that gets redder and less blue as the utilisation grows. Pure function, no window.
 */
class UtilisationColourTest {

    /** Colour components are floats in [0, 1]; a difference below this is no difference to the eye or the test. */
    private static final float SAME = 1e-6f;

    private static float[] colour(float u) {
        float[] rgb = new float[3];
        GlRenderer.utilisationColour(u, rgb);
        return rgb;
    }

    @Test
    void greenAtZeroYellowAtOneRedAboveAndForNaN() {
        float[] zero = colour(0);
        assertTrue(zero[1] > 0.7f && zero[0] < 0.2f && zero[2] < 0.2f, "green at 0: " + str(zero));
        float[] one = colour(1);
        assertTrue(one[0] > 0.9f && one[1] > 0.8f && one[2] < 0.05f, "yellow at 1: " + str(one));
        float[] red = colour(1.0001f);
        assertTrue(red[0] > 0.9f && red[1] < 0.2f && red[2] < 0.2f, "red just above 1: " + str(red));
        assertArrayEquals(red, colour(7f), SAME, "every utilisation above 1 is the same red");
        assertArrayEquals(red, colour(Float.POSITIVE_INFINITY), SAME, "infinite: red");
        assertArrayEquals(red, colour(Float.NaN), SAME, "NaN: red, never green");
        assertArrayEquals(zero, colour(-0.5f), SAME, "below 0 (round-off) is drawn as 0");
    }

    @Test
    void theRampBetweenZeroAndOneMovesSteadilyFromGreenToYellow() {
        float[] prev = colour(0);
        for (int k = 1; k <= 100; k++) {
            float[] c = colour(k / 100f);
            assertTrue(c[0] > prev[0] && c[2] < prev[2] && c[1] >= prev[1] - SAME, "at " + k / 100f + ": " + str(prev) + " -> " + str(c));
            for (float x : c) assertTrue(x >= 0 && x <= 1, "in [0, 1]: " + str(c));
            prev = c;
        }
    }

    private static String str(float[] c) { return "(" + c[0] + ", " + c[1] + ", " + c[2] + ")"; }
}
