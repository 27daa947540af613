#pragma once
// A homeomorphism A <-> B with the inferred topology (paper Sec. 6.4): both surfaces are cut along compatible
// cut graphs (homap/cut_graph.h) into disks with the same boundary word, both disks are embedded onto the same
// convex 4g-gon by Tutte's barycentric embedding (bijective for a convex boundary and positive weights), and the
// two embeddings are overlaid: every vertex of A is located in B's embedding, and every vertex of B in A's.
// Method, guarantees, numbers: docs/homeomorphism.md.
#include <Eigen/Core>
#include <vector>

#include "homap/cut_graph.h"
#include "homap/maps.h"

namespace homap {

/// A cut disk embedded in the plane.
struct DiskEmbedding {
  CutDisk disk;
  Eigen::MatrixX2d uv;             ///< per disk vertex
  double min_area_ratio = 0;       ///< smallest triangle area / polygon area
  Index non_positive = 0;          ///< triangles with signed area <= 0 (0 after verification)
};

/// Embeds the loop system's cut disk onto the regular 4g-gon with corners e^{2πi j/4g}: side j of the boundary
/// word runs from corner j to corner j+1, the vertices on it placed by normalized arc length along their loop
/// (so the two copies of a cut vertex get the same loop parameter, on both surfaces); interior vertices by
/// uniform (Tutte) weights, solved with CHOLMOD. Does not verify (see verify_embedding).
DiskEmbedding embed_disk(const LoopSystem& system);

/// Throws NumericalError unless every triangle is positively oriented and the triangle areas sum to the
/// polygon's area (together: the embedding is a bijection onto the polygon).
void verify_embedding(const DiskEmbedding& e, const std::string& what);

struct HomeomorphismOptions {
  CutGraphOptions cut;
};

struct Homeomorphism {
  CompatibleCutGraphs cut;
  DiskEmbedding embedding_a, embedding_b;
  /// Every vertex of the original A as a point of the original B, and every vertex of B as a point of A.
  std::vector<SurfacePoint> a_to_b, b_to_a;
  double cut_seconds = 0, embed_seconds = 0, locate_seconds = 0;
};

/// Cut graphs, embeddings (verified), overlay. Errors as compatible_cut_graphs; NumericalError when an
/// embedding fails verification or a vertex cannot be located.
Homeomorphism homeomorphism(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                            const HomologyBasis& basis_b, const MatrixXi& homology_map,
                            const HomeomorphismOptions& options = {});

/// Every vertex of the refined B (`from_a` false; original vertices first, so the first |V_B| entries are b_to_a)
/// as a point of the original A, or of the refined A as a point of the original B: the same overlay, extended
/// to the vertices the refinement added (for textures carried on the refined meshes). NumericalError as there.
std::vector<SurfacePoint> refined_vertex_images(const Homeomorphism& h, bool from_a);

}  // namespace homap
