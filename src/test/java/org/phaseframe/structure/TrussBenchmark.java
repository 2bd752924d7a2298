package org.phaseframe.structure;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;

/**
 * A published truss benchmark from {@code resources/benchmarks} (inches, lbf, psi), built as a
 * unit-agnostic frame: E in psi, and the material "density" set to the weight density (lbf/in³)
 * so that {@link Frame#mass(double[])} returns the weight in lbf.
 */
final class TrussBenchmark {

    final JsonNode json;
    final Frame frame;
    final List<LoadCase> cases = new ArrayList<>();
    final int[][] groups;
    final double weightDensity;

    private TrussBenchmark(String file) throws IOException, InvalidFrameException {
        json = new ObjectMapper().readTree(Path.of("resources/benchmarks", file).toFile());
        weightDensity = json.get("weight_density").asDouble();
        Frame.Builder b = Frame.builder(new Material("benchmark", json.get("E").asDouble(), weightDensity, 1.0));
        boolean planar = json.path("planar_fix_z_all_nodes").asBoolean(false);
        JsonNode nodes = json.get("nodes");
        JsonNode sup = json.get("supports");
        for (int i = 0; i < nodes.size(); i++) {
            JsonNode p = nodes.get(i);
            JsonNode s = sup.get(String.valueOf(i));
            boolean sx = s != null && s.get(0).asBoolean(), sy = s != null && s.get(1).asBoolean(), sz = s != null && s.get(2).asBoolean();
            b.node(i, p.get(0).asDouble(), p.get(1).asDouble(), p.get(2).asDouble(), sx, sy, sz || planar);
        }
        JsonNode members = json.get("members");
        for (int e = 0; e < members.size(); e++) b.member(e, members.get(e).get(0).asInt(), members.get(e).get(1).asInt(), 1.0);
        frame = b.build();
        for (JsonNode c : json.get("load_cases")) {
            List<LoadCase.NodalLoad> loads = new ArrayList<>();
            for (Iterator<Map.Entry<String, JsonNode>> it = c.get("loads").fields(); it.hasNext(); ) {
                Map.Entry<String, JsonNode> l = it.next();
                JsonNode f = l.getValue();
                loads.add(new LoadCase.NodalLoad(Integer.parseInt(l.getKey()), f.get(0).asDouble(), f.get(1).asDouble(), f.get(2).asDouble()));
            }
            cases.add(LoadCase.ofNodalLoads(c.get("name").asText(), loads));
        }
        JsonNode g = json.get("groups");
        groups = new int[g.size()][];
        for (int k = 0; k < g.size(); k++) {
            groups[k] = new int[g.get(k).size()];
            for (int i = 0; i < g.get(k).size(); i++) groups[k][i] = g.get(k).get(i).asInt();
        }
    }

    static TrussBenchmark tenBar() throws Exception { return new TrussBenchmark("truss10.json"); }

    static TrussBenchmark twentyFiveBar() throws Exception { return new TrussBenchmark("truss25.json"); }

    /** Member areas from per-group areas. */
    double[] memberAreas(double[] groupAreas) {
        double[] a = new double[frame.memberCount()];
        for (int k = 0; k < groups.length; k++) for (int e : groups[k]) a[e] = groupAreas[k];
        return a;
    }

    /** Per-group stress limits (tension, compression), from the file's arrays (per member or per group). */
    double[][] stressLimits() {
        JsonNode sl = json.get("stress_limits");
        double[] t = new double[groups.length], c = new double[groups.length];
        for (int k = 0; k < groups.length; k++) {
            int idx = sl.get("tension").size() == groups.length ? k : groups[k][0];
            t[k] = sl.get("tension").get(idx).asDouble();
            c[k] = sl.get("compression").get(idx).asDouble();
        }
        return new double[][] {t, c};
    }
}
