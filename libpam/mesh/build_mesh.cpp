// libpam/mesh — polygon arrays to pam::Mesh. The closed-manifold checks run on
// the raw arrays, before OpenMesh sees them, because OpenMesh silently drops
// faces it cannot link; we want the first offending element named instead.
#include "mesh/build_mesh.h"

#include "mesh/validate.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pam {
namespace {

std::string vid(std::uint32_t v) { return "vertex " + std::to_string(v); }

}  // namespace

Violation check_polygons(std::span<const double> positions, std::span<const std::uint32_t> sizes,
                         std::span<const std::uint32_t> indices, bool allow_boundary) {
  const std::size_t nv = positions.size() / 3, nf = sizes.size();
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (!std::isfinite(positions[i]))
      return make_violation(Rule::NonFinitePosition, Element::Vertex, std::int64_t(i / 3), -1,
                            "vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
  if (nf == 0) return make_violation(Rule::Empty, Element::None, -1, -1, "the mesh has no faces");

  // Face degree and indices (Definition 1: triangles and quadrilaterals only).
  std::vector<std::size_t> first(nf + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) first[f + 1] = first[f] + sizes[f];
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t n = sizes[f];
    if (n < 3)
      return make_violation(Rule::DegenerateFace, Element::Face, std::int64_t(f), -1,
                            "face " + std::to_string(f) + " has " + std::to_string(n) +
                                " corners; a face needs at least 3");
    if (n > 4)
      return make_violation(Rule::FaceDegree, Element::Face, std::int64_t(f), -1,
                            "face " + std::to_string(f) + " has " + std::to_string(n) +
                                " corners; a PAM has only triangles and quads (Definition 1)");
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t v = indices[first[f] + i];
      if (v >= nv)
        return make_violation(Rule::DegenerateFace, Element::Face, std::int64_t(f), v,
                              "face " + std::to_string(f) + " uses vertex " + std::to_string(v) +
                                  " but there are only " + std::to_string(nv) + " vertices");
      for (std::uint32_t j = 0; j < i; ++j)
        if (indices[first[f] + j] == v)
          return make_violation(Rule::DegenerateFace, Element::Face, std::int64_t(f), v,
                                "face " + std::to_string(f) + " repeats " + vid(v));
    }
  }

  // Outgoing half-edges per vertex (counting sort: O(corners)), each with its
  // target and the vertex before it in its face.
  struct Out {
    std::uint32_t to, prev, face;
  };
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (std::uint32_t v : indices) ++start[v + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  for (std::size_t v = 0; v < nv; ++v)
    if (start[v + 1] == start[v])
      return make_violation(Rule::IsolatedVertex, Element::Vertex, std::int64_t(v), -1,
                            vid(std::uint32_t(v)) + " is used by no face");
  std::vector<Out> out(indices.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t f = 0; f < nf; ++f) {
      const std::uint32_t n = sizes[f];
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t v = indices[first[f] + i];
        out[fill[v]++] = {indices[first[f] + (i + 1) % n], indices[first[f] + (i + n - 1) % n],
                          std::uint32_t(f)};
      }
    }
  }
  for (std::size_t v = 0; v < nv; ++v)
    std::sort(out.begin() + start[v], out.begin() + start[v + 1],
              [](const Out& a, const Out& b) { return a.to < b.to; });
  auto find_out = [&](std::uint32_t from, std::uint32_t to) -> const Out* {
    auto b = out.begin() + start[from], e = out.begin() + start[from + 1];
    auto it = std::lower_bound(b, e, to, [](const Out& o, std::uint32_t t) { return o.to < t; });
    return (it != e && it->to == to) ? &*it : nullptr;
  };

  // Each directed edge once (else more than two faces, or two faces with
  // opposite orientation), and its reverse present (else an open boundary or
  // a t-junction: Definition 1 (iii) and closedness).
  for (std::uint32_t v = 0; v < nv; ++v)
    for (std::uint32_t k = start[v]; k < start[v + 1]; ++k) {
      const Out& o = out[k];
      if (k + 1 < start[v + 1] && out[k + 1].to == o.to)
        return make_violation(Rule::NonManifoldEdge, Element::Vertex, v, o.to,
                              "edge " + std::to_string(v) + "-" + std::to_string(o.to) +
                                  " is used twice in the same direction (faces " +
                                  std::to_string(o.face) + " and " +
                                  std::to_string(out[k + 1].face) +
                                  "): more than two faces or inconsistent orientation");
      if (!allow_boundary && !find_out(o.to, v))
        return make_violation(Rule::OpenBoundary, Element::Vertex, v, o.to,
                              "edge " + std::to_string(v) + "-" + std::to_string(o.to) +
                                  " has a face only on one side (face " + std::to_string(o.face) +
                                  "): the mesh is open or has a t-junction");
    }

  // Disc-like stars (Definition 1 (iii)): rotating from one corner of v to the
  // next (across the edge to the previous vertex) must visit all corners of v.
  // On a boundary the corners form a chain instead: it starts at the corner
  // whose edge has no twin, and there may be only one such corner.
  for (std::uint32_t v = 0; v < nv; ++v) {
    const std::uint32_t n = start[v + 1] - start[v];
    const Out* first = &out[start[v]];
    std::uint32_t chain_starts = 0;
    if (allow_boundary)
      for (std::uint32_t k = start[v]; k < start[v + 1]; ++k)
        if (!find_out(out[k].to, v)) {
          first = &out[k];
          ++chain_starts;
        }
    const Out* o = first;
    std::uint32_t steps = 0;
    do {
      o = find_out(v, o->prev);
      ++steps;
    } while (o && o != first && steps <= n);
    if (chain_starts > 1 || steps != n)
      return make_violation(Rule::NonManifoldVertex, Element::Vertex, v, -1,
                            "the faces at " + vid(v) +
                                " do not form a single disc (Definition 1 (iii)): " +
                                std::to_string(n) + " faces in more than one fan");
  }
  return {};
}

