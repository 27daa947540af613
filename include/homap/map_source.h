#pragma once
// Which input map to build, as the front ends describe it (the `homap infer` map options, the file forms of
// `homap.infer`'s map keywords), and the one factory that builds it (docs/maps.md).
#include <memory>
#include <string>
#include <vector>

#include "homap/maps.h"

namespace homap {

/// Exactly one source must be set: a map file (vtpm, v2v, p2p_21, samples, softmap, fmap, landmark_pairs), a
/// pair of landmark files (A's, B's), or `project`. The other fields are that source's options.
struct MapSource {
  std::string vtpm, v2v, p2p_21, samples, softmap, fmap, landmark_pairs;
  std::vector<std::string> landmarks;   ///< A's file, B's file (.pinned or .vts)
  bool project = false;                 ///< closest-point projection of A's vertices onto B
  std::vector<std::string> fmap_bases;  ///< fmap: Φ_A's file, Φ_B's file; or instead
  int fmap_eigen = 0;                   ///< fmap: K > 0 computes both bases (first K eigenfunctions); C is K x K
  bool fmap_transposed = false, softmap_transposed = false;  ///< the file stores the transpose
  std::vector<std::string> align_landmarks;  ///< project: landmark files (A's, B's) to align A to B first
  bool align_scale = false, align_rigid = false;  ///< with align_landmarks: always / never fit a uniform scale

  /// Every input file named, for checking that no output overwrites one.
  std::vector<std::string> files() const;
};

/// The usage errors of a source (InputError in the words of `homap infer`'s options): not exactly one source,
/// fmap without (or with both) bases and eigen count, alignment options without projection or both scales.
void check_map_source(const MapSource& source);

/// Reads the files and builds the map (check_map_source first). Reader errors name the file and line.
std::unique_ptr<InputMap> make_input_map(const MapSource& source, const Surface& a, const Surface& b,
                                         const TransportOptions& transport = {});

}  // namespace homap
