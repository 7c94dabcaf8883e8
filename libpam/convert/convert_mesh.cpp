// libpam/convert — the conversion pipeline (§4).
#include "convert/convert_mesh.h"

#include "convert/dual_mesh.h"
#include "convert/face_quality.h"
#include "convert/field_perturbation.h"
#include "convert/tied_critical_points.h"
#include "convert/front_propagation.h"
#include "convert/level_relaxation.h"
#include "convert/level_set_embedding.h"
#include "convert/surface_distance.h"
#include "convert/triangle_topology.h"
#include "mesh/build_mesh.h"
#include "mesh/union_find.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <set>
#include <string>

namespace pam {
namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// Reports to the caller's callback, never going back: the pipeline repeats
// stages (refitting, one pass per part), the caller sees stages in order
// and fractions that only grow.
// Long steps between stages poll `ticker`, which repeats the last stage and
// fraction at least every 20 ms, so a cancel is seen within that.
struct Progress {
  const ConvertOptions& options;
  mutable int stage = -1;
  mutable double fraction = 0;
  mutable ProgressTicker ticker;
  explicit Progress(const ConvertOptions& o) : options(o) {
    if (o.progress)
      ticker = ProgressTicker(
          [this](double) { return options.progress(ConvertStage(std::max(stage, 0)), fraction); });
  }
  Progress(const Progress&) = delete;
  void operator()(ConvertStage s, double f) const {
    f = std::clamp(f, 0.0, 1.0);
    if (int(s) > stage) {
      // Embed, front and dual count rounds out of their maximum; a stage
      // that needed fewer is done all the same: say so before the next
      // stage starts, so the caller sees every stage end at 1.
      if (stage >= 0 && fraction < 1) {
        fraction = 1;
        ticker.report(fraction);
      }
      stage = int(s), fraction = f;
    } else {
      fraction = std::max(fraction, int(s) == stage ? f : fraction);
    }
    ticker.report(fraction);
  }
  ProgressTicker* poller() const { return &ticker; }
};

// Why a band cannot become one rib structure, or "" if it can.
std::string band_problem(const LevelSets& ls, std::uint32_t index) {
  const LevelBand& b = ls.bands[index];
  if (b.is_disc()) {
    if (b.extrema != 1) return "a disc holding " + std::to_string(b.extrema) + " extrema";
    const std::uint32_t c = b.curves[0];
    const LevelBand& other = ls.bands[ls.curve_above[c] == index ? ls.curve_below[c] : ls.curve_above[c]];
    if (other.is_disc()) return "a single level curve between two extrema";
    return "";
  }
  if (b.is_pants() && b.extrema == 0) {
    // Two saddles one level apart would share a curve; its samples must
    // then serve two junction layouts at once. A level between them gives
    // each saddle its own curves.
    for (std::uint32_t c : b.curves) {
      const std::uint32_t other = ls.curve_above[c] == index ? ls.curve_below[c] : ls.curve_above[c];
      if (ls.bands[other].is_pants()) return "two saddles sharing a level curve";
    }
    return "";
  }
  if (b.is_cylinder() && b.extrema == 0) return "";
  return "a band with " + std::to_string(b.curves.size()) + " boundary curves, genus " + std::to_string(b.genus()) +
         " and " + std::to_string(b.extrema) + " extrema";
}

struct Part {
  PolygonArrays polygons;
  std::uint32_t levels = 0, inserted = 0;
};

Part convert_part(const TriangleMesh& mesh, const TriangleTopology& topo, const Eigen::VectorXd& field,
                  const ConvertOptions& options, const Progress& progress, std::uint32_t part, double diagonal) {
  Part out;
  Eigen::VectorXd f = distinct_values(mesh, field);
  const TriangleIndex input_index(mesh);
  double spacing = 0;
  std::vector<double> levels = place_levels(mesh, f, options.slices, options.spacing, &spacing);
  if (levels.empty())
    throw ConvertError(ConvertErrorKind::InvalidArgument,
                       "the field is constant on connected part " + std::to_string(part) +
                           ": give it constraints with two different values");
  const std::size_t initial = levels.size();
  const std::vector<double> initial_levels = levels;
  // Jacobi steps of level relaxation (level_relaxation.h) after the levels
  // that part critical points: enough to spread a stack of halved bands
  // over several neighbours (on the shared meshes 4 steps leave half the
  // folds beside saddles, 16 nearly none). The error-driven levels are not
  // relaxed: grading them into their neighbours moves them away from the
  // stray part they were put in for, and makes the armadillo's conversion
  // a third slower through the wider re-checks.
  constexpr int relax_steps = 16;
  const double lo = f.minCoeff(), hi = f.maxCoeff();
  LevelSets ls;
  std::uint32_t perturbations = 0;  // rounds of separate_tied_vertices
  FrontOptions fo;
  fo.adaptive = options.adaptive_sampling;
  std::vector<std::pair<double, double>> changed;  // f ranges the last round's new levels touched
  for (std::uint32_t fit = 0;; ++fit) {
    const std::vector<double> levels_before = levels;
    bool relaxed = false;  // this round's levels were evened out once already
    for (std::uint32_t round = 0;; ++round) {
      progress(ConvertStage::Embed, double(round) / (options.max_refinements + 1));
      ls = embed_level_sets(mesh, topo, f, levels);
      // Insert a level in the middle of every band that is not a disc with
      // one extremum, a cylinder or a pair of pants: it separates the
      // critical points between two slices (a handle is a split followed by
      // a merge, so it is found here and kept, §8).
      std::set<double> insert;
      std::string problem;
      double where_lo = 0, where_hi = 0;
      std::uint32_t where_interval = 0;
      for (std::uint32_t bi = 0; bi < ls.bands.size(); ++bi) {
        const LevelBand& b = ls.bands[bi];
        std::string p = band_problem(ls, bi);
        if (p.empty()) continue;
        const double a = b.index == 0 ? lo : ls.levels[b.index - 1];
        const double c = b.index >= ls.levels.size() ? hi : ls.levels[b.index];
        if (problem.empty()) problem = p, where_lo = a, where_hi = c, where_interval = b.index;
        const double mid = 0.5 * (a + c);
        if (mid > a && mid < c) insert.insert(mid);
      }
      if (problem.empty()) {
        // Halving a band until its critical points are parted leaves bands
        // of 1/4, 1/8, ... of the spacing beside the saddles; even them out
        // between the critical values (no band changes its kind) and slice
        // once more.
        if (relaxed || levels.size() == levels_before.size()) break;
        relaxed = true;
        const auto moved = relax_levels(levels, initial_levels, lo, hi, critical_values(mesh, f), relax_steps);
        if (moved.empty()) break;
        changed.insert(changed.end(), moved.begin(), moved.end());
        continue;
      }
      if ((insert.empty() || (where_hi - where_lo) < 1e-6 * (hi - lo)) && perturbations < 8 &&
          separate_tied_vertices(mesh, topo, f, ls, where_interval)) {
        // Critical points at one value (a symmetric model's two saddles at
        // one height) were spread apart: slice again from the levels before
        // the halving that could not part them.
        ++perturbations;
        levels = levels_before;
        round = 0;
        continue;
      }
      if (round >= options.max_refinements || insert.empty() || (where_hi - where_lo) < 1e-12 * (hi - lo))
        throw ConvertError(ConvertErrorKind::Failed,
                           "connected part " + std::to_string(part) + ": " + problem + " between f = " + num(where_lo) +
                               " and f = " + num(where_hi) +
                               " could not be separated by more levels (a degenerate critical point); "
                               "perturb the field or choose other constraints");
      levels.insert(levels.end(), insert.begin(), insert.end());
      std::sort(levels.begin(), levels.end());
      levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
    }

    progress(ConvertStage::Front, double(fit) / (options.fit_rounds + 1));
    if (fit == 0) {
      fo.adaptive = options.adaptive_sampling;
      fo.target_edge = options.target_edge > 0 ? options.target_edge : spacing;
      if (options.target_edge <= 0 && options.zero_level_samples > 0) {
        // The paper's control: the count on the middle level (the zero level of
        // a field that straddles 0) sets the resolution.
        const double middle = (lo < 0 && hi > 0) ? 0.0 : 0.5 * (lo + hi);
        const std::uint32_t level =
            std::uint32_t(std::min_element(ls.levels.begin(), ls.levels.end(),
                                           [&](double x, double y) { return std::abs(x - middle) < std::abs(y - middle); }) -
                          ls.levels.begin());
        double length = 0;
        for (std::uint32_t c = 0; c < ls.curve_first.size(); ++c) {
          if (ls.curve_level[c] != level) continue;
          double l = 0;
          std::uint32_t x = ls.curve_first[c];
          for (std::uint32_t k = 0; k < ls.curve_size[c]; ++k, x = ls.cut_next[x])
            l += (ls.cut_point[ls.cut_next[x]] - ls.cut_point[x]).norm();
          length = std::max(length, l);
        }
        if (length > 0) fo.target_edge = length / options.zero_level_samples;
      }
      if (!(fo.target_edge > 0)) fo.target_edge = 1;
    }
    const Front front = propagate_front(ls, fo);
    progress(ConvertStage::Dual, double(fit) / (options.fit_rounds + 1));
    const bool check_follows = options.fit_tolerance > 0 && fit < options.fit_rounds;
    // After the first round only the neighbourhood of the new levels
    // changed: the union of those ranges as sorted disjoint intervals, so a
    // vertex or curve is looked up in O(log ranges).
    std::sort(changed.begin(), changed.end());
    std::vector<std::pair<double, double>> near_ranges;
    for (const auto& r : changed)
      if (!near_ranges.empty() && r.first <= near_ranges.back().second)
        near_ranges.back().second = std::max(near_ranges.back().second, r.second);
      else
        near_ranges.push_back(r);
    auto recheck = [&](double x) {
      if (fit == 0) return true;
      const auto after = std::upper_bound(near_ranges.begin(), near_ranges.end(), x,
                                          [](double v, const std::pair<double, double>& r) { return v < r.first; });
      return after != near_ranges.begin() && x <= std::prev(after)->second;
    };
    std::vector<bool> near_curve(front.count.size());
    for (std::size_t c = 0; c < near_curve.size(); ++c) near_curve[c] = recheck(ls.levels[ls.curve_level[c]]);
    // A refit round checks the faces on the curves near its new levels only:
    // place just their rib vertices (most of a dual's time is placing), and
    // the others once the round turns out to be the last (incremental
    // re-slicing: 4 of the man's 5 duals at 300 slices need a tenth of it).
    std::vector<bool> placed;
    if (check_follows && fit > 0) {
      placed.assign(front.rib_pole.size(), false);
      for (std::size_t c = 0; c < front.count.size(); ++c)
        if (near_curve[c])
          for (std::uint32_t k = 0; k < front.count[c]; ++k)
            for (int side = 0; side < 2; ++side) placed[front.gap_vertex[side][front.sample_base[c] + k]] = true;
    }
    out.polygons = dual_mesh(mesh, f, input_index, front, progress.poller(), placed.empty() ? nullptr : &placed);
    auto complete = [&] {
      if (!placed.empty()) place_rib_vertices(mesh, f, input_index, front, placed, out.polygons, progress.poller());
    };
    if (!check_follows) break;
    // Where the PAM strays from the input by more than the tolerance (a
    // feature between two slices, a fold cut by a band), slice finer: one
    // more level in each interval holding a stray input vertex, and on both
    // sides of the curve of a stray PAM face.
    const double tol = options.fit_tolerance * diagonal;
    // Round 0 checks the whole PAM; later rounds the fans of the faces on the
    // curves near their new levels, over just those faces' vertices.
    TriangleMesh pam_tris;
    if (fit == 0) {
      pam_tris = fan_triangulation(out.polygons);
    } else {
      std::vector<int> compact(out.polygons.positions.size() / 3, -1);
      std::vector<int> corners;  // three per triangle, compact ids
      int used = 0;
      for (std::size_t c = 0, face = 0, at = 0; c < front.count.size(); ++c)
        for (std::uint32_t k = 0; k < front.count[c]; at += out.polygons.sizes[face], ++k, ++face) {
          if (!near_curve[c]) continue;
          auto id = [&](std::uint32_t i) {
            int& x = compact[out.polygons.indices[at + i]];
            if (x < 0) x = used++;
            return x;
          };
          for (std::uint32_t i = 2; i < out.polygons.sizes[face]; ++i) corners.insert(corners.end(), {id(0), id(i - 1), id(i)});
        }
      pam_tris.positions.resize(used, 3);
      for (std::size_t v = 0; v < compact.size(); ++v)
        if (compact[v] >= 0)
          for (int x = 0; x < 3; ++x) pam_tris.positions(compact[v], x) = out.polygons.positions[3 * v + std::size_t(x)];
      pam_tris.triangles = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(
          corners.data(), Eigen::Index(corners.size() / 3), 3);
    }
    progress.poller()->poll();
    std::set<double> insert;
    std::vector<std::pair<double, double>> split;
    auto split_interval = [&](std::size_t j) {  // interval below level j (j == size: above the last)
      const double a = j == 0 ? lo : ls.levels[j - 1], c = j >= ls.levels.size() ? hi : ls.levels[j];
      // Thirds: two levels per interval halve the rounds a stray part needs.
      for (const double x : {a + (c - a) / 3, a + 2 * (c - a) / 3})
        if (x > a && x < c) insert.insert(x);
      split.emplace_back(j < 3 ? lo : ls.levels[j - 3], j + 2 >= ls.levels.size() ? hi : ls.levels[j + 2]);
    };
    {
      std::vector<Eigen::Vector3d> points;
      std::vector<Eigen::Index> vertex;
      for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v)
        if (recheck(f[v])) points.emplace_back(mesh.positions.row(v).transpose()), vertex.push_back(v);
      progress.poller()->poll();
      const std::vector<bool> near = points_within(pam_tris, points, tol);
      progress.poller()->poll();
      for (std::size_t i = 0; i < points.size(); ++i)
        if (!near[i])
          split_interval(std::size_t(std::upper_bound(ls.levels.begin(), ls.levels.end(), f[vertex[i]]) -
                                     ls.levels.begin()));
    }
    std::size_t face = 0, at = 0;
    for (std::size_t c = 0; c < front.count.size(); ++c) {
      progress.poller()->poll();
      for (std::uint32_t k = 0; k < front.count[c]; ++k, ++face) {
        const std::uint32_t sz = out.polygons.sizes[face];
        at += sz;
        if (!near_curve[c]) continue;  // not re-checked (and, in a refit round, not placed)
        Eigen::Vector3d cen = Eigen::Vector3d::Zero();
        for (std::uint32_t i = at - sz; i < at; ++i)
          for (int x = 0; x < 3; ++x) cen[x] += out.polygons.positions[3 * out.polygons.indices[i] + std::size_t(x)] / sz;
        // The face's own sample triangle bounds the distance from above;
        // only faces it does not clear need the whole surface.
        const std::uint32_t t = front.sample_triangle[front.sample_base[c] + k];
        const Eigen::Vector3d q = closest_point_on_triangle(cen, mesh.positions.row(mesh.triangles(t, 0)).transpose(),
                                                            mesh.positions.row(mesh.triangles(t, 1)).transpose(),
                                                            mesh.positions.row(mesh.triangles(t, 2)).transpose());
        if ((q - cen).norm() > tol && !input_index.within(cen, tol)) {
          split_interval(ls.curve_level[c]);
          split_interval(ls.curve_level[c] + 1);
        }
      }
    }
    if (insert.empty()) {
      complete();
      break;
    }
    std::sort(split.begin(), split.end());
    changed = std::move(split);
    levels.insert(levels.end(), insert.begin(), insert.end());
    std::sort(levels.begin(), levels.end());
    levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  }
  out.levels = std::uint32_t(ls.levels.size());
  out.inserted = std::uint32_t(ls.levels.size() - initial);
  return out;
}

