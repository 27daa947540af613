#pragma once
// Input maps A -> B (Sec. 5.4–5.5, 6.1). Every kind implements one interface: carry complex vertex fields
// of A onto B's vertices. Adding a kind means adding one InputMap subclass and its reader.
//
// Kinds and their one place each (all readers throw InputError "<file>:<line>: ..." on bad input):
//   1 vertex-to-point map (.vtpm)      read_vtpm / vtpm_map, write_vtpm
//   2 vertex-to-vertex map             read_v2v / v2v_map
//   3 landmarks (.pinned, .vts, pairs) read_landmarks, read_landmark_pairs / landmark_map
//   4 sample correspondences           read_samples / samples_map
//   5 functional map                   read_dense_matrix, read_npy, laplacian_eigenbasis / make_functional_map,
//                                      functional_map
//   6 soft map (.mtx)                  read_matrix_market / make_soft_map, soft_map
//   7 extrinsic projection             rigid_alignment, closest_points / projection_map
// Kinds 1–4 and 7 are point correspondences and share make_correspondence_map.
// Conventions: maps go A -> B; vertex and face indices are 0-based in mesh-file order; the cotan Laplacian
// is positive semi-definite.
#include <Eigen/Core>
#include <Eigen/Sparse>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "homap/operators.h"
#include "homap/surface.h"

