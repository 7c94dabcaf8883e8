// bench/bench_convert_quality — shading and fit of the default conversion
// (§4) on every mesh of the shared data folder: folded edges (the two faces'
// normals more than 120° apart) in the input and in the PAM, the worst
// quad's scaled Jacobian, the two-sided distance (max and RMS, % of the
// bounding-box diagonal), faces, levels and time.
// Goals (conversion issue, items 2 and 3): folded edges no more than the
// input's and at most 0.05 % of the PAM's edges where the input has none;
// maximum distance under 1 % of the diagonal.
// Usage: bench_convert_quality [name-part ...]  (only the meshes whose file
// name contains one of them; PAMESH_DATA overrides the data folder,
// PAMESH_BENCH_REPEAT=k times each conversion k times and keeps the best,
// PAMESH_BENCH_SAVE=folder writes each PAM there as <mesh>.obj,
// PAMESH_BENCH_FIT_ROUNDS, PAMESH_BENCH_FIT_TOLERANCE and PAMESH_BENCH_SLICES
// override those options,
// PAMESH_BENCH_FIELDS=folder converts with the field stored there as
// <mesh>.field (one value a line), storing the automatic one first if absent:
// comparisons then do not move with the tip finder)
#include "convert/conversion.h"
#include "convert/triangle_topology.h"
#include "io/mesh_files.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

std::filesystem::path data_folder() {
  const char* env = std::getenv("PAMESH_DATA");
  return env ? std::filesystem::path(env)
             : std::filesystem::path(PAMESH_SOURCE_DIR) / ".." / "shared" / "data";
}

bool is_mesh(const std::filesystem::path& p) {
  const std::string e = p.extension().string();
  return e == ".obj" || e == ".off" || e == ".ply" || e == ".stl";
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path data = data_folder();
  if (!std::filesystem::is_directory(data)) {
    std::printf("no data folder %s; nothing measured\n", data.string().c_str());
    return 0;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(data)) {
    if (!entry.is_regular_file() || !is_mesh(entry.path())) continue;
    const std::string name = entry.path().filename().string();
    bool wanted = argc < 2;
    for (int i = 1; i < argc; ++i) wanted = wanted || name.find(argv[i]) != std::string::npos;
    if (wanted) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  const int repeat = std::max(
      1, std::getenv("PAMESH_BENCH_REPEAT") ? std::atoi(std::getenv("PAMESH_BENCH_REPEAT")) : 1);
  const char* save = std::getenv("PAMESH_BENCH_SAVE");
  std::printf(
      "default conversion (automatic field, default options); folds: normals > 120 deg apart; "
      "distance two-sided, %% of the diagonal; time: best of %d\n",
      repeat);
  std::printf("%-34s %7s %8s %8s %8s %7s %8s %8s %8s %7s %7s %8s %8s  %s\n", "mesh", "tri in",
              "in fold", "in %", "out fold", "out %", "worst SJ", "max d %", "rms d %", "faces",
              "levels", "field s", "conv s", "goal");
  int met = 0, total = 0;
  for (const auto& path : files) {
    const std::string name = path.filename().string();
    pam::TriangleMesh t;
    try {
      t = pam::triangles_from_polygons(pam::read_polygons(path.string()));
    } catch (const std::exception& e) {
      std::printf("%-34s unreadable: %s\n", name.c_str(), e.what());
      continue;
    }
    pam::FieldChoice field;
    std::vector<double> values;
    if (const char* dir = std::getenv("PAMESH_BENCH_FIELDS")) {
      const std::filesystem::path fp =
          std::filesystem::path(dir) / (path.stem().string() + ".field");
      if (!std::filesystem::exists(fp)) {
        const Eigen::VectorXd f = pam::conversion_field(t, pam::analyse_triangles(t), field);
        std::ofstream out(fp);
        out.precision(17);
        for (Eigen::Index v = 0; v < f.size(); ++v) out << f[v] << "\n";
      }
      std::ifstream in(fp);
      for (double x; in >> x;) values.push_back(x);
      field.kind = pam::FieldKind::Given;
      field.values = values;
    }
    pam::Conversion best;
    double field_s = 1e30, conv_s = 1e30;
    bool failed = false;
    for (int run = 0; run < repeat && !failed; ++run) {
      try {
        pam::ConvertOptions o;
        if (const char* v = std::getenv("PAMESH_BENCH_FIT_ROUNDS"))
          o.fit_rounds = std::uint32_t(std::atoi(v));
        if (const char* v = std::getenv("PAMESH_BENCH_SLICES"))
          o.slices = std::uint32_t(std::atoi(v));
        if (const char* v = std::getenv("PAMESH_BENCH_FIT_TOLERANCE"))
          o.fit_tolerance = std::atof(v);
        pam::Conversion c = pam::run_conversion(t, field, o);
        field_s = std::min(field_s, c.field_seconds);
        conv_s = std::min(conv_s, c.result.report.seconds);
        if (run == 0) best = std::move(c);
      } catch (const std::exception& e) {
        std::printf("%-34s conversion failed: %s\n", name.c_str(), e.what());
        failed = true;
      }
    }
    if (failed) {
      ++total;
      continue;
    }
    const pam::ConvertReport& r = best.result.report;
    const pam::TriangleTopology topo = pam::analyse_triangles(best.input);
    const double in_edges = double(topo.n_edges());
    // The PAM is closed: E = (sum of face sizes) / 2.
    const double out_edges = double(r.quads * 4 + r.triangles * 3) / 2;
    const double in_pct = 100.0 * r.input_folded_edges / std::max(1.0, in_edges);
    const double out_pct = 100.0 * r.folded_edges / std::max(1.0, out_edges);
    const bool folds_ok =
        r.input_folded_edges > 0 ? r.folded_edges <= r.input_folded_edges : out_pct <= 0.05;
    const bool dist_ok = r.max_distance < 0.01;
    ++total;
    if (folds_ok && dist_ok) ++met;
    std::printf("%-34s %7u %8u %7.3f%% %8u %6.3f%% %8.3f %8.3f %8.4f %7u %7u %8.3f %8.3f  %s%s\n",
                name.c_str(), r.triangles_in, r.input_folded_edges, in_pct, r.folded_edges, out_pct,
                r.worst_scaled_jacobian, 100 * r.max_distance, 100 * r.rms_distance, r.faces,
                r.levels, field_s, conv_s, folds_ok ? "folds ok" : "FOLDS",
                dist_ok ? ", dist ok" : ", DIST");
    if (save)
      pam::save_mesh(best.result.pam,
                     (std::filesystem::path(save) / (path.stem().string() + ".obj")).string());
  }
  std::printf("goal met on %d of %d meshes\n", met, total);
  return 0;
}
