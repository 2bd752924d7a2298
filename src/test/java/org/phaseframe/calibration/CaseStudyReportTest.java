package org.phaseframe.calibration;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.phaseframe.mesh.RoofVolume;
import org.phaseframe.structure.Frame;
import org.phaseframe.structure.Lattices;
import org.phaseframe.structure.Material;

/** The case-study pictures draw something (the renderer keeps working headless). */
class CaseStudyReportTest {

    @Test
    void frameRendersMembersAndSupportsHeadless(@TempDir Path dir) throws Exception {
        System.setProperty("java.awt.headless", "true");
        Frame f = Lattices.octetBlock(4, 4, 2, 5, 1e-3, Material.S355);
        // Area-only members have no section: give them one so the picture can size them.
        org.phaseframe.structure.ChsSection[] s = new org.phaseframe.structure.ChsSection[f.memberCount()];
        var cat = org.phaseframe.io.StructureJson.bundledCatalogue();
        for (int e = 0; e < s.length; e++) s[e] = cat.get(e % 3 == 0 ? 5 : 0);
        java.util.Set<Integer> colours = CaseStudyReport.renderForTest(dir.resolve("f.png"), f.withSections(s), RoofVolume.caseStudy().mesh());
        // The lightest section's blue-grey and the heaviest's red (t = 1: 240, 30, 30), colours nothing else uses.
        assertTrue(colours.contains(0x8fa8c8), "lightest members drawn");
        assertTrue(colours.contains((240 << 16) | (30 << 8) | 30), "heaviest members drawn");
    }
}