namespace homap {

/// A point on a triangle: (1 − u − v)·p0 + u·p1 + v·p2 with p_k = corner k of face `face` in file order.
/// face = -1 means "no point" (used for vertices of A without image in sparse or partial maps).
struct SurfacePoint {
  Index face = -1;
  double u = 0, v = 0;
};

/// Projection maps: the alignment applied to A before projecting (x ↦ s·R·x + t).
struct AlignmentStats {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1;
  double rms_residual = 0;                  ///< of the aligned pairs
  double rigid_rms = 0, similarity_rms = 0; ///< both candidates' residuals
  std::string model;                        ///< "rigid" or "similarity"
  bool chosen_automatically = true;
};

/// Statistics a map reports about itself and its transport.
struct TransportStats {
  std::string kind;                ///< "vtpm", "v2v", "landmarks", "samples", "fmap", "softmap", "projection"
  Index samples = 0;               ///< correspondences used (point maps) or non-empty rows (operator maps)
  Index clamped = 0;               ///< barycentric coordinates clamped into the triangle on reading
  Index filled = 0;                ///< B vertices filled by harmonic least squares (operator maps)
  Index near_zero = 0;             ///< B vertices whose transported value had near-zero modulus
  double smoothness = 0;           ///< smoothness weight w used (chosen by cross-validation when automatic)
  double inlier_share = 1;         ///< point maps: fitted share of correspondences consistent with their neighbours
  std::optional<AlignmentStats> alignment;  ///< projection maps with an alignment
};

struct Correspondences;

class InputMap {
 public:
  virtual ~InputMap() = default;
  /// Transports k complex fields on A (|V_A| x k) to fields on B (|V_B| x k). The phase is the transported value;
  /// the modulus is the transport's confidence: point maps return their least-squares fit unnormalized (about 1
  /// where the correspondences agree, toward 0 where they cancel out), operator maps unit modulus. Values of
  /// near-zero modulus are exactly 0 and their vertices counted in stats.near_zero.
  virtual Eigen::MatrixXcd transport(const Eigen::MatrixXcd& fields_on_a, TransportStats& stats) const = 0;
  /// TransportStats::kind: vtpm, v2v, landmarks, samples, fmap, softmap or projection.
  virtual std::string kind() const = 0;
  /// The point correspondences behind a point map (kinds 1–4, 7), for display; null for operator maps.
  virtual const Correspondences* correspondences() const { return nullptr; }
  /// Point maps: transports of the same fields from subsets of the correspondences, for resampling the
  /// inference: the fits without each of the cross-validation folds (each leaves out a third, fixed
  /// pseudo-random assignment) at the smoothness transport() used, unnormalized like transport(). Free after
  /// transport() of the
  /// same fields with automatic smoothness (the folds were fitted then). Empty for operator maps.
  virtual std::vector<Eigen::MatrixXcd> resampled_transports(const Eigen::MatrixXcd& /*fields_on_a*/) const {
    return {};
  }
};

/// Point correspondences (pa, pb): B's fields are the least-squares minimizer of Σ |z(pb) − z(pa)|² +
/// w ‖Δz‖² (barycentric on both sides, area-weighted cotan Laplacian), one CHOLMOD factorization for all fields.
struct Correspondences {
  std::vector<SurfacePoint> on_a, on_b;
};

struct TransportOptions {
  /// w in Σ|P_b z − P_a z_a|² + w zᴴ L M̃⁻¹ L z (L cotan Laplacian of B, M̃ = M / mean(M) its lumped mass in
  /// units where the average vertex area is 1, so w depends neither on the mesh's units nor on its resolution
  /// relative to the per-sample fitting terms).
  double smoothness_weight = 1e-3;
  /// A transported value with |z| below this is "near zero": not normalized (point maps) or filled (operator
  /// maps). Inputs are unit-modulus, so transported values are weighted averages of modulus ≤ 1.
  double near_zero_modulus = 1e-6;
  /// Point maps: choose w per map by 3-fold cross-validation (the w in kSmoothnessGrid whose fit best predicts
  /// the held-out correspondences' values) instead of smoothness_weight, which operator maps always use.
  bool automatic_smoothness = true;
  /// Point maps: weight each correspondence by its neighbourhood consensus (outliers lose their weight).
  bool consensus_weights = true;
};
/// The candidate weights of automatic smoothness.
inline constexpr double kSmoothnessGrid[] = {1e-3, 1e-2, 1e-1, 1, 10, 100, 1000};

/// The point map of kinds 1–4 and 7. Throws InputError when `pairs` is empty, the two sides differ in length,
/// or a point's face is out of range or its coordinates are not finite. The factorization happens here.
std::unique_ptr<InputMap> make_correspondence_map(const Surface& a, const Surface& b, Correspondences pairs,
                                                  std::string kind, Index clamped = 0,
                                                  const TransportOptions& options = {});

/// Decoded images f(B_A): transports the periodic potentials of A's forms and decodes them on B's edges.
Eigen::MatrixXd transport_forms(const Surface& a, const Surface& b, const Eigen::MatrixXd& forms_on_a,
                                const InputMap& map, TransportStats& stats);

// ---- Points ------------------------------------------------------------------------------------------------

/// Vertex v as a surface point (a corner of one incident face).
SurfacePoint vertex_point(const Surface& s, Index v);
/// Position of a surface point.
Eigen::Vector3d point_position(const Surface& s, const SurfacePoint& p);
/// How far barycentric coordinates may lie outside [0, 1] and still be clamped into the triangle.
inline constexpr double kBarycentricTolerance = 1e-3;
/// Barycentric coordinates (w0, w1, w2) = (1−u−v, u, v) within kBarycentricTolerance of the triangle are clamped
/// into it (returns true when clamped); returns std::nullopt for non-finite or farther-out coordinates.
std::optional<bool> clamp_barycentric(double& u, double& v);

// ---- 1. Vertex-to-point map (.vtpm, format in docs/maps.md) -------------------------------------------------

/// Images of A's vertices on B (face -1: no image) and the number of clamped coordinates.
struct VertexToPointMap {
  std::vector<SurfacePoint> image;  ///< |V_A| entries
  Index clamped = 0;
};
/// Validates the vertex counts (lines 1–2), that every (v0, v1) is a halfedge of B (or `-1 -1 0 0`), the
/// coordinates (clamped as clamp_barycentric) and that at least one vertex has an image.
VertexToPointMap read_vtpm(const std::string& path, const Surface& a, const Surface& b);
/// Writes a .vtpm (atomically) for |image| vertices of A; face -1 writes `-1 -1 0 0`.
void write_vtpm(const std::string& path, const Surface& b, const std::vector<SurfacePoint>& image);
/// Correspondences (vertex i of A, image[i]) for every vertex with an image.
Correspondences vertex_correspondences(const Surface& a, const std::vector<SurfacePoint>& image);
std::unique_ptr<InputMap> vtpm_map(const Surface& a, const Surface& b, const std::string& path,
                                   const TransportOptions& options = {});

// ---- 2. Vertex-to-vertex map --------------------------------------------------------------------------------

/// One target vertex of B per line, one line per vertex of A in order; -1 = no image. '#' starts a comment.
std::vector<Index> read_v2v(const std::string& path, const Surface& a, const Surface& b);
std::unique_ptr<InputMap> v2v_map(const Surface& a, const Surface& b, const std::string& path,
                                  const TransportOptions& options = {});
/// The other direction, as pyFM's point maps `p2p_21` (mesh 1 = A): one vertex of A per line, one line per vertex
/// of B; -1 = none. Transported as the correspondences (p2p_21[v], v) of every vertex v of B.
std::vector<Index> read_p2p_21(const std::string& path, const Surface& a, const Surface& b);
Correspondences p2p_21_correspondences(const Surface& a, const Surface& b, const std::vector<Index>& source_of_b);
std::unique_ptr<InputMap> p2p_21_map(const Surface& a, const Surface& b, const std::string& path,
                                     const TransportOptions& options = {});

// ---- 3. Landmarks --------------------------------------------------------------------------------------------

/// Paired landmark files (line i of A's file ↔ line i of B's file), each `.pinned` (one vertex per line) or
/// `.vts` (`vertex x y z`, coordinates ignored). The files must have the same number of landmarks.
Correspondences read_landmarks(const std::string& path_a, const std::string& path_b, const Surface& a,
                               const Surface& b);
/// One file with two columns `vertex_of_A vertex_of_B` per line.
Correspondences read_landmark_pairs(const std::string& path, const Surface& a, const Surface& b);
std::unique_ptr<InputMap> landmark_map(const Surface& a, const Surface& b, const std::string& path_a,
                                       const std::string& path_b, const TransportOptions& options = {});
std::unique_ptr<InputMap> landmark_map(const Surface& a, const Surface& b, const std::string& pairs_path,
                                       const TransportOptions& options = {});

// ---- 4. Sample correspondences ---------------------------------------------------------------------------

struct SampleCorrespondences {
  Correspondences pairs;
  Index clamped = 0;
};
/// One pair per line: `fa ua va fb ub vb` (faces and SurfacePoint coordinates on A and B). '#' comments.
SampleCorrespondences read_samples(const std::string& path, const Surface& a, const Surface& b);
/// Writes correspondences in the format read_samples reads (atomically, coordinates round-trip exactly).
void write_samples(const std::string& path, const Correspondences& pairs);
std::unique_ptr<InputMap> samples_map(const Surface& a, const Surface& b, const std::string& path,
                                      const TransportOptions& options = {});

// ---- 5. Functional map ---------------------------------------------------------------------------------------

/// Dense real matrix from a `.npy` file (float64/float32, little-endian, C or Fortran order, 1-D read as a
/// column) or otherwise a whitespace-separated text file (one row per line, '#' comments).
Eigen::MatrixXd read_dense_matrix(const std::string& path);
Eigen::MatrixXd read_npy(const std::string& path);
/// The k eigenfunctions of L φ = λ M φ with smallest λ (L cotan Laplacian, M lumped mass), M-orthonormal
/// (Φᵀ M Φ = I), sorted by increasing λ (Spectra, shift-invert with a CHOLMOD factorization). |V| x k.
Eigen::MatrixXd laplacian_eigenbasis(const Surface& s, Index k, Eigen::VectorXd* eigenvalues = nullptr);

struct FunctionalMapOptions {
  /// false: C is k_B x k_A and maps A's coefficients to B's (pyFM's FM_12 with A = mesh1).
  /// true: the stored matrix is k_A x k_B and C is its transpose.
  bool transposed = false;
  TransportOptions transport;
};
/// z_B = Φ_B C Φ_Aᵀ M_A z_A (M_A lumped mass, so Φ_A must be M_A-orthonormal), then normalized; B vertices with
/// near-zero results are filled by harmonic least squares. C must be k_B x k_A (after `transposed`),
/// Φ_A |V_A| x k_A, Φ_B |V_B| x k_B; otherwise InputError naming the shapes.
std::unique_ptr<InputMap> make_functional_map(const Surface& a, const Surface& b, Eigen::MatrixXd C,
                                              Eigen::MatrixXd basis_a, Eigen::MatrixXd basis_b,
                                              const FunctionalMapOptions& options = {});
/// Reads C (and the bases, text or .npy); empty basis paths mean "compute laplacian_eigenbasis", which needs a
/// square C (k x k).
std::unique_ptr<InputMap> functional_map(const Surface& a, const Surface& b, const std::string& c_path,
                                         const std::string& basis_a_path = "",
                                         const std::string& basis_b_path = "",
                                         const FunctionalMapOptions& options = {});

// ---- 6. Soft map --------------------------------------------------------------------------------------------

/// Matrix Market coordinate file (real/integer/pattern, general/symmetric), 1-based entries. Errors name the
/// file and line; negative or non-finite values are rejected when `nonnegative`.
SparseMatrix read_matrix_market(const std::string& path, bool nonnegative = true);

struct SoftMapOptions {
  /// false: W is |V_B| x |V_A| (row b = weights of B's vertex b over A's vertices); true: the stored matrix is
  /// |V_A| x |V_B| and W is its transpose.
  bool transposed = false;
  TransportOptions transport;
};
/// z_B = rownormalize(W) z_A, then normalized; empty rows and near-zero results are filled harmonically.
std::unique_ptr<InputMap> make_soft_map(const Surface& a, const Surface& b, SparseMatrix W,
                                        const SoftMapOptions& options = {}, const std::string& source = "");
std::unique_ptr<InputMap> soft_map(const Surface& a, const Surface& b, const std::string& path,
                                   const SoftMapOptions& options = {});

// ---- 7. Extrinsic projection -------------------------------------------------------------------------------

/// x ↦ s·R·x + t mapping A's positions near B's.
struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1;
  double rms_residual = 0;  ///< RMS distance of the aligned pairs
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const { return scale * (rotation * x) + translation; }
};
/// Least-squares rigid (optionally uniformly scaled) alignment of the points pairs.on_a onto pairs.on_b
/// (Umeyama). Throws InputError for fewer than 3 pairs or (near-)collinear points.
RigidTransform rigid_alignment(const Surface& a, const Surface& b, const Correspondences& pairs,
                               bool with_scale = false);
