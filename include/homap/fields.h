#pragma once
// Fields from homological data transfer (paper Sec. 6.3, Fig. 10): integration of 1-forms along edge paths,
// harmonic vector fields carried by the cohomology map M̄ = M⁻ᵀ, and n-direction fields (n = 1, 2, 4) whose
// singularities and turning numbers are carried to another surface and realized there by a trivial connection
// (Crane, Desbrun, Schröder 2010). Method and conventions: docs/fields.md.
//
// Conventions: a 1-form is a value per edge e = (i, j), i < j, oriented from i to j (Surface::E()). Per-face
// vectors are 3-d vectors in the face plane (components along the normal are ignored). The frame of face f is
// e1 = unit(V[F(f,1)] − V[F(f,0)]), e2 = n_f × e1; an angle θ_f is measured from e1 towards e2 (counter-
// clockwise seen from the normal side). An n-direction field is an angle per face modulo 2π/n.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "homap/harmonic.h"
#include "homap/homology.h"
#include "homap/paths.h"

namespace homap {

// ---- Integration along edge paths -------------------------------------------------------------------------

/// The edge path through consecutive vertices; `closed` adds the edge from the last vertex back to the first.
/// Throws InputError naming the position when a vertex is out of range or two consecutive vertices are not
/// adjacent (`what` prefixes the message).
Path path_from_vertices(const Surface& s, const std::vector<Index>& vertices, bool closed, const std::string& what);
/// Checks that halfedges are in range and consecutive (head(h_i) == tail(h_{i+1}), and back to the start when
/// `closed`); InputError naming the position otherwise.
void check_halfedge_path(const Surface& s, const Path& halfedges, bool closed, const std::string& what);
/// Σ_i sign(h_i) forms(edge(h_i), :) for every column of `forms` (|E| x k, finite): the integral of each 1-form
/// along the path. InputError for a wrong row count or a non-finite value (naming the edge).
Eigen::RowVectorXd integrate_along(const Surface& s, const Eigen::MatrixXd& forms, const Path& halfedges);

// ---- 1-forms and per-face vectors -------------------------------------------------------------------------

/// Per-face vector of a 1-form: the mean over the face of its Whitney interpolant (its value at the barycenter),
/// W_f = (1/3) Σ_{edges ij of f} α_ij (∇λ_j − ∇λ_i). For a form closed on f this is the unique tangent vector
/// with W_f · (x_j − x_i) = α_ij on all three edges. |F| x 3.
MatrixX3d face_vectors_of_form(const Surface& s, const Eigen::VectorXd& form);
/// Relative closedness defect of a 1-form: max_f |d1 α|_f / max_e |α_e| (0 for the zero form).
double closedness_defect(const Surface& s, const Eigen::VectorXd& form, Index* worst_face = nullptr);

/// Where a harmonic field comes from (docs/fields.md "Reading the class").
enum class FieldInput { ClosedForm, FaceVectors, Coefficients };

struct HarmonicClassOptions {
  /// A closed form must have closedness_defect <= this; above it the input is refused.
  double closedness_tolerance = 1e-6;
};

/// Coefficients x (2g) of the cohomology class of a closed 1-form in the harmonic basis dual to `basis`:
/// x_i = ∮_{a_i} α (its periods along the basis loops). Throws InputError for a wrong size, a non-finite
/// value, or a defect above the tolerance (the message says how far from closed the form is and where).
Eigen::VectorXd periods_of_closed_form(const Surface& s, const HomologyBasis& basis, const Eigen::VectorXd& form,
                                       const HarmonicClassOptions& options = {});
/// Coefficients x of the harmonic part of a per-face vector field X (|F| x 3): the L2 projection onto the
/// harmonic fields Y_j = face_vectors_of_form(α_j), x = G⁻¹ (∫ X·Y_j), G_ij = ∫ Y_i·Y_j. Exact for any X (closed
/// or not): harmonic fields are L2-orthogonal to gradients and to rotated gradients, so the exact and
/// co-exact parts of X do not contribute. InputError for a wrong shape or a non-finite value (naming the face).
Eigen::VectorXd harmonic_coefficients_of_face_vectors(const Surface& s, const HarmonicBasis& harmonic,
                                                      const MatrixX3d& vectors);

/// A harmonic field on a surface: its class, its harmonic 1-form and per-face vectors.
struct HarmonicField {
  Eigen::VectorXd coefficients;  ///< in the harmonic basis (= periods along the basis loops)
  Eigen::VectorXd form;          ///< |E|, Σ_j coefficients_j α_j
  MatrixX3d vectors;             ///< |F| x 3, face_vectors_of_form(form)
};
HarmonicField harmonic_field(const Surface& s, const HarmonicBasis& harmonic, const Eigen::VectorXd& coefficients);

/// Transfer of a harmonic field A -> B: y = M̄ x, and B's harmonic field of that class. Then
/// ∮_{c'} β = ∮_c α for every loop c on A and any loop c' on B in the class M [c]. InputError for a
/// coefficient vector that is not 2g or M not unimodular / not 2g x 2g.
HarmonicField transfer_harmonic_field(const Surface& b, const HarmonicBasis& harmonic_b, const MatrixXi& homology_map,
                                      const Eigen::VectorXd& coefficients_a);

// ---- n-direction fields -----------------------------------------------------------------------------------

/// Per-face frames (rows): e1 = unit first edge, e2 = n × e1.
void face_frames(const Surface& s, MatrixX3d& e1, MatrixX3d& e2);
/// Angles of per-face vectors in the face frames. InputError naming the face when a vector is not finite or
/// has (almost) no component in the face plane.
Eigen::VectorXd angles_of_face_vectors(const Surface& s, const MatrixX3d& vectors, const std::string& what);
/// Unit per-face vectors cos θ e1 + sin θ e2.
MatrixX3d face_vectors_of_angles(const Surface& s, const Eigen::VectorXd& angles);

/// What homap reads off an n-direction field (docs/fields.md "Direction fields").
struct DirectionFieldAnalysis {
  int n = 1;
  /// Index of every vertex in units of 1/n (index = vertex_index[v] / n); Σ = n χ.
  Eigen::VectorXi vertex_index;
  /// Turning numbers along the basis loops a_i in units of 1/n, as a linear function of the class (read off
  /// along the surface's dual generators, see below).
  Eigen::VectorXi turning_numbers;
  /// Turning numbers (units of 1/n) along the dual generators: the field's rotation relative to the cycle's
  /// tangent, an integer for any field.
  Eigen::VectorXi generator_turning_numbers;
  /// Σ_e w_e (δ_e / n)², δ_e the field's rotation across dual edge e relative to Levi-Civita transport and
  /// w_e = |e| / |c_f − c_g| (c the face centroids): a discrete Dirichlet energy of the unit field.
  double dirichlet_energy = 0;
  /// Σ_e (δ_e / n)²: the connection norm the design minimizes.
  double rotation_norm = 0;
  /// Vertices with a nonzero index.
  std::vector<Index> singularities() const;
};

/// Analyzes per-face angles of an n-direction field (n in {1, 2, 4}) with respect to `basis`.
DirectionFieldAnalysis analyze_direction_field(const Surface& s, const HomologyBasis& basis,
                                               const Eigen::VectorXd& angles, int n);

/// A designed n-direction field.
struct DirectionField {
  Eigen::VectorXd angles;            ///< per face, in the face frames
  DirectionFieldAnalysis analysis;   ///< measured on `angles` (not copied from the prescription)
  double connection_residual = 0;    ///< max violation of the holonomy constraints (radians)
  /// Vertices whose measured index differs from the prescription (the connection turns by more than π/n across
  /// a dual edge next to them, which per-face angles cannot show); empty when the design is realized.
  std::vector<Index> unrealized;
  bool turning_realized = true;      ///< measured turning numbers equal the prescription
};

/// The smoothest n-direction field (minimum Σ_e x_e² over connection adjustments x, one sparse solve) with
/// vertex indices `vertex_index` (units of 1/n, Σ = n χ) and turning numbers `turning_numbers` (units of 1/n)
/// along the basis loops: a trivial connection. The direction of face 0 is `angle0`. InputError for wrong sizes,
/// n not in {1, 2, 4} and indices that do not sum to n χ.
DirectionField design_direction_field(const Surface& s, const HomologyBasis& basis, int n,
                                      const Eigen::VectorXi& vertex_index, const Eigen::VectorXi& turning_numbers,
                                      double angle0 = 0);

/// Transfer of an n-direction field A -> B.
struct DirectionFieldTransfer {
  DirectionFieldAnalysis on_a;      ///< read off the input
  Eigen::VectorXi vertex_index_b;   ///< the prescription on B: A's cones carried by `vertex_image` (summed)
  Eigen::VectorXi turning_numbers_b;  ///< the prescription on B: M̄ t_A
  DirectionField on_b;              ///< designed on B
};
/// Reads the field on A, carries each singular vertex v to vertex_image[v] on B (indices landing on one vertex
/// add up) and the turning numbers by t_B = M̄ t_A, and designs the field on B. InputError for wrong sizes, a
/// singular vertex without an image (vertex_image[v] < 0) or M not fitting the bases.
DirectionFieldTransfer transfer_direction_field(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                                                const HomologyBasis& basis_b, const MatrixXi& homology_map,
                                                const Eigen::VectorXd& angles_a, int n,
                                                const std::vector<Index>& vertex_image);

}  // namespace homap

