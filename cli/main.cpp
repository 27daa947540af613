#include <algorithm>
#include <iostream>

#include "command.h"
#include "homap/error.h"

namespace homap::cli {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace homap::cli

int main(int argc, char** argv) {
  using namespace homap::cli;
  CLI::App app{"homap: infer the homology map between two closed surfaces from an imperfect correspondence"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "homap 0.1.0");
  auto& commands = registry();
  std::sort(commands.begin(), commands.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  std::function<int()> action;
  bool quiet = false, verbose = false;
  for (auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    auto run = c.setup(*sub);
    sub->add_flag("-q,--quiet", quiet, "no progress output on stderr");
    sub->add_flag("-v,--verbose", verbose, "more progress output on stderr");
    sub->callback([&action, run] { action = run; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  Log::level = quiet ? 0 : (verbose ? 2 : 1);
  try {
    return action ? action() : 2;
  } catch (const homap::InputError& e) {
    std::cerr << "homap: error: " << e.what() << "\n";
    return 2;
  } catch (const homap::NumericalError& e) {
    std::cerr << "homap: numerical failure: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "homap: internal failure: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "homap: internal failure: " << e.what() << "\n";
    return 3;
  }
}
