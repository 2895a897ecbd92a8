#include "softgrasp/grasp/contact_detection.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::grasp {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kPadSampleSpacing = 1e-3;  // m: pad surface sample spacing for detection
// m: neighbourhood for the object's local surface, at least three times the contact face's longest
// edge (object/surface_query.hpp: a patch of about one face reads a curved mesh as planar)
constexpr double kLocalSurfaceRadius = 3e-3;
constexpr int kMaxSteps = 5000;

// Sample points of each link in its own frame: the soft pad's outer surface, else the vertices
// of its geometry.
std::vector<PointMatrix> link_samples(const hand::Hand& hand) {
  std::vector<PointMatrix> samples;
  for (const hand::Link& link : hand.links()) {
    if (link.soft_pad) {
      samples.push_back(hand::pad_surface(*link.soft_pad, kPadSampleSpacing).vertices());
      continue;
    }
    Eigen::Index count = 0;
    for (const auto& mesh : link.geometry) count += mesh.num_vertices();
    PointMatrix points(count, 3);
    Eigen::Index row = 0;
    for (const auto& mesh : link.geometry) {
      points.middleRows(row, mesh.num_vertices()) = mesh.vertices();
      row += mesh.num_vertices();
    }
    samples.push_back(std::move(points));
  }
  return samples;
}

// The links downstream of each DOF's joints (the links its motion moves), ascending.
std::vector<std::vector<int>> links_moved_by_dof(const hand::Hand& hand) {
  const auto& joints = hand.joints();
  const int n_links = static_cast<int>(hand.links().size());
  // children per link
  std::vector<std::vector<int>> child_links(static_cast<std::size_t>(n_links));
  for (const hand::Joint& j : joints) {
    child_links[static_cast<std::size_t>(j.parent_link)].push_back(j.child_link);
  }
  std::vector<std::vector<int>> moved(hand.dofs().size());
  for (std::size_t k = 0; k < hand.dofs().size(); ++k) {
    std::vector<char> mark(static_cast<std::size_t>(n_links), 0);
    for (const hand::DofCoupling& c : hand.dofs()[k].joints) {
      std::vector<int> stack = {joints[static_cast<std::size_t>(c.joint)].child_link};
      while (!stack.empty()) {
        const int l = stack.back();
        stack.pop_back();
        if (mark[static_cast<std::size_t>(l)]) continue;
        mark[static_cast<std::size_t>(l)] = 1;
        for (int c2 : child_links[static_cast<std::size_t>(l)]) stack.push_back(c2);
      }
    }
    for (int l = 0; l < n_links; ++l) {
      if (mark[static_cast<std::size_t>(l)]) moved[k].push_back(l);
    }
  }
  return moved;
}

struct LinkDistance {
  double distance = std::numeric_limits<double>::infinity();
  Eigen::Index sample = -1;
  Vec3 point_object = Vec3::Zero();  // the sample in O
};

LinkDistance link_distance(const object::Object& object, const PointMatrix& samples,
                           const Eigen::Isometry3d& X_OL) {
  LinkDistance best;
  for (Eigen::Index i = 0; i < samples.rows(); ++i) {
    const Vec3 p = X_OL * Vec3(samples.row(i).transpose());
    const double d = object::closest_point(object, p).signed_distance;
    if (d < best.distance) {
      best.distance = d;
      best.sample = i;
      best.point_object = p;
    }
  }
  return best;
}

// World pose of a joint's frame and its axis: X_WC of the child link, axis R_WC a.
double lever_arm(const hand::Hand& hand, const hand::Dof& dof, const std::vector<int>& moved,
                 const std::vector<PointMatrix>& samples,
                 const std::vector<Eigen::Isometry3d>& poses) {
  double lever = 0.0;
  for (const hand::DofCoupling& c : dof.joints) {
    const hand::Joint& j = hand.joints()[static_cast<std::size_t>(c.joint)];
    if (j.type == hand::JointType::kPrismatic) {
      lever += std::abs(c.ratio);
      continue;
    }
    if (j.type != hand::JointType::kRevolute) continue;
    const Eigen::Isometry3d& X_WC = poses[static_cast<std::size_t>(j.child_link)];
    const Vec3 axis = (X_WC.linear() * j.axis).normalized();
    const Vec3 origin = X_WC.translation();
    double r = 0.0;
    for (int l : moved) {
      const PointMatrix& s = samples[static_cast<std::size_t>(l)];
      const Eigen::Isometry3d& X_WL = poses[static_cast<std::size_t>(l)];
      for (Eigen::Index i = 0; i < s.rows(); ++i) {
        const Vec3 v = X_WL * Vec3(s.row(i).transpose()) - origin;
        r = std::max(r, (v - v.dot(axis) * axis).norm());
      }
    }
    lever += std::abs(c.ratio) * r;
  }
  return lever;
}

