// homap layout RESULT.json A_MESH B_MESH LAYOUT_FILE -o OUT_DIR [--vtpm MAP | --nodes-b FILE]
//              [--no-homology-constraint] [--report OUT.html]
// Layout transfer (paper Sec. 6.5, Fig. 16; docs/layout.md): the layout's graph embedded on B with A's cyclic
// orders and every cycle in the class M applied to its class on A.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.h"
#include "homap/error.h"
#include "homap/io.h"
#include "homap/layout.h"
#include "homap/maps.h"
#include "homap/report.h"
#include "output_dir.h"
#include "result_bases.h"

namespace homap::cli {
namespace {

struct LayoutArgs {
  std::string result, mesh_a, mesh_b, layout, output, vtpm, nodes_b;
  bool no_constraint = false;
  std::string report;
  std::size_t max_states = LayoutOptions{}.max_states;
};

void write_paths(const std::string& path, const Layout& layout, const LayoutSide& side, const std::string& what) {
  write_atomically(path, [&](std::ostream& out) {
    out << fmt::format("# homap layout: the paths of {} on {} (the refined mesh), one per line, edge k on line k\n",
                       layout.source, what);
    for (std::size_t k = 0; k < side.paths.size(); ++k)
      out << fmt::format("# edge {}: node {} -> node {}\n{}\n", k, layout.edges[k].from, layout.edges[k].to,
                         fmt::join(side.paths[k], " "));
  });
}

/// The paths as OBJ polylines (one `l` element per edge, grouped as `o edge_<k>`) for viewers.
void write_polylines(const std::string& path, const LayoutSide& side) {
  const Surface& s = side.mesh.surface;
  write_atomically(path, [&](std::ostream& out) {
    out << "# homap layout paths on " << s.source() << ": one open polyline per layout edge\n";
    out.precision(9);
    std::size_t first = 1;
    for (std::size_t k = 0; k < side.paths.size(); ++k) {
      out << "o edge_" << k << "\n";
      for (Index v : side.paths[k]) out << "v " << s.V()(v, 0) << ' ' << s.V()(v, 1) << ' ' << s.V()(v, 2) << "\n";
      out << "l";
      for (std::size_t i = 0; i < side.paths[k].size(); ++i) out << ' ' << first + i;
      out << "\n";
      first += side.paths[k].size();
    }
  });
}

int run(const LayoutArgs& args) {
  namespace fs = std::filesystem;
  if (!args.vtpm.empty() && !args.nodes_b.empty())
    throw InputError("homap layout: give the nodes on B by --vtpm or by --nodes-b, not both");
  if (fs::exists(args.output) && !fs::is_directory(args.output))
    throw InputError(fmt::format("{}: the output must be a directory", args.output));
  const Surface a = read_surface(args.mesh_a);
  const Surface b = read_surface(args.mesh_b);
  const ResultBases stored = read_result_bases(args.result, a, b);
  if (stored.result.orientation == Orientation::Reversing)
    throw InputError(fmt::format("{}: the result is orientation-reversing; layout transfer needs an "
                                 "orientation-preserving map (mirror one mesh first)",
                                 args.result));
  const Layout layout = read_layout(args.layout, a);
  validate_layout(layout, a);  // crossing given paths are input errors, before any output exists
  LayoutOptions options;
  options.homology_constraint = !args.no_constraint;
  options.max_states = args.max_states;
  if (!args.nodes_b.empty()) options.node_vertices_b = read_layout_nodes(args.nodes_b, b, layout.nodes.size());
  if (!args.vtpm.empty()) {
    const VertexToPointMap map = read_vtpm(args.vtpm, a, b);
    for (std::size_t i = 0; i < layout.nodes.size(); ++i) {
      const SurfacePoint& p = map.image[std::size_t(layout.nodes[i])];
      if (p.face < 0)
        throw InputError(fmt::format("{}: vertex {} (node {} of {}) has no image; pass --nodes-b", args.vtpm,
                                     layout.nodes[i], i, args.layout));
      options.node_points_b.push_back(p);
    }
  }

  const std::vector<std::string> inputs = {args.result, args.mesh_a, args.mesh_b, args.layout, args.vtpm, args.nodes_b};
  // The report is checked before the output directory is made (a bad path leaves nothing), unless it goes into it.
  const bool report_in_output = !args.report.empty() && lies_in(args.report, args.output);
  if (!args.report.empty() && !report_in_output) check_output_path(args.report, inputs);
  OutputDirectory out_dir(args.output);
  const auto out = [&](const char* name) { return out_dir.file(name); };
  if (report_in_output) check_output_path(args.report, inputs);
  for (const char* name : {"a_refined.obj", "b_refined.obj", "paths_a.txt", "paths_b.txt", "layout_a.obj",
                           "layout_b.obj", "layout_a.ply", "layout_b.ply", "layout.json"})
    check_output_path(out(name), inputs);

  const LayoutTransfer t =
      layout_transfer(a, stored.basis_a, b, stored.basis_b, stored.result.homology_map, layout, options);

  OutputBatch batch;  // every file or none
  write_mesh(out("a_refined.obj"), t.a.mesh.surface.V(), t.a.mesh.surface.F());
  write_mesh(out("b_refined.obj"), t.b.mesh.surface.V(), t.b.mesh.surface.F());
  write_paths(out("paths_a.txt"), layout, t.a, "A");
  write_paths(out("paths_b.txt"), layout, t.b, "B");
  write_polylines(out("layout_a.obj"), t.a);
  write_polylines(out("layout_b.obj"), t.b);
  write_paths_ply(out("layout_a.ply"), t.a.mesh.surface, t.a.paths);  // edge k in the report's color k
  write_paths_ply(out("layout_b.ply"), t.b.mesh.surface, t.b.paths);
  const nlohmann::json summary = layout_summary(t, args.layout);
  write_atomically(out("layout.json"), [&](std::ostream& o) { o << summary.dump(2) << "\n"; });
  if (!args.report.empty()) write_report_html(args.report, layout_report(stored.result, a, b, t, summary));
  batch.commit();
  out_dir.keep();
  if (Log::level > 0) {
    std::cerr << fmt::format("layout: {} nodes, {} edges ({} cycles); vertices added A {}, B {}; {:.2f} s\n",
                             layout.nodes.size(), layout.edges.size(), t.cycles.size(), t.a.vertices_added(),
                             t.b.vertices_added(), t.seconds);
    if (!t.classes_match)
      std::cerr << "note: without the homology constraint B's cycles are not all in the classes M h_A\n";
    std::cerr << fmt::format("wrote {}/{{a_refined.obj, b_refined.obj, paths_a.txt, paths_b.txt, layout_{{a,b}}.obj, "
                             "layout_{{a,b}}.ply, layout.json}}\n",
                             args.output);
  }
  return 0;
}

const Registration layout_registration{Command{
    "layout",
    "Embed a layout graph of A on B with A's cyclic orders and the inferred homology map (Sec. 6.5)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<LayoutArgs>();
      sub.add_option("result", args->result, "result.json written by `homap infer`")->required();
      sub.add_option("mesh_a", args->mesh_a, "mesh A")->required();
      sub.add_option("mesh_b", args->mesh_b, "mesh B")->required();
      sub.add_option("layout", args->layout, "layout file on A (docs/layout.md)")->required();
      sub.add_option("-o,--output", args->output, "output directory (created if missing)")->required();
      sub.add_option("--vtpm", args->vtpm, "the input map A -> B (.vtpm): each node goes to its image's nearest vertex");
      sub.add_option("--nodes-b", args->nodes_b, "the nodes' vertices on B, one per line");
      sub.add_flag("--no-homology-constraint", args->no_constraint,
                   "B's edges: shortest paths in A's cyclic orders, any class (the paper's Fig. 16d; loses twists)");
      sub.add_option("--report", args->report, "also write an HTML report: the layout's paths on A and B");
      sub.add_option("--max-states", args->max_states,
                     "covering-graph states per path search at most (about 40 bytes each); beyond: exit 3")
          ->check(CLI::Range(std::size_t{1}, std::size_t{2'000'000'000}));
      return [args] { return run(*args); };
    }}};

}  // namespace
}  // namespace homap::cli
