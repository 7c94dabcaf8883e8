// bench/bench_tips — how well the automatic constraints (§4: a pole on
// every protrusion) find the tips a rigger marks. For each model the
// default conversion (automatic field, default options) runs and every
// marked tip counts as found when a pole lies within 5 % of the bounding-box
// diagonal (recall); every pole counts as right when a marked tip lies
// within the same distance (precision). Models: the generated creature with
// 0..8 legs (its tips are known: head, tail, feet) and the shared meshes
// with the tips of tests/tips/shared_tips.txt (main limbs only: precision
// there is a lower bound, and recall an upper one). Prints per model and in
// total; the goal (recall >= 95 %, precision >= 90 % on a rigger's full
// marking, ears and tails included) needs marks not made yet.
// Usage: bench_tips [persistence]  (the automatic constraints' persistence;
// default: the library's)
#include "convert/conversion.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Score {
  std::size_t tips = 0, found = 0, poles = 0, right = 0;
};

Score score(const pam::TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& tips,
            double persistence) {
  pam::FieldChoice field;
  if (persistence > 0) field.automatic.persistence = persistence;
  pam::ConvertOptions o;
  o.report_distance = false;
  const pam::Conversion c = pam::run_conversion(mesh, field, o);
  const double diag =
      (mesh.positions.colwise().maxCoeff() - mesh.positions.colwise().minCoeff()).norm();
  std::vector<Eigen::Vector3d> poles;
  for (std::uint32_t v : c.result.pam.structure().poles) {
    const auto& p = c.result.pam.point(pam::VH(int(v)));
    poles.emplace_back(p[0], p[1], p[2]);
  }
  Score s;
  s.tips = tips.size();
  s.poles = poles.size();
  for (const auto& t : tips)
    for (const auto& p : poles)
      if ((p - t).norm() < 0.05 * diag) {
        ++s.found;
        break;
      }
  for (const auto& p : poles)
    for (const auto& t : tips)
      if ((p - t).norm() < 0.05 * diag) {
        ++s.right;
        break;
      }
  return s;
}

void print(const char* name, const Score& s) {
  std::printf(
      "%-34s tips %3zu found %3zu (recall %5.1f%%)  poles %3zu at a tip %3zu (precision %5.1f%%)\n",
      name, s.tips, s.found, s.tips ? 100.0 * s.found / s.tips : 0.0, s.poles, s.right,
      s.poles ? 100.0 * s.right / s.poles : 0.0);
}

void add(Score& total, const Score& s) {
  total.tips += s.tips, total.found += s.found, total.poles += s.poles, total.right += s.right;
}

}  // namespace

int main(int argc, char** argv) {
  const double persistence = argc >= 2 ? std::atof(argv[1]) : 0;
  Score creatures, shared;
  std::printf("generated creatures (resolution 64; tips: head, tail, feet)\n");
  for (std::uint32_t legs : {0u, 2u, 3u, 4u, 6u, 8u}) {
    pam::CreatureOptions co;
    co.legs = legs;
    const Score s = score(pam::make_creature(co), pam::creature_tips(co), persistence);
    print(("creature, " + std::to_string(legs) + " legs").c_str(), s);
    add(creatures, s);
  }
  print("creatures in all", creatures);

  const char* env = std::getenv("PAMESH_DATA");
  const std::filesystem::path data =
      env ? std::filesystem::path(env)
          : std::filesystem::path(PAMESH_SOURCE_DIR) / ".." / "shared" / "data";
  std::ifstream list(std::filesystem::path(PAMESH_SOURCE_DIR) / "tests" / "tips" /
                     "shared_tips.txt");
  std::map<std::string, std::vector<Eigen::Vector3d>> marked;
  for (std::string line; std::getline(list, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string file;
    Eigen::Vector3d p;
    if (in >> file >> p[0] >> p[1] >> p[2]) marked[file].push_back(p);
  }
  if (!std::filesystem::is_directory(data)) {
    std::printf("shared meshes skipped: %s not found\n", data.string().c_str());
  } else {
    std::printf("shared meshes (tips of tests/tips/shared_tips.txt: main limbs only)\n");
    for (const auto& [file, tips] : marked) {
      const std::filesystem::path path = data / file;
      if (!std::filesystem::exists(path)) {
        std::printf("%-34s skipped: not found\n", file.c_str());
        continue;
      }
      const Score s =
          score(pam::triangles_from_polygons(pam::read_polygons(path.string())), tips, persistence);
      print(file.c_str(), s);
      add(shared, s);
    }
    print("shared meshes in all", shared);
  }
  Score all = creatures;
  add(all, shared);
  print("everything", all);
  // The shared meshes' marks are the conversion tests' main limbs, which the
  // finder was tuned on; a rigger's full marking (ears, tails, snouts, toes,
  // short and close protrusions) is still to be made, so no verdict on the
  // goal (recall >= 95 %, precision >= 90 % on such marks) is printed.
  std::printf(
      "goal (recall >= 95%%, precision >= 90%% on a rigger's full marking): not measured; these "
      "marks "
      "cover the main limbs only\n");
  return 0;
}
