// Orientation of the map (docs/orientation.md): a reversing map's cohomology map carries −Ω_A to Ω_B. The solver
// takes any antisymmetric unimodular pair of forms, so reversal is only a sign on Ω_A, and the answer is already in
// the user's bases: M = M̄⁻ᵀ then satisfies Mᵀ Ω_B M = −Ω_A.
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "homap/error.h"
#include "infer/problem.h"

namespace homap {

std::string to_string(Orientation o) { return o == Orientation::Preserving ? "preserving" : "reversing"; }

std::string to_string(OrientationMode m) {
  return m == OrientationMode::Auto ? "auto" : m == OrientationMode::Preserving ? "preserving" : "reversing";
}

OrientationMode parse_orientation_mode(const std::string& name) {
  if (name == "auto") return OrientationMode::Auto;
  if (name == "preserving") return OrientationMode::Preserving;
  if (name == "reversing") return OrientationMode::Reversing;
  throw InputError("unknown orientation '" + name + "' (expected 'auto', 'preserving' or 'reversing')");
}

MatrixXi oriented_form(const MatrixXi& omega_a, Orientation o) {
  return o == Orientation::Preserving ? omega_a : MatrixXi(-omega_a);
}

namespace infer_detail {
namespace {

Orientation other(Orientation o) {
  return o == Orientation::Preserving ? Orientation::Reversing : Orientation::Preserving;
}

double form_sign(const MatchingProblem& p) {
  const Eigen::MatrixXd omega_b = p.omega_b.cast<double>();
  const Eigen::MatrixXd carried = p.target * p.omega_a.cast<double>() * p.target.transpose();
  const double norm = omega_b.squaredNorm();
  return norm > 0 ? (carried.array() * omega_b.array()).sum() / norm : 0.0;
}

MatchingResult solve(const MatchingProblem& base, Orientation o, const MatchingOptions& options) {
  MatchingProblem p = base;
  p.omega_a = oriented_form(base.omega_a, o);
  return solve_symplectic_matching(p, options);
}

// Certified when positive: no matrix of the rival orientation is nearer than margin·s. Negative: the rival's best
// found beats the chosen answer by that much. 0 when the bounds overlap (time limit): nothing certified.
double margin(const MatchingResult& chosen, const MatchingResult& rival) {
  const double unit = chosen.unit > 0 ? chosen.unit : 1.0;
  if (rival.lower_bound >= chosen.objective) return (rival.lower_bound - chosen.objective) / unit;
  if (rival.objective < chosen.objective) return (rival.objective - chosen.objective) / unit;
  return 0;
}

}  // namespace

OrientedSolve solve_oriented(const MatchingProblem& problem, const MatchingOptions& options, OrientationMode mode) {
  OrientationEvidence ev;
  ev.mode = mode;
  ev.form_sign = form_sign(problem);
  // The secondary solve only measures the other orientation: no runner-up, and no progress reports (the CLI's
  // progress values must not jump back).
  MatchingOptions secondary = options;
  secondary.runner_up = false;
  secondary.progress = nullptr;

  Orientation first = mode == OrientationMode::Reversing ? Orientation::Reversing : Orientation::Preserving;
  if (mode == OrientationMode::Auto && ev.form_sign < 0) first = Orientation::Reversing;  // usually the winner
  MatchingResult chosen = solve(problem, first, options);
  // The decision needs only whether the rival comes within kMinOrientationMargin of the answer: once its bound
  // is well past that, searching on would only sharpen a margin that is already decisive (a clean genus-8 map spent
  // its whole time limit there). Twice the margin, so that a bound stopped at the cutoff never rounds below it.
  secondary.cutoff = chosen.objective + 2 * kMinOrientationMargin * (chosen.unit > 0 ? chosen.unit : 1.0);
  MatchingResult rival = solve(problem, other(first), secondary);
  ev.orientation = first;
  if (mode == OrientationMode::Auto) {
    Orientation winner = rival.objective < chosen.objective ? other(first) : first;
    const double gap = winner == first ? margin(chosen, rival) : margin(rival, chosen);
    // Without evidence either way, the default is the common case (and the answer of homap before orientations).
    if (gap < kMinOrientationMargin) winner = Orientation::Preserving;
    if (winner != first) {
      // The form's sign misled, or the data do not decide: solve the winner again with its runner-up.
      ev.orientation = winner;
      rival = std::move(chosen);
      chosen = solve(problem, winner, options);
    }
  }
  ev.other_objective = rival.objective;
  ev.other_lower_bound = rival.lower_bound;
  ev.other_proven = rival.status == MatchingStatus::Optimal;
  ev.other_cohomology_map = rival.cohomology_map;
  ev.margin = margin(chosen, rival);
  ev.decided = std::abs(ev.margin) >= kMinOrientationMargin;

  OrientedSolve out;
  out.problem = problem;
  out.problem.omega_a = oriented_form(problem.omega_a, ev.orientation);
  out.matching = std::move(chosen);
  out.evidence = std::move(ev);
  return out;
}

bool orientation_warnings(const OrientationEvidence& e, std::vector<std::string>& warnings) {
  const std::string chosen = to_string(e.orientation), rival = to_string(other(e.orientation));
  if (e.mode == OrientationMode::Auto) {
    if (e.decided) return false;
    warnings.push_back(fmt::format("the map does not decide the orientation: the best orientation-preserving and "
                                   "-reversing answers are within {:.3g} lattice units (at least {:g} needed); this "
                                   "is the {} one, the default without evidence (force one with --orientation)",
                                   std::abs(e.margin), kMinOrientationMargin, chosen));
    return true;
  }
  if (e.margin <= -kMinOrientationMargin) {
    warnings.push_back(fmt::format("the orientation was forced to {}, but the data favour an orientation-{} map by "
                                   "{:.3g} lattice units",
                                   chosen, rival, -e.margin));
    return true;
  }
  if (!e.decided)
    warnings.push_back(fmt::format("the orientation was forced to {}; the data do not decide it (the best {} "
                                   "answer is within {:.3g} lattice units)",
                                   chosen, rival, std::abs(e.margin)));
  return false;
}

}  // namespace infer_detail
}  // namespace homap
