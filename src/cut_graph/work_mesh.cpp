#include "cut_graph/work_mesh.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "cut_graph/split_pattern.h"
#include "homap/error.h"
#include "homap/limits.h"

namespace homap::cut_detail {

WorkMesh::WorkMesh(const Surface& s, const PeriodCochains& c)
    : source_(s.source()),
      original_vertices_(s.num_vertices()),
      width_(int(c.intersection_form.rows())),
      position_(std::size_t(s.num_vertices())),
      F_(std::size_t(s.num_halfedges())),
      opposite_(F_.size()),
      edge_(F_.size()),
      out_(std::size_t(s.num_vertices())),
      ends_(2 * std::size_t(s.num_edges())),
      edge_halfedge_(std::size_t(s.num_edges())),
      length_(std::size_t(s.num_edges())),
      eta_(std::size_t(s.num_edges()) * std::size_t(width_), 0),
      original_face_(std::size_t(s.num_faces())),
      coordinates_(std::size_t(s.num_faces()), Eigen::Matrix3d::Identity()),
      slot_(std::size_t(s.num_faces()), -1) {
  for (Index v = 0; v < s.num_vertices(); ++v) position_[v] = s.position(v), out_[v] = s.vertex_halfedge(v);
  for (Index h = 0; h < s.num_halfedges(); ++h) F_[h] = s.tail(h), opposite_[h] = s.opposite(h), edge_[h] = s.edge(h);
  for (Index e = 0; e < s.num_edges(); ++e) {
    ends_[2 * e] = s.E()(e, 0), ends_[2 * e + 1] = s.E()(e, 1);
    edge_halfedge_[e] = s.edge_halfedge(e);
    length_[e] = s.edge_length(e);
    for (Index t = c.offset[e]; t < c.offset[e + 1]; ++t) eta_[std::size_t(e) * width_ + c.index[t]] += c.value[t];
  }
  for (Index f = 0; f < s.num_faces(); ++f) original_face_[f] = f;
}

Index WorkMesh::find_halfedge(Index u, Index v) const {
  const Index h0 = vertex_halfedge(u);
  Index h = h0;
  do {
    if (head(h) == v) return h;
    h = next_around(h);
  } while (h != h0);
  return -1;
}

bool WorkMesh::eta_zero(Index e) const {
  const int* row = eta(e);
  return std::all_of(row, row + width_, [](int x) { return x == 0; });
}

Eigen::VectorXi WorkMesh::along(Index h) const {
  return sign(h) * Eigen::Map<const Eigen::VectorXi>(eta(edge(h)), width_);
}

std::vector<Index>& WorkMesh::array(Array a) {
  switch (a) {
    case kFace: return F_;
    case kOpposite: return opposite_;
    case kEdge: return edge_;
    case kOut: return out_;
    case kEnds: return ends_;
    case kEdgeHalfedge: break;
  }
  return edge_halfedge_;
}

void WorkMesh::set(Array a, std::size_t i, Index value) {
  std::vector<Index>& x = array(a);
  if (!trials_.empty()) {  // entries that exist at the trial's start are journaled; later ones are truncated
    const Checkpoint& c = trials_.back();
    const std::size_t size = a == kOut ? c.vertices : a == kEnds ? 2 * c.edges : a == kEdgeHalfedge ? c.edges : 3 * c.faces;
    if (i < size) journal_.push_back({a, Index(i), x[i]});
  }
  x[i] = value;
}

void WorkMesh::begin_trial() {
  trials_.push_back({position_.size(), original_face_.size(), length_.size(), journal_.size(), face_journal_.size()});
}

void WorkMesh::commit() {
  trials_.pop_back();
  if (trials_.empty()) journal_.clear(), face_journal_.clear();
}

void WorkMesh::rollback() {
  const Checkpoint c = trials_.back();
  trials_.pop_back();
  std::vector<Index> restored_edges;
  for (std::size_t i = journal_.size(); i-- > c.journal;) {
    const Entry& entry = journal_[i];
    array(entry.array)[std::size_t(entry.index)] = entry.value;
    if (entry.array == kEnds) restored_edges.push_back(entry.index / 2);
  }
  for (std::size_t i = face_journal_.size(); i-- > c.face_journal;) {
    const FaceEntry& entry = face_journal_[i];
    original_face_[entry.face] = entry.original_face;
    coordinates_[entry.face] = entry.coordinates;
  }
  journal_.resize(c.journal), face_journal_.resize(c.face_journal);
  position_.resize(c.vertices), out_.resize(c.vertices);
  F_.resize(3 * c.faces), opposite_.resize(3 * c.faces), edge_.resize(3 * c.faces);
  original_face_.resize(c.faces), coordinates_.resize(c.faces), slot_.resize(c.faces);
  ends_.resize(2 * c.edges), edge_halfedge_.resize(c.edges), length_.resize(c.edges);
  eta_.resize(c.edges * std::size_t(width_));
  for (Index e : restored_edges)
    if (std::size_t(e) < c.edges) length_[e] = (position(edge_vertex(e, 1)) - position(edge_vertex(e, 0))).norm();
}

void WorkMesh::split_edges(const std::vector<char>& split) {
  const Index n0 = num_vertices(), m0 = num_faces(), e0 = num_edges();
  std::vector<Index> flagged;  // the split edges in index order; edge flagged[r] gets midpoint n0 + r
  for (Index e = 0; e < e0; ++e)
    if (split[e]) flagged.push_back(e);
  if (flagged.empty()) return;
  auto midpoint = [&](Index e) {
    return n0 + Index(std::lower_bound(flagged.begin(), flagged.end(), e) - flagged.begin());
  };
  std::vector<Index> faces;  // the faces around the split edges, in index order
  for (Index e : flagged) {
    const Index h = edge_halfedge_[e];
    faces.push_back(face(h)), faces.push_back(face(opposite(h)));
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());

  // The new faces, computed and checked before the mesh changes.
  struct Piece {
    std::size_t parent;  // position in `faces`
    Pattern pattern;
    std::array<Index, 3> vertex;
    Eigen::Matrix3d coordinates;
  };
  struct Parent {
    std::array<Index, 6> vertex;  // corners, then the midpoints of edges 0..2 (-1: not split)
    std::array<Index, 3> opposite, edge;
    std::size_t first_piece = 0, pieces = 0;
  };
  std::vector<Parent> parents(faces.size());
  std::vector<Piece> pieces;
  pieces.reserve(4 * faces.size());
  auto position_of = [&](Index v) -> Eigen::Vector3d {
    if (v < n0) return position_[v];
    const Index e = flagged[std::size_t(v - n0)];
    return 0.5 * (position_[ends_[2 * e]] + position_[ends_[2 * e + 1]]);
  };
  const double max_cot = 1 / std::tan(limits::kMinAngle);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Index f = faces[i];
    Parent& p = parents[i];
    std::array<bool, 3> is_split;
    std::array<Eigen::RowVector3d, 6> bary;
    for (int k = 0; k < 3; ++k) {
      const Index h = 3 * f + k;
      p.vertex[k] = tail(h), p.opposite[k] = opposite(h), p.edge[k] = edge(h);
      is_split[k] = split[p.edge[k]] != 0;
      p.vertex[3 + k] = is_split[k] ? midpoint(p.edge[k]) : -1;
      bary[k] = coordinates_[f].row(k);
    }
    for (int k = 0; k < 3; ++k) bary[3 + k] = 0.5 * (bary[k] + bary[(k + 1) % 3]);
    p.first_piece = pieces.size();
    for (const Pattern& pattern : patterns(is_split)) {
      Piece piece{i, pattern, {}, {}};
      for (int j = 0; j < 3; ++j) piece.vertex[j] = p.vertex[pattern[j]], piece.coordinates.row(j) = bary[pattern[j]];
      for (int j = 0; j < 3; ++j) {  // the angle rule of Surface's geometry check (homap/limits.h)
        const Eigen::Vector3d o = position_of(piece.vertex[j]);
        const Eigen::Vector3d a = position_of(piece.vertex[(j + 1) % 3]) - o, b = position_of(piece.vertex[(j + 2) % 3]) - o;
        const double sine = a.cross(b).norm(), cosine = a.dot(b);
        if (!(sine > 0 && std::abs(cosine) <= max_cot * sine))
          throw NumericalError(fmt::format("cut graph: refining {} made an invalid mesh: a piece of face {} has an "
                                           "angle of {:.3g} rad at vertex {} (below {:.3g} rad)",
                                           source_, f, std::atan2(sine, cosine), piece.vertex[j], limits::kMinAngle));
      }
      pieces.push_back(piece);
    }
    p.pieces = pieces.size() - p.first_piece;
  }