namespace homap {

// ---- Field files (docs/fields.md "File formats") ----------------------------------------------------------

/// A 1-form file: either |E| lines of one value in homap's edge order (Surface::E()), or lines `i j value`, the
/// value on the edge from vertex i to vertex j (every edge exactly once, either direction). '#' comments.
Eigen::VectorXd read_edge_form(const std::string& path, const Surface& s);
/// Writes `i j value` lines (i < j, homap's edge order), atomically.
void write_edge_form(const std::string& path, const Surface& s, const Eigen::VectorXd& form);

/// A per-face field file: |F| lines, each one angle (radians, in the face frames) or three vector components.
struct FaceFieldFile {
  int columns = 0;        ///< 1 or 3
  Eigen::MatrixXd values; ///< |F| x columns
};
FaceFieldFile read_face_field(const std::string& path, const Surface& s);
/// Writes |F| lines of `x y z` (or one value per line for a single column), atomically; `header` lines are
/// written as '#' comments.
void write_face_rows(const std::string& path, const Eigen::MatrixXd& rows, const std::string& header);
/// ASCII PLY of the mesh with per-face properties vx vy vz (the field) and, when `vertex_index` is not empty,
/// a per-vertex int property `index` (singularity index numerators, units of 1/n). Atomic.
void write_face_field_ply(const std::string& path, const Surface& s, const MatrixX3d& vectors,
                          const Eigen::VectorXi& vertex_index = {});

/// For each point on B (face -1: none), the nearest corner of its face (Euclidean); -1 for no point.
std::vector<Index> nearest_corners(const Surface& b, const std::vector<Index>& face,
                                   const std::vector<Eigen::Vector2d>& uv);

}  // namespace homap
