// homap classes RESULT [--class H]... [--cohomology X]... [--turning T]... [-o FILE]
//   Homology classes (M h), cohomology coefficients (M̄ x) and turning numbers (M̄ t) moved from A to B.
// homap shortest MESH (--loops FILE | --result RESULT --side a|b) --class H [--from U --to V | --through V] -o FILE
//   A shortest loop (or path) in a prescribed homology class.
#include <fmt/format.h>

#include <iostream>

#include "command.h"
#include "homap/error.h"
#include "homap/fields.h"
#include "homap/io.h"
#include "homap/paths.h"
#include "homap/result_format.h"
#include "number_list.h"
#include "result_bases.h"

namespace homap::cli {
namespace {

template <class Vector>
std::string format_vector(const Vector& h) {
  std::string out = "[";
  for (Index i = 0; i < h.size(); ++i) out += fmt::format("{}{:.17g}", i ? " " : "", double(h[i]));
  return out + "]";
}

struct ClassesArgs {
  std::string result, output;
  std::vector<std::string> classes, cohomology, turning;
};

int run_classes(const ClassesArgs& args) {
  if (!args.output.empty()) check_output_path(args.output, {args.result});
  const StoredResult result = read_result(args.result);
  const MatrixXi& m = result.homology_map;
  const MatrixXi mbar = cohomology_map(m);
  const Index n = m.rows();
  std::string text = fmt::format("# homap classes: {} (2g = {})\n", args.result, n);
  text += "# M (homology, A -> B):";
  for (Index i = 0; i < n; ++i) text += " " + format_vector(Eigen::VectorXi(m.row(i)));
  text += "\n# M̄ = M⁻ᵀ (cohomology and turning numbers):";
  for (Index i = 0; i < n; ++i) text += " " + format_vector(Eigen::VectorXi(mbar.row(i)));
  text += "\n";
  for (const auto& c : args.classes) {
    const Eigen::VectorXi h = parse_integer_list(c, n, "--class");
    text += fmt::format("class {} on A -> {} on B\n", format_vector(h), format_vector(Eigen::VectorXi(m * h)));
  }
  for (const auto& c : args.cohomology) {
    const Eigen::VectorXd x = parse_number_list(c, n, "--cohomology");
    text += fmt::format("cohomology {} on A -> {} on B\n", format_vector(x),
                        format_vector(Eigen::VectorXd(transfer_cohomology_coefficients(m, x))));
  }
  for (const auto& c : args.turning) {
    const Eigen::VectorXi t = parse_integer_list(c, n, "--turning");
    text += fmt::format("turning {} on A -> {} on B\n", format_vector(t), format_vector(Eigen::VectorXi(mbar * t)));
  }
  if (args.output.empty())
    std::cout << text;
  else
    write_atomically(args.output, [&](std::ostream& out) { out << text; });
  return 0;
}

struct ShortestArgs {
  std::string mesh, loops, result, side = "a", h, output;
  Index from = -1, to = -1, through = -1;
  int max_starts = LoopSearchOptions{}.max_starts;
  std::size_t max_states = LoopSearchOptions{}.max_states;
};

int run_shortest(const ShortestArgs& args) {
  check_output_path(args.output, {args.mesh, args.loops, args.result});
  if (args.loops.empty() == args.result.empty())
    throw InputError("homap shortest: give the homology basis as exactly one of --loops FILE or --result RESULT");
  if ((args.from >= 0) != (args.to >= 0)) throw InputError("homap shortest: --from and --to go together");
  if (args.from >= 0 && args.through >= 0) throw InputError("homap shortest: --through is for loops, not with --from/--to");
  const Surface s = read_surface(args.mesh);
  HomologyBasis basis;
  if (!args.loops.empty()) {
    try {
      basis = basis_from_vertex_loops(s, read_vertex_loops(args.loops));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", args.loops, e.what()));
    }
  } else {
    const StoredResult r = read_result(args.result);
    const auto& loops = args.side == "a" ? r.basis_a : r.basis_b;
    check_vertex_loops(s, loops, fmt::format("{}: basis_{}", args.result, args.side));
    basis = basis_from_result(s, loops, args.result, args.side == "a" ? "basis_a" : "basis_b");
  }
  for (const Index v : {args.from, args.to, args.through})
    if (v >= s.num_vertices())
      throw InputError(fmt::format("vertex {} is out of range: {} has {} vertices", v, args.mesh, s.num_vertices()));
  const Eigen::VectorXi h = parse_integer_list(args.h, Index(basis.loops.size()), "--class");
  LoopSearchOptions options;
  options.max_starts = args.max_starts;
  options.max_states = args.max_states;
  const bool path = args.from >= 0;
  const Path edges = path ? shortest_path_in_class(s, basis, args.from, args.to, h, options)
                          : shortest_loop_in_class(s, basis, h, args.through, options);
  std::vector<Index> vertices;
  if (path) {
    vertices.push_back(args.from);
    for (const Index x : edges) vertices.push_back(s.head(x));
  } else if (!edges.empty()) {
    vertices = loop_vertices(s, edges);
  }
  write_atomically(args.output, [&](std::ostream& out) {
    out << fmt::format("# homap shortest: {} {} in class {} on {}, {} edges, length {:.9g}\n",
                       path ? "path" : "loop", path ? fmt::format("{} -> {}", args.from, args.to) : "",
                       format_vector(h), args.mesh, edges.size(), path_length(s, edges));
    out << (path ? "# vertex sequence from --from to --to\n" : "# closed vertex sequence (first vertex not repeated)\n");
    if (!path && edges.empty()) out << "# (class 0: the empty loop)\n";
    for (size_t i = 0; i < vertices.size(); ++i) out << (i ? " " : "") << vertices[i];
    if (!vertices.empty()) out << "\n";
  });
  if (Log::level > 0)
    std::cerr << fmt::format("{} of {} edges, length {:.6g} -> {}\n", path ? "path" : "loop", edges.size(),
                             path_length(s, edges), args.output);
  return 0;
}

const Registration classes_registration{Command{
    "classes",
    "Move homology classes (M h), cohomology coefficients and turning numbers (M̄ x) from A to B",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<ClassesArgs>();
      sub.add_option("result", args->result, "result.json written by `homap infer`")->required();
      sub.add_option("--class", args->classes, "homology coordinates h on A's basis, e.g. \"1 0 0 0\" (repeatable)");
      sub.add_option("--cohomology", args->cohomology,
                     "real coefficients x on A's harmonic basis (= periods along A's loops) (repeatable)");
      sub.add_option("--turning", args->turning, "turning numbers along A's basis loops (repeatable)");
      sub.add_option("-o,--output", args->output, "output file (default: standard output)");
      return [args] { return run_classes(*args); };
    }}};

const Registration shortest_registration{Command{
    "shortest",
    "A shortest loop (or path between two vertices) in a prescribed homology class",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<ShortestArgs>();
      sub.add_option("mesh", args->mesh, "the mesh")->required();
      sub.add_option("--loops", args->loops, "homology basis: a loops file (2g closed vertex sequences)");
      sub.add_option("--result", args->result, "homology basis: basis_a or basis_b of a result.json");
      sub.add_option("--side", args->side, "with --result: a or b (default a)")->check(CLI::IsMember({"a", "b"}));
      sub.add_option("--class", args->h, "coordinates h in the basis, e.g. \"1 0 -1 0\"")->required();
      sub.add_option("--from", args->from, "path start vertex (with --to): the path's periods are Ωᵀh (docs/fields.md)")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--to", args->to, "path end vertex")->check(CLI::NonNegativeNumber);
      sub.add_option("--through", args->through, "loop through this vertex (exact)")->check(CLI::NonNegativeNumber);
      sub.add_option("--max-starts", args->max_starts, "loop start vertices tried; 0 = all (provably shortest)")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--max-states", args->max_states,
                     "covering-graph states searched at most (about 40 bytes and a few µs each); beyond: exit 3")
          ->check(CLI::Range(std::size_t{1}, std::size_t{2'000'000'000}));
      sub.add_option("-o,--output", args->output, "output vertex sequence file")->required();
      return [args] { return run_shortest(*args); };
    }}};

}  // namespace
}  // namespace homap::cli
