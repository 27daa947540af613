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

/// L2 stretch (Sander et al. 2001) of the map from the embedding to the surface, the embedding scaled to the
/// surface's area: 1 for an isometry, larger for more distortion (Tutte's compressed interiors: 10-1000).
/// Infinity when a triangle is flipped or degenerate. `s` is the surface the disk was cut from.
double embedding_stretch(const Surface& s, const DiskEmbedding& e);

struct SmoothingStats {
  int iterations = 0;         ///< solves done (the best of them is kept)
  double stretch_before = 0;  ///< embedding_stretch of the input embedding
  double stretch_after = 0;   ///< of the kept one (<= stretch_before)
};

/// Smooths an embedding with the boundary fixed: up to `iterations` Tutte solves with positive weights, the
/// first with (symmetrized) mean-value weights, each later one with the previous weights divided by the L2
/// stretch of both ends (Yoshizawa et al. 2004), stopping when the stretch no longer decreases. Every solve is a
/// bijection onto the polygon (positive weights, convex boundary); the iterate with the least stretch and no
/// flipped triangle is kept (the input if none beats it). InputError for iterations < 0.
SmoothingStats smooth_embedding(const LoopSystem& system, DiskEmbedding& e, int iterations);

struct PullStats {
  std::vector<double> steps;   ///< per accepted round: the share of the way to the fitted positions taken
  double residual_before = 0;  ///< RMS distance (polygon units, circumradius 1) of the targets' images in B's
  double residual_after = 0;   ///< embedding to their positions in A's embedding, before and after
};

/// Moves B's interior disk vertices toward the input map: `targets` holds, per original vertex v of A, its image
/// on the original B (face -1: none), which should sit at uv_A(v) in B's embedding (then the composite map sends
/// v to its target). Each round fits B's interior to the targets (least squares, a small uniform Dirichlet term,
/// boundary fixed; each target in the copy, among v's copies in A's disk and their images under the polygon's
/// side pairings, nearest to where it is now) and moves toward the fit as far as no triangle flips (0.9 of the
/// largest flip-free step, the whole step when nothing flips), so `eb` stays a bijection. Stops early when the
/// residual no longer decreases. InputError for rounds < 0, a wrong number of targets or a target not on B.
PullStats pull_toward_targets(const LoopSystem& a, const DiskEmbedding& ea, const LoopSystem& b, DiskEmbedding& eb,
                              const std::vector<SurfacePoint>& targets, int rounds);

struct HomeomorphismOptions {
  CutGraphOptions cut;
  /// 0: both disks by uniform Tutte weights. N > 0: both smoothed by smooth_embedding with N iterations
  /// before the overlay (docs/homeomorphism.md "Smoothing").
  int smoothing = 0;
  /// Per vertex of A its image under the input map on B (face -1: none; empty: no pull). With pull_rounds > 0,
  /// B's embedding is then pulled toward them (pull_toward_targets).
  std::vector<SurfacePoint> targets;
  int pull_rounds = 0;
};

struct Homeomorphism {
  CompatibleCutGraphs cut;
  DiskEmbedding embedding_a, embedding_b;
  /// Every vertex of the original A as a point of the original B, and every vertex of B as a point of A.
  std::vector<SurfacePoint> a_to_b, b_to_a;
  SmoothingStats smoothing_a, smoothing_b;  ///< iterations 0 without smoothing
  PullStats pull;                           ///< no steps without targets
  double cut_seconds = 0, embed_seconds = 0, locate_seconds = 0;
};

/// Cut graphs, embeddings (verified), overlay. Errors as compatible_cut_graphs; NumericalError when an
/// embedding fails verification or a vertex cannot be located.
Homeomorphism homeomorphism(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                            const HomologyBasis& basis_b, const MatrixXi& homology_map,
                            const HomeomorphismOptions& options = {});

/// Distance between two maps into B, per vertex |x_v − y_v| in space, relative to B's bounding-box diagonal: mean and
/// max over the vertices where both have an image (face >= 0). InputError for different lengths.
struct MapDistance {
  double mean = 0, max = 0;
  Index compared = 0;
};
MapDistance map_distance(const Surface& b, const std::vector<SurfacePoint>& x, const std::vector<SurfacePoint>& y);

/// Every vertex of the refined B (`from_a` false; original vertices first, so the first |V_B| entries are b_to_a)
/// as a point of the original A, or of the refined A as a point of the original B: the same overlay, extended
/// to the vertices the refinement added (for textures carried on the refined meshes). NumericalError as there.
std::vector<SurfacePoint> refined_vertex_images(const Homeomorphism& h, bool from_a);

}  // namespace homap