  // Vertices and the split edges' halves: edge e = (lo, hi) keeps lo -> m, a new edge takes hi -> m. With the
  // midpoint's potential that of hi (as in split_edges of period_mesh.h), η(lo -> m) = η(e) and η(hi -> m) = 0.
  for (std::size_t r = 0; r < flagged.size(); ++r) position_.push_back(position_of(n0 + Index(r)));
  out_.resize(position_.size(), -1);
  std::vector<Index> upper(flagged.size());  // the new edge hi -> m per split edge
  auto new_edge = [&](Index u, Index v) {
    const Index e = num_edges();
    ends_.push_back(std::min(u, v)), ends_.push_back(std::max(u, v));
    edge_halfedge_.push_back(-1);
    length_.push_back((position_[u] - position_[v]).norm());
    eta_.resize(eta_.size() + std::size_t(width_), 0);
    return e;
  };
  for (std::size_t r = 0; r < flagged.size(); ++r) {
    const Index e = flagged[r], m = n0 + Index(r), hi = ends_[2 * e + 1];
    upper[r] = new_edge(hi, m);
    set(kEnds, 2 * std::size_t(e) + 1, m);
    length_[e] = (position_[m] - position_[ends_[2 * e]]).norm();
  }
  auto half_edge_id = [&](Index e, Index corner) {  // the half of split edge e at `corner`
    return corner == ends_[2 * e] ? e : upper[std::size_t(std::lower_bound(flagged.begin(), flagged.end(), e) - flagged.begin())];
  };

