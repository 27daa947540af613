// The report's inputs from what the front ends have: an inference just run (homap infer --report,
// homap.infer(report=...)) or a stored result (homap view).
#include <cmath>

#include "homap/error.h"
#include "homap/harmonic.h"
#include "homap/homology.h"
#include "homap/paths.h"
#include "homap/report.h"

namespace homap {
namespace {

/// Angles in turns of unit complex potentials; NaN where a potential is 0 (undefined).
Eigen::MatrixXd turns(const Eigen::MatrixXcd& z) {
  Eigen::MatrixXd t(z.rows(), z.cols());
  for (Index i = 0; i < z.rows(); ++i)
    for (Index j = 0; j < z.cols(); ++j) t(i, j) = std::abs(z(i, j)) > 0 ? std::arg(z(i, j)) / (2 * M_PI) : std::nan("");
  return t;
}

/// φ of the harmonic forms dual to `loops` (A), or of the harmonic forms in the classes `classes` columns (B).
Eigen::MatrixXd harmonic_potentials(const Surface& s, const std::vector<std::vector<Index>>& loops,
                                    const MatrixXi* classes) {
  const HomologyBasis basis = basis_from_vertex_loops(s, loops);
  Eigen::MatrixXd forms = harmonic_basis(s, basis).forms;
  if (classes) forms = forms * classes->cast<double>();
  return integrate_potentials(s, forms, loops.empty() ? 0 : loops[0][0]);
}

}  // namespace

ReportInputs inference_report(const InferResult& r, const Surface& a, const Surface& b, const InputMap& map,
                              const std::string& result_source, std::string* note) {
  ReportInputs report;
  report.a = &a;
  report.b = &b;
  report.result = parse_result_text(result_json(r, a, b), result_source).json;
  report.result_source = result_source;
  if (const Correspondences* pairs = map.correspondences()) {
    const size_t stride = std::max<size_t>(1, pairs->on_a.size() / 4000);  // keep the report light
    for (size_t i = 0; i < pairs->on_a.size(); i += stride) {
      report.samples_a.push_back(point_position(a, pairs->on_a[i]));
      report.samples_b.push_back(point_position(b, pairs->on_b[i]));
    }
  }
  report.potentials_a = turns(r.potentials_a);
  report.potentials_b = turns(r.potentials_b);
  try {
    for (Index j = 0; j < 2 * r.genus; ++j) {
      const Loop image = shortest_loop_in_class(b, r.basis_b, r.matching.homology_map.col(j));
      report.image_cycles_b.push_back(loop_vertices(b, image));
    }
  } catch (const NumericalError& e) {
    report.image_cycles_b.clear();
    if (note) *note = std::string("image cycles unavailable (") + e.what() + "); showing B's basis instead";
  }
  return report;
}

ReportInputs stored_result_report(const StoredResult& result, const Surface& a, const Surface& b, bool potentials) {
  ReportInputs in;
  in.a = &a;
  in.b = &b;
  in.result = result.json;
  in.result_source = result.source;
  if (potentials) {
    const MatrixXi cohomology = result.cohomology_map ? *result.cohomology_map
                                                      : MatrixXi(unimodular_inverse(result.homology_map).transpose());
    in.potentials_a = harmonic_potentials(a, result.basis_a, nullptr);
    in.potentials_b = harmonic_potentials(b, result.basis_b, &cohomology);
  }
  return in;
}

}  // namespace homap
