#pragma once
// Uniform subdivision of closed meshes on flat arrays: Catmull-Clark (quads -> quads) and Kobbelt's sqrt(3)
// (triangles -> triangles). Each step repeats OpenMesh 9's uniform subdividers operation for operation (same
// element order, same floating-point sums in the same order), so that every generated surface stayed bit for
// bit the same when homap stopped depending on OpenMesh.
#include <array>
#include <vector>

namespace homap::subdivision {

using Point = std::array<double, 3>;

struct QuadMesh {
  std::vector<Point> points;
  std::vector<std::array<int, 4>> quads;
};

struct TriangleMesh {
  std::vector<Point> points;
  std::vector<std::array<int, 3>> triangles;
};

/// `steps` Catmull-Clark steps of a closed, oriented, manifold quad mesh. New vertices: the old ones moved,
/// then one per edge (edges numbered by first appearance in the face list), then one per face. Each quad is
/// listed from its first corner as OpenMesh's face circulator starts it; with steps = 0 the input order.
/// Throws InputError when the mesh has a boundary or a non-manifold vertex or edge.
QuadMesh catmull_clark(const QuadMesh& mesh, int steps);

/// `steps` sqrt(3) steps of a closed, oriented, manifold triangle mesh: each triangle gets its centroid, old
/// vertices are smoothed with Kobbelt's weights, old edges are flipped. Vertex count grows by the face
/// count, face count triples. Throws InputError as catmull_clark.
TriangleMesh sqrt3(const TriangleMesh& mesh, int steps);

}  // namespace homap::subdivision
