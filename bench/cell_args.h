#pragma once
// Command-line lists of the matching benchmarks' cells: "--genera 1,2,3", "--sigmas 0.3,degen" (degen = −1,
// the zeroed-columns column of benchmark_matching_instance). Both throw std::invalid_argument on a bad entry.
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace homap::bench {

inline std::vector<int> parse_genera(const char* text) {
  std::vector<int> out;
  std::stringstream list(text);
  for (std::string g; std::getline(list, g, ',');) out.push_back(std::stoi(g));
  return out;
}

inline std::vector<double> parse_sigmas(const char* text) {
  std::vector<double> out;
  std::stringstream list(text);
  for (std::string v; std::getline(list, v, ',');) out.push_back(v == "degen" ? -1.0 : std::stod(v));
  return out;
}

}  // namespace homap::bench
