// bench/bench_tips — how well the automatic constraints (§4: a pole on
// every protrusion) find the tips a rigger marks. A marked tip counts as
// found when a tip (or a pole) lies within 5 % of the bounding-box diagonal
// (recall); a tip (or pole) counts as right when a marked tip lies within
// the same distance (precision). For every model, in the same run: the
// default finder (TipFinder::AverageGeodesic) and the earlier one
// (TipFinder::SingleExtremity), both on their own tips (roots included:
// each becomes a pole), with the time per model; then the poles of a
// default conversion (automatic field). Models: generated creatures with
// tips known by construction (head or snout, tail, legs, ears; stubby and
// close-together legs; a flat hump that must get none) and the shared
// meshes with the hand-marked tips of tests/tips/shared_tips.txt
// (`file vertex-id label`; pictures in tests/tips/pictures).
// Usage: bench_tips [smallest_protrusion] [--no-convert] [--dump FILE]
#include "convert/conversion.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Score {
  std::size_t tips = 0, found = 0, poles = 0, right = 0;
  double seconds = 0;
};

double diagonal(const pam::TriangleMesh& m) {
  return (m.positions.colwise().maxCoeff() - m.positions.colwise().minCoeff()).norm();
}

Score match(const std::vector<Eigen::Vector3d>& tips, const std::vector<Eigen::Vector3d>& poles,
            double diag) {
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

Score finder_score(const pam::TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& tips,
                   pam::AutoConstraintOptions o, std::vector<std::uint32_t>* ids = nullptr) {
  // The finder's own time: the topology is the conversion's anyway.
  const pam::TriangleTopology topology = pam::analyse_triangles(mesh);
  const auto start = std::chrono::steady_clock::now();
  const pam::Protrusions p = pam::find_protrusions(mesh, topology, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<Eigen::Vector3d> found;
  for (std::uint32_t v : p.roots) found.push_back(mesh.positions.row(v).transpose());
  for (std::uint32_t v : p.tips) found.push_back(mesh.positions.row(v).transpose());
  if (ids) {
    *ids = p.roots;
    ids->insert(ids->end(), p.tips.begin(), p.tips.end());
  }
  Score s = match(tips, found, diagonal(mesh));
  s.seconds = seconds;
  return s;
}

Score pole_score(const pam::TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& tips,
                 pam::AutoConstraintOptions a) {
  pam::FieldChoice field;
  field.automatic = a;
  pam::ConvertOptions o;
  o.report_distance = false;
  const auto start = std::chrono::steady_clock::now();
  const pam::Conversion c = pam::run_conversion(mesh, field, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<Eigen::Vector3d> poles;
  for (std::uint32_t v : c.result.pam.structure().poles) {
    const auto& p = c.result.pam.point(pam::VH(int(v)));
    poles.emplace_back(p[0], p[1], p[2]);
  }
  Score s = match(tips, poles, diagonal(mesh));
  s.seconds = seconds;
  return s;
}

void add(Score& total, const Score& s) {
  total.tips += s.tips, total.found += s.found, total.poles += s.poles, total.right += s.right,
      total.seconds += s.seconds;
}

double pct(std::size_t a, std::size_t b) {
  return b ? 100.0 * double(a) / double(b) : 0.0;
}

struct Totals {
  Score now, old, poles;
};

void row(const std::string& name, const Score& now, const Score& old, const Score* poles) {
  std::printf("%-31s %3zu | %5.1f %5.1f %3zu %7.1f | %5.1f %5.1f %3zu %7.1f", name.c_str(),
              now.tips, pct(now.found, now.tips), pct(now.right, now.poles), now.poles,
              1e3 * now.seconds, pct(old.found, old.tips), pct(old.right, old.poles), old.poles,
              1e3 * old.seconds);
  if (poles)
    std::printf(" | %5.1f %5.1f %3zu", pct(poles->found, poles->tips),
                pct(poles->right, poles->poles), poles->poles);
  std::printf("\n");
}

void header(const char* what) {
  std::printf("\n%s\n%-31s %3s | %-26s | %-26s | %s\n", what, "model", "tip",
              "default: rec% prec% n  ms", "earlier: rec% prec% n  ms",
              "poles after conversion: rec% prec% n");
}

// --dump: the default finder's tips of the shared meshes, in the marks' format
// (render_marks.py --found draws them beside the marks).
std::FILE* dump = nullptr;

void evaluate(const std::string& name, const pam::TriangleMesh& mesh,
              const std::vector<Eigen::Vector3d>& tips, double smallest, bool convert, Totals& t,
              const char* file = nullptr) {
  pam::AutoConstraintOptions now, old;
  if (smallest > 0) now.smallest_protrusion = smallest;
  old.finder = pam::TipFinder::SingleExtremity;
  std::vector<std::uint32_t> ids;
  const Score a = finder_score(mesh, tips, now, &ids), b = finder_score(mesh, tips, old);
  if (dump && file)
    for (std::size_t i = 0; i < ids.size(); ++i)
      std::fprintf(dump, "%s %u %s%zu\n", file, ids[i], i ? "tip" : "root", i);
  add(t.now, a);
  add(t.old, b);
  if (!convert) {
    row(name, a, b, nullptr);
    return;
  }
  Score c;
  try {
    c = pole_score(mesh, tips, now);
  } catch (const std::exception& e) {
    c.tips = tips.size();
    std::printf("  (%s: conversion failed: %s)\n", name.c_str(), e.what());
  }
  add(t.poles, c);
  row(name, a, b, &c);
}

}  // namespace

int main(int argc, char** argv) {
  double smallest = 0;
  bool convert = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-convert") == 0)
      convert = false;
    else if (std::strcmp(argv[i], "--dump") == 0 && i + 1 < argc)
      dump = std::fopen(argv[++i], "w");
    else
      smallest = std::atof(argv[i]);
  }
  Totals creatures, shared;
  header("generated creatures (resolution 64; tips known by construction)");
  struct Variant {
    const char* name;
    std::uint32_t legs;
    pam::CreatureFeatures f;
  };
  const std::vector<Variant> variants = {
      {"0 legs", 0, {}},
      {"2 legs", 2, {}},
      {"3 legs", 3, {}},
      {"4 legs", 4, {}},
      {"6 legs", 6, {}},
      {"8 legs", 8, {}},
      {"4 legs, ears", 4, {true, false, false, false, false}},
      {"4 legs, snout, ears", 4, {true, true, false, false, false}},
      {"4 stubby legs", 4, {false, false, true, false, false}},
      {"4 close legs", 4, {false, false, false, true, false}},
      {"6 close legs, ears", 6, {true, false, false, true, false}},
      {"4 legs, flat hump", 4, {false, false, false, false, true}},
      {"4 stubby, snout, ears, hump", 4, {true, true, true, false, true}},
  };
  std::size_t bump_tips = 0, bumps = 0;
  for (const Variant& v : variants) {
    pam::CreatureOptions co;
    co.legs = v.legs;
    const pam::TriangleMesh mesh = pam::make_creature(co, v.f);
    evaluate(std::string("creature, ") + v.name, mesh, pam::creature_tips(co, v.f), smallest,
             convert, creatures);
    if (v.f.flat_bump) {
      ++bumps;
      pam::AutoConstraintOptions now;
      if (smallest > 0) now.smallest_protrusion = smallest;
      const pam::Protrusions p = pam::find_protrusions(mesh, pam::analyse_triangles(mesh), now);
      std::vector<std::uint32_t> all = p.tips;
      all.insert(all.end(), p.roots.begin(), p.roots.end());
      for (std::uint32_t t : all)
        bump_tips += (mesh.positions.row(t).transpose() - pam::creature_bump_top()).norm() <
                     0.05 * diagonal(mesh);
    }
  }
  row("creatures in all", creatures.now, creatures.old, convert ? &creatures.poles : nullptr);
  std::printf("flat humps with a default tip on them: %zu of %zu\n", bump_tips, bumps);

  const char* env = std::getenv("PAMESH_DATA");
  const std::filesystem::path data =
      env ? std::filesystem::path(env)
          : std::filesystem::path(PAMESH_SOURCE_DIR) / ".." / "shared" / "data";
  std::ifstream list(std::filesystem::path(PAMESH_SOURCE_DIR) / "tests" / "tips" /
                     "shared_tips.txt");
  std::map<std::string, std::vector<std::uint32_t>> marked;
  for (std::string line; std::getline(list, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string file;
    std::uint32_t v;
    if (in >> file >> v) marked[file].push_back(v);
  }
  if (!std::filesystem::is_directory(data)) {
    std::printf("shared meshes skipped: %s not found\n", data.string().c_str());
  } else {
    header("shared meshes (hand-marked tips of tests/tips/shared_tips.txt)");
    for (const auto& [file, ids] : marked) {
      const std::filesystem::path path = data / file;
      if (!std::filesystem::exists(path)) {
        std::printf("%-31s skipped: not found\n", file.c_str());
        continue;
      }
      const pam::TriangleMesh mesh =
          pam::triangles_from_polygons(pam::read_polygons(path.string()));
      std::vector<Eigen::Vector3d> tips;
      for (std::uint32_t v : ids) tips.push_back(mesh.positions.row(v).transpose());
      evaluate(file, mesh, tips, smallest, convert, shared, file.c_str());
    }
    row("shared meshes in all", shared.now, shared.old, convert ? &shared.poles : nullptr);
  }
  Totals all = creatures;
  add(all.now, shared.now), add(all.old, shared.old), add(all.poles, shared.poles);
  row("everything", all.now, all.old, convert ? &all.poles : nullptr);
  if (dump) std::fclose(dump);
  // Issue 16's goal holds for each set on its own: the creatures' 100 %
  // must not make up for the shared meshes.
  auto met = [](const Score& s) {
    return pct(s.found, s.tips) >= 95 && pct(s.right, s.poles) >= 90 ? "met" : "NOT met";
  };
  std::printf(
      "goal (default finder: recall >= 95%%, precision >= 90%%): creatures %s, shared "
      "meshes %s\n",
      met(creatures.now), shared.now.tips ? met(shared.now) : "not measured");
  return 0;
}
