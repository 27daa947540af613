// A minimal halfedge kernel with OpenMesh's conventions (halfedges 2e and 2e+1 of edge e, halfedge 2e runs
// in the direction the edge was created; vertex circulation clockwise, h -> next(opposite(h)), from the
// vertex's stored outgoing halfedge; face circulation along next from the face's stored halfedge), and the
// two subdividers written against it. Which halfedge a vertex or face stores decides the order of the
// floating-point sums, so add_face, the edge and face splits and the flip set them exactly as OpenMesh does.
#include "generate/subdivide.h"

#include <cmath>
#include <string>
#include <utility>

#include "homap/error.h"

namespace homap::subdivision {
namespace {

Point& operator+=(Point& a, const Point& b) {
  for (int k = 0; k < 3; ++k) a[k] += b[k];
  return a;
}
Point& operator*=(Point& a, double s) {
  for (double& x : a) x *= s;
  return a;
}
Point& operator/=(Point& a, double s) {
  for (double& x : a) x /= s;
  return a;
}

class Halfedges {
 public:
  std::vector<Point> points;
  std::vector<int> to, next, prev, face;  // per halfedge; face -1 on the boundary
  std::vector<int> out;                   // per vertex: an outgoing halfedge, -1 when isolated
  std::vector<int> first;                 // per face: the halfedge its circulation starts from

  int num_vertices() const { return int(out.size()); }
  int num_edges() const { return int(to.size()) / 2; }
  int num_faces() const { return int(first.size()); }

  int add_vertex(const Point& p) {
    points.push_back(p);
    out.push_back(-1);
    return num_vertices() - 1;
  }
  int new_face() {
    first.push_back(-1);
    return num_faces() - 1;
  }
  /// Halfedge a -> b (its opposite b -> a is the returned index + 1), unlinked.
  int new_edge(int a, int b) {
    const int h = int(to.size());
    to.insert(to.end(), {b, a});
    next.insert(next.end(), {-1, -1});
    prev.insert(prev.end(), {-1, -1});
    face.insert(face.end(), {-1, -1});
    return h;
  }
  void link(int h, int n) {
    next[h] = n;
    prev[n] = h;
  }
  bool boundary_vertex(int v) const { return out[v] < 0 || face[out[v]] < 0; }
  int rotate(int h) const { return next[h ^ 1]; }  // the next outgoing halfedge, clockwise

  int find_halfedge(int a, int b) const {
    const int start = out[a];
    if (start < 0) return -1;
    int h = start;
    do {
      if (to[h] == b) return h;
      h = rotate(h);
    } while (h >= 0 && h != start);
    return -1;
  }
  void adjust_outgoing(int v) {
    const int start = out[v];
    if (start < 0) return;
    int h = start;
    do {
      if (face[h] < 0) {
        out[v] = h;
        return;
      }
      h = rotate(h);
    } while (h >= 0 && h != start);
  }

  /// Adds face (v[0], ..., v[n-1]), n <= 4, keeping boundary loops linked; false when it would make the mesh
  /// non-manifold. Boundary halfedges are relinked and vertices' outgoing halfedges set in OpenMesh's order.
  bool add_face(const int* v, int n) {
    int he[4];
    bool is_new[4], needs_adjust[4];
    std::pair<int, int> cache[24];
    int cached = 0;
    for (int i = 0; i < n; ++i) {
      if (!boundary_vertex(v[i])) return false;
      he[i] = find_halfedge(v[i], v[(i + 1) % n]);
      is_new[i] = he[i] < 0;
      needs_adjust[i] = false;
      if (!is_new[i] && face[he[i]] >= 0) return false;
    }
    for (int i = 0; i < n; ++i) {  // two consecutive old halfedges not yet consecutive: move the patch between
      const int ii = (i + 1) % n;
      if (is_new[i] || is_new[ii]) continue;
      const int inner_prev = he[i], inner_next = he[ii];
      if (next[inner_prev] == inner_next) continue;
      int boundary_prev = inner_next ^ 1;
      do boundary_prev = next[boundary_prev] ^ 1;
      while (face[boundary_prev] >= 0);
      const int boundary_next = next[boundary_prev];
      if (boundary_prev == inner_prev) return false;
      cache[cached++] = {boundary_prev, next[inner_prev]};
      cache[cached++] = {prev[inner_next], boundary_next};
      cache[cached++] = {inner_prev, inner_next};
    }
    for (int i = 0; i < n; ++i)
      if (is_new[i]) he[i] = new_edge(v[i], v[(i + 1) % n]);
    const int f = new_face();
    first[f] = he[n - 1];
    for (int i = 0; i < n; ++i) {
      const int ii = (i + 1) % n, vh = v[ii];
      const int inner_prev = he[i], inner_next = he[ii];
      const int id = (is_new[i] ? 1 : 0) | (is_new[ii] ? 2 : 0);
      if (id) {
        const int outer_prev = inner_next ^ 1, outer_next = inner_prev ^ 1;
        if (id == 1) {
          cache[cached++] = {prev[inner_next], outer_next};
          out[vh] = outer_next;
        } else if (id == 2) {
          const int boundary_next = next[inner_prev];
          cache[cached++] = {outer_prev, boundary_next};
          out[vh] = boundary_next;
        } else if (out[vh] < 0) {
          out[vh] = outer_next;
          cache[cached++] = {outer_prev, outer_next};
        } else {
          const int boundary_next = out[vh];
          cache[cached++] = {prev[boundary_next], outer_next};
          cache[cached++] = {outer_prev, boundary_next};
        }
        cache[cached++] = {inner_prev, inner_next};
      } else {
        needs_adjust[ii] = out[vh] == inner_next;
      }
      face[he[i]] = f;
    }
    for (int i = 0; i < cached; ++i) link(cache[i].first, cache[i].second);
    for (int i = 0; i < n; ++i)
      if (needs_adjust[i]) adjust_outgoing(v[i]);
    return true;
  }

