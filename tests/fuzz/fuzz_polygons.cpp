// tests/fuzz — polygon arrays → PAM → validate, skeleton, rig, save, reload,
// all through the C ABI as a client would call it.
//
// Input (little-endian, read front to back; a short input just ends early):
//   u8  flags     bit 0: give a seed edge (the first face's first edge),
//                 bit 1: seed kind spine (else rib); bits 2-3: the save
//                 format (obj, ply, off, obj)
//   u16 vertices  (at most 2000), then 3 x i16 per vertex: coordinate/64,
//                 -32768 meaning NaN
//   u16 faces     (at most 4000), then per face u8 size (at most 6) and
//                 that many u16 indices (taken modulo vertices + 2, so a few
//                 are out of range)
// Invariants: a refused creation names a reason and returns no handle; a
// created mesh validates, has a consistent skeleton (one arc per region,
// arcs between existing nodes), its rig (when one is made) has a weight row
// per vertex summing to 1, and save-then-load gives the same faces and
// bit-identical positions.
#include "fuzz_support.h"

#include <cmath>
#include <limits>

using fuzz::fuzz_fail;
using fuzz::must;

namespace {

void check_skeleton(const pam_mesh* m) {
  pam_counts c{};
  c.struct_size = sizeof c;
  must(pam_mesh_get_counts(&c, m), "pam_mesh_get_counts");
  size_t nodes = 0, arcs = 0;
  must(pam_skeleton_get_nodes(nullptr, nullptr, 0, &nodes, m), "pam_skeleton_get_nodes");
  must(pam_skeleton_get_arcs(nullptr, 0, &arcs, m), "pam_skeleton_get_arcs (query)");
  if (nodes != c.skeleton_nodes || arcs != c.skeleton_arcs || arcs != c.regions)
    fuzz_fail("skeleton counts disagree with pam_mesh_get_counts");
  std::vector<std::uint32_t> ends(2 * arcs);
  must(pam_skeleton_get_arcs(ends.data(), arcs, &arcs, m), "pam_skeleton_get_arcs");
  for (const std::uint32_t e : ends)
    if (e >= nodes) fuzz_fail("an arc ends at a node that does not exist");
  std::vector<std::uint32_t> of_vertex(c.vertices);
  size_t n = 0;
  must(pam_skeleton_get_vertex_nodes(of_vertex.data(), of_vertex.size(), &n, m),
       "pam_skeleton_get_vertex_nodes");
  for (const std::uint32_t v : of_vertex)
    if (v >= nodes) fuzz_fail("a vertex maps to a node that does not exist");
}

void check_rig(const pam_mesh* m, size_t vertices) {
  pam_rig* rig = nullptr;
  const pam_status s = pam_rig_create(&rig, m, nullptr);
  if (s != PAM_OK) {
    if (rig || !*pam_last_error_message()) fuzz_fail("a refused rig left a handle or no message");
    return;
  }
  std::size_t joints = 0, rig_vertices = 0;
  must(pam_rig_get_counts(&joints, &rig_vertices, rig), "pam_rig_get_counts");
  if (rig_vertices != vertices || joints == 0) fuzz_fail("rig counts are wrong");
  std::vector<std::uint32_t> ids(4 * vertices);
  std::vector<double> w(4 * vertices);
  std::size_t weight_count = 0;
  must(pam_rig_get_weights(ids.data(), w.data(), vertices, &weight_count, rig),
       "pam_rig_get_weights");
  if (weight_count != vertices) fuzz_fail("pam_rig_get_weights counts another number of vertices");
  for (size_t v = 0; v < vertices; ++v) {
    const double sum = w[4 * v] + w[4 * v + 1] + w[4 * v + 2] + w[4 * v + 3];
    if (!(std::fabs(sum - 1) < 1e-9)) fuzz_fail("skin weights of a vertex do not sum to 1");
    for (int k = 0; k < 4; ++k)
      if (ids[4 * v + k] >= joints) fuzz_fail("a skin weight names a joint that does not exist");
  }
  pam_rig_destroy(rig);
}

void check_round_trip(const pam_mesh* m, int format) {
  static const char* const kExt[] = {".obj", ".ply", ".off", ".obj"};
  const std::string path = fuzz::scratch_dir() + "/mesh" + kExt[format];
  must(pam_mesh_save(m, path.c_str()), "pam_mesh_save");
  pam_mesh* back = nullptr;
  pam_label_options lo;
  pam_label_options_init(&lo);
  // Labels are recomputed on load: a mesh that needed a seed needs it again.
  const fuzz::State before = fuzz::state_of(m);
  if (!before.kinds.empty()) {
    lo.seed_vertex_a = before.edges[0];
    lo.seed_vertex_b = before.edges[1];
    lo.seed_kind = pam_edge_kind(before.kinds[0]);
  }
  must(pam_mesh_create_from_file(&back, nullptr, path.c_str(), &lo), "reloading a saved PAM");
  const fuzz::State after = fuzz::state_of(back);
  if (!before.same_mesh(after)) fuzz_fail("save then load is not identical");
  pam_mesh_destroy(back);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Bytes in(data, size);
  const std::uint8_t flags = in.u8();
  const std::uint32_t nv = std::min<std::uint32_t>(in.u16(), 2000);
  std::vector<double> positions(3 * std::size_t(nv));
  for (double& x : positions) {
    const auto q = std::int16_t(in.u16());
    x = q == std::numeric_limits<std::int16_t>::min() ? std::nan("") : q / 64.0;
  }
  const std::uint32_t nf = std::min<std::uint32_t>(in.u16(), 4000);
  std::vector<std::uint32_t> sizes, indices;
  for (std::uint32_t f = 0; f < nf && !in.done(); ++f) {
    const std::uint32_t k = std::min<std::uint32_t>(in.u8(), 6);
    sizes.push_back(k);
    for (std::uint32_t c = 0; c < k; ++c) indices.push_back(in.u16() % (nv + 2));
  }
  pam_label_options lo;
  pam_label_options_init(&lo);
  if ((flags & 1) && !sizes.empty() && sizes[0] >= 2) {
    lo.seed_vertex_a = indices[0];
    lo.seed_vertex_b = indices[1];
    lo.seed_kind = (flags & 2) ? PAM_EDGE_SPINE : PAM_EDGE_RIB;
  }
  pam_mesh* m = nullptr;
  pam_violation v;
  pam_violation_init(&v);
  const pam_status s =
      pam_mesh_create_from_polygons(&m, &v, positions.data(), nv, sizes.data(), sizes.size(),
                                    indices.data(), indices.size(), &lo);
  if (s != PAM_OK) {
    if (m || !*pam_last_error_message())
      fuzz_fail("a refused creation left a handle or no message");
    return 0;
  }
  if (pam_mesh_validate(&v, m, nullptr) != PAM_OK)
    fuzz_fail(std::string("a created PAM does not validate: ") + pam_last_error_message());
  check_skeleton(m);
  check_rig(m, fuzz::state_of(m).positions.size() / 3);
  check_round_trip(m, (flags >> 2) & 3);
  pam_mesh_destroy(m);
  return 0;
}
