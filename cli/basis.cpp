// homap basis MESH [--root V | --loops FILE] [-o basis.json]: homology basis, intersection form and harmonic
// cohomology basis of one surface, with their residuals.
#include <chrono>
#include <fmt/format.h>
#include <iostream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>

#include "command.h"
#include "homap/harmonic.h"
#include "homap/homology.h"
#include "homap/io.h"

namespace homap::cli {
namespace {

struct BasisArgs {
  std::string mesh, loops, output;
  Index root = -1;
};

double geometric_length(const Surface& s, const Loop& loop) {
  double length = 0;
  for (const Index h : loop) length += s.edge_length(s.edge(h));
  return length;
}

int run(const BasisArgs& args) {
  using clock = std::chrono::steady_clock;
  if (!args.output.empty()) check_output_path(args.output, {args.mesh, args.loops});
  auto t = clock::now();
  const Surface s = read_surface(args.mesh);
  const double t_load = since(t);
  t = clock::now();
  const HomologyBasis basis = args.loops.empty() ? tree_cotree_basis(s, {.root = args.root})
                                                 : basis_from_vertex_loops(s, read_vertex_loops(args.loops));
  const double t_basis = since(t);
  t = clock::now();
  const HarmonicBasis harmonic = harmonic_basis(s, basis);
  const double t_harmonic = since(t);

  std::cout << fmt::format("{}: genus {}, {} vertices, {} edges, {} faces\n", args.mesh, s.genus(), s.num_vertices(),
                           s.num_edges(), s.num_faces());
  std::cout << (basis.root >= 0 ? fmt::format("tree-cotree basis, root vertex {}\n", basis.root)
                                : fmt::format("user basis from {}\n", args.loops));
  for (size_t i = 0; i < basis.loops.size(); ++i)
    std::cout << fmt::format("  loop {:>2}: {:>6} edges, length {:.6g}\n", i, basis.loops[i].size(),
                             geometric_length(s, basis.loops[i]));
  std::cout << "intersection form Ω:\n";
  for (Index i = 0; i < basis.intersection_form.rows(); ++i) {
    std::string row = "  [";
    for (Index j = 0; j < basis.intersection_form.cols(); ++j)
      row += fmt::format("{:>3}", basis.intersection_form(i, j));
    std::cout << row << " ]\n";
  }
  std::cout << fmt::format("harmonic basis residuals: closedness {:.3e}, co-closedness {:.3e}, duality {:.3e}\n",
                           harmonic.closedness_residual, harmonic.coclosedness_residual, harmonic.duality_residual);
  if (Log::level > 0)
    std::cerr << fmt::format("time: load {:.3f} s, basis + Ω {:.3f} s, harmonic basis {:.3f} s\n", t_load, t_basis,
                             t_harmonic);

  if (!args.output.empty()) {
    nlohmann::json json;
    json["mesh"] = args.mesh;
    json["genus"] = s.genus();
    json["vertices"] = s.num_vertices();
    json["edges"] = s.num_edges();
    json["faces"] = s.num_faces();
    json["root"] = basis.root;
    json["basis"] = nlohmann::json::array();
    for (const Loop& loop : basis.loops) json["basis"].push_back(loop_vertices(s, loop));
    json["intersection_form"] = nlohmann::json::array();
    for (Index i = 0; i < basis.intersection_form.rows(); ++i) {
      std::vector<int> row(basis.intersection_form.cols());
      for (Index j = 0; j < basis.intersection_form.cols(); ++j) row[j] = basis.intersection_form(i, j);
      json["intersection_form"].push_back(row);
    }
    json["residuals"] = {{"closedness", harmonic.closedness_residual},
                         {"coclosedness", harmonic.coclosedness_residual},
                         {"duality", harmonic.duality_residual}};
    // One key per line: readable, yet compact for loops of thousands of vertices.
    write_atomically(args.output, [&](std::ostream& out) {
      out << "{\n";
      for (auto it = json.begin(); it != json.end(); ++it)
        out << "  " << nlohmann::json(it.key()).dump() << ": " << it.value().dump()
            << (std::next(it) == json.end() ? "\n" : ",\n");
      out << "}\n";
    });
  }
  return 0;
}

const Registration basis_registration{Command{
    "basis", "homology basis, intersection form and harmonic cohomology basis of a surface",
    [](CLI::App& sub) {
      auto args = std::make_shared<BasisArgs>();
      sub.add_option("MESH", args->mesh, "closed surface (OBJ/OFF/PLY)")->required()->check(CLI::ExistingFile);
      auto* root = sub.add_option("--root", args->root, "root vertex of the tree-cotree loops (default: the vertex "
                                                        "closest to the centroid)")
                       ->check(CLI::Range(0, std::numeric_limits<Index>::max()));
      sub.add_option("--loops", args->loops,
                     "use these 2g loops instead (one closed vertex sequence per line, first vertex not repeated)")
          ->check(CLI::ExistingFile)
          ->excludes(root);
      sub.add_option("-o,--output", args->output,
                     "write JSON: genus, basis (closed vertex sequences, first vertex not repeated), "
                     "intersection_form, residuals");
      return [args] { return run(*args); };
    }}};

}  // namespace
}  // namespace homap::cli
