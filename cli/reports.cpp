// cli/reports.cpp — mesh summaries, the quality report and edit changes
// (see reports.h).
#include "reports.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace pamesh::cli {

namespace {

const char* node_kind_name(std::uint8_t kind) {
  switch (kind) {
    case PAM_NODE_POLE: return "pole";
    case PAM_NODE_LOOP: return "loop";
    case PAM_NODE_JUNCTION: return "junction";
    default: return "?";
  }
}

}  // namespace

bool print_summary(const pam_mesh* mesh, bool list_skeleton) {
  pam_counts c{};
  c.struct_size = sizeof c;
  pam_status st = pam_mesh_get_counts(&c, mesh);
  if (st != PAM_OK) {
    print_error("cannot read the counts", st);
    return false;
  }
  std::printf("vertices: %zu\nedges: %zu\nfaces: %zu\ntriangles: %zu\nquads: %zu\n", c.vertices,
              c.edges, c.faces, c.triangles, c.quads);

  pam_violation violation;
  pam_violation_init(&violation);
  st = pam_mesh_validate(&violation, mesh, nullptr);
  if (st == PAM_ERR_NOT_PAM) {
    print_violation(violation);
    return false;
  }
  if (st != PAM_OK) {
    print_error("validation failed", st);
    return false;
  }
  std::printf("valid PAM\n");
  std::printf("rib edges: %zu\nspine edges: %zu\n", c.rib_edges, c.spine_edges);

  std::vector<std::uint32_t> poles;
  if (!fetch(
          poles, 1,
          [&](std::uint32_t* b, std::size_t cap, std::size_t* n) {
            return pam_mesh_get_poles(b, cap, n, mesh);
          },
          "poles"))
    return false;
  std::printf("poles: %zu", poles.size());
  constexpr std::size_t kListed = 12;
  for (std::size_t i = 0; i < poles.size() && i < kListed; ++i)
    std::printf("%s%u", i ? ", " : " (vertices ", poles[i]);
  std::printf("%s\n", poles.empty() ? "" : poles.size() > kListed ? ", ...)" : ")");

  std::printf("regions: %zu (%zu polar, %zu annular)\n", c.regions, c.polar_regions,
              c.annular_regions);
  std::printf("co-regions: %zu\nrib loops: %zu\n", c.coregions, c.rib_loops);

  std::vector<double> node_pos;
  std::vector<std::uint8_t> node_kind;
  std::vector<std::uint32_t> arcs;
  std::vector<std::uint8_t> region_kind;
  if (!fetch(
          node_kind, 1,
          [&](std::uint8_t* b, std::size_t cap, std::size_t* n) {
            return pam_skeleton_get_nodes(nullptr, b, cap, n, mesh);
          },
          "skeleton nodes") ||
      !fetch(
          node_pos, 3,
          [&](double* b, std::size_t cap, std::size_t* n) {
            return pam_skeleton_get_nodes(b, nullptr, cap, n, mesh);
          },
          "skeleton node positions") ||
      !fetch(
          arcs, 2,
          [&](std::uint32_t* b, std::size_t cap, std::size_t* n) {
            return pam_skeleton_get_arcs(b, cap, n, mesh);
          },
          "skeleton arcs") ||
      !fetch(
          region_kind, 1,
          [&](std::uint8_t* b, std::size_t cap, std::size_t* n) {
            return pam_mesh_get_region_kinds(b, cap, n, mesh);
          },
          "region kinds"))
    return false;
  std::size_t by_kind[3] = {0, 0, 0};
  for (const std::uint8_t k : node_kind)
    if (k < 3) ++by_kind[k];
  std::printf("skeleton nodes: %zu (%zu poles, %zu loops, %zu junctions)\n", node_kind.size(),
              by_kind[PAM_NODE_POLE], by_kind[PAM_NODE_LOOP], by_kind[PAM_NODE_JUNCTION]);
  std::printf("skeleton arcs: %zu\n", arcs.size() / 2);
  if (list_skeleton) {
    // Barycentres of symmetric loops come out as 1e-17 instead of 0; print
    // them as 0 so the listing reads as the shape it describes.
    double scale = 0;
    for (const double x : node_pos) scale = std::max(scale, std::fabs(x));
    auto clean = [&](double x) { return std::fabs(x) <= 1e-12 * scale ? 0.0 : x; };
    for (std::size_t i = 0; i < node_kind.size(); ++i)
      std::printf("  node %zu: %-8s at (%.6g, %.6g, %.6g)\n", i, node_kind_name(node_kind[i]),
                  clean(node_pos[3 * i]), clean(node_pos[3 * i + 1]), clean(node_pos[3 * i + 2]));
    for (std::size_t i = 0; i < arcs.size() / 2; ++i)
      std::printf(
          "  arc %zu: node %u - node %u (%s region)\n", i, arcs[2 * i], arcs[2 * i + 1],
          i < region_kind.size() && region_kind[i] == PAM_REGION_POLAR ? "polar" : "annular");
  }
  return true;
}

