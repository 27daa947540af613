#pragma once
// A result.json read for the meshes it was computed on: the homology map and both bases, checked against each
// other (Mᵀ Ω_B M = ±Ω_A). Shared by the subcommands that apply a result (transfer, field).
#include <fmt/format.h>

#include <string>

#include "homap/error.h"
#include "homap/homology.h"
#include "homap/result_format.h"

namespace homap::cli {

struct ResultBases {
  StoredResult result;
  HomologyBasis basis_a, basis_b;
};

/// A basis stored in result.json (read_result checked vertex range and adjacency): |det Ω| = 1.
inline HomologyBasis basis_from_result(const Surface& s, const std::vector<std::vector<Index>>& loops,
                                       const std::string& path, const char* name) {
  try {
    return basis_from_vertex_loops(s, loops);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: \"{}\" does not fit {} (wrong mesh?): {}", path, name, s.source(), e.what()));
  }
}

inline ResultBases read_result_bases(const std::string& path, const Surface& a, const Surface& b) {
  if (a.genus() != b.genus())
    throw InputError(fmt::format("genus mismatch: A ({}) has genus {}, B ({}) has genus {}", a.source(), a.genus(),
                                 b.source(), b.genus()));
  ResultBases r{parse_result(read_json_file(path), path, a, b), {}, {}};
  r.basis_a = basis_from_result(a, r.result.basis_a, path, "basis_a");
  r.basis_b = basis_from_result(b, r.result.basis_b, path, "basis_b");
  // A reversing map carries Ω_A to −Ω_A (docs/orientation.md).
  const MatrixXi& m = r.result.homology_map;
  const int sign = r.result.orientation == Orientation::Reversing ? -1 : 1;
  if (m.transpose() * r.basis_b.intersection_form * m != sign * r.basis_a.intersection_form)
    throw InputError(fmt::format("{}: \"homology_map\" M does not satisfy Mᵀ Ω_B M = {}Ω_A for the stored bases "
                                 "(orientation {})",
                                 path, sign < 0 ? "−" : "", to_string(r.result.orientation)));
  return r;
}

}  // namespace homap::cli
