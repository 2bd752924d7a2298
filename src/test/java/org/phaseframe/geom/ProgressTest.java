package org.phaseframe.geom;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CancellationException;
import org.junit.jupiter.api.Test;

/** The one cancellation point ({@link Progress#check}) and the mapping of a part's progress ({@link Progress#within}). */
class ProgressTest {

    @Test
    void checkThrowsTheImportsCancellationWhenRefusedAndPassesTheReportOn() {
        List<long[]> seen = new ArrayList<>();
        Progress yes = (d, t) -> seen.add(new long[] {d, t});
        yes.check(3, 7);
        assertArrayEquals(new long[] {3, 7}, seen.get(0));
        Progress no = (d, t) -> false;
        assertThrows(CancellationException.class, () -> no.check(1, 2));
    }

    @Test
    void withinMapsThePartOntoItsRangeRoundingDownAndClamping() {
        List<long[]> seen = new ArrayList<>();
        Progress outer = (d, t) -> seen.add(new long[] {d, t});
        Progress part = outer.within(10, 20, 100);
        part.update(0, 4);
        part.update(1, 4);   // 12.5 -> 12
        part.update(3, 4);   // 17.5 -> 17
        part.update(4, 4);
        part.update(9, 4);   // beyond the part's total: its end
        part.update(5, -1);  // unknown total: the part's start
        long[][] expected = {{10, 100}, {12, 100}, {17, 100}, {20, 100}, {20, 100}, {10, 100}};
        for (int k = 0; k < expected.length; k++) assertArrayEquals(expected[k], seen.get(k), "report " + k);
        Progress refusing = (d, t) -> false;
        assertThrows(CancellationException.class, () -> refusing.within(0, 1, 2).check(0, 1), "cancellation passes through");
    }
}
