// Input maps and transport: projection, map construction (factorization) and transport per kind on
// komainu_a_25k -> komainu_b_31k, and on ~1M-vertex generated surfaces.
// Run: build/bench/bench_maps [--benchmark_filter=Komainu]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "homap/generate.h"
#include "homap/harmonic.h"
#include "homap/homology.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "maps/transport.h"

namespace {
using namespace homap;

struct Fixture {
  std::unique_ptr<Surface> a, b;
  Eigen::MatrixXcd z;  // periodic potentials of A's harmonic basis (2g fields)
  std::vector<SurfacePoint> projection;
  std::string vtpm, v2v, samples, mtx;
};

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("homap_bench_maps_" + name)).string();
}

Fixture make_fixture(Surface a, Surface b, const std::string& tag) {
  Fixture f;
  f.a = std::make_unique<Surface>(std::move(a));
  f.b = std::make_unique<Surface>(std::move(b));
  f.z = periodic_potentials(*f.a, harmonic_basis(*f.a, tree_cotree_basis(*f.a)).forms);
  f.projection = closest_points(*f.b, f.a->V());
  f.vtpm = temp(tag + ".vtpm"), f.v2v = temp(tag + ".v2v"), f.samples = temp(tag + ".samples"), f.mtx = temp(tag + ".mtx");
  write_vtpm(f.vtpm, *f.b, f.projection);
  std::ofstream v2v(f.v2v), samples(f.samples), mtx(f.mtx);
  mtx << "%%MatrixMarket matrix coordinate real general\n"
      << f.b->num_vertices() << ' ' << f.a->num_vertices() << ' ' << f.a->num_vertices() << '\n';
  for (Index v = 0; v < f.a->num_vertices(); ++v) {
    const SurfacePoint& p = f.projection[size_t(v)];
    const double w[3] = {1 - p.u - p.v, p.u, p.v};
    const int k = int(std::max_element(w, w + 3) - w);
    const Index nearest = f.b->F()(p.face, k);
    v2v << nearest << '\n';
    const SurfacePoint pa = vertex_point(*f.a, v);
    samples << pa.face << ' ' << pa.u << ' ' << pa.v << ' ' << p.face << ' ' << p.u << ' ' << p.v << '\n';
    mtx << nearest + 1 << ' ' << v + 1 << " 1\n";
  }
  return f;
}

const Fixture* komainu() {
  static const std::unique_ptr<Fixture> f = [] {
    const std::string dir = std::string(HOMAP_SHARED_DATA) + "/reference/";
    if (!std::filesystem::exists(dir + "komainu_a_25k.obj")) return std::unique_ptr<Fixture>();
    return std::make_unique<Fixture>(
        make_fixture(read_surface(dir + "komainu_a_25k.obj"), read_surface(dir + "komainu_b_31k.obj"), "komainu"));
  }();
  return f.get();
}

const Fixture* million() {
  static const std::unique_ptr<Fixture> f = [] {
    GenerateOptions ga, gb;
    ga.genus = gb.genus = 2;
    ga.target_vertices = 1000000;
    gb.target_vertices = 800000;
    return std::make_unique<Fixture>(make_fixture(generate_surface(ga), generate_surface(gb), "million"));
  }();
  return f.get();
}

template <const Fixture* (*get)()>
const Fixture* require(benchmark::State& state) {
  const Fixture* f = get();
  if (!f) state.SkipWithError("shared data absent");
  return f;
}

template <const Fixture* (*get)()>
void Projection(benchmark::State& state) {
  const Fixture* f = require<get>(state);
  if (!f) return;
  for (auto _ : state) benchmark::DoNotOptimize(closest_points(*f->b, f->a->V()));
  state.counters["points"] = double(f->a->num_vertices());
  state.counters["faces"] = double(f->b->num_faces());
}

// Construction (factorization) of the dense projection map.
template <const Fixture* (*get)()>
void DenseMapFactorization(benchmark::State& state) {
  const Fixture* f = require<get>(state);
  if (!f) return;
  for (auto _ : state)
    benchmark::DoNotOptimize(make_correspondence_map(*f->a, *f->b, vertex_correspondences(*f->a, f->projection), "projection"));
}

// Transport of the 2g fields through an already factored dense map (the per-field cost).
template <const Fixture* (*get)()>
void DenseTransport(benchmark::State& state) {
  const Fixture* f = require<get>(state);
  if (!f) return;
  const auto map = make_correspondence_map(*f->a, *f->b, vertex_correspondences(*f->a, f->projection), "projection");
  TransportStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(map->transport(f->z, stats));
  state.counters["fields"] = double(f->z.cols());
}

