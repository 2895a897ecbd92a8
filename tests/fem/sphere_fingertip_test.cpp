#include "softgrasp/fem/sphere_fingertip.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

namespace softgrasp::fem {
namespace {

TEST(FemSphereFingertip, IsAValidClosedHemisphere) {
  SphereFingertipOptions o;
  o.radius = 0.01;
  o.contact_radius = 0.001;
  const auto t0 = std::chrono::steady_clock::now();
  const TetMesh mesh = make_sphere_fingertip(o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("nodes %ld tets %ld boundary faces %ld fixed %zu (%.3f s)\n",
              static_cast<long>(mesh.num_nodes()), static_cast<long>(mesh.num_tets()),
              static_cast<long>(mesh.boundary_faces().rows()), mesh.fixed_nodes().size(), seconds);
  // volume of the inscribed polyhedron: below (2/3)πR³, within the chordal error
  const double exact = 2.0 / 3.0 * std::numbers::pi * std::pow(o.radius, 3);
  EXPECT_LT(mesh.volume(), exact);
  EXPECT_GT(mesh.volume(), 0.97 * exact);
}

}  // namespace
}  // namespace softgrasp::fem
