#pragma once
// Layout transfer (paper Sec. 6.5, Fig. 16): a graph embedded on A (nodes at vertices, edges as non-crossing
// paths) is embedded on B with the same cyclic order of edges at every node and every cycle of the graph in the
// class M applied to its class on A, so that a twist of the input map is reproduced where plain shortest paths
// lose it. Method, file format, guarantees and limits: docs/layout.md.
#include <cstddef>
#include <string>
#include <vector>

#include "homap/cut_graph.h"
#include "homap/maps.h"

namespace homap {

/// An edge of a layout: two distinct nodes and optionally its path on A.
struct LayoutEdge {
  int from = -1, to = -1;   ///< node indices
  /// Vertices of A from nodes[from] to nodes[to] along edges of A; empty: computed (shortest, non-crossing).
  std::vector<Index> path;
  int line = 0;             ///< line in the layout file (0: not from a file), for messages
};

/// A layout on A.
struct Layout {
  std::vector<Index> nodes;     ///< vertices of A, pairwise distinct
  std::vector<int> node_lines;  ///< optional, parallel to nodes: lines in the layout file
  std::vector<LayoutEdge> edges;
  std::string source;           ///< the layout file (or a description), prefixes messages
};

/// Reads a layout file (docs/layout.md): `node V` and `edge I J [V0 V1 ... Vk]` lines, '#' comments. Checks
/// everything that needs only the file and A (InputError "<file>:<line>: ..."): syntax, vertices and nodes out
/// of range, a node repeated, an edge from a node to itself, a given path that is not a path of edges of A from
/// the edge's first node to its second. Crossing paths are found by layout_transfer (validate_layout).
Layout read_layout(const std::string& path, const Surface& a);

/// Reads the nodes on B: one vertex of B per non-comment line, line k for node k. InputError "<file>:<line>"
/// for syntax, a vertex out of range, a vertex repeated, or a count other than `nodes`.
std::vector<Index> read_layout_nodes(const std::string& path, const Surface& b, std::size_t nodes);

/// Checks a layout against A (what read_layout checks, for layouts built in code) and that the given paths
/// are simple, avoid the other nodes and meet only at shared end nodes. InputError naming the edges.
void validate_layout(const Layout& layout, const Surface& a);

struct LayoutOptions {
  /// Where the nodes go on B (at most one of the two; neither: each node's nearest vertex of B in space).
  /// node_vertices_b: explicit vertices of B (distinct). node_points_b: points on B (e.g. the input map's
  /// images); each node goes to the nearest vertex of its point's face, and where two nodes would share a
  /// vertex, B is refined around it until they separate.
  std::vector<Index> node_vertices_b;
  std::vector<SurfacePoint> node_points_b;
  /// true: every cycle of the layout on B has class M times its class on A. false (the paper's Fig. 16d): the
  /// edges on B are plain shortest paths with the same cyclic orders, in any class.
  bool homology_constraint = true;
  std::size_t max_states = 10'000'000;  ///< homology-cover states per path search (NumericalError beyond)
};

/// One side's embedded layout.
struct LayoutSide {
  RefinedSurface mesh;
  std::vector<Index> nodes;               ///< node vertices on the refined mesh
  std::vector<std::vector<Index>> paths;  ///< per layout edge: vertices from its `from` node to its `to` node
  /// Per node: the edge ends counter-clockwise, +(k+1) where edge k leaves, −(k+1) where it arrives, starting
  /// with the largest code (a canonical start, so that equal cyclic orders compare equal).
  std::vector<std::vector<int>> rotation;
  MatrixXi cycle_classes;                 ///< column j: homology coordinates of fundamental cycle j
  Index vertices_added() const { return mesh.surface.num_vertices() - mesh.original_vertices; }
};

struct LayoutTransfer {
  LayoutSide a, b;
  std::vector<int> tree_edges;  ///< a spanning forest of the layout graph (edge indices)
  /// Fundamental cycle j: the non-tree edge cycle_edges[j] followed by the tree path back; as signed edge
  /// codes, +(k+1) = edge k from its `from` to its `to` node, −(k+1) backwards.
  std::vector<int> cycle_edges;
  std::vector<std::vector<int>> cycles;
  MatrixXi homology_map;
  bool homology_constrained = true;
  bool classes_match = true;  ///< b.cycle_classes == M a.cycle_classes (verified when constrained)
  double seconds = 0;
};

/// Embeds the layout on A (given paths as they are, the others as shortest paths avoiding the edges placed
/// before, in file order) and on B: first a spanning forest's edges, then each remaining edge, every path the
/// shortest one on B cut along the paths placed so far that leaves and enters its nodes in the sectors that
/// reproduce A's cyclic order and (constrained) closes its fundamental cycle in class M h_A. Meshes are refined
/// locally (edge splits) where paths need room. Verified before returning: paths simple, meeting only at end
/// nodes, equal cyclic orders at every node, and (constrained) B's cycle classes = M A's.
/// InputError: genus mismatch, M of the wrong size or not symplectic, a bad layout (validate_layout), bad nodes
/// on B, an edge with no path on A that avoids the earlier ones. NumericalError naming the edge: no path on B
/// in the required sectors and class (the layout cannot be embedded compatibly on the cut surface, see
/// docs/layout.md), a search over budget, a failed verification.
LayoutTransfer layout_transfer(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                               const HomologyBasis& basis_b, const MatrixXi& homology_map, const Layout& layout,
                               const LayoutOptions& options = {});

}  // namespace homap
