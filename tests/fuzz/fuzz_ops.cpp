// tests/fuzz — random C ABI operation sequences on the fixtures, checking the
// transaction rules of DESIGN.md after every call:
//   - a refused call returns an error with a message and leaves the mesh
//     (positions bit for bit, faces, edges and their labels) and the
//     journal counters exactly as they were;
//   - an accepted edit leaves a PAM that validates (open PAMs allowed: an
//     incision opens one), the journal within its budget (beyond it only
//     by the newest undo and next redo step, which are never dropped), and
//     — outside a group, with a budget above 0 — undo gives back the state
//     before the call and redo the state after it, bit-identical.
//
// Input (little-endian, front to back): u8 fixture selector and two u8
// parameters, then up to 48 operations of u8 opcode and operands read as
// they are needed (ids taken modulo the current counts, with a few beyond
// them). Meshes stop growing at 4000 faces.
#include "fuzz_support.h"

#include <cmath>
#include <limits>

using fuzz::Bytes;
using fuzz::fuzz_fail;
using fuzz::must;
using fuzz::State;

namespace {

pam_mesh* make_fixture(Bytes& in) {
  const std::uint8_t which = in.u8() % 6, a = in.u8(), b = in.u8();
  pam_mesh* m = nullptr;
  pam_status s = PAM_OK;
  switch (which) {
    case 0:
    case 1: {
      pam_capsule_options o;
      pam_capsule_options_init(&o);
      o.rib_loops = 1 + a % 6;
      o.spines = 3 + b % 8;
      s = pam_mesh_create_capsule(&m, &o);
      break;
    }
    case 2: {
      pam_torus_options o;
      pam_torus_options_init(&o);
      o.major_segments = 3 + a % 8;
      o.minor_segments = 3 + b % 6;
      o.ribs_around_tube = a & 1;
      s = pam_mesh_create_torus(&m, &o);
      break;
    }
    case 3: {
      pam_junction_options o;
      pam_junction_options_init(&o);
      o.arc_vertices = 1 + a % 3;
      o.loops_per_branch = 1 + b % 3;
      s = pam_mesh_create_junction(&m, &o);
      break;
    }
    case 4: s = pam_mesh_create_octahedron(&m, 1.0, a % 3); break;
    default: s = pam_mesh_create_branch(&m, 1 + a % 4, 3 + b % 6, 0.5, 2.0); break;
  }
  must(s, "creating the fixture");
  return m;
}

// An id below `n` most of the time, sometimes just beyond it.
std::uint32_t pick(Bytes& in, size_t n) {
  const std::uint32_t r = in.u16();
  return (r & 15) == 15 ? std::uint32_t(n + (r >> 4) % 3) : std::uint32_t(n ? (r >> 4) % n : 0);
}

// A parameter t: mostly inside (0, 1), sometimes on or outside it, or NaN.
double param(Bytes& in) {
  const std::uint8_t r = in.u8();
  if (r == 0) return 0;
  if (r == 255) return std::nan("");
  if (r == 254) return 1.5;
  return r / 255.0;
}

// A rib edge's ends, picked from the current edges (or an arbitrary pair).
void pick_edge(Bytes& in, const State& st, std::uint32_t& a, std::uint32_t& b) {
  const size_t ne = st.kinds.size();
  if (ne == 0 || (in.u8() & 7) == 7) {
    a = pick(in, st.positions.size() / 3);
    b = pick(in, st.positions.size() / 3);
    return;
  }
  std::uint32_t e = in.u16() % ne;
  const bool want_rib = (in.u8() & 3) != 0;
  for (size_t k = 0; k < ne && (st.kinds[e] == PAM_EDGE_RIB) != want_rib; ++k)
    e = std::uint32_t((e + 1) % ne);
  const bool flip = in.u8() & 1;
  a = st.edges[2 * e + (flip ? 1 : 0)];
  b = st.edges[2 * e + (flip ? 0 : 1)];
}

enum class Kind { Edit, Undo, Redo, Other };

struct Runner {
  pam_mesh* m;
  int last_op = -1;  // for the failure message