// Euler characteristic and part count of polygon arrays.
std::pair<long, std::uint32_t> euler_and_parts(std::size_t nv, const std::vector<std::uint32_t>& sizes,
                                               const std::vector<std::uint32_t>& indices) {
  UnionFind uf(nv);
  std::size_t at = 0;
  for (std::uint32_t s : sizes) {
    for (std::uint32_t k = 1; k < s; ++k) uf.unite(indices[at], indices[at + k]);
    at += s;
  }
  std::uint32_t parts = 0;
  uf.take_dense_labels(parts);
  return {long(nv) - long(indices.size() / 2) + long(sizes.size()), parts};
}

}  // namespace

ConvertResult convert_to_pam(const TriangleMesh& mesh, const Eigen::VectorXd& field, const ConvertOptions& options) {
  return convert_to_pam(mesh, analyse_triangles(mesh), field, options);
}

ConvertResult convert_to_pam(const TriangleMesh& mesh, const TriangleTopology& topo, const Eigen::VectorXd& field,
                             const ConvertOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Progress progress(options);
  if (options.slices < 2 || options.slices > 100000)
    throw ConvertError(ConvertErrorKind::InvalidArgument, "slices must be between 2 and 100000");
  if (!(options.target_edge >= 0) || !std::isfinite(options.target_edge))
    throw ConvertError(ConvertErrorKind::InvalidArgument, "the target edge length must be finite and >= 0");
  if (field.size() != mesh.positions.rows())
    throw ConvertError(ConvertErrorKind::InvalidArgument, "the field has " + std::to_string(field.size()) +
                                                              " values for " + std::to_string(mesh.positions.rows()) +
                                                              " vertices");
  for (Eigen::Index v = 0; v < field.size(); ++v)
    if (!std::isfinite(field[v]))
      throw ConvertError(ConvertErrorKind::NonFinite, "the field value at vertex " + std::to_string(v) + " is not finite");

  ConvertResult result;
  ConvertReport& rep = result.report;
  rep.triangles_in = std::uint32_t(mesh.triangles.rows());
  rep.components = topo.component_count;
  const long chi_in = long(mesh.positions.rows()) - long(topo.n_edges()) + long(mesh.triangles.rows());
  rep.genus = std::uint32_t(std::max(0L, (2L * topo.component_count - chi_in) / 2));
  rep.diagonal = (mesh.positions.colwise().maxCoeff() - mesh.positions.colwise().minCoeff()).norm();

  PolygonArrays all;
  for (std::uint32_t part = 0; part < topo.component_count; ++part) {
    Part p;
    if (topo.component_count == 1) {
      p = convert_part(mesh, topo, field, options, progress, part, rep.diagonal);
    } else {
      std::vector<std::uint32_t> map;
      const TriangleMesh sub = extract_component(mesh, topo, part, map);
      Eigen::VectorXd f(Eigen::Index(map.size()));
      for (std::size_t i = 0; i < map.size(); ++i) f[Eigen::Index(i)] = field[map[i]];
      p = convert_part(sub, analyse_triangles(sub), f, options, progress, part, rep.diagonal);
    }
    const std::uint32_t offset = std::uint32_t(all.positions.size() / 3);
    all.positions.insert(all.positions.end(), p.polygons.positions.begin(), p.polygons.positions.end());
    all.sizes.insert(all.sizes.end(), p.polygons.sizes.begin(), p.polygons.sizes.end());
    for (std::uint32_t i : p.polygons.indices) all.indices.push_back(i + offset);
    rep.levels += p.levels;
    rep.inserted_levels += p.inserted;
  }

  progress(ConvertStage::Validate, 0);
  const auto [chi_out, parts_out] = euler_and_parts(all.positions.size() / 3, all.sizes, all.indices);
  if (chi_out != chi_in || parts_out != topo.component_count)
    throw ConvertError(ConvertErrorKind::Failed,
                       "internal: the converted mesh has Euler characteristic " + std::to_string(chi_out) + " in " +
                           std::to_string(parts_out) + " parts, the input " + std::to_string(chi_in) + " in " +
                           std::to_string(topo.component_count));
  try {
    result.pam = build_pam(all.positions, all.sizes, all.indices, {}, false, progress.poller());
  } catch (const std::exception& e) {
    throw ConvertError(ConvertErrorKind::Failed, std::string("internal: the converted mesh is not a PAM: ") + e.what());
  }
  {
    const FaceQuality out_q = face_quality(result.pam);
    rep.folded_edges = out_q.folded_edges;
    rep.worst_scaled_jacobian = out_q.worst_scaled_jacobian;
    rep.input_folded_edges = face_quality(mesh, topo).folded_edges;
  }
  const Structure& st = result.pam.structure();
  rep.faces = std::uint32_t(result.pam.n_faces());
  for (std::uint32_t s : all.sizes) (s == 4 ? rep.quads : rep.triangles) += 1;
  rep.poles = std::uint32_t(st.poles.size());
  rep.regions = std::uint32_t(st.region_kind.size());
  rep.skeleton_nodes = std::uint32_t(st.skeleton.node_count());
  if (options.report_distance) {
    progress(ConvertStage::Report, 0);
    const SurfaceDistance d = two_sided_distance(mesh, fan_triangulation(all), progress.poller());
    rep.max_distance = rep.diagonal > 0 ? d.max / rep.diagonal : 0;
    rep.rms_distance = rep.diagonal > 0 ? d.rms / rep.diagonal : 0;
  }
  progress(ConvertStage::Report, 1);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace pam