  template <size_t N>
  static Halfedges build(const std::vector<Point>& points, const std::vector<std::array<int, N>>& faces) {
    Halfedges m;
    for (const Point& p : points) m.add_vertex(p);
    for (size_t f = 0; f < faces.size(); ++f) {
      for (int v : faces[f])
        if (v < 0 || v >= m.num_vertices())
          throw InputError("subdivision: face " + std::to_string(f) + " has an out-of-range vertex");
      if (!m.add_face(faces[f].data(), int(N)))
        throw InputError("subdivision: face " + std::to_string(f) + " makes the mesh non-manifold");
    }
    for (int h = 0; h < int(m.face.size()); ++h)
      if (m.face[h] < 0) throw InputError("subdivision: the mesh has a boundary");
    for (int v = 0; v < m.num_vertices(); ++v)
      if (m.out[v] < 0) throw InputError("subdivision: vertex " + std::to_string(v) + " is isolated");
    return m;
  }

  template <size_t N>
  std::vector<std::array<int, N>> faces() const {
    std::vector<std::array<int, N>> result(first.size());
    for (size_t f = 0; f < first.size(); ++f)
      for (int k = 0, h = first[f]; k < int(N); ++k, h = next[h]) result[f][k] = to[h];
    return result;
  }

  // --- Catmull-Clark (OpenMesh's CatmullClarkT on a closed mesh) ---

  void catmull_clark_step() {
    const int nv = num_vertices(), ne = num_edges(), nf = num_faces();
    std::vector<Point> face_points(nf), edge_points(ne), vertex_points(nv);
    for (int f = 0; f < nf; ++f) {
      Point c{0, 0, 0};
      double valence = 0;
      int h = first[f];
      do c += points[to[h]], valence += 1, h = next[h];
      while (h != first[f]);
      face_points[f] = c /= valence;
    }
    for (int e = 0; e < ne; ++e) {
      Point p = points[to[2 * e]];
      p += points[to[2 * e + 1]];
      p += face_points[face[2 * e]];
      p += face_points[face[2 * e + 1]];
      edge_points[e] = p *= 0.25;
    }
    for (int v = 0; v < nv; ++v) {  // (n-2)/n P + (sum of neighbours + sum of face points) / n^2
      Point p{0, 0, 0}, q{0, 0, 0};
      double valence = 0;
      int h = out[v];
      do p += points[to[h]], valence += 1, h = rotate(h);
      while (h != out[v]);
      p /= valence * valence;
      do q += face_points[face[h]], h = rotate(h);
      while (h != out[v]);
      q /= valence * valence;
      Point own = points[v];
      own *= valence - 2;
      own /= valence;
      own += q;
      vertex_points[v] = p += own;
    }
    points = std::move(vertex_points);
    for (int e = 0; e < ne; ++e) split_edge(e, edge_points[e]);
    for (int f = 0; f < nf; ++f) split_face(f, face_points[f]);
  }

  void split_edge(int e, const Point& p) {
    const int h = 2 * e, o = 2 * e + 1, head = to[h];
    const int vh = add_vertex(p);
    int t = next[o];
    while (next[t] != o) t = next[t];
    const int n = new_edge(vh, head), no = n + 1;
    to[h] = vh;
    link(t, no);
    link(n, next[h]);
    link(h, n);
    link(no, o);
    face[no] = face[o];
    first[face[no]] = no;
    face[n] = face[h];
    first[face[h]] = h;
    out[vh] = n;
    out[head] = no;
  }