  // One operation; returns its status and what kind of call it was.
  pam_status step(Bytes& in, const State& st, Kind& kind) {
    const size_t nv = st.positions.size() / 3, nf = st.sizes.size();
    const std::uint8_t op = in.u8() % 18;
    last_op = op;
    kind = Kind::Edit;
    switch (op) {
      case 0:
        if (nf > 4000) return PAM_OK;
        return pam_mesh_refine_region(nullptr, nullptr, m, pick(in, nf), param(in));
      case 1:
        if (nf > 4000) return PAM_OK;
        return pam_mesh_refine_coregion(nullptr, nullptr, m, pick(in, nf), param(in));
      case 2: return pam_mesh_contract_region(m, pick(in, nf));
      case 3: return pam_mesh_contract_coregion(m, pick(in, nf));
      case 4: {
        const std::uint32_t id = pick(in, nv);
        double p[3];
        for (double& x : p) x = std::int16_t(in.u16()) / 1024.0;
        if (in.u8() == 255) p[1] = std::numeric_limits<double>::infinity();
        return pam_mesh_set_positions(m, &id, 1, p);
      }
      case 5: {
        double mat[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        const std::uint8_t shape = in.u8();
        for (int k = 0; k < 12; ++k)
          if (shape & 1) mat[k] += std::int8_t(in.u8()) / 64.0;
        if (shape == 2) mat[5] = 0;   // singular
        if (shape == 4) mat[15] = 2;  // not affine
        if (shape == 6) mat[3] = std::nan("");
        return pam_mesh_transform(m, mat);
      }
      case 6: kind = Kind::Undo; return pam_journal_undo(m);
      case 7: kind = Kind::Redo; return pam_journal_redo(m);
      case 8: kind = Kind::Other; return pam_journal_begin_group(m, "fuzz");
      case 9: kind = Kind::Other; return pam_journal_end_group(m);
      case 10: {
        // A rib path of one or two edges from a picked rib edge.
        std::uint32_t path[3];
        pick_edge(in, st, path[0], path[1]);
        size_t n = 2;
        if (in.u8() & 1) {
          for (size_t e = 0; e < st.kinds.size(); ++e) {
            const std::uint32_t u = st.edges[2 * e], w = st.edges[2 * e + 1];
            if (st.kinds[e] != PAM_EDGE_RIB) continue;
            if (u == path[1] && w != path[0]) {
              path[2] = w;
              n = 3;
              break;
            }
            if (w == path[1] && u != path[0]) {
              path[2] = u;
              n = 3;
              break;
            }
          }
        }
        return pam_mesh_incise(nullptr, m, path, n);
      }
      case 11: {
        size_t loops = 0, total = 0;
        must(pam_mesh_get_boundary_loops(nullptr, 0, nullptr, 0, &loops, &total, m),
             "boundary loops (query)");
        std::vector<std::uint32_t> sizes(loops), verts(total);
        must(pam_mesh_get_boundary_loops(sizes.data(), loops, verts.data(), total, &loops, &total,
                                         m),
             "boundary loops");
        std::uint32_t a = pick(in, nv), b = pick(in, nv);
        if (total >= 2 && (in.u8() & 3)) {
          const std::uint32_t i = in.u16() % std::uint32_t(sizes[0]);
          a = verts[i];
          b = verts[(i + 1) % sizes[0]];
          if (in.u8() == 0) std::swap(a, b);
        }
        return pam_mesh_cap_boundary(nullptr, m, a, b, nullptr);
      }
      case 12: {
        std::uint32_t a, b;
        pick_edge(in, st, a, b);
        return pam_mesh_remove_feature(nullptr, m, a, b);
      }
      case 13: {
        kind = Kind::Other;
        const std::uint8_t r = in.u8();
        return pam_journal_set_budget(m, r < 128 ? size_t(r) * 512 : size_t(256) << 20);
      }
      case 14: {
        pam_simplify_options o;
        pam_simplify_options_init(&o);
        o.max_removals = 1 + in.u8() % 4;
        return pam_mesh_simplify(nullptr, m, &o);
      }
      case 15:
        if (nf > 600) return PAM_OK;
        return pam_mesh_subdivide_polar(m, 1);
      case 16: kind = Kind::Other; return pam_journal_clear(m);
      default: {
        std::uint32_t a1, b1, a2, b2;
        pick_edge(in, st, a1, b1);
        pick_edge(in, st, a2, b2);
        return pam_mesh_stitch_boundaries(m, a1, b1, a2, b2, std::int8_t(in.u8()) % 8);
      }
    }
  }
};

void check_valid(const pam_mesh* m, const char* when) {
  pam_validate_options vo;
  pam_validate_options_init(&vo);
  vo.allow_rib_boundaries = 1;
  pam_violation v;
  pam_violation_init(&v);
  if (pam_mesh_validate(&v, m, &vo) != PAM_OK)
    fuzz_fail(std::string("not a PAM ") + when + ": " + pam_last_error_message());
}

// pam_journal_set_budget: the journal fits its budget, except that the
// newest undo step and the next redo step are never dropped (0 drops all).
void check_journal(const State& s, const char* when) {
  const pam_journal_info& j = s.journal;
  if (j.group_depth > 0) return;  // an open group's steps are one step to be
  if (j.budget_bytes == 0 && (j.undo_steps || j.redo_steps))
    fuzz_fail(std::string("a zero budget keeps steps ") + when);
  if (j.bytes > j.budget_bytes && (j.undo_steps > 1 || j.redo_steps > 1))
    fuzz_fail(std::string("journal holds ") + std::to_string(j.bytes) + " bytes in " +
              std::to_string(j.undo_steps) + " undo and " + std::to_string(j.redo_steps) +
              " redo steps over a budget of " + std::to_string(j.budget_bytes) + " " + when);
}

std::string journal_text(const State& s) {
  const pam_journal_info& j = s.journal;
  return std::to_string(j.undo_steps) + "/" + std::to_string(j.redo_steps) + "/" +
         std::to_string(j.bytes) + "/" + std::to_string(j.budget_bytes) + "/" +
         std::to_string(j.group_depth);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  Runner r{make_fixture(in)};
  State before = fuzz::state_of(r.m);
  for (int i = 0; i < 48 && !in.done(); ++i) {
    Kind kind;
    const pam_status s = r.step(in, before, kind);
    State after = fuzz::state_of(r.m);
    const std::string at = "after operation " + std::to_string(i) + " (opcode " +
                           std::to_string(r.last_op) + ", " + pam_status_name(s) + ": " +
                           pam_last_error_message() + ")";
    if (s != PAM_OK) {
      if (!*pam_last_error_message()) fuzz_fail("an error without a message " + at);
      if (!after.same_mesh(before)) fuzz_fail("a refused call changed the mesh " + at);
      if (!after.same_journal(before))
        fuzz_fail("a refused call changed the journal (undo/redo/bytes/budget/groups " +
                  journal_text(before) + " -> " + journal_text(after) + ") " + at);
      continue;
    }
    check_journal(after, at.c_str());
    if (kind == Kind::Other) {
      before = after;
      continue;
    }
    check_valid(r.m, at.c_str());
    const bool changed = !after.same_mesh(before) || !after.same_journal(before);
    if (kind == Kind::Edit && changed && after.journal.group_depth == 0 &&
        after.journal.undo_steps > 0) {
      // Undo must give back the state before the call, redo the state after.
      must(pam_journal_undo(r.m), ("undo " + at).c_str());
      const State undone = fuzz::state_of(r.m);
      check_valid(r.m, ("after undo " + at).c_str());
      // The newest step is never dropped by the budget, so it is this call's.
      if (!undone.same_mesh(before))
        fuzz_fail("undo did not restore the state before the call " + at);
      must(pam_journal_redo(r.m), ("redo " + at).c_str());
      const State redone = fuzz::state_of(r.m);
      if (!redone.same_mesh(after)) fuzz_fail("undo then redo is not exact " + at);
      // (While undone, a snapshot step may hold the larger mesh and the
      // budget may then drop older steps; with the same steps kept, the
      // counters must come back exactly.)
      const bool same_steps = redone.journal.undo_steps == after.journal.undo_steps &&
                              redone.journal.redo_steps == after.journal.redo_steps;
      if (same_steps && !redone.same_journal(after))
        fuzz_fail("undo then redo changed the journal counters (" +
                  std::to_string(after.journal.bytes) + " -> " +
                  std::to_string(redone.journal.bytes) + " bytes) " + at);
    }
    // Undo then redo may have dropped old steps: go on from what is there.
    before = fuzz::state_of(r.m);
  }
  pam_mesh_destroy(r.m);
  return 0;
}
