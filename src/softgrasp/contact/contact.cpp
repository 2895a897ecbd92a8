#include "softgrasp/contact/contact.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {
namespace {

void require_finite_point(const Vec3& p, const char* field) {
  if (!p.allFinite()) {
    throw InvalidInput(fmt::format("{}: must be finite, got [{}, {}, {}]", field, p.x(), p.y(),
                                   p.z()));
  }
}

}  // namespace

std::string_view contact_model_name(ContactModel model) {
  switch (model) {
    case ContactModel::kPointWithFriction:
      return "pcwf";
    case ContactModel::kSoftFinger:
      return "sfc";
    case ContactModel::kFiniteArea:
      return "finite_area";
  }
  return "unknown";
}

ContactModel parse_contact_model(std::string_view name) {
  for (ContactModel m :
       {ContactModel::kPointWithFriction, ContactModel::kSoftFinger, ContactModel::kFiniteArea}) {
    if (name == contact_model_name(m)) return m;
  }
  throw InvalidInput(fmt::format(
      "model: unknown contact model \"{}\"; expected one of \"pcwf\", \"sfc\", \"finite_area\"",
      name));
}

Contact::Contact(ContactModel model, const Vec3& position, const ContactFrame& frame, double mu,
                 double e_z, PointMatrix boundary)
    : model_(model),
      position_(position),
      frame_(frame),
      mu_(mu),
      e_z_(e_z),
      boundary_(std::move(boundary)) {}

Contact Contact::point_with_friction(const Vec3& position, const Vec3& normal, double mu) {
  require_finite_point(position, "position");
  const ContactFrame frame = ContactFrame::from_normal(normal);
  require_finite_nonnegative(mu, "mu");
  return Contact(ContactModel::kPointWithFriction, position, frame, mu, 0.0, PointMatrix(0, 3));
}

Contact Contact::soft_finger(const Vec3& position, const Vec3& normal, double mu, double e_z) {
  require_finite_point(position, "position");
  const ContactFrame frame = ContactFrame::from_normal(normal);
  require_finite_nonnegative(mu, "mu");
  require_finite_nonnegative(e_z, "e_z", " (a length in m)");
  return Contact(ContactModel::kSoftFinger, position, frame, mu, e_z, PointMatrix(0, 3));
}

Contact Contact::finite_area(const Vec3& position, const Vec3& normal, double mu, double e_z,
                             const PointMatrix& patch) {
  require_finite_point(position, "position");
  const ContactFrame frame = ContactFrame::from_normal(normal);
  require_finite_nonnegative(mu, "mu");
  require_finite_nonnegative(e_z, "e_z", " (a length in m)");
  if (patch.rows() < 3) {
    throw InvalidInput(fmt::format(
        "boundary: a finite-area contact needs at least 3 patch points, got {}", patch.rows()));
  }
  for (Eigen::Index i = 0; i < patch.rows(); ++i) {
    if (!patch.row(i).allFinite()) {
      throw InvalidInput(fmt::format("boundary/{}: must be finite, got [{}, {}, {}]", i,
                                     patch(i, 0), patch(i, 1), patch(i, 2)));
    }
  }
  const std::vector<int> hull = convex_boundary_in_plane(patch, frame);
  if (hull.size() < 3) {
    throw InvalidInput(
        "boundary: patch points are collinear in the contact plane; a patch needs an area "
        "(use \"sfc\" for a contact without one)");
  }
  PointMatrix boundary(static_cast<Eigen::Index>(hull.size()), 3);
  for (size_t i = 0; i < hull.size(); ++i) boundary.row(static_cast<Eigen::Index>(i)) = patch.row(hull[i]);
  return Contact(ContactModel::kFiniteArea, position, frame, mu, e_z, std::move(boundary));
}

std::vector<int> convex_boundary_in_plane(const PointMatrix& points, const ContactFrame& frame) {
  // Andrew's monotone chain in (t1, t2) coordinates; collinear points are dropped.
  const auto n = static_cast<int>(points.rows());
  std::vector<Eigen::Vector2d> uv(static_cast<size_t>(n));
  double extent = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec3 p = points.row(i).transpose();
    uv[i] = {p.dot(frame.t1()), p.dot(frame.t2())};
  }
  for (int i = 0; i < n; ++i) extent = std::max(extent, (uv[i] - uv[0]).norm());
  const double tol = 1e-12 * std::max(extent, 1e-300);
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return uv[a].x() != uv[b].x() ? uv[a].x() < uv[b].x() : uv[a].y() < uv[b].y();
  });
  const auto cross = [&](int o, int a, int b) {
    const Eigen::Vector2d oa = uv[a] - uv[o];
    const Eigen::Vector2d ob = uv[b] - uv[o];
    return oa.x() * ob.y() - oa.y() * ob.x();
  };
  std::vector<int> chain(2 * static_cast<size_t>(n));
  size_t k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cross(chain[k - 2], chain[k - 1], order[i]) <= tol * extent) --k;
    chain[k++] = order[i];
  }
  for (int i = n - 2, lower = static_cast<int>(k) + 1; i >= 0; --i) {
    while (static_cast<int>(k) >= lower && cross(chain[k - 2], chain[k - 1], order[i]) <= tol * extent) --k;
    chain[k++] = order[i];
  }
  chain.resize(k > 1 ? k - 1 : k);
  return chain;
}

}  // namespace softgrasp
