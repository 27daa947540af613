#pragma once
// Synthetic symplectic matching instances with a planted answer, for tests, benchmarks and users who want to
// try the solver (homap.benchmark_instance in Python). Not part of the solver's contract (homap/matching.h).
#include "homap/matching.h"

namespace homap {

/// A synthetic instance for tests and benchmarks: planted symplectic M̄* (a product of random transvections),
/// G = Qᵀ diag(λ) Q with condition number `condition` and det 1, C = M̄* + E with columns e_j = σ L^{-T} ξ
/// (G = L Lᵀ, ξ ~ N(0, I), so e_jᵀ G e_j ~ σ² χ²_n). Canonical: Ω_A = Ω_B = J; otherwise Ω = Uᵀ J U with
/// random unimodular U (different on both sides). Deterministic for a seed.
struct PlantedMatching {
  MatchingProblem problem;
  MatrixXi planted;
};
PlantedMatching planted_matching_instance(int genus, double sigma, double condition, bool canonical,
                                          unsigned long long seed);

/// Instance `index` of the benchmark cell (genus, sigma) in BENCHMARKS.md (bench_matching): seed 7919·g +
/// 104729·index + 1000·(σ + 2), condition number 10^(1 + u) with u uniform from that seed, canonical forms for
/// even indices. sigma < 0 is the "degen" column: σ = 0.1 and max(1, g/2) columns of C zeroed.
PlantedMatching benchmark_matching_instance(int genus, double sigma, int index);

}  // namespace homap
