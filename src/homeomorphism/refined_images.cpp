// The overlay of homeomorphism() for every vertex of a refined mesh, the added ones included.
#include <fmt/format.h>

#include <algorithm>

#include "homap/error.h"
#include "homap/homeomorphism.h"
#include "homeomorphism/point_location.h"

namespace homap {

std::vector<SurfacePoint> refined_vertex_images(const Homeomorphism& h, bool from_a) {
  const LoopSystem& from = from_a ? h.cut.a : h.cut.b;
  const LoopSystem& to = from_a ? h.cut.b : h.cut.a;
  const DiskEmbedding& from_embedding = from_a ? h.embedding_a : h.embedding_b;
  const DiskEmbedding& to_embedding = from_a ? h.embedding_b : h.embedding_a;
  const Surface& s = from.mesh.surface;
  std::vector<SurfacePoint> image(s.num_vertices());
  const Index original = Index(from_a ? h.a_to_b.size() : h.b_to_a.size());
  std::copy_n((from_a ? h.a_to_b : h.b_to_a).begin(), std::min(original, s.num_vertices()), image.begin());
  if (original >= s.num_vertices()) return image;
  const homeo_detail::TriangleLocator locator(to_embedding.uv, to_embedding.disk.faces);
  for (Index v = original; v < s.num_vertices(); ++v) {
    const Index he = s.vertex_halfedge(v);
    const Eigen::Vector2d p = from_embedding.uv.row(from_embedding.disk.faces[Surface::face(he)][he % 3]);
    const homeo_detail::Location l = locator.locate(p);
    if (l.face < 0 || l.worst < -1e-7)  // the overlay's tolerance (homeomorphism.cpp)
      throw NumericalError(fmt::format("refined vertex {} of {} lies in no triangle of the other embedding", v,
                                       from_a ? "A" : "B"));
    image[v] = to.mesh.original_point(l.face, l.weights);
  }
  return image;
}

}  // namespace homap
