// Shared helpers of the C++ tests: polygon edits and exact state snapshots.
#pragma once

#include "mesh/build_mesh.h"
#include "mesh/fixtures.h"
#include "journal/journal.h"
#include "mesh/mesh.h"
#include "mesh/validate.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include <cstring>
#include <filesystem>
#include <vector>

namespace pam::test {

// The shared test meshes' folder (../shared/data beside the repository, as
// the build defines it); empty when the build does not know one.
inline std::filesystem::path shared_data() {
#ifdef PAMESH_SHARED_DATA
  return PAMESH_SHARED_DATA;
#else
  return {};
#endif
}

// Everything a journal must restore: positions, connectivity, labels.
struct State {
  std::vector<double> positions;
  std::vector<std::uint32_t> sizes, indices;
  std::vector<std::uint8_t> kinds;
  bool operator==(const State& o) const {
    return positions.size() == o.positions.size() &&
           std::memcmp(positions.data(), o.positions.data(), positions.size() * sizeof(double)) == 0 &&
           sizes == o.sizes && indices == o.indices && kinds == o.kinds;
  }
};

inline State state_of(const Mesh& m) {
  State s;
  s.positions = flat_positions(m);
  face_arrays(m, s.sizes, s.indices);
  for (EH e : m.poly().edges()) s.kinds.push_back(std::uint8_t(m.kind(e)));
  return s;
}

// The mesh as polygon arrays (positions, face sizes, indices).
inline PolygonArrays arrays_of(const Mesh& m) {
  PolygonArrays a;
  a.positions = flat_positions(m);
  face_arrays(m, a.sizes, a.indices);
  return a;
}

// Remove face f from polygon arrays.
inline PolygonArrays without_face(const PolygonArrays& a, std::size_t f) {
  PolygonArrays b;
  b.positions = a.positions;
  std::size_t at = 0;
  for (std::size_t i = 0; i < a.sizes.size(); ++i) {
    if (i != f) {
      b.sizes.push_back(a.sizes[i]);
      b.indices.insert(b.indices.end(), a.indices.begin() + at, a.indices.begin() + at + a.sizes[i]);
    }
    at += a.sizes[i];
  }
  return b;
}

// Replace face f by the given faces.
inline PolygonArrays replace_face(const PolygonArrays& a, std::size_t f,
                                  const std::vector<std::vector<std::uint32_t>>& faces) {
  PolygonArrays b = without_face(a, f);
  for (const auto& g : faces) {
    b.sizes.push_back(std::uint32_t(g.size()));
    b.indices.insert(b.indices.end(), g.begin(), g.end());
  }
  return b;
}

// The vertices of face f.
inline std::vector<std::uint32_t> face_of(const PolygonArrays& a, std::size_t f) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < f; ++i) at += a.sizes[i];
  return {a.indices.begin() + at, a.indices.begin() + at + a.sizes[f]};
}

}  // namespace pam::test

namespace pam::test {

// The raw connectivity of every element, for exact comparisons of undo/redo
// of topology changes (ids included).
struct Kernel {
  std::vector<int> vertex_halfedge, next, prev, to, face, face_halfedge;
  std::vector<double> positions;
  std::vector<std::uint8_t> kinds;
  bool operator==(const Kernel&) const = default;
};

inline Kernel kernel_of(const Mesh& mesh) {
  const PolyMesh& m = mesh.poly();
  Kernel k;
  k.positions = flat_positions(mesh);
  for (VH v : m.vertices()) k.vertex_halfedge.push_back(m.halfedge_handle(v).idx());
  for (HH h : m.halfedges()) {
    k.next.push_back(m.next_halfedge_handle(h).idx());
    k.prev.push_back(m.prev_halfedge_handle(h).idx());
    k.to.push_back(m.to_vertex_handle(h).idx());
    k.face.push_back(m.face_handle(h).idx());
  }
  for (FH f : m.faces()) k.face_halfedge.push_back(m.halfedge_handle(f).idx());
  for (EH e : m.edges()) k.kinds.push_back(std::uint8_t(mesh.kind(e)));
  return k;
}

}  // namespace pam::test

namespace pam::test {

// The fixtures every operation test runs on: capsules (with and without
// rings), both labellings of a torus, the octahedron and a junction.
inline std::vector<Mesh> op_fixtures() {
  std::vector<Mesh> out;
  out.push_back(make_capsule(4, 7));
  out.push_back(make_capsule(2, 5));
  out.push_back(make_capsule(1, 5));
  out.push_back(make_torus(8, 5, 2, 0.5, true));
  out.push_back(make_torus(8, 5, 2, 0.5, false));
  out.push_back(make_octahedron());
  out.push_back(make_junction(2, 2));
  return out;
}

}  // namespace pam::test

namespace pam::test {

// 200 seeded random steps on `m`, each a refinement or an attempted
// contraction of a random face's region or co-region: every success must
// validate, every refusal (std::domain_error) must leave the mesh exactly as
// it was; then everything is undone (and, with `redo`, redone) comparing
// each state bit for bit. Returns the number of contractions that happened.
template <class Refine, class Contract>
int random_refine_contract(Mesh m, std::uint64_t seed, Refine refine, Contract contract, bool redo) {
  std::mt19937_64 rng(seed);
  Journal j;
  std::vector<Kernel> states{kernel_of(m)};
  int contractions = 0;
  for (int i = 0; i < 200; ++i) {
    const FH f(int(rng() % m.n_faces()));
    const Kernel before = kernel_of(m);
    if (rng() % 2) {
      refine(m, &j, f);
    } else {
      try {
        contract(m, &j, f);
        ++contractions;
      } catch (const std::domain_error&) {
        EXPECT_TRUE(kernel_of(m) == before) << "seed " << seed << " step " << i;
        if (!(kernel_of(m) == before)) return contractions;
        continue;
      }
    }
    const Violation v = validate(m);
    EXPECT_FALSE(v) << "seed " << seed << " step " << i << ": " << v.message;
    if (v) return contractions;
    states.push_back(kernel_of(m));
  }
  for (std::size_t i = states.size() - 1; i > 0; --i) {
    const bool ok = j.undo(m) && kernel_of(m) == states[i - 1];
    EXPECT_TRUE(ok) << "seed " << seed << " undo to " << i - 1;
    if (!ok) return contractions;
  }
  for (std::size_t i = 1; redo && i < states.size(); ++i) {
    const bool ok = j.redo(m) && kernel_of(m) == states[i];
    EXPECT_TRUE(ok) << "seed " << seed << " redo to " << i;
    if (!ok) return contractions;
  }
  return contractions;
}

}  // namespace pam::test
