package org.phaseframe.ui;

import java.util.Locale;
import java.util.function.DoubleConsumer;
import javafx.geometry.Insets;
import javafx.scene.control.Label;
import javafx.scene.control.Slider;
import javafx.scene.control.Tooltip;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.Priority;
import javafx.scene.layout.VBox;

/**
 * One parameter of the panel: its name, a slider, the current value with its unit, and a tooltip
 * naming the thesis term. The slider may be linear, logarithmic or integer. Changes made by the
 * user call the consumer; {@link #set} (used to show the engine's values) does not. FX thread only.
 */
final class ParamSlider extends VBox {

    enum Scale { LINEAR, LOG, INTEGER }

    private final Slider slider = new Slider(0, 1000, 0);
    private final Label value = new Label();
    private final String unit;
    private final Scale scale;
    private double min, max;
    private boolean setting;
    private final String name;
    private java.util.function.BiConsumer<String, String> announce = (n, v) -> {};

    ParamSlider(String name, String unit, String tooltip, double min, double max, double initial, Scale scale, DoubleConsumer onChange) {
        this.unit = unit;
        this.name = name;
        this.scale = scale;
        this.min = min;
        this.max = max;
        Label label = new Label(name);
        BorderPane top = new BorderPane();
        top.setLeft(label);
        top.setRight(value);
        value.setStyle("-fx-font-family: monospace;");
        slider.setMaxWidth(Double.MAX_VALUE);
        VBox.setVgrow(slider, Priority.NEVER);
        getChildren().addAll(top, slider);
        setPadding(new Insets(2, 0, 2, 0));
        Tooltip tip = new Tooltip(tooltip);
        tip.setWrapText(true);
        tip.setMaxWidth(360);
        Tooltip.install(this, tip);
        Tooltip.install(slider, tip);
        setId(name);
        set(initial);
        slider.valueProperty().addListener((obs, was, now) -> {
            double v = toValue(now.doubleValue());
            show(v);
            if (setting) return;
            try {
                onChange.accept(v);
                announce.accept(name, value.getText());
            } catch (IllegalArgumentException e) {
                announce.accept(name, "refused: " + e.getMessage());
            }
        });
    }

    /** Called after each user change with the parameter's name and its shown value (or why it was refused). */
    void onAnnounce(java.util.function.BiConsumer<String, String> a) { announce = a; }

    /** Shows {@code v} without calling the consumer. */
    void set(double v) {
        setting = true;
        try {
            slider.setValue(toSlider(v));
            show(v);
        } finally {
            setting = false;
        }
    }

    /** Changes the range (e.g. for a new volume's scale) and shows {@code v}. */
    void range(double newMin, double newMax, double v) {
        min = newMin;
        max = newMax;
        set(v);
    }

    /** The value the slider shows. */
    double get() { return toValue(slider.getValue()); }

    /** Moves the slider as a user would (calls the consumer); for tests and scripted runs. */
    void userSet(double v) { slider.setValue(toSlider(v)); }

    Slider slider() { return slider; }

    private void show(double v) {
        String s = scale == Scale.INTEGER ? String.valueOf(Math.round(v)) : fmt(v);
        value.setText(unit.isEmpty() ? s : s + " " + unit);
    }

    static String fmt(double v) {
        if (v == 0) return "0";
        double a = Math.abs(v);
        if (a >= 1e5 || a < 1e-3) return String.format(Locale.ROOT, "%.3g", v);
        return String.format(Locale.ROOT, "%.4g", v);
    }

    private double toValue(double s) {
        double t = s / 1000;
        return switch (scale) {
            case LINEAR -> min + t * (max - min);
            case LOG -> Math.exp(Math.log(min) + t * (Math.log(max) - Math.log(min)));
            case INTEGER -> Math.round(min + t * (max - min));
        };
    }

    private double toSlider(double v) {
        double c = Math.max(min, Math.min(max, v));
        double t = switch (scale) {
            case LINEAR, INTEGER -> max == min ? 0 : (c - min) / (max - min);
            case LOG -> (Math.log(c) - Math.log(min)) / (Math.log(max) - Math.log(min));
        };
        return 1000 * t;
    }
}
