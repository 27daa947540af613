// The map-source factory: the one dispatch from a source description to the readers of maps.h.
#include "homap/map_source.h"

#include <fmt/format.h>

#include "homap/error.h"

namespace homap {

std::vector<std::string> MapSource::files() const {
  std::vector<std::string> out = {vtpm, v2v, p2p_21, samples, softmap, fmap, landmark_pairs};
  for (const auto* list : {&landmarks, &fmap_bases, &align_landmarks}) out.insert(out.end(), list->begin(), list->end());
  std::erase(out, std::string());
  return out;
}

void check_map_source(const MapSource& o) {
  const int sources = !o.vtpm.empty() + !o.v2v.empty() + !o.p2p_21.empty() + !o.landmarks.empty() +
                      !o.landmark_pairs.empty() + !o.samples.empty() + !o.fmap.empty() + !o.softmap.empty() + o.project;
  if (sources != 1)
    throw InputError(fmt::format("exactly one map source is needed (--vtpm, --v2v, --p2p-21, --landmarks, "
                                 "--landmark-pairs, --samples, --fmap, --softmap or --project); {} given",
                                 sources));
  for (const auto& [pair, name] : {std::pair{&o.landmarks, "--landmarks"}, std::pair{&o.fmap_bases, "--fmap-bases"},
                                   std::pair{&o.align_landmarks, "--align-landmarks"}})
    if (!pair->empty() && pair->size() != 2)
      throw InputError(fmt::format("{} takes two files (A's and B's), {} given", name, pair->size()));
  if (!o.fmap.empty() && o.fmap_bases.empty() && o.fmap_eigen <= 0)
    throw InputError("--fmap needs --fmap-bases PHI_A PHI_B or --fmap-eigen K");
  if (!o.fmap.empty() && !o.fmap_bases.empty() && o.fmap_eigen > 0)
    throw InputError("--fmap takes either --fmap-bases or --fmap-eigen, not both");
  if (!o.align_landmarks.empty() && !o.project) throw InputError("--align-landmarks goes with --project");
  if (o.align_scale && o.align_landmarks.empty()) throw InputError("--align-scale goes with --align-landmarks");
  if (o.align_rigid && o.align_landmarks.empty()) throw InputError("--align-rigid goes with --align-landmarks");
  if (o.align_rigid && o.align_scale) throw InputError("--align-rigid and --align-scale exclude each other");
}

std::unique_ptr<InputMap> make_input_map(const MapSource& o, const Surface& a, const Surface& b,
                                         const TransportOptions& transport) {
  check_map_source(o);
  if (!o.vtpm.empty()) return vtpm_map(a, b, o.vtpm, transport);
  if (!o.v2v.empty()) return v2v_map(a, b, o.v2v, transport);
  if (!o.p2p_21.empty()) return p2p_21_map(a, b, o.p2p_21, transport);
  if (!o.landmarks.empty()) return landmark_map(a, b, o.landmarks[0], o.landmarks[1], transport);
  if (!o.landmark_pairs.empty()) return landmark_map(a, b, o.landmark_pairs, transport);
  if (!o.samples.empty()) return samples_map(a, b, o.samples, transport);
  if (!o.softmap.empty()) {
    SoftMapOptions options;
    options.transposed = o.softmap_transposed;
    options.transport = transport;
    return soft_map(a, b, o.softmap, options);
  }
  if (!o.fmap.empty()) {
    FunctionalMapOptions options;
    options.transposed = o.fmap_transposed;
    options.transport = transport;
    if (o.fmap_eigen > 0) {
      const Eigen::MatrixXd C = read_dense_matrix(o.fmap);
      if (C.rows() != o.fmap_eigen || C.cols() != o.fmap_eigen)
        throw InputError(fmt::format("{}: C is {} x {}, but --fmap-eigen {} needs a {} x {} matrix", o.fmap, C.rows(),
                                     C.cols(), o.fmap_eigen, o.fmap_eigen, o.fmap_eigen));
      return functional_map(a, b, o.fmap, "", "", options);
    }
    return functional_map(a, b, o.fmap, o.fmap_bases[0], o.fmap_bases[1], options);
  }
  ProjectionOptions options;
  options.transport = transport;
  options.scale = o.align_scale ? AlignScale::Similarity : o.align_rigid ? AlignScale::Rigid : AlignScale::Auto;
  if (!o.align_landmarks.empty()) options.align_with = read_landmarks(o.align_landmarks[0], o.align_landmarks[1], a, b);
  return projection_map(a, b, options);
}

}  // namespace homap
