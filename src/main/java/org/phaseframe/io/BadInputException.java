package org.phaseframe.io;

import java.util.List;

/**
 * Bad input from a user: a malformed file, an invalid argument, a mesh that cannot be filled.
 *
 * <p>Carries one or more one-line problem descriptions, each naming what is wrong and where (file
 * and line, element index or argument). The CLI prints each line to stderr and exits with code 2;
 * the GUI shows them in a dialog. Never carries a stack trace to the user.
 */
public final class BadInputException extends Exception {

    private final List<String> problems;

    public BadInputException(List<String> problems) {
        super(problems.isEmpty() ? "bad input" : problems.get(0));
        if (problems.isEmpty()) throw new IllegalArgumentException("at least one problem is required");
        this.problems = List.copyOf(problems);
    }

    public BadInputException(String problem) {
        this(List.of(problem));
    }

    /** The problems, one line each, in the order found. */
    public List<String> problems() { return problems; }
}
