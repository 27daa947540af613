// Transport of periodic potentials: identity maps, a Dehn twist written as every map kind, functional maps,
// and the reference pairs.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "homap/error.h"
#include "homap/harmonic.h"
#include "homap/homology.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "test_meshes.h"

namespace homap {
namespace {

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("homap_test_maps_" + name)).string();
}

struct Removed {  // deletes a temporary file at scope exit
  std::string path;
  ~Removed() { std::remove(path.c_str()); }
};

// Vertex loops of the grid torus: the longitude j = 0 and the meridian i = 0.
std::vector<std::vector<Index>> grid_loops(Index nu, Index nv) {
  std::vector<Index> longitude, meridian;
  for (Index i = 0; i < nu; ++i) longitude.push_back(i * nv);
  for (Index j = 0; j < nv; ++j) meridian.push_back(j);
  return {longitude, meridian};
}

Eigen::MatrixXd harmonic_forms(const Surface& s, const HomologyBasis& basis) { return harmonic_basis(s, basis).forms; }

// Dehn twist of the n x n grid torus: f(i, j) = (i, j − i); it maps vertices to vertices.
Index twist(Index v, Index n) {
  const Index i = v / n, j = v % n;
  return i * n + ((j - i) % n + n) % n;
}

void write_lines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const auto& line : lines) out << line << '\n';
}