// One numeric factorization of the dense map's fit system P_bᵀP_b + L M̃⁻¹ L (what cross-validation repeats per
// fold and weight), with the solver's settings for one factorization (arg 0) or for many (arg 1:
// PositiveDefiniteSolver::Reuse::Many). "analysis_s": the constructor (symbolic analysis + first factorization).
template <const Fixture* (*get)()>
void FitRefactorization(benchmark::State& state) {
  const Fixture* f = require<get>(state);
  if (!f) return;
  std::vector<Eigen::Triplet<double>> t;
  for (size_t i = 0; i < f->projection.size(); ++i) {
    const SurfacePoint& p = f->projection[i];
    const double w[3] = {1 - p.u - p.v, p.u, p.v};
    for (int k = 0; k < 3; ++k) t.emplace_back(Index(i), f->b->F()(p.face, k), w[k]);
  }
  SparseMatrix P(Index(f->projection.size()), f->b->num_vertices());
  P.setFromTriplets(t.begin(), t.end());
  const SparseMatrix K = maps_detail::smoothness_term(*f->b, 1.0) + SparseMatrix(SparseMatrix(P.transpose()) * P);
  const auto t0 = std::chrono::steady_clock::now();
  const std::unique_ptr<PositiveDefiniteSolver> solver =
      std::make_unique<PositiveDefiniteSolver>(
          K, state.range(0) ? PositiveDefiniteSolver::Reuse::Many : PositiveDefiniteSolver::Reuse::Once);
  state.counters["analysis_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto _ : state) solver->refactorize(K);
  state.counters["unknowns"] = double(K.rows());
}

// Read (or build) + construct + transport, per kind.
template <const Fixture* (*get)()>
void EndToEnd(benchmark::State& state) {
  const Fixture* f = require<get>(state);
  if (!f) return;
  const Surface &a = *f->a, &b = *f->b;
  const int kind = int(state.range(0));
  const char* names[] = {"vtpm", "v2v", "samples", "softmap", "projection", "landmarks"};
  state.SetLabel(names[kind]);
  Correspondences landmarks;
  for (Index v = 0; v < a.num_vertices(); v += a.num_vertices() / 30) {
    landmarks.on_a.push_back(vertex_point(a, v));
    landmarks.on_b.push_back(f->projection[size_t(v)]);
  }
  TransportStats stats;
  for (auto _ : state) {
    std::unique_ptr<InputMap> map;
    switch (kind) {
      case 0: map = vtpm_map(a, b, f->vtpm); break;
      case 1: map = v2v_map(a, b, f->v2v); break;
      case 2: map = samples_map(a, b, f->samples); break;
      case 3: map = soft_map(a, b, f->mtx); break;
      case 4: map = projection_map(a, b); break;
      default: map = make_correspondence_map(a, b, landmarks, "landmarks"); break;
    }
    benchmark::DoNotOptimize(map->transport(f->z, stats));
  }
}

// Functional map with k = 50 computed eigenbases: the bases (Spectra) and the transport separately.
void KomainuEigenbasis50(benchmark::State& state) {
  const Fixture* f = require<komainu>(state);
  if (!f) return;
  for (auto _ : state) benchmark::DoNotOptimize(laplacian_eigenbasis(*f->b, 50));
}

void KomainuFunctionalMapTransport50(benchmark::State& state) {
  const Fixture* f = require<komainu>(state);
  if (!f) return;
  const Eigen::MatrixXd phi_a = laplacian_eigenbasis(*f->a, 50), phi_b = laplacian_eigenbasis(*f->b, 50);
  // C = Φ_B⁺ Π Φ_A of the projection map (evaluated at the projected points).
  Eigen::MatrixXd pulled(f->a->num_vertices(), 50);  // rows: Φ_B at f(v)
  for (Index v = 0; v < f->a->num_vertices(); ++v) {
    const SurfacePoint& p = f->projection[size_t(v)];
    const auto F = f->b->F().row(p.face);
    pulled.row(v) = (1 - p.u - p.v) * phi_b.row(F[0]) + p.u * phi_b.row(F[1]) + p.v * phi_b.row(F[2]);
  }
  const Eigen::MatrixXd C = (phi_a.transpose() * lumped_mass(*f->a).asDiagonal() * pulled).transpose();
  const auto map = make_functional_map(*f->a, *f->b, C, phi_a, phi_b);
  TransportStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(map->transport(f->z, stats));
  state.counters["filled"] = double(stats.filled);
}

BENCHMARK(Projection<komainu>)->Name("Komainu/Projection")->Unit(benchmark::kMillisecond);
BENCHMARK(DenseMapFactorization<komainu>)->Name("Komainu/DenseMapFactorization")->Unit(benchmark::kMillisecond);
BENCHMARK(DenseTransport<komainu>)->Name("Komainu/DenseTransport")->Unit(benchmark::kMillisecond);
BENCHMARK(FitRefactorization<komainu>)->Name("Komainu/FitRefactorization")->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
BENCHMARK(EndToEnd<komainu>)->Name("Komainu/EndToEnd")->DenseRange(0, 5)->Unit(benchmark::kMillisecond);
BENCHMARK(KomainuEigenbasis50)->Name("Komainu/Eigenbasis50")->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(KomainuFunctionalMapTransport50)->Name("Komainu/FunctionalMapTransport50")->Unit(benchmark::kMillisecond);
BENCHMARK(Projection<million>)->Name("Million/Projection")->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(DenseMapFactorization<million>)->Name("Million/DenseMapFactorization")->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(DenseTransport<million>)->Name("Million/DenseTransport")->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
