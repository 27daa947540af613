#pragma once
// Subcommand registry: each cli/<name>.cpp registers one subcommand with a static Registration.
// Exit codes: 0 success, 2 bad usage or bad input (homap::InputError), 3 internal failure.
#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace homap::cli {

struct Command {
  std::string name;
  std::string description;
  /// Adds options to `sub` and returns the action that runs after parsing (returns the exit code).
  std::function<std::function<int()>(CLI::App& sub)> setup;
};

std::vector<Command>& registry();

struct Registration {
  explicit Registration(Command c) { registry().push_back(std::move(c)); }
};

/// Progress and log lines go to stderr. Every subcommand takes -q/--quiet (silences info) and -v/--verbose
/// (enables debug lines), parsed once in main.cpp; quiet wins over verbose.
struct Log {
  static inline int level = 1;  // 0 quiet, 1 info, 2 verbose
};

/// Seconds of wall time since t0 (the subcommands' timing lines).
inline double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace homap::cli
