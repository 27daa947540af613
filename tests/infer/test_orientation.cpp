// Orientation-reversing maps and self-maps (issue 16 §1): face-flipped and mirrored copies, and the symmetries
// of generated surfaces, checked against the homology action computed by mapping the basis loops vertex by vertex.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <queue>

#include "homap/generate.h"
#include "homap/infer.h"
#include "homap/result_format.h"
#include "homap/maps.h"
#include "test_meshes.h"

using namespace homap;

namespace {

Surface generated(int genus) {
  GenerateOptions o;
  o.genus = genus;
  o.target_vertices = 1500;
  return generate_surface(o);
}

Surface flipped(const Surface& s, bool mirror) {
  MatrixX3d V = s.V();
  if (mirror) V.col(0) *= -1;
  MatrixX3i F = s.F();
  F.col(1).swap(F.col(2));
  return Surface(V, F, s.source() + (mirror ? "-mirrored" : "-flipped"));
}

std::unique_ptr<InputMap> vertex_map(const Surface& a, const Surface& b, const std::vector<Index>& image) {
  std::vector<SurfacePoint> points;
  for (Index v : image) points.push_back(vertex_point(b, v));
  return make_correspondence_map(a, b, vertex_correspondences(a, points), "v2v");
}

std::vector<Index> identity(const Surface& s) {
  std::vector<Index> id(size_t(s.num_vertices()));
  for (Index v = 0; v < s.num_vertices(); ++v) id[size_t(v)] = v;
  return id;
}

// v -> the vertex of b nearest to T(x_v) (brute force).
template <typename Transform>
std::vector<Index> nearest_vertex_map(const Surface& a, const Surface& b, Transform T) {
  std::vector<Index> image;
  for (Index v = 0; v < a.num_vertices(); ++v) {
    const Eigen::Vector3d p = T(a.position(v));
    Index best = 0;
    (b.V().rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
    image.push_back(best);
  }
  return image;
}

// Breadth-first path from u to w, both ends included.
std::vector<Index> bfs_path(const Surface& s, Index u, Index w) {
  std::vector<Index> parent(size_t(s.num_vertices()), -1);
  std::queue<Index> q;
  q.push(u);
  parent[size_t(u)] = u;
  while (!q.empty() && parent[size_t(w)] < 0) {
    const Index v = q.front();
    q.pop();
    const Index h0 = s.vertex_halfedge(v);
    Index h = h0;
    do {
      const Index x = s.head(h);
      if (parent[size_t(x)] < 0) parent[size_t(x)] = v, q.push(x);
      h = s.next_around(h);
    } while (h != h0);
  }
  std::vector<Index> path{w};
  while (path.back() != u) path.push_back(parent[size_t(path.back())]);
  return {path.rbegin(), path.rend()};
}

// The homology map of a vertex map, brute force: each basis loop of A mapped vertex by vertex (gaps closed by
// shortest edge paths) and its class read off on B by intersection numbers.
MatrixXi action_on_homology(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                            const HomologyBasis& basis_b, const std::vector<Index>& image) {
  const Index n = Index(basis_a.loops.size());
  MatrixXi M(n, n);
  for (Index j = 0; j < n; ++j) {
    const std::vector<Index> loop = loop_vertices(a, basis_a.loops[size_t(j)]);
    std::vector<Index> mapped;
    for (size_t k = 0; k < loop.size(); ++k) {
      const Index u = image[size_t(loop[k])], w = image[size_t(loop[(k + 1) % loop.size()])];
      const std::vector<Index> step = bfs_path(b, u, w);
      mapped.insert(mapped.end(), step.begin(), step.end() - 1);
    }
    M.col(j) = homology_coordinates(b, basis_b, loop_from_vertices(b, mapped));
  }
  return M;
}

// Pfaffian of a small antisymmetric integer matrix by expansion along the first row.
long long pfaffian(const MatrixXi& a) {
  const Index n = a.rows();
  if (n == 0) return 1;
  long long total = 0;
  for (Index j = 1; j < n; ++j) {
    if (a(0, j) == 0) continue;
    std::vector<Index> keep;
    for (Index k = 1; k < n; ++k)
      if (k != j) keep.push_back(k);
    MatrixXi minor(n - 2, n - 2);
    for (Index r = 0; r < n - 2; ++r)
      for (Index c = 0; c < n - 2; ++c) minor(r, c) = a(keep[size_t(r)], keep[size_t(c)]);
    total += (j % 2 ? 1 : -1) * a(0, j) * pfaffian(minor);
  }
  return total;
}

// Pf(M̄ X M̄ᵀ) = det(M̄) Pf(X) with X = ±Ω_A: det M̄ = (±1)^g Pf(Ω_B) / Pf(Ω_A), and C ≈ M̄ has its sign.
void expect_determinant(const InferResult& r, Orientation o, const std::string& what) {
  const int g = r.genus;
  const long long sign = o == Orientation::Reversing && g % 2 ? -1 : 1;
  const long long expected = sign * pfaffian(r.basis_b.intersection_form) * pfaffian(r.basis_a.intersection_form);
  EXPECT_EQ(integer_determinant(r.matching.cohomology_map), expected) << what;
  EXPECT_GT(r.problem.target.determinant() * double(expected), 0) << what << ": det C";
}

MatrixXi product(const MatrixXi& m, const MatrixXi& omega) { return m.transpose() * omega * m; }

void expect_consistent(const InferResult& r, Orientation expected, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(r.matching.status, MatchingStatus::Optimal);
  EXPECT_EQ(r.orientation.orientation, expected);
  const MatrixXi& M = r.matching.homology_map;
  const MatrixXi sign_a = oriented_form(r.basis_a.intersection_form, expected);
  EXPECT_EQ(product(M, r.basis_b.intersection_form), sign_a) << "Mᵀ Ω_B M must be ±Ω_A";
  EXPECT_EQ(r.problem.omega_a, sign_a);
  EXPECT_TRUE(is_symplectic(r.matching.cohomology_map, sign_a, r.basis_b.intersection_form));
  if (r.matching.runner_up) {
    EXPECT_TRUE(is_symplectic(*r.matching.runner_up, sign_a, r.basis_b.intersection_form)) << "runner-up";
    ASSERT_TRUE(r.matching.runner_up_homology_map);
    EXPECT_EQ(product(*r.matching.runner_up_homology_map, r.basis_b.intersection_form), sign_a) << "runner-up M";
  }
  // The other orientation's best answer satisfies the other constraint.
  ASSERT_TRUE(r.orientation.other_cohomology_map);
  EXPECT_TRUE(is_symplectic(*r.orientation.other_cohomology_map, MatrixXi(-sign_a), r.basis_b.intersection_form));
}

}  // namespace

// B = A with every face flipped, identity map: with the same loops on both (Ω_B = −Ω_A) the answer is exactly I,
// and with B's own tree-cotree basis it is the loops' image read off on B.
class FlippedCopy : public ::testing::TestWithParam<int> {};

TEST_P(FlippedCopy, IsReversingWithTheIdentityAction) {
  const int genus = GetParam();
  const Surface a = generated(genus);
  for (bool mirror : {false, true}) {
    const Surface b = flipped(a, mirror);
    const auto map = vertex_map(a, b, identity(a));
    const std::string what = std::string(mirror ? "mirrored" : "flipped") + " genus " + std::to_string(genus);

    InferOptions same_loops;
    same_loops.loops_a = same_loops.loops_b = std::vector<std::vector<Index>>{};
    for (const Loop& loop : tree_cotree_basis(a).loops) same_loops.loops_a->push_back(loop_vertices(a, loop));
    same_loops.loops_b = same_loops.loops_a;
    const InferResult r = infer_homology_map(a, b, *map, same_loops);
    EXPECT_EQ(r.basis_b.intersection_form, MatrixXi(-r.basis_a.intersection_form)) << what;
    expect_consistent(r, Orientation::Reversing, what);
    EXPECT_EQ(r.matching.homology_map, MatrixXi::Identity(2 * genus, 2 * genus)) << what;
    EXPECT_TRUE(r.orientation.decided) << what;
    EXPECT_GT(r.orientation.margin, kMinOrientationMargin) << what;
    EXPECT_LT(r.orientation.form_sign, -0.9) << what;
    expect_determinant(r, Orientation::Reversing, what);
    EXPECT_TRUE(r.confidence.warnings.empty()) << what << ": " << r.confidence.warnings.front();

    const InferResult own = infer_homology_map(a, b, *map);
    expect_consistent(own, Orientation::Reversing, what + ", own bases");
    EXPECT_EQ(own.matching.homology_map,
              action_on_homology(a, own.basis_a, b, own.basis_b, identity(a))) << what;
    expect_determinant(own, Orientation::Reversing, what + ", own bases");
  }
}

INSTANTIATE_TEST_SUITE_P(Genus, FlippedCopy, ::testing::Values(1, 2, 3, 4));

TEST(Orientation, ForcingTheWrongOrientationSaysSo) {
  const Surface a = generated(2);
  const Surface b = flipped(a, false);
  const auto map = vertex_map(a, b, identity(a));
  InferOptions forced;
  forced.orientation = OrientationMode::Preserving;
  const InferResult r = infer_homology_map(a, b, *map, forced);
  expect_consistent(r, Orientation::Preserving, "forced preserving on a flipped copy");
  EXPECT_LT(r.orientation.margin, -kMinOrientationMargin);
  EXPECT_EQ(r.confidence.support, Support::Ambiguous);
  ASSERT_FALSE(r.confidence.warnings.empty());
  EXPECT_NE(r.confidence.warnings.back().find("forced to preserving"), std::string::npos) << r.confidence.warnings.back();

  // Forcing the right one changes nothing but the mode.
  forced.orientation = OrientationMode::Reversing;
  const InferResult right = infer_homology_map(a, b, *map, forced);
  const InferResult automatic = infer_homology_map(a, b, *map);
  expect_consistent(right, Orientation::Reversing, "forced reversing");
  EXPECT_EQ(right.matching.homology_map, automatic.matching.homology_map);
  EXPECT_EQ(right.matching.nodes, automatic.matching.nodes);
  EXPECT_TRUE(right.confidence.warnings.empty());
}

TEST(Orientation, AMapWithoutInformationLeavesItUndecidedAndSaysSo) {
  // Every vertex of the torus to one vertex: C = 0, both orientations fit equally (badly).
  const Surface torus = test::grid_torus(16, 8);
  const auto map = vertex_map(torus, torus, std::vector<Index>(size_t(torus.num_vertices()), 0));
  const InferResult r = infer_homology_map(torus, torus, *map);
  EXPECT_FALSE(r.orientation.decided);
  EXPECT_EQ(r.orientation.orientation, Orientation::Preserving) << "the default without evidence";
  EXPECT_EQ(MatrixXi(product(r.matching.homology_map, r.basis_b.intersection_form)), r.basis_a.intersection_form);
  EXPECT_LT(r.orientation.margin, kMinOrientationMargin);
  EXPECT_EQ(r.confidence.support, Support::Ambiguous);
  bool said = false;
  for (const std::string& w : r.confidence.warnings) said |= w.find("does not decide the orientation") != std::string::npos;
  EXPECT_TRUE(said);
}

// Symmetries of the ring chain (centred, bent in the xy-plane, symmetric under x -> −x and z -> −z), each mapped
// onto the surface itself by nearest vertices. The same mesh has the same basis on both sides, so M is the
// symmetry's matrix on H1 in one basis: an involution here, with the trace of its action.
struct Symmetry {
  const char* name;
  Eigen::Vector3d scale;
  Orientation orientation;
};
const Symmetry kSymmetries[] = {
    {"reflection z", {1, 1, -1}, Orientation::Reversing},
    {"reflection x", {-1, 1, 1}, Orientation::Reversing},
    {"rotation about y by pi", {-1, 1, -1}, Orientation::Preserving},
    {"identity", {1, 1, 1}, Orientation::Preserving},
};

class SelfMap : public ::testing::TestWithParam<int> {};

TEST_P(SelfMap, SymmetriesActAsComputedFromTheirLoops) {
  const int genus = GetParam();
  const Surface s = generated(genus);
  const Index n = 2 * genus;
  for (const Symmetry& sym : kSymmetries) {
    const std::string what = std::string(sym.name) + ", genus " + std::to_string(genus);
    const std::vector<Index> image =
        nearest_vertex_map(s, s, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(sym.scale.cwiseProduct(x)); });
    const auto map = vertex_map(s, s, image);
    const InferResult r = infer_homology_map(s, s, *map);
    expect_consistent(r, sym.orientation, what);
    EXPECT_TRUE(r.orientation.decided) << what << ", margin " << r.orientation.margin;
    ASSERT_EQ(r.basis_a.intersection_form, r.basis_b.intersection_form);
    const MatrixXi& M = r.matching.homology_map;
    EXPECT_EQ(M, action_on_homology(s, r.basis_a, s, r.basis_b, image)) << what;
    expect_determinant(r, sym.orientation, what);
    EXPECT_EQ(MatrixXi(M * M), MatrixXi::Identity(n, n)) << what << ": every one is an involution";
    if (sym.scale == Eigen::Vector3d(1, 1, 1)) {
      EXPECT_EQ(M, MatrixXi::Identity(n, n));
    }
    // z -> −z fixes each hole's loop (in the plane z = 0) and reverses each ring's meridian: eigenvalues ±1, g each.
    if (sym.scale == Eigen::Vector3d(1, 1, -1)) {
      EXPECT_EQ(M.trace(), 0) << what;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Genus, SelfMap, ::testing::Values(1, 2, 3, 4));

TEST(Orientation, ResultJsonReportsIt) {
  const Surface a = generated(1);
  const Surface b = flipped(a, true);
  const auto map = vertex_map(a, b, identity(a));
  const std::string json = result_json(infer_homology_map(a, b, *map), a, b);
  EXPECT_NE(json.find("\"orientation\": \"reversing\""), std::string::npos);
  for (const char* key : {"\"orientation_evidence\"", "\"margin\"", "\"form_sign\"", "\"other_objective\"",
                          "\"other_cohomology_map\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}