  // Faces: a parent's first piece takes its index, the others are appended.
  std::vector<Index> piece_face(pieces.size());
  Index next_face = m0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    slot_[faces[i]] = Index(i);
    for (std::size_t j = 0; j < parents[i].pieces; ++j) piece_face[parents[i].first_piece + j] = j == 0 ? faces[i] : next_face++;
  }
  F_.resize(3 * std::size_t(next_face)), opposite_.resize(F_.size(), -1), edge_.resize(F_.size(), -1);
  original_face_.resize(std::size_t(next_face)), coordinates_.resize(std::size_t(next_face)), slot_.resize(std::size_t(next_face), -1);
  for (std::size_t t = 0; t < pieces.size(); ++t) {
    const Index f = piece_face[t];
    const Index parent = faces[pieces[t].parent];
    if (f < m0) {
      if (!trials_.empty() && std::size_t(f) < trials_.back().faces)
        face_journal_.push_back({f, original_face_[f], coordinates_[f]});
    } else {
      original_face_[f] = original_face_[parent];
    }
    coordinates_[f] = pieces[t].coordinates;
    for (int j = 0; j < 3; ++j) set(kFace, 3 * std::size_t(f) + j, pieces[t].vertex[j]);
  }

  // Halfedges along each parent edge k, from corner k to corner k + 1 (two when it is split), and the others.
  std::vector<std::array<std::array<Index, 2>, 3>> along_parent(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    along_parent[i] = {{{-1, -1}, {-1, -1}, {-1, -1}}};
    for (std::size_t t = parents[i].first_piece; t < parents[i].first_piece + parents[i].pieces; ++t)
      for (int j = 0; j < 3; ++j) {
        const int a = pieces[t].pattern[j], b = pieces[t].pattern[(j + 1) % 3];
        const Index h = 3 * piece_face[t] + j;
        if (a < 3 && (b == (a + 1) % 3 || b == 3 + a)) along_parent[i][a][0] = h;  // edge a or its first half
        else if (a >= 3 && b == (a - 2) % 3) along_parent[i][a - 3][1] = h;          // second half of edge a - 3
      }
  }
  // Edges and twins along the parents' edges.
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Parent& p = parents[i];
    for (int k = 0; k < 3; ++k) {
      const auto& here = along_parent[i][k];
      const Index oo = p.opposite[k];
      const Index g = slot_[face(oo)];
      const int kk = oo % 3;
      if (p.vertex[3 + k] < 0) {
        set(kEdge, std::size_t(here[0]), p.edge[k]);
        if (g < 0) {  // the neighbour is not split: its halfedge keeps its index
          set(kOpposite, std::size_t(here[0]), oo);
          set(kOpposite, std::size_t(oo), here[0]);
        } else {
          set(kOpposite, std::size_t(here[0]), along_parent[std::size_t(g)][kk][0]);
        }
      } else {
        set(kEdge, std::size_t(here[0]), half_edge_id(p.edge[k], p.vertex[k]));
        set(kEdge, std::size_t(here[1]), half_edge_id(p.edge[k], p.vertex[(k + 1) % 3]));
        set(kOpposite, std::size_t(here[0]), along_parent[std::size_t(g)][kk][1]);
        set(kOpposite, std::size_t(here[1]), along_parent[std::size_t(g)][kk][0]);
      }
    }
  }
  // Interior edges: twins are the reversed pattern codes in the same parent; η from the parent's potential (0 at
  // corner 0, summed along its halfedges; a midpoint takes the potential of its edge's higher-index end).
  std::vector<int> phi_a(static_cast<std::size_t>(width_)), phi_b(static_cast<std::size_t>(width_));
  auto potential = [&](const Parent& p, int code, std::vector<int>& phi) {
    int c = code;
    if (code >= 3) {
      const int k = code - 3, k1 = (k + 1) % 3;
      c = p.vertex[k] > p.vertex[k1] ? k : k1;
    }
    std::fill(phi.begin(), phi.end(), 0);
    for (int j = 0; j < c; ++j) {
      const int sign = p.vertex[j] < p.vertex[(j + 1) % 3] ? 1 : -1;
      const int* row = eta(p.edge[j]);
      for (int k = 0; k < width_; ++k) phi[std::size_t(k)] += sign * row[k];
    }
  };
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Parent& p = parents[i];
    struct Inner {
      Index h;
      int a, b;
      bool done;
    };
    std::array<Inner, 12> inner;
    int count = 0;
    for (std::size_t t = p.first_piece; t < p.first_piece + p.pieces; ++t)
      for (int j = 0; j < 3; ++j) {
        const int a = pieces[t].pattern[j], b = pieces[t].pattern[(j + 1) % 3];
        const bool boundary = (a < 3 && (b == (a + 1) % 3 || b == 3 + a)) || (a >= 3 && b == (a - 2) % 3);
        if (!boundary) inner[std::size_t(count++)] = {3 * piece_face[t] + j, a, b, false};
      }
    for (int x = 0; x < count; ++x) {
      if (inner[std::size_t(x)].done) continue;
      const Inner& u = inner[std::size_t(x)];
      int y = 0;
      while (y < count && !(inner[std::size_t(y)].a == u.b && inner[std::size_t(y)].b == u.a)) ++y;
      if (y == count) throw NumericalError("cut graph: internal error, an edge split without a twin");
      const Index e = new_edge(tail(u.h), head(u.h));
      potential(p, u.a, phi_a);
      potential(p, u.b, phi_b);
      const int sign = tail(u.h) < head(u.h) ? 1 : -1;
      int* row = eta_.data() + std::size_t(e) * std::size_t(width_);
      for (int k = 0; k < width_; ++k) row[k] = sign * (phi_b[std::size_t(k)] - phi_a[std::size_t(k)]);
      const Index v = inner[std::size_t(y)].h;
      set(kEdge, std::size_t(u.h), e), set(kEdge, std::size_t(v), e);
      set(kOpposite, std::size_t(u.h), v), set(kOpposite, std::size_t(v), u.h);
      inner[std::size_t(x)].done = inner[std::size_t(y)].done = true;
    }
  }
  // Per edge and vertex one halfedge (a split parent's halfedges changed).
  for (std::size_t t = 0; t < pieces.size(); ++t)
    for (int j = 0; j < 3; ++j) {
      const Index h = 3 * piece_face[t] + j, v = tail(h);
      set(kEdgeHalfedge, std::size_t(edge(h)), h);
      if (out_[v] < 0 || tail(out_[v]) != v) set(kOut, std::size_t(v), h);
    }
  for (Index f : faces) slot_[f] = -1;
}

RefinedSurface WorkMesh::refined_surface() const {
  MatrixX3d V(num_vertices(), 3);
  for (Index v = 0; v < num_vertices(); ++v) V.row(v) = position_[v].transpose();
  MatrixX3i F(num_faces(), 3);
  for (Index h = 0; h < num_halfedges(); ++h) F(face(h), h % 3) = F_[h];
  try {
    return RefinedSurface{Surface(std::move(V), std::move(F), source_), original_vertices_, original_face_, coordinates_};
  } catch (const InputError& e) {
    throw NumericalError(fmt::format("cut graph: refining {} made an invalid mesh: {}", source_, e.what()));
  }
}

Eigen::VectorXi loop_periods(const WorkMesh& m, const std::vector<Index>& loop) {
  Eigen::VectorXi p = Eigen::VectorXi::Zero(m.width());
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Index h = m.find_halfedge(loop[i], loop[(i + 1) % loop.size()]);
    if (h < 0) throw NumericalError("cut graph: a loop uses a pair of vertices that is not an edge");
    p += m.along(h);
  }
  return p;
}

}  // namespace homap::cut_detail