TEST(Transport, IdentityVtpmAndV2vReproduceTheFieldsAndForms) {
  const Surface s = test::grid_torus(24, 12);
  const HomologyBasis basis = tree_cotree_basis(s);
  const Eigen::MatrixXd forms = harmonic_forms(s, basis);
  const Eigen::MatrixXcd z = periodic_potentials(s, forms);

  std::vector<SurfacePoint> identity;
  std::vector<std::string> v2v;
  for (Index v = 0; v < s.num_vertices(); ++v) {
    identity.push_back(vertex_point(s, v));
    v2v.push_back(std::to_string(v));
  }
  const Removed vtpm{temp_file("identity.vtpm")}, v2v_file{temp_file("identity.v2v")};
  write_vtpm(vtpm.path, s, identity);
  write_lines(v2v_file.path, v2v);

  // With a vanishing smoothness weight the transport is exact; with the default weight the regularizer moves
  // the fields by O(w) (measured: 1.9e-4 on z, 2.1e-5 on the forms) and loop integrals stay exact.
  TransportOptions exact;
  exact.smoothness_weight = 1e-12;
  exact.automatic_smoothness = false;
  const std::vector<Loop>& loops = basis.loops;
  for (const TransportOptions& options : {exact, TransportOptions{}}) {
    const bool is_exact = options.smoothness_weight < 1e-9;
    for (const auto& map : {vtpm_map(s, s, vtpm.path, options), v2v_map(s, s, v2v_file.path, options)}) {
      TransportStats stats;
      const Eigen::MatrixXcd zb = map->transport(z, stats);
      EXPECT_EQ(stats.samples, s.num_vertices());
      EXPECT_EQ(stats.near_zero, 0);
      EXPECT_LT((zb - z).cwiseAbs().maxCoeff(), is_exact ? 1e-8 : 1e-3) << stats.kind;
      const Eigen::MatrixXd decoded = transport_forms(s, s, forms, *map, stats);
      EXPECT_LT((decoded - forms).cwiseAbs().maxCoeff(), is_exact ? 1e-8 : 1e-4) << stats.kind;
      EXPECT_LT((loop_integrals(s, loops, decoded) - loop_integrals(s, loops, forms)).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(Transport, SmoothingIsTheOnlyDeviationOfAnIdentityMap) {
  // With a larger weight the fields move away from the originals, so the tolerance above is not vacuous.
  const Surface s = test::grid_torus(24, 12);
  const Eigen::MatrixXd forms = harmonic_forms(s, tree_cotree_basis(s));
  Correspondences pairs;
  for (Index v = 0; v < s.num_vertices(); ++v) pairs.on_a.push_back(vertex_point(s, v));
  pairs.on_b = pairs.on_a;
  TransportOptions strong;
  strong.smoothness_weight = 10;
  TransportStats stats;
  const Eigen::MatrixXd decoded = transport_forms(s, s, forms, *make_correspondence_map(s, s, pairs, "id", 0, strong), stats);
  EXPECT_GT((decoded - forms).cwiseAbs().maxCoeff(), 1e-6);
}

class DehnTwist : public ::testing::Test {
 protected:
  static constexpr Index n = 16;
  Surface s = test::grid_torus(n, n);
  HomologyBasis basis = basis_from_vertex_loops(s, grid_loops(n, n));
  Eigen::MatrixXd forms = harmonic_forms(s, basis);

  // ∮ over B's longitude / meridian of the transported forms (rows loops, columns forms).
  Eigen::MatrixXd periods(const InputMap& map, TransportStats& stats) const {
    return loop_integrals(s, basis.loops, transport_forms(s, s, forms, map, stats));
  }
  // ∮_b f(α_j) = ∮_{f⁻¹ b} α_j with f⁻¹(i, j) = (i, j + i): f⁻¹(longitude) = {(i, i)} ~ longitude + meridian
  // and f⁻¹(meridian) = meridian; α_j is dual to (longitude, meridian).
  static Eigen::Matrix2d expected() {
    Eigen::Matrix2d P;
    P << 1, 1, 0, 1;
    return P;
  }
};

TEST_F(DehnTwist, DenseVtpmIntegratesToTheExpectedIntegers) {
  std::vector<SurfacePoint> image;
  for (Index v = 0; v < s.num_vertices(); ++v) image.push_back(vertex_point(s, twist(v, n)));
  const Removed file{temp_file("twist.vtpm")};
  write_vtpm(file.path, s, image);
  TransportStats stats;
  const Eigen::MatrixXd P = periods(*vtpm_map(s, s, file.path), stats);
  EXPECT_LT((P - expected()).cwiseAbs().maxCoeff(), 1e-9) << P;
  EXPECT_EQ(stats.kind, "vtpm");
  EXPECT_EQ(stats.near_zero, 0);
}

TEST(Transport, TwistThroughFacesIntegratesToTheExpectedIntegers) {
  // On the 2n x n grid torus, f(i, j) = (i, j − i/2) is again one full Dehn twist, but odd rows land mid-edge,
  // so the vtpm carries real barycentric coordinates.
  const Index n = 12, nu = 2 * n;
  const Surface s = test::grid_torus(nu, n);
  const HomologyBasis basis = basis_from_vertex_loops(s, grid_loops(nu, n));
  const Eigen::MatrixXd forms = harmonic_forms(s, basis);
  std::vector<SurfacePoint> image;
  for (Index v = 0; v < s.num_vertices(); ++v) {
    const Index i = v / n, j = v % n;
    const Index j0 = ((j - (i + 1) / 2) % n + n) % n;  // floor(j − i/2) mod n
    const double t = i % 2 ? 0.5 : 0.0;                // j − i/2 = j0 + t
    // Face (p, qr, pr) of cell (i, j0) has pr = (i, j0 + 1) as corner 2: the point (1 − t) p + t pr.
    image.push_back({2 * (i * n + j0) + 1, 0.0, t});
  }
  const Removed file{temp_file("half_step_twist.vtpm")};
  write_vtpm(file.path, s, image);
  TransportStats stats;
  const auto map = vtpm_map(s, s, file.path);
  const Eigen::MatrixXd P = loop_integrals(s, basis.loops, transport_forms(s, s, forms, *map, stats));
  Eigen::Matrix2d expected;  // f⁻¹(i, j) = (i, j + i/2): over 2n rows the longitude gains one meridian
  expected << 1, 1, 0, 1;
  EXPECT_LT((P - expected).cwiseAbs().maxCoeff(), 1e-9) << P;
  EXPECT_EQ(stats.near_zero, 0);
}

TEST_F(DehnTwist, EveryKindGivesTheSameForms) {
  const Index nv = s.num_vertices();
  std::vector<SurfacePoint> image;
  std::vector<std::string> v2v, samples;
  std::vector<std::string> mtx = {"%%MatrixMarket matrix coordinate real general",
                                  std::to_string(nv) + " " + std::to_string(nv) + " " + std::to_string(nv)};
  Eigen::MatrixXd permutation = Eigen::MatrixXd::Zero(nv, nv);  // Π: row f(v) = e_v
  for (Index v = 0; v < nv; ++v) {
    const Index w = twist(v, n);
    image.push_back(vertex_point(s, w));
    v2v.push_back(std::to_string(w));
    const SurfacePoint pa = vertex_point(s, v), pb = vertex_point(s, w);
    samples.push_back(std::to_string(pa.face) + " " + std::to_string(pa.u) + " " + std::to_string(pa.v) + " " +
                      std::to_string(pb.face) + " " + std::to_string(pb.u) + " " + std::to_string(pb.v));
    mtx.push_back(std::to_string(w + 1) + " " + std::to_string(v + 1) + " 1");
    permutation(w, v) = 1;
  }
  const Removed vtpm{temp_file("kinds.vtpm")}, v2v_file{temp_file("kinds.v2v")},
      samples_file{temp_file("kinds.samples")}, mtx_file{temp_file("kinds.mtx")};
  write_vtpm(vtpm.path, s, image);
  write_lines(v2v_file.path, v2v);
  write_lines(samples_file.path, samples);
  write_lines(mtx_file.path, mtx);

  // Point kinds solve the same least squares; the soft map applies Π exactly, which the least squares match when
  // the smoothness weight vanishes (with the default weight they differ by O(w), periods stay the same).
  TransportOptions exact;
  exact.smoothness_weight = 1e-12;
  exact.automatic_smoothness = false;
  SoftMapOptions soft_exact;
  soft_exact.transport = exact;
  for (const TransportOptions& options : {exact, TransportOptions{}}) {
    TransportStats stats;
    const Eigen::MatrixXd reference = transport_forms(s, s, forms, *vtpm_map(s, s, vtpm.path, options), stats);
    EXPECT_LT((loop_integrals(s, basis.loops, reference) - expected()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((transport_forms(s, s, forms, *v2v_map(s, s, v2v_file.path, options), stats) - reference).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((transport_forms(s, s, forms, *samples_map(s, s, samples_file.path, options), stats) - reference).cwiseAbs().maxCoeff(), 1e-12);
    if (options.smoothness_weight == exact.smoothness_weight) {
      const Eigen::MatrixXd soft = transport_forms(s, s, forms, *soft_map(s, s, mtx_file.path, soft_exact), stats);
      EXPECT_EQ(stats.kind, "softmap");
      EXPECT_EQ(stats.filled, 0);
      EXPECT_LT((soft - reference).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
  TransportStats stats;
  const Eigen::MatrixXd soft = transport_forms(s, s, forms, *soft_map(s, s, mtx_file.path), stats);
  EXPECT_LT((loop_integrals(s, basis.loops, soft) - expected()).cwiseAbs().maxCoeff(), 1e-9);
  SoftMapOptions transposed;
  transposed.transposed = true;
  const Eigen::MatrixXd soft_t = transport_forms(
      s, s, forms, *make_soft_map(s, s, SparseMatrix(permutation.transpose().sparseView()), transposed), stats);
  EXPECT_LT((soft_t - soft).cwiseAbs().maxCoeff(), 1e-15);

  // Functional map C = Φ_B⁺ Π Φ_A with Φ_B⁺ = Φ_Bᵀ M_B (mass-orthonormal bases).
  const Index k = 30;
  Eigen::VectorXd lambda;
  const Eigen::MatrixXd phi = laplacian_eigenbasis(s, k, &lambda);
  const Eigen::MatrixXd C = phi.transpose() * lumped_mass(s).asDiagonal() * permutation * phi;
  const Eigen::MatrixXd fmap = transport_forms(s, s, forms, *make_functional_map(s, s, C, phi, phi), stats);
  EXPECT_EQ(stats.kind, "fmap");
  const Eigen::MatrixXd P = loop_integrals(s, basis.loops, fmap);
  EXPECT_LT((P - expected()).cwiseAbs().maxCoeff(), 1e-9) << P;
}

TEST(Eigenbasis, MassOrthonormalEigenfunctions) {
  const Surface s = test::grid_torus(20, 10);
  Eigen::VectorXd lambda;
  const Eigen::MatrixXd phi = laplacian_eigenbasis(s, 8, &lambda);
  const Eigen::VectorXd m = lumped_mass(s);
  const SparseMatrix L = cotan_laplacian(s);
  EXPECT_LT((phi.transpose() * m.asDiagonal() * phi - Eigen::MatrixXd::Identity(8, 8)).norm(), 1e-8);
  EXPECT_NEAR(lambda[0], 0, 1e-8);  // constants
  for (Index j = 0; j < 8; ++j) {
    if (j > 0) {
      EXPECT_LE(lambda[j - 1], lambda[j] + 1e-12);
    }
    const Eigen::VectorXd residual = L * phi.col(j) - lambda[j] * m.cwiseProduct(phi.col(j));
    EXPECT_LT(residual.norm(), 1e-7 * (1 + lambda[j]));
  }
  EXPECT_THROW(laplacian_eigenbasis(s, 0), InputError);
  EXPECT_THROW(laplacian_eigenbasis(s, s.num_vertices()), InputError);
}

TEST(OperatorMaps, EmptyRowsAreFilledHarmonically) {
  const Surface s = test::grid_torus(24, 12);
  const Eigen::MatrixXd forms = harmonic_forms(s, tree_cotree_basis(s));
  const Index nv = s.num_vertices();
  std::vector<Eigen::Triplet<double>> one_hot;
  for (Index v = 0; v < nv; ++v)
    if (v % 5) one_hot.emplace_back(v, v, 2.0);  // every 5th row empty; weights are normalized
  SparseMatrix W(nv, nv);
  W.setFromTriplets(one_hot.begin(), one_hot.end());
  TransportStats stats;
  const auto map = make_soft_map(s, s, W);
  const Eigen::MatrixXcd z = periodic_potentials(s, forms), zb = map->transport(z, stats);
  EXPECT_EQ(stats.filled, (nv + 4) / 5);
  EXPECT_EQ(stats.samples, nv - (nv + 4) / 5);
  EXPECT_EQ(stats.near_zero, 0);
  EXPECT_LT((zb.cwiseAbs().array() - 1).abs().maxCoeff(), 1e-12);
  // Kept rows are the originals; filled rows interpolate their neighbours closely on this smooth field.
  for (Index v = 0; v < nv; ++v) EXPECT_LT(std::abs(zb(v, 0) - z(v, 0)), v % 5 ? 1e-12 : 0.05);
}

TEST(PointMaps, SparseLandmarksGiveUnnormalizedFits) {
  // The fit's modulus is its confidence (InputMap::transport): about 1 at the exact landmarks, less between
  // them; its phase decodes to the same forms as the normalized field.
  const Surface s = test::grid_torus(24, 12);
  Correspondences pairs;
  for (Index v = 0; v < s.num_vertices(); v += 23) {
    pairs.on_a.push_back(vertex_point(s, v));
    pairs.on_b.push_back(vertex_point(s, v));
  }
  const Eigen::MatrixXd forms = harmonic_forms(s, tree_cotree_basis(s));
  const Eigen::MatrixXcd z = periodic_potentials(s, forms);
  TransportStats stats;
  const auto map = make_correspondence_map(s, s, pairs, "landmarks");
  const Eigen::MatrixXcd zb = map->transport(z, stats);
  EXPECT_EQ(stats.samples, Index(pairs.on_a.size()));
  ASSERT_TRUE(zb.allFinite());
  for (Index v = 0; v < s.num_vertices(); v += 23)
    for (Index j = 0; j < zb.cols(); ++j) {
      EXPECT_GT(std::abs(zb(v, j)), 0.9) << v;
      EXPECT_LT(std::abs(std::arg(zb(v, j) * std::conj(z(v, j)))), 0.05) << v;
    }
  EXPECT_LT(zb.cwiseAbs().minCoeff(), 0.99);
  Eigen::MatrixXcd unit = zb;
  for (Index i = 0; i < unit.size(); ++i) unit.data()[i] /= std::abs(unit.data()[i]);
  EXPECT_LT((decode_forms(s, zb) - decode_forms(s, unit)).cwiseAbs().maxCoeff(), 1e-12);
}

// ---- reference pairs ----------------------------------------------------------------------------------------

struct Pair {
  std::string a, b;
};

Eigen::MatrixXd reference_periods(const Surface& a, const Surface& b, const InputMap& map, TransportStats& stats) {
  const Eigen::MatrixXd forms = harmonic_forms(a, tree_cotree_basis(a));
  const Eigen::MatrixXd decoded = transport_forms(a, b, forms, map, stats);
  return loop_integrals(b, tree_cotree_basis(b).loops, decoded);
}

void report(const std::string& name, const Eigen::MatrixXd& P, const TransportStats& stats) {
  std::cout << "[ maps     ] " << name << " (" << stats.kind << ", samples " << stats.samples << ", clamped "
            << stats.clamped << ", filled " << stats.filled << ", near zero " << stats.near_zero
            << "): loop integrals over B's basis (rows loops, columns forms)\n"
            << P << "\n";
  for (Index k = 0; k < P.size(); ++k) EXPECT_NEAR(P(k), std::round(P(k)), 1e-9) << name;
}

TEST(Reference, DenseVtpmPairs) {
  HOMAP_REQUIRE_SHARED(dir_probe, "reference/double_torus_blocky.obj");
  const std::string dir = std::filesystem::path(dir_probe).parent_path().string() + "/";
  const std::vector<std::tuple<std::string, std::string, std::string>> pairs = {
      {"double_torus_round_iso.obj", "double_torus_blocky.obj", "double_torus_round_iso_on_blocky_id.vtpm"},
      {"double_torus_round_iso.obj", "double_torus_blocky.obj", "double_torus_round_iso_on_blocky_handle_twist.vtpm"},
      {"double_torus_round_iso.obj", "double_torus_blocky.obj", "double_torus_round_iso_on_blocky_half_twist.vtpm"},
      {"double_torus_round_iso.obj", "double_torus_blocky.obj", "double_torus_round_iso_on_blocky_full_twist.vtpm"},
      {"bob_tri.obj", "donut.obj", "bob_tri_on_donut.vtpm"},
      {"pretzel.obj", "three_hole_smooth.obj", "pretzel_on_three_hole_smooth.vtpm"}};
  for (const auto& [fa, fb, fm] : pairs) {
    const Surface a = read_surface(dir + fa), b = read_surface(dir + fb);
    TransportStats stats;
    const Eigen::MatrixXd P = reference_periods(a, b, *vtpm_map(a, b, dir + fm), stats);
    report(fm, P, stats);
    // The double-torus and bob maps are homeomorphisms up to small defects, so their periods are unimodular;
    // the pretzel map is the paper's example where integrating (Eq. 17) fails (Fig. 11): no such check.
    if (fm.rfind("pretzel", 0) != 0) {
      EXPECT_EQ(std::abs(std::round(P.determinant())), 1.0) << fm;
    }
  }
}

TEST(Reference, LandmarkPairs) {
  HOMAP_REQUIRE_SHARED(dir_probe, "reference/pyramid_frame.pinned");
  const std::string dir = std::filesystem::path(dir_probe).parent_path().string() + "/";
  for (const auto& [fa, fb, la, lb] : std::vector<std::tuple<std::string, std::string, std::string, std::string>>{
           {"bob_tri.obj", "donut.obj", "bob_tri_donut.pinned", "donut_bob.pinned"},
           {"pyramid_frame.obj", "eiffel_tower.obj", "pyramid_frame.pinned", "eiffel_tower.pinned"}}) {
    const Surface a = read_surface(dir + fa), b = read_surface(dir + fb);
    TransportStats stats;
    report(la, reference_periods(a, b, *landmark_map(a, b, dir + la, dir + lb), stats), stats);
  }
}

TEST(Reference, ShrecProjectionAfterAlignment) {
  HOMAP_REQUIRE_SHARED(dir_probe, "reference/shrec07_108.vts");
  const std::string dir = std::filesystem::path(dir_probe).parent_path().string() + "/";
  const Surface a = read_surface(dir + "shrec07_108.off"), b = read_surface(dir + "shrec07_105.off");
  ProjectionOptions options;
  options.align_with = read_landmarks(dir + "shrec07_108.vts", dir + "shrec07_105.vts", a, b);
  options.scale = AlignScale::Auto;  // the scales differ: auto must scale

  TransportStats stats;
  report("shrec07_108 -> shrec07_105", reference_periods(a, b, *projection_map(a, b, options), stats), stats);
  EXPECT_EQ(stats.samples, a.num_vertices());
  ASSERT_TRUE(stats.alignment.has_value());
  EXPECT_EQ(stats.alignment->model, "similarity");
  EXPECT_LT(stats.alignment->similarity_rms, stats.alignment->rigid_rms);
}

}  // namespace
}  // namespace homap