fem::PadLocation nearest_location(const fem::PadFingertipOptions& o, double angle_deg) {
  const std::pair<fem::PadLocation, double> named[] = {
      {fem::PadLocation::kFlat, o.flat_angle},
      {fem::PadLocation::kIntermediate, o.intermediate_angle},
      {fem::PadLocation::kRound, o.round_angle}};
  fem::PadLocation best = fem::PadLocation::kFlat;
  double gap = std::numeric_limits<double>::infinity();
  for (const auto& [location, angle] : named) {
    if (std::abs(angle - angle_deg) < gap) {
      gap = std::abs(angle - angle_deg);
      best = location;
    }
  }
  return best;
}

}  // namespace

ContactDetectionResult detect_contacts(const Scene& scene) {
  validate(scene);
  const auto start = Clock::now();
  const hand::Hand& hand = scene.hand;
  const object::Object& object = scene.object;
  const Eigen::Isometry3d X_OW = scene.object_pose.inverse();
  const std::vector<PointMatrix> samples = link_samples(hand);
  const std::vector<std::vector<int>> moved = links_moved_by_dof(hand);
  const auto n_links = hand.links().size();
  const double tol = scene.contact_tolerance;

  ContactDetectionResult result;
  result.dof_values = scene.joints.dof_values;

  auto distances = [&](const std::vector<Eigen::Isometry3d>& poses) {
    std::vector<LinkDistance> d(n_links);
    for (std::size_t l = 0; l < n_links; ++l) {
      if (samples[l].rows() == 0) continue;
      d[l] = link_distance(object, samples[l], X_OW * poses[l]);
    }
    return d;
  };

  // the closing DOFs and their directions
  std::vector<int> closing_direction(hand.dofs().size(), 0);
  if (scene.joints.close_until_contact) {
    std::vector<int>& direction = closing_direction;
    if (!scene.joints.close_directions.empty()) {
      direction = scene.joints.close_directions;
    } else {
      const std::vector<int> leaves = hand.leaf_links();
      const std::vector<std::vector<int>> fingers = hand.fingers();
      bool any_pad = false;
      for (int l : leaves) any_pad = any_pad || hand.links()[static_cast<std::size_t>(l)].soft_pad;
      for (std::size_t f = 0; f < leaves.size(); ++f) {
        const bool padded = hand.links()[static_cast<std::size_t>(leaves[f])].soft_pad.has_value();
        if (any_pad && !padded) continue;
        for (int k : fingers[f]) direction[static_cast<std::size_t>(k)] = 1;
      }
    }
    std::vector<char> active(direction.size(), 0);
    std::vector<char> touched(direction.size(), 0);
    for (std::size_t k = 0; k < direction.size(); ++k) active[k] = direction[k] != 0;

    Eigen::VectorXd& q = result.dof_values;
    for (int step = 0; step < kMaxSteps; ++step) {
      if (std::none_of(active.begin(), active.end(), [](char a) { return a != 0; })) break;
      result.steps = step + 1;
      const std::vector<Eigen::Isometry3d> poses = hand.link_poses(scene.hand_pose, q);
      const std::vector<LinkDistance> d = distances(poses);
      // how many active DOFs move each link (their motions add up)
      std::vector<int> movers(n_links, 0);
      for (std::size_t k = 0; k < direction.size(); ++k) {
        if (!active[k]) continue;
        for (int l : moved[k]) ++movers[static_cast<std::size_t>(l)];
      }
      Eigen::VectorXd next = q;
      for (std::size_t k = 0; k < direction.size(); ++k) {
        if (!active[k]) continue;
        double dk = std::numeric_limits<double>::infinity();
        int share = 1;
        for (int l : moved[k]) {
          dk = std::min(dk, d[static_cast<std::size_t>(l)].distance);
          share = std::max(share, movers[static_cast<std::size_t>(l)]);
        }
        if (dk <= tol) {  // one of its links touches: this DOF stops
          active[k] = 0;
          touched[k] = 1;
          continue;
        }
        const hand::Dof& dof = hand.dofs()[k];
        const double lever = lever_arm(hand, dof, moved[k], samples, poses);
        const double limit = direction[k] > 0 ? dof.upper : dof.lower;
        const double room = std::abs(limit - q(static_cast<Eigen::Index>(k)));
        if (!(lever > 0.0) || room <= 0.0) {  // its links cannot approach, or at its limit
          active[k] = 0;
          continue;
        }
        // no point of its links moves farther than lever·Δ, so a step of (d − tol/2)/(lever·share)
        // cannot pass through the object even with the other DOFs moving the same links
        const double delta = std::min(room, std::max(dk - 0.5 * tol, 0.5 * tol) / (lever * share));
        next(static_cast<Eigen::Index>(k)) += direction[k] * delta;
        if (delta >= room) next(static_cast<Eigen::Index>(k)) = limit;
      }
      q = next;
    }
  }

  // the contacts at the final configuration
  const std::vector<Eigen::Isometry3d> poses = hand.link_poses(scene.hand_pose, result.dof_values);
  const std::vector<LinkDistance> d = distances(poses);
  for (std::size_t l = 0; l < n_links; ++l) {
    if (d[l].sample < 0 || d[l].distance > tol) continue;
    const hand::Link& link = hand.links()[l];
    DetectedContact c;
    c.link = static_cast<int>(l);
    c.link_name = link.name;
    c.link_to_object = X_OW * poses[l];
    c.link_point = samples[l].row(d[l].sample).transpose();
    const object::ClosestPoint cp = object::closest_point(object, d[l].point_object);
    c.position = cp.point;
    c.normal = -cp.normal;
    c.distance = d[l].distance;
    double patch = kLocalSurfaceRadius;
    if (!object.primitive() && cp.face >= 0) {
      const auto& f = object.mesh().faces().row(cp.face);
      const auto& v = object.mesh().vertices();
      for (int e = 0; e < 3; ++e) {
        patch = std::max(patch, 3.0 * (v.row(f((e + 1) % 3)) - v.row(f(e))).norm());
      }
    }
    c.surface = object::local_surface(object, cp, patch);
    if (link.soft_pad) {
      // the pad decides the contact; its link's rigid geometry must stay clear of the object
      double rigid = std::numeric_limits<double>::infinity();
      for (const auto& mesh : link.geometry) {
        rigid = std::min(rigid, link_distance(object, mesh.vertices(), c.link_to_object).distance);
      }
      if (rigid < -tol) {
        result.warnings.push_back(fmt::format(
            "link '{}': its rigid geometry overlaps object '{}' by {:.3g} mm while its pad "
            "touches; place the pad farther out of the link",
            link.name, object.name(), -1e3 * rigid));
      }
      c.soft = true;
      c.pad_angle = hand::pad_location_angle(*link.soft_pad, c.link_point);
      c.pad_location = nearest_location(link.soft_pad->pad, c.pad_angle);
    }
    result.contacts.push_back(std::move(c));
  }

  // fingers (leaf links) that were closed and touch nowhere along their chain
  if (scene.joints.close_until_contact) {
    const std::vector<int> leaves = hand.leaf_links();
    const std::vector<std::vector<int>> fingers = hand.fingers();
    for (std::size_t f = 0; f < leaves.size(); ++f) {
      const bool closed = std::any_of(fingers[f].begin(), fingers[f].end(), [&](int k) {
        return closing_direction[static_cast<std::size_t>(k)] != 0;
      });
      if (!closed) continue;
      bool touches = false;
      for (int l = leaves[f]; l != hand.root_link() && !touches;
           l = hand.joints()[static_cast<std::size_t>(hand.parent_joint(l))].parent_link) {
        touches = std::any_of(result.contacts.begin(), result.contacts.end(),
                              [l](const DetectedContact& c) { return c.link == l; });
      }
      if (touches) continue;
      MissedFinger m;
      m.link = leaves[f];
      m.link_name = hand.links()[static_cast<std::size_t>(leaves[f])].name;
      m.distance = d[static_cast<std::size_t>(leaves[f])].distance;
      result.missed.push_back(m);
    }
    if (!result.missed.empty() && !scene.allow_missing_contacts) {
      const MissedFinger& m = result.missed.front();
      throw InvalidInput(fmt::format(
          "scene '{}': finger '{}' reached its joint limits without touching object '{}' "
          "(closest {:.3g} mm); set allow_missing_contacts or change the hand pose",
          scene.name, m.link_name, object.name(), 1e3 * m.distance));
    }
  }
  if (result.contacts.empty()) {
    double closest = std::numeric_limits<double>::infinity();
    for (const LinkDistance& x : d) closest = std::min(closest, x.distance);
    throw InvalidInput(fmt::format(
        "scene '{}': no link touches object '{}' (closest {:.3g} mm, contact tolerance {:.3g} "
        "mm){}",
        scene.name, object.name(), 1e3 * closest, 1e3 * tol,
        scene.joints.close_until_contact ? "" : "; set joints.close_until_contact"));
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace softgrasp::grasp