Mesh build_unlabelled(std::span<const double> positions, std::span<const std::uint32_t> sizes,
                      std::span<const std::uint32_t> indices, ProgressTicker* ticker) {
  Mesh mesh;
  PolyMesh& m = mesh.poly();
  const std::size_t nv = positions.size() / 3;
  m.reserve(nv, nv + sizes.size(), sizes.size());
  for (std::size_t v = 0; v < nv; ++v)
    m.add_vertex(OpenMesh::Vec3d(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]));
  std::vector<VH> corners;
  std::size_t at = 0;
  for (std::size_t f = 0; f < sizes.size(); ++f) {
    if (ticker && (f & 1023) == 0) ticker->poll();
    corners.clear();
    for (std::uint32_t i = 0; i < sizes[f]; ++i) corners.emplace_back(int(indices[at + i]));
    at += sizes[f];
    if (!m.add_face(corners).is_valid())
      throw std::logic_error("OpenMesh refused face " + std::to_string(f) +
                             " after the manifold checks passed");
  }
  std::fill_n(mesh.kinds_data(), m.n_edges(), EdgeKind::Unlabelled);
  mesh.topology_changed();
  return mesh;
}

Mesh build_pam(std::span<const double> positions, std::span<const std::uint32_t> sizes,
               std::span<const std::uint32_t> indices, const LabelOptions& options, bool open_pam,
               ProgressTicker* ticker) {
  auto poll = [ticker] {
    if (ticker) ticker->poll();
  };
  if (positions.size() % 3 != 0)
    throw std::invalid_argument("positions must hold 3 coordinates per vertex, got " +
                                std::to_string(positions.size()) + " values");
  std::size_t total = 0;
  for (std::uint32_t s : sizes) total += s;
  if (total != indices.size())
    throw std::invalid_argument("face sizes sum to " + std::to_string(total) + " but " +
                                std::to_string(indices.size()) + " indices were given");
  if (positions.size() / 3 >= std::size_t(INT32_MAX) || indices.size() >= std::size_t(INT32_MAX))
    throw std::invalid_argument("mesh too large for 32-bit ids");
  Violation v = check_polygons(positions, sizes, indices, open_pam);
  if (v.rule == Rule::NonFinitePosition) throw NonFiniteError(v.message);
  if (v) throw NotPamError(std::move(v), true);
  poll();
  Mesh mesh = build_unlabelled(positions, sizes, indices, ticker);
  poll();
  LabelResult r = label(mesh, options);
  poll();
  switch (r.status) {
    case LabelResult::Status::Ok: break;
    case LabelResult::Status::NotPam: throw NotPamError(std::move(r.violation), false);
    case LabelResult::Status::Ambiguous: throw AmbiguousLabellingError(r.message);
    case LabelResult::Status::BadSeed: throw std::invalid_argument(r.message);
  }
  ValidateOptions vo;
  vo.allow_rib_boundaries = open_pam;
  if (Violation bad = validate(mesh, vo)) throw NotPamError(std::move(bad), false);
  return mesh;
}

}  // namespace pam
