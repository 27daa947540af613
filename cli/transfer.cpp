// homap transfer result.json A_MESH B_MESH [--loops FILE_ON_A] [--max-starts N] -o loops_on_b.txt
// Maps loops on A through the inferred homology map and writes a shortest loop on B in each image class.
#include <fmt/format.h>

#include <iostream>

#include "command.h"
#include "result_bases.h"
#include "homap/error.h"
#include "homap/io.h"
#include "homap/paths.h"
#include "homap/result_format.h"

namespace homap::cli {
namespace {

struct TransferArgs {
  std::string result, mesh_a, mesh_b, loops, output;
  int max_starts = LoopSearchOptions{}.max_starts;
  std::size_t max_states = LoopSearchOptions{}.max_states;
};

std::string format_vector(const Eigen::VectorXi& h) {
  std::string out = "[";
  for (Index i = 0; i < h.size(); ++i) out += fmt::format("{}{}", i ? " " : "", h[i]);
  return out + "]";
}

int run(const TransferArgs& args) {
  check_output_path(args.output, {args.result, args.mesh_a, args.mesh_b, args.loops});
  const Surface a = read_surface(args.mesh_a);
  const Surface b = read_surface(args.mesh_b);
  const ResultBases stored = read_result_bases(args.result, a, b);
  const MatrixXi& m = stored.result.homology_map;
  const HomologyBasis& basis_a = stored.basis_a;
  const HomologyBasis& basis_b = stored.basis_b;

  std::vector<Loop> loops_on_a;
  if (args.loops.empty()) {
    loops_on_a = basis_a.loops;
  } else {
    const auto vertex_loops = read_vertex_loops(args.loops);
    for (std::size_t i = 0; i < vertex_loops.size(); ++i) {
      for (Index v : vertex_loops[i])
        if (v >= a.num_vertices())
          throw InputError(fmt::format("{}: loop {} has vertex {}, but {} has {} vertices", args.loops, i, v,
                                       args.mesh_a, a.num_vertices()));
      try {
        loops_on_a.push_back(loop_from_vertices(a, vertex_loops[i]));
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}: loop {}: {}", args.loops, i, e.what()));
      }
    }
  }

  LoopSearchOptions options;
  options.max_starts = args.max_starts;
  options.max_states = args.max_states;
  const std::vector<Loop> loops_on_b = transfer_loops(a, basis_a, b, basis_b, m, loops_on_a, options);

  std::vector<std::string> lines;
  for (std::size_t k = 0; k < loops_on_b.size(); ++k) {
    const Eigen::VectorXi h_a = homology_coordinates(a, basis_a, loops_on_a[k]);
    const Eigen::VectorXi h_b = m * h_a;
    std::string line = fmt::format("# loop {}: class {} on A -> {} on B, {} edges, length {:.6g}\n", k,
                                   format_vector(h_a), format_vector(h_b), loops_on_b[k].size(),
                                   path_length(b, loops_on_b[k]));
    if (loops_on_b[k].empty()) {
      line += "# (null-homologous: the empty loop; no vertex line)\n";
      if (Log::level > 0) std::cerr << fmt::format("homap transfer: loop {} on A is null-homologous\n", k);
    } else {
      const auto vertices = loop_vertices(b, loops_on_b[k]);
      for (std::size_t i = 0; i < vertices.size(); ++i) line += fmt::format("{}{}", i ? " " : "", vertices[i]);
      line += "\n";
    }
    if (Log::level > 0)
      std::cerr << fmt::format("loop {:>2}: {} -> {}  length on B {:.6g}\n", k, format_vector(h_a),
                               format_vector(h_b), path_length(b, loops_on_b[k]));
    lines.push_back(std::move(line));
  }
  write_atomically(args.output, [&](std::ostream& out) {
    out << fmt::format("# homap transfer: {} loops on {} mapped by {} to shortest loops on {}\n", lines.size(),
                       args.mesh_a, args.result, args.mesh_b);
    out << "# one closed vertex sequence per loop (0-based, first vertex not repeated)\n";
    for (const auto& line : lines) out << line;
  });
  if (Log::level > 0) std::cerr << fmt::format("wrote {} loops to {}\n", lines.size(), args.output);
  return 0;
}

const Registration transfer_registration{Command{
    "transfer",
    "Map loops on A through an inferred homology map: shortest loops on B in the image classes",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<TransferArgs>();
      sub.add_option("result", args->result, "result.json written by `homap infer`")->required();
      sub.add_option("mesh_a", args->mesh_a, "mesh A (the one the result's basis_a lives on)")->required();
      sub.add_option("mesh_b", args->mesh_b, "mesh B")->required();
      sub.add_option("--loops", args->loops,
                     "loops on A, one closed vertex sequence per line (default: A's basis loops from result.json)");
      sub.add_option("--max-starts", args->max_starts,
                     "start vertices tried per loop; 0 = all crossing vertices, provably shortest (slower)")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--max-states", args->max_states,
                     "covering-graph states searched at most (about 40 bytes and a few µs each); beyond: exit 3")
          ->check(CLI::Range(std::size_t{1}, std::size_t{2'000'000'000}));
      sub.add_option("-o,--output", args->output, "output loops file on B")->required();
      return [args] { return run(*args); };
    }}};

}  // namespace
}  // namespace homap::cli
