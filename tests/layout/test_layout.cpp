// Layout transfer: the embedded layouts checked independently of the library's own verification (paths simple
// and disjoint, cyclic orders at the nodes read off the refined meshes, cycle classes read on the ORIGINAL
// meshes), on generated surfaces with M = I and a handle twist, on the double torus with the reference maps, and
// every bad-input path.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>

#include "homap/error.h"
#include "homap/generate.h"
#include "homap/infer.h"
#include "homap/io.h"
#include "homap/layout.h"
#include "homap/maps.h"
#include "homap/paths.h"
#include "refined_loops.h"
#include "test_files.h"
#include "test_meshes.h"

namespace homap {
namespace {

/// The closed vertex sequence of a cycle of layout edges (signed codes) on one side's refined mesh.
std::vector<Index> cycle_vertices(const LayoutSide& side, const std::vector<int>& codes) {
  std::vector<Index> out;
  for (int c : codes) {
    std::vector<Index> p = side.paths[std::size_t(std::abs(c) - 1)];
    if (c < 0) std::reverse(p.begin(), p.end());
    out.insert(out.end(), p.begin(), p.end() - 1);
  }
  return out;
}

/// Classes of the cycles read on the original mesh (test::classes_on_original).
MatrixXi classes_on_original(const LayoutSide& side, const std::vector<std::vector<int>>& cycles,
                             const Surface& original, const HomologyBasis& basis) {
  std::vector<std::vector<Index>> loops;
  for (const auto& c : cycles) loops.push_back(cycle_vertices(side, c));
  return test::classes_on_original(side.mesh, loops, original, basis);
}

/// Independent checks of one side: each path runs along edges between its nodes, is simple, avoids the other
/// nodes; two paths share no vertex but common end nodes. Returns the cyclic order of path ends at every node
/// (canonical start at the largest code), read from the mesh.
std::vector<std::vector<int>> check_side(const LayoutSide& side, const Layout& layout) {
  const Surface& s = side.mesh.surface;
  std::set<Index> nodes(side.nodes.begin(), side.nodes.end());
  EXPECT_EQ(nodes.size(), side.nodes.size());
  std::vector<int> owner(s.num_vertices(), -1);
  for (std::size_t k = 0; k < side.paths.size(); ++k) {
    const auto& p = side.paths[k];
    EXPECT_EQ(p.front(), side.nodes[std::size_t(layout.edges[k].from)]);
    EXPECT_EQ(p.back(), side.nodes[std::size_t(layout.edges[k].to)]);
    for (std::size_t i = 0; i + 1 < p.size(); ++i) EXPECT_GE(s.find_halfedge(p[i], p[i + 1]), 0);
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      EXPECT_EQ(nodes.count(p[i]), 0u) << "edge " << k << " passes through a node";
      EXPECT_EQ(owner[p[i]], -1) << "edge " << k << " meets edge " << owner[p[i]] << " at vertex " << p[i];
      owner[p[i]] = int(k);
    }
  }
  std::vector<std::vector<int>> rotation;
  for (std::size_t i = 0; i < side.nodes.size(); ++i) {
    std::vector<int> ends;
    for (Index h0 = s.vertex_halfedge(side.nodes[i]), h = h0;;) {
      for (std::size_t k = 0; k < side.paths.size(); ++k) {
        const auto& p = side.paths[k];
        if (layout.edges[k].from == int(i) && p[1] == s.head(h)) ends.push_back(int(k) + 1);
        if (layout.edges[k].to == int(i) && p[p.size() - 2] == s.head(h)) ends.push_back(-int(k) - 1);
      }
      h = s.next_around(h);
      if (h == h0) break;
    }
    if (!ends.empty()) std::rotate(ends.begin(), std::max_element(ends.begin(), ends.end()), ends.end());
    rotation.push_back(ends);
  }
  return rotation;
}

/// Everything a transferred layout must satisfy, read independently; returns B's classes read on B.
MatrixXi check(const LayoutTransfer& t, const Layout& layout, const Surface& a, const HomologyBasis& ba,
               const Surface& b, const HomologyBasis& bb) {
  const auto rotation_a = check_side(t.a, layout), rotation_b = check_side(t.b, layout);
  EXPECT_EQ(rotation_a, rotation_b);
  for (const auto& r : rotation_a) EXPECT_FALSE(r.empty());
  EXPECT_EQ(t.cycles.size(), layout.edges.size() - layout.nodes.size() + 1);  // connected layouts here
  const MatrixXi on_a = classes_on_original(t.a, t.cycles, a, ba), on_b = classes_on_original(t.b, t.cycles, b, bb);
  EXPECT_EQ(on_a, t.a.cycle_classes);
  EXPECT_EQ(on_b, t.b.cycle_classes);
  return on_b;
}

/// A layout around basis loop `k` of A: three nodes on it joined by its arcs (given paths), two further nodes at
/// the vertices farthest from it, joined by computed paths to the loop's nodes and to each other.
Layout loop_layout(const Surface& a, const HomologyBasis& ba, int k) {
  const std::vector<Index> loop = loop_vertices(a, ba.loops[std::size_t(k)]);
  const std::size_t n = loop.size();
  Layout layout;
  layout.source = "loop layout";
  layout.nodes = {loop[0], loop[n / 3], loop[2 * n / 3]};
  const std::size_t cut[4] = {0, n / 3, 2 * n / 3, n};
  for (int i = 0; i < 3; ++i) {
    LayoutEdge e{i, (i + 1) % 3, {}, 0};
    for (std::size_t j = cut[i]; j <= cut[i + 1]; ++j) e.path.push_back(loop[j % n]);
    layout.edges.push_back(e);
  }
  std::vector<double> d(a.num_vertices(), std::numeric_limits<double>::infinity());
  for (int extra = 0; extra < 2; ++extra) {
    const std::vector<Index>& far_from = extra == 0 ? loop : layout.nodes;
    for (Index v = 0; v < a.num_vertices(); ++v)
      for (Index w : far_from) d[v] = std::min(d[v], (a.position(v) - a.position(w)).norm());
    layout.nodes.push_back(Index(std::max_element(d.begin(), d.end()) - d.begin()));
  }
  for (const auto& [u, v] : std::vector<std::pair<int, int>>{{3, 0}, {3, 1}, {4, 2}, {4, 3}})
    layout.edges.push_back({u, v, {}, 0});
  return layout;
}

/// A homology class with non-zero intersection with class c (so a twist along c changes it).
int loop_crossing(const HomologyBasis& ba, int c) {
  for (int k = 0; k < int(ba.loops.size()); ++k)
    if (ba.intersection_form(c, k) != 0) return k;
  return -1;
}

using test::deformed;

TEST(Layout, GeneratedSurfaceIdentityAndHandleTwist) {
  for (int g : {2, 3}) {
    SCOPED_TRACE(g);
    GenerateOptions o;
    o.genus = g;
    o.target_vertices = 3000;
    const Surface a = generate_surface(o);
    const Surface b = deformed(a);
    const HomologyBasis ba = tree_cotree_basis(a);
    std::vector<std::vector<Index>> loops;
    for (const Loop& l : ba.loops) loops.push_back(loop_vertices(a, l));
    const HomologyBasis bb = basis_from_vertex_loops(b, loops);
    const MatrixXi id = MatrixXi::Identity(2 * g, 2 * g);
    Eigen::VectorXi c = Eigen::VectorXi::Zero(2 * g);
    c[0] = 1;
    const MatrixXi twist = id + c * (c.transpose() * ba.intersection_form);
    const int k = loop_crossing(ba, 0);
    ASSERT_GE(k, 0);
    const Layout layout = loop_layout(a, ba, k);
    LayoutOptions options;
    for (Index v : layout.nodes) options.node_vertices_b.push_back(v);  // same connectivity: same vertices
    const LayoutTransfer plain = layout_transfer(a, ba, b, bb, id, layout, options);
    const LayoutTransfer twisted = layout_transfer(a, ba, b, bb, twist, layout, options);
    const MatrixXi on_b_id = check(plain, layout, a, ba, b, bb);
    const MatrixXi on_b_twist = check(twisted, layout, a, ba, b, bb);
    EXPECT_EQ(plain.a.cycle_classes, twisted.a.cycle_classes);  // A's side ignores M
    EXPECT_EQ(on_b_id, plain.a.cycle_classes);
    EXPECT_EQ(on_b_twist, twist * twisted.a.cycle_classes);
    EXPECT_EQ(on_b_twist - on_b_id, (twist - id) * plain.a.cycle_classes);
    EXPECT_NE(on_b_twist, on_b_id) << "the loop cycle crosses the twist's curve";
    EXPECT_TRUE(plain.classes_match && twisted.classes_match);
  }
}

struct Reference {
  Surface a, b;
  InferResult result;
};

Reference double_torus(const std::string& map) {
  const std::string dir = "reference/";
  Surface a = read_surface(test::shared_data(dir + "double_torus_round_iso.obj"));
  Surface b = read_surface(test::shared_data(dir + "double_torus_blocky.obj"));
  InferOptions o;
  o.matching.time_limit = 30;
  const auto input = vtpm_map(a, b, test::shared_data(dir + "double_torus_round_iso_on_blocky_" + map + ".vtpm"));
  InferResult r = infer_homology_map(a, b, *input, o);
  return {std::move(a), std::move(b), std::move(r)};
}

LayoutOptions nodes_from_map(const Reference& r, const Layout& layout, const std::string& map) {
  const VertexToPointMap f =
      read_vtpm(test::shared_data("reference/double_torus_round_iso_on_blocky_" + map + ".vtpm"), r.a, r.b);
  LayoutOptions o;
  for (Index v : layout.nodes) o.node_points_b.push_back(f.image[std::size_t(v)]);
  return o;
}

TEST(Layout, DoubleTorusHandleTwistIsReproducedAndPlainPathsLoseIt) {
  HOMAP_REQUIRE_SHARED(path, "reference/double_torus_round_iso_on_blocky_handle_twist.vtpm");
  const Reference twist = double_torus("handle_twist"), id = double_torus("id");
  const MatrixXi& m_twist = twist.result.matching.homology_map;
  const MatrixXi& m_id = id.result.matching.homology_map;
  ASSERT_NE(m_twist, m_id);
  ASSERT_EQ(twist.result.basis_a.intersection_form, id.result.basis_a.intersection_form);
  // A cycle along a basis loop whose image the twist changes.
  int k = -1;
  for (int j = 0; j < 4 && k < 0; ++j)
    if (m_twist.col(j) != m_id.col(j)) k = j;
  ASSERT_GE(k, 0);
  const Layout layout = loop_layout(twist.a, twist.result.basis_a, k);
  const auto& [ba, bb] = std::tie(twist.result.basis_a, twist.result.basis_b);
  const LayoutTransfer t =
      layout_transfer(twist.a, ba, twist.b, bb, m_twist, layout, nodes_from_map(twist, layout, "handle_twist"));
  const LayoutTransfer i = layout_transfer(id.a, id.result.basis_a, id.b, id.result.basis_b, m_id, layout,
                                           nodes_from_map(id, layout, "id"));
  const MatrixXi on_b_twist = check(t, layout, twist.a, ba, twist.b, bb);
  const MatrixXi on_b_id = check(i, layout, id.a, id.result.basis_a, id.b, id.result.basis_b);
  EXPECT_EQ(on_b_twist, m_twist * t.a.cycle_classes);
  EXPECT_EQ(on_b_id, m_id * i.a.cycle_classes);
  EXPECT_EQ(t.a.cycle_classes, i.a.cycle_classes);
  EXPECT_EQ(on_b_twist - on_b_id, (m_twist - m_id) * t.a.cycle_classes);  // exactly as the Ms differ
  EXPECT_NE(on_b_twist, on_b_id);
  // Plain shortest paths in A's cyclic orders: at least one cycle loses the twist.
  LayoutOptions plain_options = nodes_from_map(twist, layout, "handle_twist");
  plain_options.homology_constraint = false;
  const LayoutTransfer plain = layout_transfer(twist.a, ba, twist.b, bb, m_twist, layout, plain_options);
  const MatrixXi on_b_plain = check(plain, layout, twist.a, ba, twist.b, bb);
  EXPECT_NE(on_b_plain, m_twist * plain.a.cycle_classes) << "plain shortest paths should lose the twist";
  EXPECT_FALSE(plain.classes_match);
}

// ---- bad input -----------------------------------------------------------------------------------------------

class LayoutInput : public ::testing::Test {
 protected:
  void SetUp() override {
    a_ = std::make_unique<Surface>(test::grid_torus(12, 6));
    basis_ = tree_cotree_basis(*a_);
  }
  /// The message of the InputError `f` throws ("" when it throws none).
  template <class F>
  static std::string input_error(F f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::string read_error(const std::string& text) {
    test::write_bytes(dir_.file("layout.txt"), text);
    return input_error([&] { read_layout(dir_.file("layout.txt"), *a_); });
  }
  std::unique_ptr<Surface> a_;
  HomologyBasis basis_;
  test::TempDir dir_;
};

TEST_F(LayoutInput, FileErrorsNameFileAndLine) {
  const std::string f = dir_.file("layout.txt");
  EXPECT_NE(read_error("node 0\nnode 1\nbogus 1\n").find(f + ":3: unknown statement"), std::string::npos);
  EXPECT_NE(read_error("node 0\nnode 72\n").find(f + ":2: vertex 72 is out of range"), std::string::npos);
  EXPECT_NE(read_error("node 0\nnode x\n").find(f + ":2: vertex 'x' is not an integer"), std::string::npos);
  EXPECT_NE(read_error("node 0\n# c\nnode 0\n").find(f + ":3: vertex 0 is already node 0 (line 1)"), std::string::npos);
  EXPECT_NE(read_error("node 0\nnode 1\nedge 1 1\n").find(f + ":3: edge from node 1 to itself"), std::string::npos);
  EXPECT_NE(read_error("node 0\nnode 1\nedge 0 2\n").find(f + ":3: node 2 is out of range"), std::string::npos);
  EXPECT_NE(read_error("node 0\nnode 1\nedge 0\n").find(f + ":3: expected"), std::string::npos);
  // Vertex 0 and 14 are not adjacent on the 12 x 6 grid torus (0 and 1 are, 1 and 7 are).
  EXPECT_NE(read_error("node 0\nnode 7\nedge 0 1 0 14 7\n").find(f + ":3: the path is not a path of edges of A"),
            std::string::npos);
  EXPECT_NE(read_error("node 0\nnode 7\nedge 0 1 1 7\n").find(f + ":3: the path must run from"), std::string::npos);
  EXPECT_NE(read_error("node 0\nnode 1\n").find(f + ": no edges"), std::string::npos);
  EXPECT_NE(read_error("").find(f + ": no nodes"), std::string::npos);
  // Nodes on B.
  test::write_bytes(dir_.file("nodes.txt"), "3\n# c\n3\n");
  EXPECT_NE(input_error([&] { read_layout_nodes(dir_.file("nodes.txt"), *a_, 2); })
                .find(dir_.file("nodes.txt") + ":3: vertex 3 is already node 0's (line 1)"),
            std::string::npos);
  test::write_bytes(dir_.file("nodes.txt"), "3\n");
  EXPECT_NE(input_error([&] { read_layout_nodes(dir_.file("nodes.txt"), *a_, 2); }).find("1 vertices for the layout's 2 nodes"),
            std::string::npos);
  test::write_bytes(dir_.file("nodes.txt"), "3\n99\n");
  EXPECT_NE(input_error([&] { read_layout_nodes(dir_.file("nodes.txt"), *a_, 2); }).find(":2: vertex 99 is out of range"),
            std::string::npos);
}

TEST_F(LayoutInput, CrossingOrTouchingGivenPathsNameBothEdges) {
  // Grid torus 12 x 6: vertex (i, j) = 6 i + j. Edge 0 runs along j = 0 from (0,0) to (2,0); edge 1 crosses it
  // at (1,0) from (1,5) to (1,1).
  Layout layout;
  layout.source = "crossing.txt";
  layout.nodes = {0, 12, 11, 7};
  layout.edges = {{0, 1, {0, 6, 12}, 4}, {2, 3, {11, 6, 7}, 5}};
  std::string e = input_error([&] { validate_layout(layout, *a_); });
  EXPECT_NE(e.find("crossing.txt:4: edge 0 (nodes 0–1) and crossing.txt:5: edge 1 (nodes 2–3)"), std::string::npos) << e;
  EXPECT_NE(e.find("vertex 6"), std::string::npos) << e;
  // The same through layout_transfer (exit 2 in the CLI), before any work.
  e = input_error([&] { layout_transfer(*a_, basis_, *a_, basis_, MatrixXi::Identity(2, 2), layout); });
  EXPECT_NE(e.find("cross or touch at vertex 6"), std::string::npos) << e;
  // Sharing a mesh edge.
  layout.nodes = {0, 12, 7};
  layout.edges = {{0, 1, {0, 6, 12}, 4}, {0, 2, {0, 6, 7}, 5}};
  EXPECT_NE(input_error([&] { validate_layout(layout, *a_); }).find("share the edge 0–6"), std::string::npos);
  // A path through another node, and one visiting a vertex twice.
  layout.nodes = {0, 12, 6};
  layout.edges = {{0, 1, {0, 6, 12}, 4}};
  EXPECT_NE(input_error([&] { validate_layout(layout, *a_); }).find("passes through node 2 (vertex 6)"),
            std::string::npos);
  layout.nodes = {0, 12};
  layout.edges = {{0, 1, {0, 6, 7, 13, 6, 12}, 4}};
  EXPECT_NE(input_error([&] { validate_layout(layout, *a_); }).find("visits vertex 6 twice"), std::string::npos);
  layout.edges = {{0, 1, {0, 6, 7, 6, 12}, 4}};
  EXPECT_NE(input_error([&] { validate_layout(layout, *a_); }).find("uses the edge 7–6 twice"), std::string::npos);
}

TEST_F(LayoutInput, LayoutsBuiltInCodeAreChecked) {
  Layout layout;
  layout.source = "code";
  layout.nodes = {0, 0};
  layout.edges = {{0, 1, {}, 0}};
  EXPECT_NE(input_error([&] { validate_layout(layout, *a_); }).find("node 1 repeats vertex 0 of node 0"),
            std::string::npos);
  layout.nodes = {0, 999};
  EXPECT_NE(input_error([&] { validate_layout(layout, *a_); }).find("vertex 999 out of range"), std::string::npos);
  layout.nodes = {0, 1};
  layout.edges = {{1, 1, {}, 0}};
  EXPECT_NE(input_error([&] { validate_layout(layout, *a_); }).find("an edge from a node to itself"), std::string::npos);
  layout.edges = {{0, 1, {0, 2, 1}, 0}};
  EXPECT_NE(input_error([&] { validate_layout(layout, *a_); }).find("not a path of edges of A"), std::string::npos);
}

TEST_F(LayoutInput, BadNodesOnBAndBadMaps) {
  Layout layout;
  layout.source = "code";
  layout.nodes = {0, 20};
  layout.edges = {{0, 1, {}, 0}};
  const MatrixXi id = MatrixXi::Identity(2, 2);
  LayoutOptions o;
  o.node_vertices_b = {5, 5};
  EXPECT_NE(input_error([&] { layout_transfer(*a_, basis_, *a_, basis_, id, layout, o); })
                .find("nodes 0 and 1 on B are both vertex 5"),
            std::string::npos);
  o.node_vertices_b = {5};
  EXPECT_NE(input_error([&] { layout_transfer(*a_, basis_, *a_, basis_, id, layout, o); }).find("1 nodes on B for 2"),
            std::string::npos);
  o.node_vertices_b.clear();
  o.node_points_b = {{3, 0.2, 0.2}, {3, 0.2, 0.2}};
  EXPECT_NE(input_error([&] { layout_transfer(*a_, basis_, *a_, basis_, id, layout, o); })
                .find("nodes 0 and 1 have the same image on B"),
            std::string::npos);
  o.node_points_b = {{-1, 0, 0}, {3, 0.2, 0.2}};
  EXPECT_NE(input_error([&] { layout_transfer(*a_, basis_, *a_, basis_, id, layout, o); }).find("node 0 (vertex 0 of A) has no image"),
            std::string::npos);
  // Two images nearest to one vertex: B is refined until they separate.
  o.node_points_b = {{3, 0.01, 0.01}, {3, 0.02, 0.01}};
  const LayoutTransfer t = layout_transfer(*a_, basis_, *a_, basis_, id, layout, o);
  EXPECT_NE(t.b.nodes[0], t.b.nodes[1]);
  EXPECT_GT(t.b.vertices_added(), 0);
  // Genus mismatch and a wrong M.
  GenerateOptions g;
  g.genus = 2;
  g.target_vertices = 1000;
  const Surface two = generate_surface(g);
  EXPECT_NE(input_error([&] { layout_transfer(*a_, basis_, two, tree_cotree_basis(two), id, layout); }).find("genus mismatch"),
            std::string::npos);
  MatrixXi reflect = id;
  reflect(0, 0) = -1;
  EXPECT_NE(input_error([&] { layout_transfer(*a_, basis_, *a_, basis_, reflect, layout); }).find("Mᵀ Ω_B M = Ω_A"),
            std::string::npos);
}

TEST(Layout, TorusParallelEdgesOneGivenAroundTheTorus) {
  // Two nodes on a 24 x 12 grid torus (vertex (i, j) = 12 i + j) joined by three edges: edge 0 given, along
  // +i to (12, 0) then +j to (12, 6); edge 1 given, diagonally along −i −j to (18, 6) then −i to (12, 6), so
  // edges 0 and 1 close a cycle once around both directions of the torus; edge 2 computed. M = [[1, 1], [0, 1]]
  // in the basis changes every class with a non-zero second coordinate.
  const Surface t = test::grid_torus(24, 12);
  const HomologyBasis basis = tree_cotree_basis(t);
  const auto at = [](int i, int j) { return Index(12 * ((i + 24) % 24) + (j + 12) % 12); };
  Layout layout;
  layout.source = "torus";
  layout.nodes = {at(0, 0), at(12, 6)};
  LayoutEdge e0{0, 1, {}, 0}, e1{0, 1, {}, 0};
  for (int i = 0; i <= 12; ++i) e0.path.push_back(at(i, 0));
  for (int j = 1; j <= 6; ++j) e0.path.push_back(at(12, j));
  for (int s = 0; s <= 6; ++s) e1.path.push_back(at(-s, -s));
  for (int i = 17; i >= 12; --i) e1.path.push_back(at(i, 6));
  layout.edges = {e0, e1, {0, 1, {}, 0}};
  for (int c : {1, 2}) {
    MatrixXi m(2, 2);
    m << 1, c == 1 ? 1 : 0, 0, 1;
    if (c == 2) m = MatrixXi::Identity(2, 2);
    ASSERT_EQ(m.transpose() * basis.intersection_form * m, basis.intersection_form);
    LayoutOptions o;
    o.node_vertices_b = layout.nodes;
    const LayoutTransfer r = layout_transfer(t, basis, t, basis, m, layout, o);
    const MatrixXi on_b = check(r, layout, t, basis, t, basis);
    EXPECT_EQ(on_b, m * r.a.cycle_classes);
    EXPECT_FALSE(r.a.cycle_classes.isZero()) << "edges 0 and 1 close a non-trivial cycle";
  }
  // A search over its budget on B is a NumericalError naming the edge.
  LayoutOptions o;
  o.max_states = 5;
  try {
    layout_transfer(t, basis, t, basis, MatrixXi::Identity(2, 2), layout, o);
    ADD_FAILURE() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("torus: edge 0 (nodes 0–1) on B: the homology-cover search exceeded its "
                                         "budget of 5 states"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace homap
