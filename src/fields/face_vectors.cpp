// Per-face vectors: 1-forms to vectors (Whitney interpolant at the barycenter), face frames and angles.
#include <cmath>
#include <string>

#include "homap/error.h"
#include "homap/fields.h"

namespace homap {

MatrixX3d face_vectors_of_form(const Surface& s, const Eigen::VectorXd& form) {
  if (form.size() != s.num_edges())
    throw InputError("1-form has " + std::to_string(form.size()) + " values, the surface has " +
                     std::to_string(s.num_edges()) + " edges");
  MatrixX3d out(s.num_faces(), 3);
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d n = s.face_normal(f);
    const double two_area = 2 * s.face_area(f);
    Eigen::Vector3d grad[3];  // ∇λ_k = n × (opposite edge, counter-clockwise) / 2A
    for (int k = 0; k < 3; ++k)
      grad[k] = n.cross(s.position(s.F()(f, (k + 2) % 3)) - s.position(s.F()(f, (k + 1) % 3))) / two_area;
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Index h = 3 * f + k;
      w += s.sign(h) * form[s.edge(h)] * (grad[(k + 1) % 3] - grad[k]);
    }
    out.row(f) = (w / 3).transpose();
  }
  return out;
}

double closedness_defect(const Surface& s, const Eigen::VectorXd& form, Index* worst_face) {
  const double scale = form.size() ? form.cwiseAbs().maxCoeff() : 0;
  double worst = 0;
  if (worst_face) *worst_face = -1;
  if (scale == 0) return 0;
  for (Index f = 0; f < s.num_faces(); ++f) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d += s.sign(3 * f + k) * form[s.edge(3 * f + k)];
    if (std::abs(d) > worst) {
      worst = std::abs(d);
      if (worst_face) *worst_face = f;
    }
  }
  return worst / scale;
}

void face_frames(const Surface& s, MatrixX3d& e1, MatrixX3d& e2) {
  e1.resize(s.num_faces(), 3);
  e2.resize(s.num_faces(), 3);
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d x = (s.position(s.F()(f, 1)) - s.position(s.F()(f, 0))).normalized();
    e1.row(f) = x.transpose();
    e2.row(f) = s.face_normal(f).cross(x).transpose();
  }
}

Eigen::VectorXd angles_of_face_vectors(const Surface& s, const MatrixX3d& vectors, const std::string& what) {
  if (vectors.rows() != s.num_faces())
    throw InputError(what + ": " + std::to_string(vectors.rows()) + " vectors, the surface has " +
                     std::to_string(s.num_faces()) + " faces (one vector per face)");
  MatrixX3d e1, e2;
  face_frames(s, e1, e2);
  Eigen::VectorXd angles(s.num_faces());
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d v = vectors.row(f).transpose();
    if (!v.allFinite()) throw InputError(what + ": face " + std::to_string(f) + " has a non-finite vector");
    const double x = v.dot(e1.row(f).transpose()), y = v.dot(e2.row(f).transpose());
    // A direction needs a tangential part well above rounding of the vector's own size.
    if (std::hypot(x, y) <= 1e-9 * v.norm() || std::hypot(x, y) == 0)
      throw InputError(what + ": face " + std::to_string(f) + " has a vector with no component in the face plane "
                       "(zero or normal): its direction is undefined");
    angles[f] = std::atan2(y, x);
  }
  return angles;
}

MatrixX3d face_vectors_of_angles(const Surface& s, const Eigen::VectorXd& angles) {
  if (angles.size() != s.num_faces())
    throw InputError("angles: " + std::to_string(angles.size()) + " values, the surface has " +
                     std::to_string(s.num_faces()) + " faces");
  MatrixX3d e1, e2;
  face_frames(s, e1, e2);
  MatrixX3d out(s.num_faces(), 3);
  for (Index f = 0; f < s.num_faces(); ++f)
    out.row(f) = std::cos(angles[f]) * e1.row(f) + std::sin(angles[f]) * e2.row(f);
  return out;
}

}  // namespace homap
