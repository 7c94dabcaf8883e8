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

namespace {

// The half-edge links of manifold polygons written directly, in the order
// OpenMesh's add_face would create them: edges numbered by their first
// corner in face order, halfedge 0 of each edge running the way that corner
// does, each face's halfedge the one into its first corner (so faces list
// their corners as given), each vertex's the one add_face leaves: the mesh
// is the same, handle for handle, as add_face builds. add_face finds every
// edge by circulating its vertices and relinks boundary fans face by face;
// here the twin of each corner is found once by bucketing the corners by
// their smaller vertex, O(corners). Returns false, with `m` untouched, where
// the arrays are not a manifold (an edge used more than twice or twice the
// same way, a vertex with two boundary fans): the caller then takes
// add_face. A vertex pinching two closed fans is not detected here; the
// input passes check_polygons first (build_unlabelled's precondition).
bool link_manifold(PolyMesh& m, std::size_t nv, std::span<const std::uint32_t> sizes,
                   std::span<const std::uint32_t> indices) {
  const std::size_t nc = indices.size();
  std::vector<std::uint32_t> face_first(sizes.size() + 1, 0);
  for (std::size_t f = 0; f < sizes.size(); ++f) face_first[f + 1] = face_first[f] + sizes[f];
  auto next_corner = [&](std::size_t f, std::uint32_t c) {
    return c + 1 == face_first[f + 1] ? face_first[f] : c + 1;
  };
  // Corners bucketed by the smaller end of their edge.
  std::vector<std::uint32_t> bucket(nv + 1, 0), corners(nc), other_end(nc);
  for (std::size_t f = 0; f < sizes.size(); ++f)
    for (std::uint32_t c = face_first[f]; c < face_first[f + 1]; ++c) {
      const std::uint32_t u = indices[c], v = indices[next_corner(f, c)];
      if (u == v || u >= nv || v >= nv) return false;
      other_end[c] = v;
      ++bucket[std::min(u, v) + 1];
    }
  for (std::size_t v = 0; v < nv; ++v) bucket[v + 1] += bucket[v];
  {
    std::vector<std::uint32_t> at(bucket.begin(), bucket.end() - 1);
    for (std::uint32_t c = 0; c < nc; ++c) corners[at[std::min(indices[c], other_end[c])]++] = c;
  }
  constexpr std::uint32_t none = UINT32_MAX;
  std::vector<std::uint32_t> twin(nc, none);
  for (std::size_t v = 0; v < nv; ++v)
    for (std::uint32_t i = bucket[v]; i < bucket[v + 1]; ++i) {
      const std::uint32_t a = corners[i];
      for (std::uint32_t j = i + 1; j < bucket[v + 1]; ++j) {
        const std::uint32_t b = corners[j];
        if (std::max(indices[a], other_end[a]) != std::max(indices[b], other_end[b])) continue;
        if (indices[a] == indices[b] || twin[a] != none || twin[b] != none) return false;
        twin[a] = b, twin[b] = a;
      }
    }
  // Boundary: the halfedge opposite a corner without a twin leaves the
  // corner's far end; one per vertex, or the vertex has two boundary fans.
  std::vector<std::uint32_t> boundary_from(nv, none);
  for (std::uint32_t c = 0; c < nc; ++c)
    if (twin[c] == none) {
      if (boundary_from[other_end[c]] != none) return false;
      boundary_from[other_end[c]] = c;
    }
  // Write the links.
  std::vector<HH> half(nc);
  for (std::size_t f = 0; f < sizes.size(); ++f)
    for (std::uint32_t c = face_first[f]; c < face_first[f + 1]; ++c)
      half[c] = twin[c] != none && twin[c] < c ? m.opposite_halfedge_handle(half[twin[c]])
                                               : m.new_edge(VH(int(indices[c])), VH(int(other_end[c])));
  for (std::size_t f = 0; f < sizes.size(); ++f) {
    const FH fh = m.new_face();
    m.set_halfedge_handle(fh, half[face_first[f + 1] - 1]);
    for (std::uint32_t c = face_first[f]; c < face_first[f + 1]; ++c) {
      m.set_face_handle(half[c], fh);
      m.set_next_halfedge_handle(half[c], half[next_corner(f, c)]);
    }
  }
  for (std::uint32_t c = 0; c < nc; ++c) {
    // A vertex's outgoing halfedge is its corner in its last face, as
    // add_face leaves it (checked halfedge by halfedge against add_face in
    // the tests); a boundary vertex's is replaced by its boundary halfedge below.
    m.set_halfedge_handle(VH(int(indices[c])), half[c]);
    if (twin[c] != none) continue;
    // Boundary halfedge v -> u opposite corner u -> v: it leaves v (its
    // vertex's outgoing halfedge, as OpenMesh wants on a boundary) and is
    // followed by the boundary halfedge leaving u.
    const HH b = m.opposite_halfedge_handle(half[c]);
    const std::uint32_t next = boundary_from[indices[c]];
    // At any vertex the corners without a twin leaving it and entering it
    // are as many, so u has its boundary halfedge.
    if (next == none) throw std::logic_error("build_unlabelled: a boundary fan without its end");
    m.set_next_halfedge_handle(b, m.opposite_halfedge_handle(half[next]));
  }
  for (std::size_t v = 0; v < nv; ++v)
    if (boundary_from[v] != none) m.set_halfedge_handle(VH(int(v)), m.opposite_halfedge_handle(half[boundary_from[v]]));
  return true;
}

}  // namespace

Mesh build_unlabelled(std::span<const double> positions, std::span<const std::uint32_t> sizes,
                      std::span<const std::uint32_t> indices, ProgressTicker* ticker) {
  Mesh mesh;
  PolyMesh& m = mesh.poly();
  const std::size_t nv = positions.size() / 3;
  m.reserve(nv, nv + sizes.size(), sizes.size());
  for (std::size_t v = 0; v < nv; ++v)
    m.add_vertex(OpenMesh::Vec3d(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]));
  if (ticker) ticker->poll();
  if (link_manifold(m, nv, sizes, indices)) {
    std::fill_n(mesh.kinds_data(), m.n_edges(), EdgeKind::Unlabelled);
    mesh.topology_changed();
    return mesh;
  }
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
