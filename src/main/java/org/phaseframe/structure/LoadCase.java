package org.phaseframe.structure;

import java.util.List;

/**
 * One load case: self-weight, nodal loads and area loads, all applied together. Immutable.
 *
 * <p><b>Self-weight</b>: each visible member's weight {@code ρ g A L} ({@link #GRAVITY} = 9.81 m/s²,
 * along −z) is lumped half to each end node. <b>Area loads</b> act on the frame's triangular faces:
 * each face's resultant is shared equally by its three nodes (see {@link AreaLoad}).
 *
 * @param name        unique within an analysis
 * @param selfWeight  whether the members' self-weight is included (SI frames only: uses g)
 * @param nodalLoads  point forces on nodes
 * @param areaLoads   pressures on faces
 */
public record LoadCase(String name, boolean selfWeight, List<NodalLoad> nodalLoads, List<AreaLoad> areaLoads) {

    /** Standard gravity used for self-weight (m/s²), acting along −z. */
    public static final double GRAVITY = 9.81;

    public LoadCase {
        if (name == null || name.isBlank()) throw new IllegalArgumentException("a load case needs a name");
        nodalLoads = List.copyOf(nodalLoads);
        areaLoads = List.copyOf(areaLoads);
    }

    /** A case of nodal loads only. */
    public static LoadCase ofNodalLoads(String name, List<NodalLoad> loads) { return new LoadCase(name, false, loads, List.of()); }

    /**
     * A force on a node (node index, not id), in the frame's force unit (N).
     */
    public record NodalLoad(int node, double fx, double fy, double fz) {}

    /** How a face pressure becomes a force. */
    public enum Direction {
        /** Along −z, pressure × true (inclined) face area: self-weight of cladding, snow on a slope per true area. */
        GRAVITY_TRUE_AREA,
        /** Along −z, pressure × plan area (the face's projection on the xy plane): imposed and snow loads per plan area. */
        GRAVITY_PLAN_AREA,
        /**
         * Normal to the face, pressure × area: wind. Positive pressure pushes against the face normal
         * (the right-hand normal of the corner order a→b→c, which points out of a consistently
         * oriented closed surface), so positive is pressure onto the surface, negative is suction.
         */
        NORMAL
    }

    /**
     * A uniform pressure on some faces.
     *
     * @param faces     face indices
     * @param pressure  (Pa, or force per area in the frame's units); finite
     * @param direction how it acts
     */
    public record AreaLoad(int[] faces, double pressure, Direction direction) {
        public AreaLoad {
            faces = faces.clone();
            if (direction == null) throw new IllegalArgumentException("direction is required");
        }

        @Override public int[] faces() { return faces.clone(); }
    }

    /** Checks indices and finiteness; one line per problem, naming this case. */
    public void validate(Frame frame, List<String> problems) {
        String at = "load case " + name + ": ";
        for (NodalLoad l : nodalLoads) {
            if (l.node() < 0 || l.node() >= frame.nodeCount()) problems.add(at + "nodal load on node index " + l.node() + " which does not exist");
            else if (!(Double.isFinite(l.fx()) && Double.isFinite(l.fy()) && Double.isFinite(l.fz()))) {
                problems.add(at + "nodal load on node " + frame.nodeId(l.node()) + " is not finite");
            }
        }
        for (AreaLoad a : areaLoads) {
            if (!Double.isFinite(a.pressure())) problems.add(at + "area load pressure is not finite");
            for (int f : a.faces) if (f < 0 || f >= frame.faceCount()) problems.add(at + "area load on face index " + f + " which does not exist");
        }
        if (selfWeight && frame.material().density() == 0) problems.add(at + "self-weight asked for but the material density is 0");
    }

    /**
     * Writes this case's nodal load vector ({@code 3n}) for the given analysis areas. Allocation-free
     * apart from a 3-element scratch.
     */
    public void loadVector(Frame frame, double[] areas, double[] dest) {
        java.util.Arrays.fill(dest, 0.0);
        if (selfWeight) {
            double rg = frame.material().density() * GRAVITY;
            for (int e = 0; e < frame.memberCount(); e++) {
                if (frame.hidden(e)) continue;
                double half = 0.5 * rg * areas[e] * frame.length(e);
                dest[3 * frame.start(e) + 2] -= half;
                dest[3 * frame.end(e) + 2] -= half;
            }
        }
        for (NodalLoad l : nodalLoads) {
            dest[3 * l.node()] += l.fx();
            dest[3 * l.node() + 1] += l.fy();
            dest[3 * l.node() + 2] += l.fz();
        }
        double[] av = new double[3];
        for (AreaLoad a : areaLoads) {
            for (int f : a.faces) {
                frame.faceAreaVector(f, av);
                double fx = 0, fy = 0, fz = 0;
                switch (a.direction()) {
                    case GRAVITY_TRUE_AREA -> fz = -a.pressure() * Math.sqrt(av[0] * av[0] + av[1] * av[1] + av[2] * av[2]);
                    case GRAVITY_PLAN_AREA -> fz = -a.pressure() * Math.abs(av[2]);
                    case NORMAL -> {
                        fx = -a.pressure() * av[0];
                        fy = -a.pressure() * av[1];
                        fz = -a.pressure() * av[2];
                    }
                }
                for (int k = 0; k < 3; k++) {
                    int node = frame.faceNode(f, k);
                    dest[3 * node] += fx / 3;
                    dest[3 * node + 1] += fy / 3;
                    dest[3 * node + 2] += fz / 3;
                }
            }
        }
    }
}