  void split_face(int f, const Point& p) {  // an n-gon (2n after the edge splits) into n quads around p
    int corners = 0, h = first[f];
    do ++corners, h = next[h];
    while (h != first[f]);
    const int vh = add_vertex(p);
    const int hend = first[f];
    int hh = next[hend];
    int hold = new_edge(to[hend], vh);
    link(hend, hold);
    face[hold] = f;
    hold ^= 1;
    for (int i = 1; i < corners / 2; ++i) {
      const int hnext = next[hh];
      const int fnew = new_face();
      first[fnew] = hh;
      const int hnew = new_edge(to[hnext], vh);
      face[hnew] = face[hold] = face[hh] = face[hnext] = fnew;
      link(hnew, hold);
      link(hold, hh);
      link(hh, hnext);
      hh = next[hnext];
      link(hnext, hnew);
      hold = hnew ^ 1;
    }
    link(hold, hh);
    link(hh, hend);
    hh = next[hend];
    link(hend, hh);
    link(hh, hold);
    face[hold] = f;
    out[vh] = hold;
  }

  // --- sqrt(3) (OpenMesh's Sqrt3T on a closed mesh) ---

  void sqrt3_step() {
    const int nv = num_vertices(), ne = num_edges(), nf = num_faces();
    std::vector<Point> moved(nv);
    for (int v = 0; v < nv; ++v) {
      Point p{0, 0, 0};
      int valence = 0, h = out[v];
      do p += points[to[h]], ++valence, h = rotate(h);
      while (h != out[v]);
      const double alpha = (4.0 - 2.0 * std::cos(2.0 * M_PI / double(valence))) / 9.0;
      p *= alpha / double(valence);
      Point own = points[v];
      own *= 1 - alpha;
      moved[v] = p += own;
    }
    for (int f = 0; f < nf; ++f) {
      const int h = first[f];
      Point c = points[to[h]];
      c += points[to[next[h]]];
      c += points[to[next[next[h]]]];
      moved.push_back(c *= 1.0 / 3.0);
      split_face_at(f, add_vertex(c));
    }
    points = std::move(moved);
    for (int e = 0; e < ne; ++e) flip(e);
  }

  void split_face_at(int f, int vh) {  // a triangle fan around vh
    const int hend = first[f];
    int hh = next[hend];
    int hold = new_edge(to[hend], vh);
    link(hend, hold);
    face[hold] = f;
    hold ^= 1;
    while (hh != hend) {
      const int hnext = next[hh];
      const int fnew = new_face();
      first[fnew] = hh;
      const int hnew = new_edge(to[hh], vh);
      link(hnew, hold);
      link(hold, hh);
      link(hh, hnew);
      face[hnew] = face[hold] = face[hh] = fnew;
      hold = hnew ^ 1;
      hh = hnext;
    }
    link(hold, hend);
    link(next[hend], hold);
    face[hold] = f;
    out[vh] = hold;
  }

  void flip(int e) {
    const int a0 = 2 * e, b0 = 2 * e + 1;
    const int a1 = next[a0], a2 = next[a1], b1 = next[b0], b2 = next[b1];
    const int va0 = to[a0], va1 = to[a1], vb0 = to[b0], vb1 = to[b1];
    const int fa = face[a0], fb = face[b0];
    to[a0] = va1;
    to[b0] = vb1;
    link(a0, a2);
    link(a2, b1);
    link(b1, a0);
    link(b0, b2);
    link(b2, a1);
    link(a1, b0);
    face[a1] = fb;
    face[b1] = fa;
    first[fa] = a0;
    first[fb] = b0;
    if (out[va0] == b0) out[va0] = a1;
    if (out[vb0] == a0) out[vb0] = b1;
  }
};

}  // namespace

QuadMesh catmull_clark(const QuadMesh& mesh, int steps) {
  Halfedges m = Halfedges::build(mesh.points, mesh.quads);
  for (int s = 0; s < steps; ++s) m.catmull_clark_step();
  return {std::move(m.points), m.faces<4>()};
}

TriangleMesh sqrt3(const TriangleMesh& mesh, int steps) {
  Halfedges m = Halfedges::build(mesh.points, mesh.triangles);
  for (int s = 0; s < steps; ++s) m.sqrt3_step();
  return {std::move(m.points), m.faces<3>()};
}

}  // namespace homap::subdivision
