#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "homap/error.h"
#include "homap/generate.h"

using namespace homap;

namespace {

double min_angle_degrees(const Surface& s) {
  double smallest = 180;
  for (Index f = 0; f < s.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = s.position(s.F()(f, k)), b = s.position(s.F()(f, (k + 1) % 3)),
                            c = s.position(s.F()(f, (k + 2) % 3));
      const Eigen::Vector3d u = b - a, w = c - a;
      smallest = std::min(smallest, std::atan2(u.cross(w).norm(), u.dot(w)) * 180 / M_PI);
    }
  return smallest;
}

/// Enclosed volume by the divergence theorem; positive iff faces are oriented outward.
double signed_volume(const Surface& s) {
  double volume = 0;
  for (Index f = 0; f < s.num_faces(); ++f)
    volume += s.position(s.F()(f, 0)).dot(s.position(s.F()(f, 1)).cross(s.position(s.F()(f, 2)))) / 6;
  return volume;
}

}  // namespace

class GenerateFamilies : public ::testing::TestWithParam<SurfaceFamily> {};

TEST_P(GenerateFamilies, EveryGenusIsAValidClosedSurfaceOfThatGenus) {
  for (int genus = 0; genus <= 16; ++genus) {
    for (const Index target : {1000, 5000}) {
      GenerateOptions options;
      options.genus = genus;
      options.target_vertices = target;
      options.family = GetParam();
      const Surface s = generate_surface(options);  // throws if invalid
      SCOPED_TRACE("genus " + std::to_string(genus) + ", target " + std::to_string(target));
      EXPECT_EQ(s.genus(), genus);
      EXPECT_EQ(s.euler_characteristic(), 2 - 2 * genus);
      EXPECT_LE(double(s.num_vertices()), 1.5 * target);
      EXPECT_GE(double(s.num_vertices()), target / 1.5);
      EXPECT_GT(min_angle_degrees(s), 15.0);
      EXPECT_GT(signed_volume(s), 0.0);
      for (Index f = 0; f < s.num_faces(); ++f) ASSERT_GT(s.face_area(f), 1e-6 * s.bounding_box_diagonal() *
                                                                               s.bounding_box_diagonal() / target);
    }
  }
}

TEST_P(GenerateFamilies, DeterministicAndScalesWithTarget) {
  GenerateOptions options;
  options.genus = 3;
  options.family = GetParam();
  options.target_vertices = 20000;
  const Surface a = generate_surface(options), b = generate_surface(options);
  EXPECT_EQ(a.V(), b.V());
  EXPECT_EQ(a.F(), b.F());
  EXPECT_LE(double(a.num_vertices()), 1.5 * 20000);
  EXPECT_GE(double(a.num_vertices()), 20000 / 1.5);
  options.target_vertices = 200000;
  const Surface big = generate_surface(options);
  EXPECT_EQ(big.genus(), 3);
  EXPECT_LE(double(big.num_vertices()), 1.5 * 200000);
  EXPECT_GE(double(big.num_vertices()), 200000 / 1.5);
  EXPECT_GT(min_angle_degrees(big), 15.0);
}

INSTANTIATE_TEST_SUITE_P(Families, GenerateFamilies,
                         ::testing::Values(SurfaceFamily::RingChain, SurfaceFamily::PerforatedPlate),
                         [](const auto& info) {
                           return info.param == SurfaceFamily::RingChain ? "RingChain" : "PerforatedPlate";
                         });

TEST(Generate, FamiliesLookDifferentAtEqualGenus) {
  GenerateOptions options;
  options.genus = 2;
  options.target_vertices = 4000;
  const Surface ring = generate_surface(options);
  options.family = SurfaceFamily::PerforatedPlate;
  const Surface plate = generate_surface(options);
  // Isoperimetric ratio A^3 / V^2 (scale-free): the chain's round bars vs the flat plate.
  auto area = [](const Surface& s) {
    double a = 0;
    for (Index f = 0; f < s.num_faces(); ++f) a += s.face_area(f);
    return a;
  };
  const double ring_ratio = std::pow(area(ring), 3) / std::pow(signed_volume(ring), 2);
  const double plate_ratio = std::pow(area(plate), 3) / std::pow(signed_volume(plate), 2);
  EXPECT_GT(std::abs(std::log(ring_ratio / plate_ratio)), std::log(1.1)) << ring_ratio << " vs " << plate_ratio;
}

TEST(Generate, RejectsBadOptions) {
  GenerateOptions options;
  options.genus = -1;
  EXPECT_THROW(generate_surface(options), InputError);
  options.genus = 2;
  options.target_vertices = 0;
  EXPECT_THROW(generate_surface(options), InputError);
}
