#pragma once
// The shape pairs and input maps of ../shared/data/reference that the benchmarks run (one list for all).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "homap/io.h"
#include "homap/maps.h"

namespace homap::bench {

struct ReferencePair {
  std::string name, a, b;  // display name, A's and B's mesh file in the data directory
  std::function<std::unique_ptr<InputMap>(const Surface&, const Surface&, const std::string& dir)> map;
  bool landmarks = false;  // a handful of points (degraded by dropping landmarks, not by keeping 0.5 %)
};

/// Every map is built with transport options t (default: homap's robust transport).
inline std::vector<ReferencePair> reference_pairs(const TransportOptions& t = {}) {
  const auto vtpm = [t](std::string file) {
    return [file, t](const Surface& a, const Surface& b, const std::string& d) { return vtpm_map(a, b, d + "/" + file, t); };
  };
  const auto landmarks = [t](std::string on_a, std::string on_b) {
    return [on_a, on_b, t](const Surface& a, const Surface& b, const std::string& d) {
      return landmark_map(a, b, d + "/" + on_a, d + "/" + on_b, t);
    };
  };
  return {
      {"double torus id (Fig. 2)", "double_torus_round_iso.obj", "double_torus_blocky.obj",
       vtpm("double_torus_round_iso_on_blocky_id.vtpm")},
      {"double torus handle twist (Fig. 2)", "double_torus_round_iso.obj", "double_torus_blocky.obj",
       vtpm("double_torus_round_iso_on_blocky_handle_twist.vtpm")},
      {"double torus half twist (Fig. 2)", "double_torus_round_iso.obj", "double_torus_blocky.obj",
       vtpm("double_torus_round_iso_on_blocky_half_twist.vtpm")},
      {"double torus full twist (Fig. 18)", "double_torus_round_iso.obj", "double_torus_blocky.obj",
       vtpm("double_torus_round_iso_on_blocky_full_twist.vtpm")},
      {"bob -> donut vtpm (Fig. 5)", "bob_tri.obj", "donut.obj", vtpm("bob_tri_on_donut.vtpm")},
      {"bob -> donut landmarks", "bob_tri.obj", "donut.obj", landmarks("bob_tri_donut.pinned", "donut_bob.pinned"),
       true},
      {"pretzel -> three hole (Fig. 11)", "pretzel.obj", "three_hole_smooth.obj",
       vtpm("pretzel_on_three_hole_smooth.vtpm")},
      {"pyramid -> eiffel landmarks (Fig. 9)", "pyramid_frame.obj", "eiffel_tower.obj",
       landmarks("pyramid_frame.pinned", "eiffel_tower.pinned"), true},
      {"shrec07 108 -> 105 projection (Fig. 7)", "shrec07_108.off", "shrec07_105.off",
       [t](const Surface& a, const Surface& b, const std::string& d) {
         ProjectionOptions o;
         o.transport = t;
         o.align_with = read_landmarks(d + "/shrec07_108.vts", d + "/shrec07_105.vts", a, b);
         return projection_map(a, b, o);
       }},
      {"komainu 25k -> 31k projection (Fig. 8 meshes)", "komainu_a_25k.obj", "komainu_b_31k.obj",
       [t](const Surface& a, const Surface& b, const std::string&) {
         ProjectionOptions o;
         o.transport = t;
         return projection_map(a, b, o);
       }},
  };
}

}  // namespace homap::bench
