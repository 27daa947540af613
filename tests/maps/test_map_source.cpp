// map_source.h: the usage errors of a source description, and the factory dispatching to the same readers the
// per-kind functions use (the kind and statistics of the built map tell which reader ran).
#include <gtest/gtest.h>

#include <functional>

#include "homap/error.h"
#include "homap/map_source.h"
#include "test_meshes.h"

namespace homap {
namespace {

const std::string kData = std::string(HOMAP_TEST_DATA) + "/maps/";

void expect_usage_error(const MapSource& source, const std::string& fragment) {
  try {
    check_map_source(source);
    ADD_FAILURE() << "no InputError; expected " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(MapSource, UsageErrors) {
  expect_usage_error({}, "exactly one map source is needed (--vtpm, --v2v, --p2p-21, --landmarks, "
                         "--landmark-pairs, --samples, --fmap, --softmap or --project); 0 given");
  MapSource two;
  two.v2v = "x.v2v";
  two.project = true;
  expect_usage_error(two, "; 2 given");
  MapSource fmap;
  fmap.fmap = "C.txt";
  expect_usage_error(fmap, "--fmap needs --fmap-bases PHI_A PHI_B or --fmap-eigen K");
  fmap.fmap_bases = {"a.txt", "b.txt"};
  fmap.fmap_eigen = 4;
  expect_usage_error(fmap, "--fmap takes either --fmap-bases or --fmap-eigen, not both");
  fmap.fmap_eigen = 0;
  fmap.fmap_bases = {"a.txt"};
  expect_usage_error(fmap, "--fmap-bases takes two files (A's and B's), 1 given");
  MapSource align;
  align.v2v = "x.v2v";
  align.align_landmarks = {"a.pinned", "b.pinned"};
  expect_usage_error(align, "--align-landmarks goes with --project");
  MapSource scale;
  scale.project = true;
  scale.align_scale = true;
  expect_usage_error(scale, "--align-scale goes with --align-landmarks");
  scale.align_scale = false;
  scale.align_rigid = true;
  expect_usage_error(scale, "--align-rigid goes with --align-landmarks");
  scale.align_landmarks = {"a.pinned", "b.pinned"};
  scale.align_scale = true;
  expect_usage_error(scale, "--align-rigid and --align-scale exclude each other");
  scale.align_scale = false;
  EXPECT_NO_THROW(check_map_source(scale));
  EXPECT_EQ(scale.files(), (std::vector<std::string>{"a.pinned", "b.pinned"}));
}

TEST(MapSource, FactoryBuildsEachKindFromItsFiles) {
  const Surface s = test::grid_torus(3, 3);
  const auto source = [](const std::function<void(MapSource&)>& set) {
    MapSource out;
    set(out);
    return out;
  };
  const std::vector<std::pair<MapSource, std::string>> cases = {
      {source([](MapSource& o) { o.v2v = kData + "identity.v2v"; }), "v2v"},
      {source([](MapSource& o) { o.vtpm = kData + "identity.vtpm"; }), "vtpm"},
      {source([](MapSource& o) { o.landmarks = {kData + "a.pinned", kData + "b.pinned"}; }), "landmarks"},
      {source([](MapSource& o) { o.landmark_pairs = kData + "pairs.txt"; }), "landmarks"},
      {source([](MapSource& o) { o.samples = kData + "samples.txt"; }), "samples"},
      {source([](MapSource& o) { o.softmap = kData + "soft.mtx"; }), "softmap"},
      {source([](MapSource& o) { o.project = true; }), "projection"},
  };
  for (const auto& [src, kind] : cases) EXPECT_EQ(make_input_map(src, s, s)->kind(), kind);
  // Reader errors still name the file; --fmap-eigen K checks C's shape.
  MapSource short_v2v;
  short_v2v.v2v = kData + "short.v2v";
  EXPECT_THROW(make_input_map(short_v2v, s, s), InputError);
  MapSource eigen;
  eigen.fmap = kData + "C23.txt";
  eigen.fmap_eigen = 2;
  try {
    make_input_map(eigen, s, s);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("but --fmap-eigen 2 needs a 2 x 2 matrix"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace homap
