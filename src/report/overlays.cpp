// Curve sets, the checker texture and extra panel sections of the HTML report: validation and metadata.
#include "report/overlays.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "homap/error.h"

namespace homap {

CheckerPattern checker_pattern(const MatrixX3d& reference, int cells) {
  if (reference.rows() == 0) throw InputError("checker pattern: the reference has no points");
  if (cells < 1) throw InputError(fmt::format("checker pattern: {} cells, expected at least 1", cells));
  CheckerPattern p;
  p.low = reference.colwise().minCoeff().transpose();
  p.high = reference.colwise().maxCoeff().transpose();
  const double extent = (p.high - p.low).maxCoeff();
  p.cell = extent > 0 ? extent / cells : 1;
  return p;
}

std::array<unsigned char, 3> checker_color(const CheckerPattern& pattern, const Eigen::Vector3d& p) {
  int parity = 0;
  std::array<unsigned char, 3> rgb{};
  for (int c = 0; c < 3; ++c) {
    const double span = pattern.high[c] - pattern.low[c];
    const double t = span > 0 ? std::clamp((p[c] - pattern.low[c]) / span, 0.0, 1.0) : 0.5;
    parity += int(std::floor((p[c] - pattern.low[c]) / pattern.cell));
    rgb[c] = (unsigned char)std::lround(255 * (0.25 + 0.7 * t));
  }
  if (parity & 1)
    for (auto& x : rgb) x = (unsigned char)std::lround(0.45 * x);
  return rgb;
}

namespace report_detail {
namespace {

using nlohmann::json;

void check_point(const Surface& s, const SurfacePoint& p, const std::string& what) {
  if (p.face < 0 || p.face >= s.num_faces())
    throw InputError(fmt::format("{}: face {} out of range ({} has {} faces)", what, p.face, s.source(),
                                 s.num_faces()));
  double u = p.u, v = p.v;
  if (!clamp_barycentric(u, v))
    throw InputError(fmt::format("{}: barycentric coordinates ({}, {}) lie outside face {}", what, p.u, p.v,
                                 p.face));
}

void validate_curve_side(const ReportCurves& set, const ReportCurveSide& side, const Surface& s,
                         const std::string& what) {
  if (!side.colors.empty() && side.colors.size() != side.curves.size())
    throw InputError(fmt::format("{}: {} colors for {} curves", what, side.colors.size(), side.curves.size()));
  for (std::size_t k = 0; k < side.colors.size(); ++k)
    if (side.colors[k] < 0 || side.colors[k] >= 1000)
      throw InputError(fmt::format("{}: curve {} has color {}, expected a palette index 0..999", what, k,
                                   side.colors[k]));
  const std::size_t least = set.closed ? 3 : 2;
  for (std::size_t k = 0; k < side.curves.size(); ++k) {
    if (side.curves[k].size() < least)
      throw InputError(fmt::format("{}: curve {} has {} points, a{} curve needs at least {}", what, k,
                                   side.curves[k].size(), set.closed ? " closed" : "n open", least));
    for (std::size_t i = 0; i < side.curves[k].size(); ++i)
      check_point(s, side.curves[k][i], fmt::format("{}: curve {} point {}", what, k, i));
  }
  for (std::size_t i = 0; i < side.marks.size(); ++i)
    check_point(s, side.marks[i], fmt::format("{}: mark {}", what, i));
}

bool empty(const ReportCurveSide& side) { return side.curves.empty() && side.marks.empty(); }

/// Area-weighted vertex normals (unit; zero at a vertex whose faces all have zero area).
MatrixX3d vertex_normals(const Surface& s) {
  MatrixX3d n = MatrixX3d::Zero(s.num_vertices(), 3);
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d w = 2 * s.face_area(f) * s.face_normal(f);
    for (int k = 0; k < 3; ++k) n.row(s.F()(f, k)) += w.transpose();
  }
  for (Index v = 0; v < n.rows(); ++v)
    if (n.row(v).norm() > 0) n.row(v).normalize();
  return n;
}

json points_blob(const std::vector<Eigen::Vector3d>& points, Blobs& blobs) {
  std::vector<float> values;
  values.reserve(3 * points.size());
  for (const auto& p : points)
    for (int c = 0; c < 3; ++c) values.push_back(float(p[c]));
  return blobs.add(std::move(values), "f32");
}

json curve_side_meta(const ReportCurveSide& side, const Surface& s, const MatrixX3d& normals, Blobs& blobs) {
  if (empty(side)) return nullptr;
  std::vector<Eigen::Vector3d> points, directions;
  json lengths = json::array(), colors = json::array();
  for (std::size_t k = 0; k < side.curves.size(); ++k) {
    for (const SurfacePoint& p : side.curves[k]) {
      points.push_back(point_position(s, p));
      const Eigen::Vector3i f = s.F().row(p.face).transpose();
      Eigen::Vector3d n =
          ((1 - p.u - p.v) * normals.row(f[0]) + p.u * normals.row(f[1]) + p.v * normals.row(f[2])).transpose();
      if (n.norm() > 0) n.normalize();
      directions.push_back(n);
    }
    lengths.push_back(side.curves[k].size());
    colors.push_back(side.colors.empty() ? int(k) : side.colors[k]);
  }
  std::vector<Eigen::Vector3d> marks;
  for (const SurfacePoint& p : side.marks) marks.push_back(point_position(s, p));
  return {{"points", points.empty() ? json(nullptr) : points_blob(points, blobs)},
          {"normals", points.empty() ? json(nullptr) : points_blob(directions, blobs)},
          {"lengths", lengths},
          {"colors", colors},
          {"marks", marks.empty() ? json(nullptr) : points_blob(marks, blobs)},
          {"mark_count", marks.size()}};
}

json texture_side_meta(const MatrixX3d& coords, Blobs& blobs) {
  if (coords.rows() == 0) return nullptr;
  std::vector<float> values(std::size_t(coords.rows()) * 3);
  for (Index v = 0; v < coords.rows(); ++v)
    for (int c = 0; c < 3; ++c) values[3 * std::size_t(v) + c] = float(coords(v, c));
  return blobs.add(std::move(values), "f32");
}

}  // namespace

void validate_overlays(const ReportInputs& in) {
  for (std::size_t j = 0; j < in.curves.size(); ++j) {
    const ReportCurves& set = in.curves[j];
    const std::string what = fmt::format("report: curve set {}{}", j, set.name.empty() ? "" : " (" + set.name + ")");
    if (set.name.empty()) throw InputError(what + " has no name");
    if (empty(set.a) && empty(set.b)) throw InputError(what + " has curves and marks on neither side");
    validate_curve_side(set, set.a, *in.a, what + " on A");
    validate_curve_side(set, set.b, *in.b, what + " on B");
  }
  const ReportTexture& t = in.texture;
  if (t.name.empty()) {
    if (t.coords_a.rows() || t.coords_b.rows()) throw InputError("report: the texture has coordinates but no name");
  } else {
    const CheckerPattern& p = t.pattern;
    if (!(std::isfinite(p.cell) && p.cell > 0) || !p.low.allFinite() || !p.high.allFinite() ||
        (p.high - p.low).minCoeff() < 0)
      throw InputError(fmt::format("report: texture {}: the checker needs a finite cell > 0 (got {}) and a finite "
                                   "box with high >= low",
                                   t.name, p.cell));
    if (t.coords_a.rows() == 0 && t.coords_b.rows() == 0)
      throw InputError("report: texture " + t.name + " has coordinates on neither side");
    for (const auto& [coords, s, side] : {std::tuple{&t.coords_a, in.a, "A"}, std::tuple{&t.coords_b, in.b, "B"}}) {
      if (coords->rows() == 0) continue;
      if (coords->rows() != s->num_vertices())
        throw InputError(fmt::format("report: texture {} has {} coordinates on {} but {} has {} vertices", t.name,
                                     coords->rows(), side, s->source(), s->num_vertices()));
      for (Index v = 0; v < coords->rows(); ++v)
        if (!coords->row(v).allFinite())
          throw InputError(fmt::format("report: texture {}: the coordinate of vertex {} on {} is not finite", t.name,
                                       v, side));
    }
  }
  for (const auto& [title, values] : in.sections) {
    if (title.empty()) throw InputError("report: a panel section has no title");
    if (!values.is_object()) throw InputError("report: panel section " + title + " is not a JSON object");
  }
}

int curve_palette_size(const ReportInputs& in) {
  int size = 0;
  for (const ReportCurves& set : in.curves)
    for (const ReportCurveSide* side : {&set.a, &set.b}) {
      for (int c : side->colors) size = std::max(size, c + 1);
      if (side->colors.empty()) size = std::max(size, int(side->curves.size()));
    }
  return size;
}

void add_overlays_meta(const ReportInputs& in, json& meta, Blobs& blobs) {
  if (!in.curves.empty()) {
    json sets = json::array();
    for (const ReportCurves& set : in.curves) {
      // Normals only for the sides that have curves (a side's normals are recomputed per set: sets are few).
      auto side_meta = [&](const ReportCurveSide& side, const Surface& s) {
        return empty(side) ? json(nullptr) : curve_side_meta(side, s, vertex_normals(s), blobs);
      };
      sets.push_back({{"name", set.name}, {"closed", set.closed}, {"a", side_meta(set.a, *in.a)},
                      {"b", side_meta(set.b, *in.b)}});
    }
    meta["curves"] = sets;
  }
  if (!in.texture.name.empty()) {
    const CheckerPattern& p = in.texture.pattern;
    meta["texture"] = {{"name", in.texture.name},
                       {"kind", "checker"},
                       {"low", {p.low[0], p.low[1], p.low[2]}},
                       {"high", {p.high[0], p.high[1], p.high[2]}},
                       {"cell", p.cell},
                       {"a", texture_side_meta(in.texture.coords_a, blobs)},
                       {"b", texture_side_meta(in.texture.coords_b, blobs)}};
  }
  if (!in.cycles_visible) meta["cycles_visible"] = false;
  if (!in.sections.empty()) {
    json sections = json::array();
    for (const auto& [title, values] : in.sections) sections.push_back({{"title", title}, {"values", values}});
    meta["sections"] = sections;
  }
}

ReportCurveSide curves_on_original(const RefinedSurface& mesh, const std::vector<std::vector<Index>>& curves,
                                   const std::vector<Index>& marks) {
  ReportCurveSide out;
  for (const auto& sequence : curves) {
    std::vector<SurfacePoint> curve;
    curve.reserve(sequence.size());
    for (Index v : sequence) curve.push_back(mesh.original_point_of_vertex(v));
    out.curves.push_back(std::move(curve));
  }
  for (Index v : marks) out.marks.push_back(mesh.original_point_of_vertex(v));
  return out;
}

}  // namespace report_detail
}  // namespace homap
