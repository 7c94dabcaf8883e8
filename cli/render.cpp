// pamesh render — a PNG picture of a PAM: faces coloured by region, the
// line skeleton drawn over them and the poles marked, drawn with cairo
// (headless, into an image surface). A triangle mesh that is not a PAM is
// converted first (§4, the library's default options).
#include "commands.h"
#include "common.h"
#include "files.h"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

namespace pamesh::cli {

namespace {

// The picture's size and view when the command line does not say (the
// tool's own choices: no library call takes them).
constexpr std::uint32_t kWidth = 800;
constexpr std::uint32_t kHeight = 600;
constexpr double kElevation = 20;
constexpr double kAzimuth = -60;

using Rgb = std::array<double, 3>;

Rgb hsv(double h, double s, double v) {
  const double h6 = (h - std::floor(h)) * 6.0;
  const int sector = static_cast<int>(h6) % 6;
  const double f = h6 - std::floor(h6);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (sector) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

// The glTF export's and Mesh.render's region colours: hue 0.13 + r/phi,
// polar caps paler.
Rgb region_rgb(std::uint32_t region, bool polar) {
  constexpr double kInversePhi = 0.6180339887498949;
  return hsv(std::fmod(0.13 + kInversePhi * region, 1.0), polar ? 0.35 : 0.75, polar ? 1.0 : 0.85);
}

using Vec = std::array<double, 3>;
Vec sub(const Vec& a, const Vec& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec unit(const Vec& a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? Vec{a[0] / n, a[1] / n, a[2] / n} : Vec{0, 0, 0};
}

class Render final : public Command {
 public:
  CommandSpec spec() override {
    return {
        .name = "render",
        .summary = "draw a PAM as a PNG: regions coloured, skeleton drawn, poles marked",
        .positionals = {{.name = "FILE"},
                        {.name = "OUTPUT", .extensions = {".png"}, .output = true}},
        .description =
            "Read a mesh file (OBJ, PLY or OFF) and write a PNG picture of it: faces coloured by "
            "region (polar caps paler), shaded by a headlight, the line skeleton in black with "
            "white nodes, the poles facing the viewer as red dots; orthographic, --up axis up, "
            "seen from --elevation and --azimuth. A file that is not a PAM (an ordinary closed "
            "triangle "
            "mesh) is converted first with the library's default options, as `pamesh convert` "
            "would. Drawn with cairo; no display is needed.",
        .options = {
            count({.name = "--width",
                   .metavar = "PX",
                   .help = "picture width",
                   .noun = "pixel count",
                   .min = 16,
                   .max = 8192},
                  width_),
            count({.name = "--height",
                   .metavar = "PX",
                   .help = "picture height",
                   .noun = "pixel count",
                   .min = 16,
                   .max = 8192},
                  height_),
            real({.name = "--elevation",
                  .metavar = "DEG",
                  .help = "view elevation above the xy plane",
                  .noun = "angle",
                  .min = -90,
                  .max = 90,
                  .unit = "degrees"},
                 elevation_),
            real({.name = "--azimuth",
                  .metavar = "DEG",
                  .help = "view azimuth about z",
                  .noun = "angle",
                  .min = -360,
                  .max = 360,
                  .unit = "degrees"},
                 azimuth_),
            choice({.name = "--up",
                    .metavar = "AXIS",
                    .help = "the axis that points up in the picture (many scanned models use y)"},
                   up_, {{"x", 0}, {"y", 1}, {"z", 2}}),
            flag({.name = "--no-skeleton", .help = "do not draw the line skeleton"}, skeleton_, 0),
            flag({.name = "--no-poles", .help = "do not mark the poles"}, poles_, 0),
        }};
  }

  int run(const Arguments& a) override {
    const std::string& file = a.positional[0];
    const std::string& output = a.positional[1];
    MeshPtr mesh = open(file);
    if (!mesh) return kExitFailure;
    std::vector<double> positions;
    std::vector<std::uint32_t> sizes, indices, regions, arcs, poles;
    std::vector<std::uint8_t> region_kinds, node_kinds;
    std::vector<double> nodes;
    const pam_mesh* m = mesh.get();
    if (!read_positions(m, positions)) return kExitFailure;
    {
      std::size_t faces = 0, corners = 0;
      pam_status st = pam_mesh_get_faces(nullptr, 0, nullptr, 0, &faces, &corners, m);
      if (st == PAM_OK) {
        sizes.resize(faces);
        indices.resize(corners);
        st = pam_mesh_get_faces(sizes.data(), faces, indices.data(), corners, &faces, &corners, m);
      }
      if (st != PAM_OK) {
        print_error("cannot read the faces", st);
        return kExitFailure;
      }
    }
    auto call = [m](auto get) {
      return [m, get](auto out, std::size_t cap, std::size_t* n) { return get(out, cap, n, m); };
    };
    if (!fetch(regions, 1, call(pam_mesh_get_face_regions), "face regions") ||
        !fetch(region_kinds, 1, call(pam_mesh_get_region_kinds), "region kinds") ||
        !fetch(arcs, 2, call(pam_skeleton_get_arcs), "skeleton arcs") ||
        !fetch(poles, 1, call(pam_mesh_get_poles), "poles"))
      return kExitFailure;
    {
      std::size_t count = 0;
      pam_status st = pam_skeleton_get_nodes(nullptr, nullptr, 0, &count, m);
      if (st == PAM_OK) {
        nodes.resize(3 * count);
        node_kinds.resize(count);
        st = pam_skeleton_get_nodes(nodes.data(), node_kinds.data(), count, &count, m);
      }
      if (st != PAM_OK) {
        print_error("cannot read the skeleton", st);
        return kExitFailure;
      }
    }
    if (!draw(output, positions, sizes, indices, regions, region_kinds, nodes, arcs, poles))
      return kExitFailure;
    std::printf("rendered %s (%zu faces, %zu regions, %zu skeleton nodes) to %s (%ux%u)\n",
                file.c_str(), sizes.size(), region_kinds.size(), node_kinds.size(), output.c_str(),
                width_, height_);
    return kExitOk;
  }

 private:
  // The PAM in `file`, or the conversion of a triangle mesh that is not one.
  MeshPtr open(const std::string& file) {
    pam_mesh* raw = nullptr;
    pam_violation violation;
    pam_violation_init(&violation);
    pam_status st = pam_mesh_create_from_file(&raw, &violation, file.c_str(), nullptr);
    if (st == PAM_OK) return MeshPtr(raw);
    if (st != PAM_ERR_NOT_PAM && st != PAM_ERR_AMBIGUOUS_LABELLING) {
      print_error("cannot read " + file, st);
      return nullptr;
    }
    std::printf("%s is not a PAM: converting it (§4, default options)\n", file.c_str());
    pam_convert_options options;
    pam_convert_options_init(&options);
    pam_convert_report report;
    report.struct_size = sizeof report;
    st = pam_convert_run_file(&raw, &report, file.c_str(), &options);
    if (st != PAM_OK) {
      print_error("cannot convert " + file, st);
      return nullptr;
    }
    return MeshPtr(raw);
  }

  bool draw(const std::string& output, const std::vector<double>& positions,
            const std::vector<std::uint32_t>& sizes, const std::vector<std::uint32_t>& indices,
            const std::vector<std::uint32_t>& regions,
            const std::vector<std::uint8_t>& region_kinds, const std::vector<double>& nodes,
            const std::vector<std::uint32_t>& arcs, const std::vector<std::uint32_t>& poles) const {
    const std::size_t nv = positions.size() / 3;
    auto point = [&](std::size_t v) {
      return Vec{positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]};
    };
    // Orthographic view: `toward` points at the viewer; axis up_ is up and
    // the azimuth turns about it from the axis after it (z up: from x).
    const int ua = up_, aa = (up_ + 1) % 3, ba = (up_ + 2) % 3;
    const double e = elevation_ * M_PI / 180, az = azimuth_ * M_PI / 180;
    Vec toward{0, 0, 0}, u_axis{0, 0, 0}, b_axis{0, 0, 0};
    toward[aa] = std::cos(e) * std::cos(az);
    toward[ba] = std::cos(e) * std::sin(az);
    toward[ua] = std::sin(e);
    u_axis[ua] = 1;
    b_axis[ba] = 1;
    const Vec up_hint = std::abs(toward[ua]) < 0.999 ? u_axis : b_axis;
    const Vec right = unit(cross(up_hint, toward));
    const Vec up = cross(toward, right);
    Vec lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t v = 0; v < nv; ++v)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], positions[3 * v + k]);
        hi[k] = std::max(hi[k], positions[3 * v + k]);
      }
    const Vec centre{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    std::vector<double> sx(nv), sy(nv), depth(nv);
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (std::size_t v = 0; v < nv; ++v) {
      const Vec r = sub(point(v), centre);
      sx[v] = dot(r, right);
      sy[v] = dot(r, up);
      depth[v] = dot(r, toward);
      x0 = std::min(x0, sx[v]), x1 = std::max(x1, sx[v]);
      y0 = std::min(y0, sy[v]), y1 = std::max(y1, sy[v]);
    }
    const double span = std::max(x1 - x0, y1 - y0) * 1.1 + 1e-12;
    const double scale = std::min(width_, height_) / span;
    auto px = [&](double x) { return width_ / 2.0 + scale * (x - (x0 + x1) / 2); };
    auto py = [&](double y) { return height_ / 2.0 - scale * (y - (y0 + y1) / 2); };

    // Faces facing the viewer, back to front (painter's algorithm).
    const std::size_t nf = sizes.size();
    std::vector<std::size_t> start(nf + 1, 0);
    for (std::size_t f = 0; f < nf; ++f) start[f + 1] = start[f] + sizes[f];
    std::vector<double> facing(nf), face_depth(nf);
    std::vector<std::size_t> order;
    std::vector<double> vertex_facing(nv, 0.0);
    for (std::size_t f = 0; f < nf; ++f) {
      Vec n{0, 0, 0}, sum{0, 0, 0};
      const std::size_t k = sizes[f];
      for (std::size_t i = 0; i < k; ++i) {
        const Vec p = point(indices[start[f] + i]), q = point(indices[start[f] + (i + 1) % k]);
        const Vec c = cross(p, q);
        for (int d = 0; d < 3; ++d) n[d] += c[d], sum[d] += p[d];
      }
      facing[f] = dot(unit(n), toward);
      face_depth[f] = dot(sub(Vec{sum[0] / k, sum[1] / k, sum[2] / k}, centre), toward);
      for (std::size_t i = 0; i < k; ++i) vertex_facing[indices[start[f] + i]] += facing[f];
      if (facing[f] > 0) order.push_back(f);
    }
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return face_depth[a] < face_depth[b]; });

    cairo_surface_t* surface =
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, int(width_), int(height_));
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 0.95, 0.95, 0.95);
    cairo_paint(cr);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_width(cr, 0.6);
    for (const std::size_t f : order) {
      const Rgb c = region_rgb(regions[f], region_kinds[regions[f]] == PAM_REGION_POLAR);
      const double shade = 0.35 + 0.65 * std::clamp(facing[f], 0.0, 1.0);
      cairo_new_path(cr);
      for (std::size_t i = 0; i < sizes[f]; ++i) {
        const std::uint32_t v = indices[start[f] + i];
        cairo_line_to(cr, px(sx[v]), py(sy[v]));
      }
      cairo_close_path(cr);
      cairo_set_source_rgb(cr, c[0] * shade, c[1] * shade, c[2] * shade);
      cairo_fill_preserve(cr);  // the stroke closes hairline gaps between faces
      cairo_stroke(cr);
    }
    auto node_xy = [&](std::size_t n, double& x, double& y) {
      const Vec r = sub(Vec{nodes[3 * n], nodes[3 * n + 1], nodes[3 * n + 2]}, centre);
      x = px(dot(r, right));
      y = py(dot(r, up));
    };
    if (skeleton_) {
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 2.0);
      for (std::size_t i = 0; i + 1 < arcs.size(); i += 2) {
        double xa, ya, xb, yb;
        node_xy(arcs[i], xa, ya);
        node_xy(arcs[i + 1], xb, yb);
        cairo_move_to(cr, xa, ya);
        cairo_line_to(cr, xb, yb);
      }
      cairo_stroke(cr);
      cairo_set_line_width(cr, 0.8);
      for (std::size_t n = 0; n < nodes.size() / 3; ++n) {
        double x, y;
        node_xy(n, x, y);
        cairo_new_sub_path(cr);
        cairo_arc(cr, x, y, 2.2, 0, 2 * M_PI);
      }
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_stroke(cr);
    }
    if (poles_) {
      for (const std::uint32_t p : poles) {
        if (vertex_facing[p] <= 0) continue;
        cairo_new_sub_path(cr);
        cairo_arc(cr, px(sx[p]), py(sy[p]), 4.5, 0, 2 * M_PI);
      }
      cairo_set_source_rgb(cr, 0.84, 0.15, 0.16);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
    }
    cairo_destroy(cr);
    // Written beside the target and renamed, as every output of the tool.
    const std::string partial = output + ".partial";
    const cairo_status_t written = cairo_surface_write_to_png(surface, partial.c_str());
    cairo_surface_destroy(surface);
    if (written != CAIRO_STATUS_SUCCESS || std::rename(partial.c_str(), output.c_str()) != 0) {
      std::remove(partial.c_str());
      std::fprintf(stderr, "pamesh: render: cannot write '%s': %s\n", output.c_str(),
                   written != CAIRO_STATUS_SUCCESS ? cairo_status_to_string(written)
                                                   : "the file could not be renamed into place");
      return false;
    }
    return true;
  }

  std::uint32_t width_ = kWidth, height_ = kHeight;
  double elevation_ = kElevation, azimuth_ = kAzimuth;
  int skeleton_ = 1, poles_ = 1, up_ = 2;
};

}  // namespace

std::unique_ptr<Command> make_render_command() {
  return std::make_unique<Render>();
}

}  // namespace pamesh::cli
