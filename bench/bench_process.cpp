// bench/bench_process — the auxiliary methods of §5 on the converted
// armadillo (about 30k faces at 150 slices): refit, polar subdivision, pole
// quadrangulation, Catmull-Clark (ours vs calling OpenSubdiv directly in the
// same run),
// simplification to half the faces, and rigging (S, A, weights). The paper
// gives no figures; the bar is interactive: each under 0.5 s on one core,
// Catmull-Clark within 2x of OpenSubdiv called directly.
// Reads ../shared/data (or $PAMESH_DATA); without it, uses the built-in creature.
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"
#include "process/catmull_clark.h"
#include "process/polar_subdivision.h"
#include "process/pole_quadrangulation.h"
#include "process/refit.h"
#include "process/simplify.h"
#include "rig/animation_skeleton.h"
#include "rig/skin_weights.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>

namespace {

using clock_type = std::chrono::steady_clock;

double best_of(int runs, const std::function<void()>& f) {
  double best = 1e30;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = clock_type::now();
    f();
    best = std::min(best, std::chrono::duration<double>(clock_type::now() - t0).count());
  }
  return best;
}

struct P {
  double x[3];
  void Clear(void* = nullptr) { x[0] = x[1] = x[2] = 0; }
  void AddWithWeight(const P& p, double w) {
    for (int k = 0; k < 3; ++k) x[k] += w * p.x[k];
  }
};

// OpenSubdiv called directly: the same uniform refinement and limit.
void opensubdiv_direct(const pam::PolygonArrays& a, int levels) {
  namespace osd = OpenSubdiv::OPENSUBDIV_VERSION;
  std::vector<int> sizes(a.sizes.begin(), a.sizes.end()), idx(a.indices.begin(), a.indices.end());
  osd::Far::TopologyDescriptor d;
  d.numVertices = int(a.positions.size() / 3);
  d.numFaces = int(sizes.size());
  d.numVertsPerFace = sizes.data();
  d.vertIndicesPerFace = idx.data();
  using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  std::unique_ptr<osd::Far::TopologyRefiner> r(Factory::Create(d, Factory::Options(osd::Sdc::SCHEME_CATMARK)));
  osd::Far::TopologyRefiner::UniformOptions u(levels);
  u.fullTopologyInLastLevel = true;
  r->RefineUniform(u);
  std::vector<P> v(std::size_t(r->GetNumVerticesTotal()));
  for (std::size_t i = 0; i < a.positions.size() / 3; ++i)
    for (int k = 0; k < 3; ++k) v[i].x[k] = a.positions[3 * i + std::size_t(k)];
  osd::Far::PrimvarRefinerReal<double> pr(*r);
  P* src = v.data();
  for (int l = 1; l <= levels; ++l) {
    P* dst = src + r->GetLevel(l - 1).GetNumVertices();
    pr.Interpolate(l, src, dst);
    src = dst;
  }
  std::vector<P> limit(static_cast<std::size_t>(r->GetLevel(levels).GetNumVertices()));
  pr.Limit(src, limit);
}

}  // namespace

int main() {
  const char* env = std::getenv("PAMESH_DATA");
  const std::filesystem::path data =
      env ? std::filesystem::path(env) : std::filesystem::path(PAMESH_SOURCE_DIR) / ".." / "shared" / "data";
  const std::filesystem::path file = data / "armadillo_29170_odedstein.obj";
  const bool have = std::filesystem::exists(file);
  const pam::TriangleMesh src =
      have ? pam::triangles_from_polygons(pam::read_polygons(file.string())) : pam::make_creature({4, 96});
  const Eigen::VectorXd f =
      pam::harmonic_field(src, pam::automatic_constraints(pam::find_protrusions(src, pam::analyse_triangles(src))));
  pam::ConvertOptions co;
  co.slices = 150;
  co.report_distance = false;
  const pam::Mesh pam = pam::convert_to_pam(src, f, co).pam;
  std::printf("%s: %zu triangles in, PAM of %zu faces\n", have ? "armadillo" : "creature (shared data absent)",
              std::size_t(src.triangles.rows()), pam.n_faces());
  bool ok = true;
  auto row = [&](const char* name, double s) {
    std::printf("%-34s %9.4f s%s\n", name, s, s < 0.5 ? "" : "  (over 0.5 s)");
    ok = ok && s < 0.5;
  };
  row("refit (5 relax + 4 normal fit)", best_of(3, [&] {
        pam::Mesh m = pam;
        pam::refit(m, src);
      }));
  row("polar subdivision (1 level)", best_of(3, [&] { pam::polar_subdivide(pam); }));
  row("pole quadrangulation", best_of(3, [&] { pam::quadrangulate_poles(pam); }));
  pam::PolygonArrays arrays;
  arrays.positions = pam::flat_positions(pam);
  pam::face_arrays(pam, arrays.sizes, arrays.indices);
  const double ours = best_of(3, [&] { pam::catmull_clark(arrays, 1); });
  const double direct = best_of(3, [&] { opensubdiv_direct(arrays, 1); });
  row("Catmull-Clark + limit (pamesh)", ours);
  std::printf("%-34s %9.4f s   ratio %.2f (goal <= 2)\n", "Catmull-Clark + limit (OpenSubdiv)", direct, ours / direct);
  ok = ok && ours <= 2 * direct;
  row("simplify to half the faces", best_of(3, [&] {
        pam::Mesh m = pam;
        pam::SimplifyOptions so;
        so.target_faces = std::uint32_t(pam.n_faces() / 2);
        pam::simplify(m, nullptr, so);
      }));
  row("rig: S, A and skin weights", best_of(3, [&] {
        const pam::JointHierarchy S = pam::joint_hierarchy(pam, pam::skeleton_centre_vertex(pam));
        const pam::AnimationSkeleton A = pam::animation_skeleton(S);
        pam::skin_weights(pam, S, A);
      }));
  std::printf("goal %s: each under 0.5 s, Catmull-Clark within 2x of OpenSubdiv\n", ok ? "met" : "NOT met");
  return ok ? 0 : 1;
}
