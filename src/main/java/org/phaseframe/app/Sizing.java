package org.phaseframe.app;

import java.util.List;
import org.phaseframe.structure.Combination;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.FullyStressedDesign;
import org.phaseframe.structure.InvalidFrameException;
import org.phaseframe.structure.LoadCase;
import org.phaseframe.structure.SectionCatalogue;
import org.phaseframe.structure.UnstableFrameException;

/**
 * The one sizing rule every frame of a fill or comparison gets ({@code fill --size}): iterated fully
 * stressed design ({@link FullyStressedDesign}) over the EN 10210 S355 CHS catalogue, one section per
 * member, utilisation at most 1.0 under every ULS combination, and the largest SLS displacement at
 * most {@code deflectionLimit} (m). Immutable.
 */
record Sizing(SectionCatalogue catalogue, double deflectionLimit, int maxIterations) {

    /** Default bound on analyses per sizing. */
    static final int DEFAULT_ITERATIONS = 60;
    /** The deflection limit's span ratio (span / 250, EN 1990 A1.4 guidance for roofs). */
    static final double SPAN_RATIO = 250;

    /** The sized design: mass (kg), maximum SLS displacement (m), ULS utilisation, and the sizer's own result. */
    record Result(double mass, double maxDeflection, double maxUtilisation, boolean converged, FullyStressedDesign.Result design) {}

    Result size(Frame frame, List<LoadCase> cases, List<Combination> combos) throws UnstableFrameException, InvalidFrameException {
        FullyStressedDesign.Options o = new FullyStressedDesign.Options(1.0, deflectionLimit, maxIterations, null);
        FullyStressedDesign.Result r = FullyStressedDesign.size(frame, catalogue, cases, combos, o);
        return new Result(r.mass(), r.maxDisplacement(), r.maxUtilisation(), r.converged(), r);
    }
}
