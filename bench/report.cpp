// Report writing speed and size: a 1M-triangle pair (grid tori, 500k vertices each) written as one HTML file.
// Run: build/bench/bench_report   (counters: MB = file size, bytes_per_element = size / (|V| + |F|) per side)
#include <benchmark/benchmark.h>

#include <filesystem>

#include "homap/report.h"
#include "../tests/test_meshes.h"

namespace {

void BM_WriteReport(benchmark::State& state) {
  const int nu = int(state.range(0)), nv = nu / 2;
  const homap::Surface s = homap::test::grid_torus(nu, nv);
  homap::ReportInputs in;
  in.a = in.b = &s;
  std::vector<homap::Index> longitude, meridian;
  for (int i = 0; i < nu; ++i) longitude.push_back(i * nv);
  for (int j = 0; j < nv; ++j) meridian.push_back(j);
  in.result = {{"genus", 1}, {"homology_map", {{1, 0}, {0, 1}}}, {"basis_a", {longitude, meridian}},
               {"basis_b", {longitude, meridian}}};
  const std::string path = (std::filesystem::temp_directory_path() / "homap_bench_report.html").string();
  for (auto _ : state) homap::write_report_html(path, in);
  const double bytes = double(std::filesystem::file_size(path));
  state.counters["faces"] = double(s.num_faces());
  state.counters["MB"] = bytes / 1e6;
  state.counters["bytes_per_element"] = (bytes - double(homap::report_viewer_script().size())) /
                                        (2.0 * (s.num_vertices() + s.num_faces()));
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(bytes));
  std::filesystem::remove(path);
}
BENCHMARK(BM_WriteReport)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
