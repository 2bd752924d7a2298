package org.phaseframe.ui;

import org.phaseframe.geom.Aabb;

/**
 * Orbit camera with z up (gravity acts along −z): a target point, a distance, a yaw about z and a
 * pitch above the xy plane; perspective projection. Produces the column-major model-view-projection
 * matrix handed to OpenGL, projects points to pixels and casts picking rays. Mutable; used by the
 * viewport's animation thread only.
 */
final class Camera {

    static final double FOV_Y = Math.toRadians(40);

    private double tx, ty, tz;
    private double distance = 5;
    private double yaw = Math.toRadians(-60);
    private double pitch = Math.toRadians(25);
    private final double[] eye = new double[3], fwd = new double[3], right = new double[3], up = new double[3];
    private final float[] mvp = new float[16];
    private int width = 1, height = 1;

    /** Frames the box: target at its centre, distance so that its diagonal fits the view. */
    void fit(Aabb box) {
        tx = 0.5 * (box.minX() + box.maxX());
        ty = 0.5 * (box.minY() + box.maxY());
        tz = 0.5 * (box.minZ() + box.maxZ());
        distance = 0.5 * box.diagonal() / Math.tan(FOV_Y / 2);
    }

    void orbit(double dxPixels, double dyPixels) {
        yaw -= dxPixels * 0.008;
        pitch = Math.max(Math.toRadians(-89), Math.min(Math.toRadians(89), pitch + dyPixels * 0.008));
    }

    void pan(double dxPixels, double dyPixels) {
        double s = 2 * distance * Math.tan(FOV_Y / 2) / height;
        tx += (-right[0] * dxPixels + up[0] * dyPixels) * s;
        ty += (-right[1] * dxPixels + up[1] * dyPixels) * s;
        tz += (-right[2] * dxPixels + up[2] * dyPixels) * s;
    }

    /** Zooms by wheel clicks (positive: away). */
    void zoom(double clicks) { distance *= Math.pow(1.12, clicks); }

    /** Recomputes the basis and the matrix for a viewport of {@code w} × {@code h} pixels; returns the matrix. */
    float[] update(int w, int h) {
        width = Math.max(1, w);
        height = Math.max(1, h);
        double cp = Math.cos(pitch);
        eye[0] = tx + distance * cp * Math.cos(yaw);
        eye[1] = ty + distance * cp * Math.sin(yaw);
        eye[2] = tz + distance * Math.sin(pitch);
        fwd[0] = tx - eye[0];
        fwd[1] = ty - eye[1];
        fwd[2] = tz - eye[2];
        norm(fwd);
        // right = fwd × z
        right[0] = fwd[1];
        right[1] = -fwd[0];
        right[2] = 0;
        norm(right);
        up[0] = right[1] * fwd[2] - right[2] * fwd[1];
        up[1] = right[2] * fwd[0] - right[0] * fwd[2];
        up[2] = right[0] * fwd[1] - right[1] * fwd[0];
        double near = distance * 0.01, far = distance * 20;
        double f = 1 / Math.tan(FOV_Y / 2), aspect = (double) width / height;
        // view rows: right, up, -fwd; translation -R·eye
        double[][] v = {
                {right[0], right[1], right[2], -dot(right, eye)},
                {up[0], up[1], up[2], -dot(up, eye)},
                {-fwd[0], -fwd[1], -fwd[2], dot(fwd, eye)},
                {0, 0, 0, 1}};
        double[][] p = {
                {f / aspect, 0, 0, 0},
                {0, f, 0, 0},
                {0, 0, (far + near) / (near - far), 2 * far * near / (near - far)},
                {0, 0, -1, 0}};
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++) {
                double s = 0;
                for (int k = 0; k < 4; k++) s += p[r][k] * v[k][c];
                mvp[c * 4 + r] = (float) s;
            }
        }
        return mvp;
    }

    float[] matrix() { return mvp; }

    /** Projects (x, y, z) to pixels (origin top left) into {@code out} = {px, py, depth}; false if behind the eye. */
    boolean project(double x, double y, double z, double[] out) {
        float[] m = mvp;
        double cx = m[0] * x + m[4] * y + m[8] * z + m[12];
        double cy = m[1] * x + m[5] * y + m[9] * z + m[13];
        double cw = m[3] * x + m[7] * y + m[11] * z + m[15];
        if (cw <= 0) return false;
        out[0] = (cx / cw * 0.5 + 0.5) * width;
        out[1] = (0.5 - cy / cw * 0.5) * height;
        out[2] = cw;
        return true;
    }

    /** The eye and the unit direction of the ray through pixel (px, py): {ox, oy, oz, dx, dy, dz}. */
    double[] ray(double px, double py) {
        double t = Math.tan(FOV_Y / 2), aspect = (double) width / height;
        double sx = (2 * px / width - 1) * t * aspect, sy = (1 - 2 * py / height) * t;
        double[] r = {eye[0], eye[1], eye[2], fwd[0] + right[0] * sx + up[0] * sy, fwd[1] + right[1] * sx + up[1] * sy,
                fwd[2] + right[2] * sx + up[2] * sy};
        double l = Math.sqrt(r[3] * r[3] + r[4] * r[4] + r[5] * r[5]);
        r[3] /= l;
        r[4] /= l;
        r[5] /= l;
        return r;
    }

    /** Unit view direction (from the eye to the target). */
    double[] forward() { return fwd.clone(); }

    private static double dot(double[] a, double[] b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

    private static void norm(double[] a) {
        double l = Math.sqrt(dot(a, a));
        if (l > 0) {
            a[0] /= l;
            a[1] /= l;
            a[2] /= l;
        }
    }
}
