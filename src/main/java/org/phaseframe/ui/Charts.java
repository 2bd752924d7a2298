package org.phaseframe.ui;

import javafx.scene.chart.LineChart;
import javafx.scene.chart.NumberAxis;
import javafx.scene.chart.XYChart;
import javafx.scene.layout.HBox;
import javafx.scene.layout.Priority;

/**
 * Live charts (JavaFX): equilateral fitness εg and edge-length CV of the adapted frame over the
 * steps (thesis Equation 1 and "check 1"; {@code FrameQuality}), mean kinetic energy and mean step
 * of the free particles, and the maximum deflection of each freeze-thaw iteration's solid (thesis
 * chapter 5). Fed from the simulation thread's sample queues; FX thread only.
 */
final class Charts extends HBox {

    private static final int KEEP = 400;

    private final XYChart.Series<Number, Number> fitness = new XYChart.Series<>(), cv = new XYChart.Series<>();
    private final XYChart.Series<Number, Number> energy = new XYChart.Series<>(), meanStep = new XYChart.Series<>();
    private final XYChart.Series<Number, Number> deflection = new XYChart.Series<>();
    private VolumeModel shownVolume;

    Charts() {
        fitness.setName("εg");
        cv.setName("edge-length CV");
        energy.setName("kinetic energy (J/kg)");
        meanStep.setName("mean step (m)");
        deflection.setName("max deflection (m)");
        getChildren().addAll(chart("Frame quality", "step", fitness, cv), chart("Kinetic energy", "step", energy),
                chart("Mean step", "step", meanStep), chart("Freeze-thaw", "iteration", deflection));
        setSpacing(2);
        setPrefHeight(190);
        setMinHeight(150);
    }

    @SafeVarargs
    private static LineChart<Number, Number> chart(String title, String xLabel, XYChart.Series<Number, Number>... series) {
        NumberAxis x = new NumberAxis();
        x.setLabel(xLabel);
        x.setForceZeroInRange(false);
        NumberAxis y = new NumberAxis();
        y.setForceZeroInRange(false);
        LineChart<Number, Number> c = new LineChart<>(x, y);
        c.setTitle(title);
        c.setAnimated(false);
        c.setCreateSymbols(series[0].getName().startsWith("max"));
        c.setLegendVisible(series.length > 1);
        c.getData().addAll(series);
        c.setPrefWidth(300);
        c.setStyle("-fx-font-size: 10px;");
        HBox.setHgrow(c, Priority.ALWAYS);
        return c;
    }

    /** Moves new samples from the driver's queues into the charts. */
    void poll(SimDriver d, Snapshot s) {
        if (s != null && s.volume() != shownVolume) {
            shownVolume = s.volume();
            for (var ser : java.util.List.of(fitness, cv, energy, meanStep, deflection)) ser.getData().clear();
        }
        SimDriver.ChartSample c;
        while ((c = d.samples.poll()) != null) {
            if (!Double.isNaN(c.fitness())) add(fitness, c.step(), c.fitness());
            if (!Double.isNaN(c.edgeCV())) add(cv, c.step(), c.edgeCV());
            add(energy, c.step(), c.kineticEnergy());
            add(meanStep, c.step(), c.meanStep());
        }
        SimDriver.Iteration it;
        while ((it = d.iterations.poll()) != null) {
            if (it.iteration() == 1) deflection.getData().clear();
            add(deflection, it.iteration(), it.maxDeflection());
        }
    }

    private static void add(XYChart.Series<Number, Number> s, double x, double y) {
        if (!Double.isFinite(y)) return;
        s.getData().add(new XYChart.Data<>(x, y));
        if (s.getData().size() > KEEP) s.getData().remove(0, s.getData().size() - KEEP);
    }
}
