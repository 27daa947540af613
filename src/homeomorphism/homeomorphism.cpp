// The overlay of the two disk embeddings: each original vertex located in the other side's embedding.
#include "homap/homeomorphism.h"

#include <fmt/format.h>

#include <chrono>

#include "homap/error.h"
#include "homeomorphism/point_location.h"

namespace homap {
namespace {

// Vertices on the polygon boundary land on an edge of the other embedding up to rounding.
constexpr double kLocationTolerance = 1e-7;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Every original vertex of `from` as a point of the original surface of `to`.
std::vector<SurfacePoint> overlay(const LoopSystem& from, const DiskEmbedding& from_embedding, const LoopSystem& to,
                                  const DiskEmbedding& to_embedding, const std::string& what) {
  const Surface& s = from.mesh.surface;
  const homeo_detail::TriangleLocator locator(to_embedding.uv, to_embedding.disk.faces);
  std::vector<SurfacePoint> image(from.mesh.original_vertices);
  for (Index v = 0; v < from.mesh.original_vertices; ++v) {
    const Index h = s.vertex_halfedge(v);
    const Index copy = from_embedding.disk.faces[Surface::face(h)][h % 3];
    const Eigen::Vector2d p = from_embedding.uv.row(copy);
    const homeo_detail::Location l = locator.locate(p);
    if (l.face < 0 || l.worst < -kLocationTolerance)
      throw NumericalError(fmt::format("{}: vertex {} at ({:.17g}, {:.17g}) lies in no triangle of the other "
                                       "embedding (closest barycentric coordinate {:.3g})",
                                       what, v, p.x(), p.y(), l.worst));
    image[v] = to.mesh.original_point(l.face, l.weights);
  }
  return image;
}

}  // namespace

Homeomorphism homeomorphism(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                            const HomologyBasis& basis_b, const MatrixXi& homology_map,
                            const HomeomorphismOptions& options) {
  if (options.smoothing < 0)
    throw InputError(fmt::format("homeomorphism: smoothing {} (the number of iterations must be >= 0)",
                                 options.smoothing));
  if (options.pull_rounds < 0)
    throw InputError(fmt::format("homeomorphism: pull_rounds {} (must be >= 0)", options.pull_rounds));
  auto t0 = std::chrono::steady_clock::now();
  CompatibleCutGraphs cut = compatible_cut_graphs(a, basis_a, b, basis_b, homology_map, options.cut);
  const double cut_seconds = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  DiskEmbedding ea = embed_disk(cut.a), eb = embed_disk(cut.b);
  SmoothingStats sa = smooth_embedding(cut.a, ea, options.smoothing);
  SmoothingStats sb = smooth_embedding(cut.b, eb, options.smoothing);
  PullStats pull;
  if (!options.targets.empty()) pull = pull_toward_targets(cut.a, ea, cut.b, eb, options.targets, options.pull_rounds);
  verify_embedding(ea, fmt::format("disk embedding of A ({})", a.source()));
  verify_embedding(eb, fmt::format("disk embedding of B ({})", b.source()));
  const double embed_seconds = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  std::vector<SurfacePoint> a_to_b = overlay(cut.a, ea, cut.b, eb, "homeomorphism A -> B");
  std::vector<SurfacePoint> b_to_a = overlay(cut.b, eb, cut.a, ea, "homeomorphism B -> A");
  Homeomorphism out{std::move(cut), std::move(ea), std::move(eb), std::move(a_to_b), std::move(b_to_a), sa, sb, std::move(pull), 0, 0, 0};
  out.cut_seconds = cut_seconds;
  out.embed_seconds = embed_seconds;
  out.locate_seconds = seconds_since(t0);
  return out;
}

}  // namespace homap
