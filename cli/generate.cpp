// homap generate --genus G [--resolution N] [--family ring-chain|plate] -o surface.obj|off|ply
#include <chrono>
#include <fmt/format.h>
#include <iostream>
#include <map>

#include "command.h"
#include "homap/generate.h"
#include "homap/io.h"

namespace homap::cli {
namespace {

struct GenerateArgs {
  GenerateOptions options;
  std::string output;
};

const Registration generate_registration{Command{
    "generate", "Write a procedural closed surface of a given genus (for tests, benchmarks and examples)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<GenerateArgs>();
      sub.add_option("--genus,-g", args->options.genus, "genus, 0..64")->required()->check(CLI::Range(0, 64));
      sub.add_option("--resolution,-r", args->options.target_vertices,
                     "target number of vertices (the result is within a factor ~1.3, or the fewest the genus needs)")
          ->capture_default_str()
          ->check(CLI::Range(Index(8), Index(20'000'000)));
      const std::map<std::string, SurfaceFamily> families{{"ring-chain", SurfaceFamily::RingChain},
                                                          {"plate", SurfaceFamily::PerforatedPlate}};
      sub.add_option("--family", args->options.family, "ring-chain (g rings in a row) or plate (a plate with g holes)")
          ->transform(CLI::CheckedTransformer(families, CLI::ignore_case));
      sub.add_option("-o,--output", args->output, "output mesh (.obj, .off or .ply)")->required();
      return [args] {
        check_output_path(args->output);
        const auto t0 = std::chrono::steady_clock::now();
        const Surface s = generate_surface(args->options);
        write_mesh(args->output, s.V(), s.F());
        if (Log::level > 0)
          std::cerr << fmt::format("{}: genus {}, {} vertices, {} faces ({:.2f} s)\n", args->output, s.genus(),
                                   s.num_vertices(), s.num_faces(),
                                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        return 0;
      };
    }}};

}  // namespace
}  // namespace homap::cli
