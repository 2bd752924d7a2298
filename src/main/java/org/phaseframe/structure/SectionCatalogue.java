package org.phaseframe.structure;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Optional;

/**
 * An ordered list of CHS sections for checks and catalogue sizing, lightest (smallest area) first.
 * Immutable, thread-safe.
 *
 * <p>Sections are looked up by designation, ignoring case, spaces and trailing zeros in the
 * numbers, so "CHS 88.9x5.0", "chs 88.9 x 5" and "CHS 88.9x5" are the same section. Read the
 * bundled EN 10210 S355 list with {@code org.phaseframe.io.StructureJson.readCatalogue}.
 */
public final class SectionCatalogue {

    private final List<ChsSection> sections;

    /** @throws IllegalArgumentException when empty or two sections share a designation */
    public SectionCatalogue(List<ChsSection> sections) {
        if (sections.isEmpty()) throw new IllegalArgumentException("a catalogue needs at least one section");
        List<ChsSection> sorted = new ArrayList<>(sections);
        sorted.sort(Comparator.comparingDouble(ChsSection::area).thenComparing(ChsSection::designation));
        for (int i = 0; i < sorted.size(); i++) {
            for (int j = i + 1; j < sorted.size(); j++) {
                if (key(sorted.get(i).designation()).equals(key(sorted.get(j).designation()))) {
                    throw new IllegalArgumentException("duplicate section " + sorted.get(i).designation());
                }
            }
        }
        this.sections = List.copyOf(sorted);
    }

    /** The sections, by increasing area. */
    public List<ChsSection> sections() { return sections; }

    public int size() { return sections.size(); }

    public ChsSection get(int index) { return sections.get(index); }

    /** Index of a section in {@link #sections()}, or -1. */
    public int indexOf(ChsSection s) { return sections.indexOf(s); }

    /** The section with this designation (normalised comparison), if any. */
    public Optional<ChsSection> find(String designation) {
        String k = key(designation);
        for (ChsSection s : sections) if (key(s.designation()).equals(k)) return Optional.of(s);
        return Optional.empty();
    }

    /** Normalised designation: lower case, no spaces, numbers without trailing zeros. */
    static String key(String designation) {
        String s = designation.toLowerCase(Locale.ROOT).replace(" ", "").replace("×", "x");
        StringBuilder out = new StringBuilder();
        int i = 0;
        while (i < s.length()) {
            char c = s.charAt(i);
            if (Character.isDigit(c) || c == '.') {
                int j = i;
                while (j < s.length() && (Character.isDigit(s.charAt(j)) || s.charAt(j) == '.')) j++;
                String num = s.substring(i, j);
                if (num.contains(".")) {
                    num = num.replaceAll("0+$", "");
                    if (num.endsWith(".")) num = num.substring(0, num.length() - 1);
                }
                out.append(num);
                i = j;
            } else {
                out.append(c);
                i++;
            }
        }
        return out.toString();
    }
}
