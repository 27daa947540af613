// Uses an installed homap: a genus-2 surface, its homology basis, and the homology map of the identity.
#include <homap/generate.h>
#include <homap/homology.h>
#include <homap/infer.h>
#include <homap/maps.h>

#include <cstdio>

int main() {
  const homap::Surface s = homap::generate_surface({.genus = 2, .target_vertices = 1500});
  const homap::HomologyBasis basis = homap::tree_cotree_basis(s);
  if (basis.loops.size() != 4 || homap::integer_determinant(basis.intersection_form) != 1) {
    std::fprintf(stderr, "basis: %zu loops, det = %lld\n", basis.loops.size(),
                 homap::integer_determinant(basis.intersection_form));
    return 1;
  }
  std::vector<homap::SurfacePoint> image;
  for (homap::Index v = 0; v < s.num_vertices(); ++v) image.push_back(homap::vertex_point(s, v));
  const auto map = homap::make_correspondence_map(s, s, homap::vertex_correspondences(s, image), "v2v");
  const homap::InferResult result = homap::infer_homology_map(s, s, *map);
  if (!result.matching.homology_map.isIdentity()) {
    std::fprintf(stderr, "the identity map's homology map is not the identity\n");
    return 1;
  }
  std::printf("genus %d, identity homology map\n", result.genus);
  return 0;
}
