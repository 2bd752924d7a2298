package org.phaseframe.ui;

/**
 * What the viewport shows, switched from the panel (JavaFX thread) and read by the viewport
 * (animation thread): volatile fields, no other coupling.
 */
final class ViewOptions {
    volatile boolean volume = true;
    /** Face bounce directions (thesis "Import of volumes"). */
    volatile boolean normals;
    volatile boolean particles = true;
    /** Fading trace of the last positions (thesis Figure 21). */
    volatile boolean traces;
    /** Visible frame members of the adapted DT. */
    volatile boolean members = true;
    /** DT edges hidden because they cross the boundary. */
    volatile boolean hidden = true;
    /** DT edges of rejected (flat or outside) tetrahedra. */
    volatile boolean others;
    volatile boolean emitter = true;
    volatile float pointSize = 4f;
    /** What a click (without dragging) does in the viewport. */
    volatile Tool tool = Tool.SELECT;
    /** Fixed particles placed by clicking are supports (fixed in liquid and solid), else liquid only. */
    volatile boolean placeSupports = true;

    enum Tool { SELECT, PLACE_FIXED }
}
