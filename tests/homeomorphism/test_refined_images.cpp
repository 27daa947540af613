// refined_vertex_images against a brute-force overlay: every disk copy of every refined vertex located in the
// other embedding by testing all its triangles; all copies of a cut vertex must land on the same point.
#include <gtest/gtest.h>

#include "homap/generate.h"
#include "homap/homeomorphism.h"
#include "homap/maps.h"
#include "test_meshes.h"

namespace homap {
namespace {

/// The point of `to`'s original surface at uv, by trying every triangle of its embedding.
Eigen::Vector3d brute_force_image(const Eigen::Vector2d& uv, const LoopSystem& to, const DiskEmbedding& e) {
  double best = -1e300;
  Eigen::Vector3d best_point = Eigen::Vector3d::Constant(NAN);
  for (std::size_t f = 0; f < e.disk.faces.size(); ++f) {
    const auto& t = e.disk.faces[f];
    const Eigen::Vector2d p0 = e.uv.row(t[0]), p1 = e.uv.row(t[1]), p2 = e.uv.row(t[2]);
    const double area = (p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x();
    const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
    const Eigen::Vector3d w(cross(p1 - uv, p2 - uv) / area, cross(p2 - uv, p0 - uv) / area, cross(p0 - uv, p1 - uv) / area);
    if (w.minCoeff() > best) {
      best = w.minCoeff();
      best_point = point_position(to.mesh.surface, SurfacePoint{Index(f), w[1], w[2]});
    }
  }
  EXPECT_GT(best, -1e-7) << "uv outside the other embedding";
  return best_point;
}

TEST(RefinedVertexImages, MatchBruteForceOverlayOnEveryDiskCopy) {
  GenerateOptions o;
  o.genus = 2;
  o.target_vertices = 1200;
  const Surface a = generate_surface(o);
  const Surface b = test::deformed(a);
  const HomologyBasis ba = tree_cotree_basis(a);
  const HomologyBasis bb = basis_from_vertex_loops(b, [&] {
    std::vector<std::vector<Index>> loops;
    for (const Loop& l : ba.loops) loops.push_back(loop_vertices(a, l));
    return loops;
  }());
  const MatrixXi id = MatrixXi::Identity(4, 4);
  const Homeomorphism h = homeomorphism(a, ba, b, bb, id);
  const double tolerance = 1e-6 * a.bounding_box_diagonal();
  for (const bool from_a : {true, false}) {
    SCOPED_TRACE(from_a ? "A -> B" : "B -> A");
    const LoopSystem& from = from_a ? h.cut.a : h.cut.b;
    const LoopSystem& to = from_a ? h.cut.b : h.cut.a;
    const DiskEmbedding& from_e = from_a ? h.embedding_a : h.embedding_b;
    const DiskEmbedding& to_e = from_a ? h.embedding_b : h.embedding_a;
    const Surface& target = from_a ? b : a;
    const std::vector<SurfacePoint> images = refined_vertex_images(h, from_a);
    ASSERT_EQ(Index(images.size()), from.mesh.surface.num_vertices());
    ASSERT_GT(from.vertices_added(), 0) << "the test needs added vertices";
    const auto& original = from_a ? h.a_to_b : h.b_to_a;
    for (Index v = 0; v < from.mesh.original_vertices; ++v) {  // the original vertices: the overlay as returned
      ASSERT_EQ(images[v].face, original[v].face);
      ASSERT_EQ(images[v].u, original[v].u);
    }
    // Refined faces of `to` map into original faces: positions compare on the original surface.
    Index copies_checked = 0, cut_vertices = 0;
    std::vector<int> copies(std::size_t(from.mesh.surface.num_vertices()), 0);
    for (std::size_t i = 0; i < from_e.disk.vertex.size(); ++i) ++copies[std::size_t(from_e.disk.vertex[i])];
    for (std::size_t i = 0; i < from_e.disk.vertex.size(); ++i) {
      const Index v = from_e.disk.vertex[i];
      if (v < from.mesh.original_vertices && copies[std::size_t(v)] == 1 && i % 7) continue;  // a sample of interior ones
      const Eigen::Vector3d expected = brute_force_image(from_e.uv.row(Index(i)), to, to_e);
      // brute_force_image gives a point of the refined `to`; the refined surface has the original's positions.
      const Eigen::Vector3d got = point_position(target, images[std::size_t(v)]);
      EXPECT_LT((got - expected).norm(), tolerance) << "vertex " << v << " copy " << i;
      ++copies_checked;
      if (copies[std::size_t(v)] > 1) ++cut_vertices;
    }
    EXPECT_GT(cut_vertices, 0);
    EXPECT_GT(copies_checked, from.vertices_added());
  }
}

}  // namespace
}  // namespace homap
