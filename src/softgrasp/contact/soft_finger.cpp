#include "softgrasp/contact/soft_finger.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/geometry/polytope_depth.hpp"

namespace softgrasp {
namespace {

constexpr double kPi = std::numbers::pi;

// A ring of `count` points at latitude `lat`, azimuths offset by `phase` (rad).
void append_ring(std::vector<Vec3>& out, double lat, int count, double phase) {
  for (int j = 0; j < count; ++j) {
    const double az = phase + 2.0 * kPi * j / count;
    out.emplace_back(std::cos(lat) * std::cos(az), std::cos(lat) * std::sin(az), std::sin(lat));
  }
}

std::vector<Vec3> even_pattern(int k) {
  // Latitude spacing from the area per point; an even number of intervals between the poles
  // puts a ring on the equator.
  const double spacing = std::sqrt(4.0 * kPi / k);
  const int half_intervals = std::max(1, static_cast<int>(std::lround(kPi / (2.0 * spacing))));
  const int rings_per_side = half_intervals - 1;  // rings strictly between equator and pole
  const int remaining = k - 2;
  std::vector<double> lat(static_cast<size_t>(rings_per_side));
  double weight_sum = 1.0;
  for (int j = 0; j < rings_per_side; ++j) {
    lat[j] = (kPi / 2.0) * (j + 1) / half_intervals;
    weight_sum += 2.0 * std::cos(lat[j]);
  }
  // Ring pair counts by rounding their share; the equator takes the rest (at least 3).
  std::vector<int> count(static_cast<size_t>(rings_per_side));
  int used = 0;
  for (int j = 0; j < rings_per_side; ++j) {
    count[j] = std::max(1, static_cast<int>(std::lround(remaining * std::cos(lat[j]) / weight_sum)));
    used += 2 * count[j];
  }
  int equator = remaining - used;
  while (equator < 3) {
    // Take from the most populated ring pair (deterministic: lowest index on ties).
    const auto it = std::max_element(count.begin(), count.end());
    SOFTGRASP_CHECK(it != count.end() && *it > 1, "ellipsoid pattern allocation");
    --*it;
    equator += 2;
  }
  std::vector<Vec3> points;
  points.emplace_back(0.0, 0.0, 1.0);
  points.emplace_back(0.0, 0.0, -1.0);
  append_ring(points, 0.0, equator, 0.0);
  for (int j = 0; j < rings_per_side; ++j) {
    // Alternate rings are rotated by half a step so that neighbouring rings interleave.
    const double phase = (j % 2 == 0) ? kPi / count[j] : 0.0;
    append_ring(points, lat[j], count[j], phase);
    append_ring(points, -lat[j], count[j], phase);
  }
  return points;
}

std::vector<Vec3> graspit20_pattern() {
  std::vector<Vec3> points;
  points.emplace_back(0.0, 0.0, 1.0);
  points.emplace_back(0.0, 0.0, -1.0);
  append_ring(points, 0.0, 8, 0.0);
  append_ring(points, kPi / 4.0, 5, 0.0);
  append_ring(points, -kPi / 4.0, 5, 0.0);
  return points;
}

}  // namespace

PointMatrix ellipsoid_directions(int points, EllipsoidPattern pattern) {
  std::vector<Vec3> dirs;
  if (pattern == EllipsoidPattern::kGraspIt20) {
    if (points != 20) {
      throw InvalidInput(fmt::format(
          "ellipsoid points: GraspIt!'s pattern has exactly 20 points, got {}", points));
    }
    dirs = graspit20_pattern();
  } else {
    if (points < 5) {
      throw InvalidInput(fmt::format(
          "ellipsoid points: must be at least 5 (two poles and a 3-point equator), got {}",
          points));
    }
    dirs = even_pattern(points);
  }
  SOFTGRASP_CHECK(static_cast<int>(dirs.size()) == points, "ellipsoid pattern size");
  PointMatrix out(points, 3);
  for (int i = 0; i < points; ++i) out.row(i) = dirs[i].transpose();
  return out;
}

double circumscription_scale(const PointMatrix& directions) {
  std::vector<Vec3> seeds(directions.rows());
  for (Eigen::Index i = 0; i < directions.rows(); ++i) seeds[i] = directions.row(i).transpose();
  const auto support = [&](const Vec3& u, Vec3& point) {
    Eigen::Index best = 0;
    const double h = (directions * u).maxCoeff(&best);
    point = directions.row(best).transpose();
    return h;
  };
  const PolytopeDepth<3> depth = compute_polytope_depth<3>(support, seeds);
  SOFTGRASP_CHECK(depth.status == DepthStatus::kConverged && depth.depth > 0.0,
                  "ellipsoid directions must surround the origin");
  return 1.0 / depth.depth;
}

ContactLoadMatrix soft_finger_loads(const ContactFrame& frame, double mu, double e_z, int points,
                                    EllipsoidPattern pattern, Linearization linearization) {
  require_finite_nonnegative(mu, "mu");
  require_finite_nonnegative(e_z, "e_z", " (a length in m)");
  const PointMatrix dirs = ellipsoid_directions(points, pattern);
  const double s =
      linearization == Linearization::kCircumscribed ? circumscription_scale(dirs) : 1.0;
  ContactLoadMatrix loads(points, 4);
  for (int i = 0; i < points; ++i) {
    const Vec3 f = frame.normal() + s * mu * (dirs(i, 0) * frame.t1() + dirs(i, 1) * frame.t2());
    loads.row(i).head<3>() = f.transpose();
    loads(i, 3) = s * mu * e_z * dirs(i, 2);
  }
  return loads;
}

}  // namespace softgrasp
