// homap degrade A_MESH B_MESH (--vtpm FILE | --v2v FILE | --input-samples FILE) [--samples N] [--keep K]
//              [--outliers P] [--noise D] [--seed S] -o out.samples
#include <fmt/format.h>
#include <iostream>

#include "command.h"
#include "homap/degrade.h"
#include "homap/error.h"
#include "homap/io.h"
#include "homap/maps.h"

namespace homap::cli {
namespace {

struct DegradeArgs {
  std::string mesh_a, mesh_b, vtpm, v2v, input_samples, output;
  DegradeOptions options;
  Index keep = 0;
};

Correspondences read_dense(const DegradeArgs& o, const Surface& a, const Surface& b) {
  const int sources = !o.vtpm.empty() + !o.v2v.empty() + !o.input_samples.empty();
  if (sources != 1)
    throw InputError(fmt::format("exactly one map to degrade is needed (--vtpm, --v2v or --input-samples); {} given",
                                 sources));
  if (!o.vtpm.empty()) return vertex_correspondences(a, read_vtpm(o.vtpm, a, b).image);
  if (!o.input_samples.empty()) return read_samples(o.input_samples, a, b).pairs;
  Correspondences pairs;
  const std::vector<Index> target = read_v2v(o.v2v, a, b);
  for (Index v = 0; v < Index(target.size()); ++v)
    if (target[size_t(v)] >= 0) {
      pairs.on_a.push_back(vertex_point(a, v));
      pairs.on_b.push_back(vertex_point(b, target[size_t(v)]));
    }
  if (pairs.on_a.empty()) throw InputError(o.v2v + ": empty map (no vertex has an image)");
  return pairs;
}

const Registration degrade_registration{Command{
    "degrade",
    "Degrade a dense map as in the paper's Fig. 12: draw samples, keep a subset, permute images (outliers), "
    "displace images along straightest geodesics (noise); writes a --samples file",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<DegradeArgs>();
      sub.add_option("A_MESH", args->mesh_a, "source surface A")->required();
      sub.add_option("B_MESH", args->mesh_b, "target surface B")->required();
      sub.add_option("--vtpm", args->vtpm, "dense vertex-to-point map A -> B");
      sub.add_option("--v2v", args->v2v, "vertex-to-vertex map A -> B");
      sub.add_option("--input-samples", args->input_samples, "correspondences in the --samples format");
      sub.add_option("--samples,-n", args->options.samples, "correspondences drawn from the map")
          ->capture_default_str()
          ->check(CLI::Range(Index(1), Index(2'000'000'000)));
      sub.add_option("--keep,-k", args->keep, "keep only this many of the drawn samples")
          ->check(CLI::Range(Index(1), Index(2'000'000'000)));
      sub.add_option("--outliers", args->options.outliers,
                     "fraction of the samples whose images are permuted among themselves (0..1)")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 1.0));
      sub.add_option("--noise", args->options.noise,
                     "geodesic displacement of every image, as a fraction of B's bounding-box diagonal")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 10.0));
      sub.add_option("--seed", args->options.seed, "random seed (same seed, same output)")->capture_default_str();
      sub.add_option("-o,--output", args->output, "output samples file (`fa ua va fb ub vb` per line)")->required();
      return [args] {
        if (args->keep > 0) args->options.keep = args->keep;
        const Surface a = read_surface(args->mesh_a);
        const Surface b = read_surface(args->mesh_b);
        const Correspondences dense = read_dense(*args, a, b);
        const Correspondences out = degrade_correspondences(a, b, dense, args->options);
        write_samples(args->output, out);
        if (Log::level > 0)
          std::cerr << fmt::format("{}: {} samples of {} (outliers {:.3g}, noise {:.3g} diag)\n", args->output,
                                   out.on_a.size(), dense.on_a.size(), args->options.outliers, args->options.noise);
        return 0;
      };
    }}};

}  // namespace
}  // namespace homap::cli