/// Exact closest point on B's triangles for every row of `points` (Embree BVH point queries).
std::vector<SurfacePoint> closest_points(const Surface& b, const MatrixX3d& points);

/// Whether the alignment fits a uniform scale. Auto: both fits, the similarity kept when its residual drop pays
/// for the extra parameter (Akaike: 3k·ln(RSS_rigid / RSS_similarity) > 2 for k pairs), so shapes of different
/// sizes are scaled and same-sized ones are not.
enum class AlignScale { Auto, Rigid, Similarity };

/// The alignment chosen (auto) or given, with both candidates' residuals.
struct AlignmentChoice {
  RigidTransform transform;
  bool scaled = false;
  double rigid_rms = 0, similarity_rms = 0;
};
AlignmentChoice choose_alignment(const Surface& a, const Surface& b, const Correspondences& pairs, AlignScale scale);

struct ProjectionOptions {
  /// Pairs to align A to B first (e.g. read_landmarks, or vertex_correspondences of another map); none: A as is.
  std::optional<Correspondences> align_with;
  AlignScale scale = AlignScale::Auto;
  TransportOptions transport;
};
/// Each vertex of A (after the optional alignment) maps to its closest point on B.
std::unique_ptr<InputMap> projection_map(const Surface& a, const Surface& b, const ProjectionOptions& options = {});

}  // namespace homap