void print_report(const pam_convert_report& r, bool distance_measured) {
  auto line = [](const char* name, const std::string& value) {
    std::printf("  %-17s %s\n", name, value.c_str());
  };
  char buf[160];
  std::printf("quality report:\n");
  line("triangles in:", std::to_string(r.triangles_in));
  line("parts:", std::to_string(r.components));
  line("genus:", std::to_string(r.genus));
  std::snprintf(buf, sizeof buf, "%u (%u inserted)", r.levels, r.inserted_levels);
  line("levels:", buf);
  line("faces out:", std::to_string(r.faces));
  std::snprintf(buf, sizeof buf, "%.1f %% (%u quads, %u triangles)",
                r.faces ? 100.0 * r.quads / r.faces : 0.0, r.quads, r.triangles);
  line("quads:", buf);
  line("poles:", std::to_string(r.poles));
  line("regions:", std::to_string(r.regions));
  line("skeleton nodes:", std::to_string(r.skeleton_nodes));
  if (distance_measured) {
    std::snprintf(buf, sizeof buf, "%.3f %% of the bounding-box diagonal (%.6g)",
                  100 * r.max_distance, r.diagonal);
    line("max distance:", buf);
    std::snprintf(buf, sizeof buf, "%.3f %% of the bounding-box diagonal", 100 * r.rms_distance);
    line("RMS distance:", buf);
  } else {
    line("max distance:", "not measured");
    line("RMS distance:", "not measured");
  }
  std::snprintf(buf, sizeof buf, "%u (the input has %u; normals more than 120 degrees apart)",
                r.folded_edges, r.input_folded_edges);
  line("folded edges:", buf);
  std::snprintf(buf, sizeof buf, "%.3f (1 square, below 0 folded)", r.worst_scaled_jacobian);
  line("worst quad:", buf);
  if (r.flipped_parts) {
    std::snprintf(buf, sizeof buf, "%u part%s faced inward and %s converted as if flipped",
                  r.flipped_parts, r.flipped_parts == 1 ? "" : "s",
                  r.flipped_parts == 1 ? "was" : "were");
    line("orientation:", buf);
  }
  if (r.dropped_vertices) line("unused vertices:", std::to_string(r.dropped_vertices) + " dropped");
  if (r.split_faces) line("polygons split:", std::to_string(r.split_faces));
  std::snprintf(buf, sizeof buf, "%.3f s", r.field_seconds);
  line("field time:", buf);
  std::snprintf(buf, sizeof buf, "%.3f s", r.convert_seconds);
  line("conversion time:", buf);
}

bool read_shape(const pam_mesh* mesh, Shape& s) {
  s.counts = pam_counts{};
  s.counts.struct_size = sizeof s.counts;
  pam_status st = pam_mesh_get_counts(&s.counts, mesh);
  if (st != PAM_OK) {
    print_error("cannot read the counts", st);
    return false;
  }
  std::vector<std::uint8_t> kinds;
  if (!fetch(
          kinds, 1,
          [&](std::uint8_t* b, std::size_t cap, std::size_t* n) {
            return pam_skeleton_get_nodes(nullptr, b, cap, n, mesh);
          },
          "skeleton nodes"))
    return false;
  s.junctions =
      std::size_t(std::count(kinds.begin(), kinds.end(), std::uint8_t(PAM_NODE_JUNCTION)));
  return true;
}

void print_change(const char* name, std::size_t before, std::size_t after) {
  std::printf("%s: %zu -> %zu\n", name, before, after);
}

bool print_skeleton_change(const Shape& a, const Shape& b) {
  std::printf("skeleton nodes: %zu -> %zu (poles %zu -> %zu, junctions %zu -> %zu)\n",
              a.counts.skeleton_nodes, b.counts.skeleton_nodes, a.counts.poles, b.counts.poles,
              a.junctions, b.junctions);
  print_change("skeleton arcs", a.counts.skeleton_arcs, b.counts.skeleton_arcs);
  auto euler = [](const Shape& s) {
    return std::int64_t(s.counts.skeleton_nodes) - std::int64_t(s.counts.skeleton_arcs);
  };
  return a.counts.poles == b.counts.poles && a.junctions == b.junctions && euler(a) == euler(b);
}

}  // namespace pamesh::cli
