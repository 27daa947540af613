// Harmonic fields: the class of a closed form or of a face field, and its transfer by M̄ = M⁻ᵀ.
#include <Eigen/Dense>
#include <fmt/format.h>
#include <cmath>
#include <string>

#include "homap/error.h"
#include "homap/fields.h"

namespace homap {

Eigen::VectorXd periods_of_closed_form(const Surface& s, const HomologyBasis& basis, const Eigen::VectorXd& form,
                                       const HarmonicClassOptions& options) {
  if (form.size() != s.num_edges())
    throw InputError("1-form has " + std::to_string(form.size()) + " values, the surface has " +
                     std::to_string(s.num_edges()) + " edges (one value per edge, oriented low -> high index)");
  for (Index e = 0; e < form.size(); ++e)
    if (!std::isfinite(form[e])) throw InputError("1-form: edge " + std::to_string(e) + " has a non-finite value");
  Index face = -1;
  const double defect = closedness_defect(s, form, &face);
  if (defect > options.closedness_tolerance)
    throw InputError(fmt::format("1-form is not closed: max_f |d1 α| / max_e |α| = {:.3g} (face {}), above the "
                                 "tolerance {:.3g}; give per-face vectors instead to use its harmonic part",
                                 defect, face, options.closedness_tolerance));
  Eigen::VectorXd x(Index(basis.loops.size()));
  for (size_t i = 0; i < basis.loops.size(); ++i) x[Index(i)] = integrate_along(s, form, basis.loops[i])[0];
  return x;
}

Eigen::VectorXd harmonic_coefficients_of_face_vectors(const Surface& s, const HarmonicBasis& harmonic,
                                                      const MatrixX3d& vectors) {
  if (vectors.rows() != s.num_faces())
    throw InputError("face vectors: " + std::to_string(vectors.rows()) + " rows, the surface has " +
                     std::to_string(s.num_faces()) + " faces (one vector per face)");
  for (Index f = 0; f < s.num_faces(); ++f)
    if (!vectors.row(f).allFinite()) throw InputError("face vectors: face " + std::to_string(f) + " is not finite");
  const Index k = harmonic.forms.cols();
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(k, k);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(k);
  std::vector<MatrixX3d> y(static_cast<size_t>(k));
  for (Index j = 0; j < k; ++j) y[size_t(j)] = face_vectors_of_form(s, harmonic.forms.col(j));
  for (Index f = 0; f < s.num_faces(); ++f) {
    const double area = s.face_area(f);
    for (Index i = 0; i < k; ++i) {
      rhs[i] += area * vectors.row(f).dot(y[size_t(i)].row(f));
      for (Index j = 0; j <= i; ++j) gram(i, j) += area * y[size_t(i)].row(f).dot(y[size_t(j)].row(f));
    }
  }
  gram = gram.selfadjointView<Eigen::Lower>();
  return gram.ldlt().solve(rhs);
}

HarmonicField harmonic_field(const Surface& s, const HarmonicBasis& harmonic, const Eigen::VectorXd& coefficients) {
  if (coefficients.size() != harmonic.forms.cols())
    throw InputError("harmonic coefficients: " + std::to_string(coefficients.size()) + " values, the basis has " +
                     std::to_string(harmonic.forms.cols()) + " forms (2g)");
  if (!coefficients.allFinite()) throw InputError("harmonic coefficients: not finite");
  HarmonicField field;
  field.coefficients = coefficients;
  field.form = harmonic.forms * coefficients;
  field.vectors = face_vectors_of_form(s, field.form);
  return field;
}

HarmonicField transfer_harmonic_field(const Surface& b, const HarmonicBasis& harmonic_b, const MatrixXi& homology_map,
                                      const Eigen::VectorXd& coefficients_a) {
  const Index k = harmonic_b.forms.cols();
  if (homology_map.rows() != k || homology_map.cols() != k)
    throw InputError("homology map is " + std::to_string(homology_map.rows()) + " x " +
                     std::to_string(homology_map.cols()) + ", B's basis has " + std::to_string(k) + " loops");
  if (coefficients_a.size() != k)
    throw InputError("harmonic coefficients on A: " + std::to_string(coefficients_a.size()) + " values, expected 2g = " +
                     std::to_string(k));
  const Eigen::VectorXd y = transfer_cohomology_coefficients(homology_map, coefficients_a);
  return harmonic_field(b, harmonic_b, y);
}

}  // namespace homap
