#include "softgrasp/studies/dlr_hand_pinch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::studies {
namespace {

constexpr int kResiduals = 7;
constexpr double kNormalScale = 0.05;  // m: weighs the normal condition like a length
constexpr double kPenetration = 1e-4;  // m: a vertex deeper than this inside the cube collides

// The DOFs that move `link` (those of its finger, hand.fingers()).
std::vector<int> finger_dofs(const hand::Hand& hand, int link) {
  const std::vector<int> leaves = hand.leaf_links();
  const std::vector<std::vector<int>> fingers = hand.fingers();
  for (std::size_t k = 0; k < leaves.size(); ++k) {
    if (leaves[k] == link) return fingers[k];
  }
  throw InvalidInput(fmt::format("dlr pinch: link '{}' is not a fingertip (a leaf link) of '{}'",
                                 hand.links()[static_cast<std::size_t>(link)].name, hand.name()));
}

// The capsule finger frame of a tip in its link frame: origin at the cap centre, x the axis; y
// and z any completion (the site's azimuth φ turns about x).
Eigen::Isometry3d tip_frame(const LinkTipFit& fit) {
  const Vec3 x = fit.axis_in_file.normalized();
  const Vec3 helper = std::abs(x.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec3 y = helper.cross(x).normalized();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << x, y, x.cross(y);
  t.translation() = fit.center_in_file;
  return t;
}

Eigen::Isometry3d rotation_x(double phi) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = Eigen::AngleAxisd(phi, Vec3::UnitX()).toRotationMatrix();
  return r;
}

struct Problem {
  const hand::Hand* hand = nullptr;
  int link_a = -1;
  int link_b = -1;
  std::vector<int> dofs;  // the optimised DOFs (A's then B's, no repeats)
  Eigen::VectorXd base;   // the other DOFs' values
  Eigen::Isometry3d tip_a, tip_b;
  fem::PadContactSite site;
  double edge = 0.0;

  // u: one value per optimised DOF (mapped into its limits), then φ_A, φ_B
  Eigen::VectorXd dof_values(const Eigen::VectorXd& u) const {
    Eigen::VectorXd q = base;
    for (std::size_t k = 0; k < dofs.size(); ++k) {
      const hand::Dof& d = hand->dofs()[static_cast<std::size_t>(dofs[k])];
      const double s = std::sin(u(static_cast<Eigen::Index>(k)));
      q(dofs[k]) = std::clamp(d.lower + (d.upper - d.lower) * 0.5 * (1.0 + s), d.lower, d.upper);
    }
    return q;
  }

  struct Contacts {
    Eigen::Isometry3d a, b;  // site frames (tip frame turned by φ) in the palm
    Vec3 pa, pb, na, nb;
  };
  Contacts contacts(const Eigen::VectorXd& u) const {
    const std::vector<Eigen::Isometry3d> poses =
        hand->link_poses(Eigen::Isometry3d::Identity(), dof_values(u));
    const auto n = static_cast<Eigen::Index>(dofs.size());
    Contacts c;
    c.a = poses[static_cast<std::size_t>(link_a)] * tip_a * rotation_x(u(n));
    c.b = poses[static_cast<std::size_t>(link_b)] * tip_b * rotation_x(u(n + 1));
    c.pa = c.a * site.point;
    c.pb = c.b * site.point;
    c.na = c.a.linear() * site.normal;
    c.nb = c.b.linear() * site.normal;
    return c;
  }

  Eigen::Matrix<double, kResiduals, 1> residual(const Eigen::VectorXd& u) const {
    const Contacts c = contacts(u);
    Eigen::Matrix<double, kResiduals, 1> r;
    // n_A = −n_B; N = n_B = −n_A is the normal of A's face out of the cube; p_A − p_B = L N
    r.head<3>() = kNormalScale * (c.na + c.nb);
    const Vec3 normal = (c.nb - c.na).normalized();
    const Vec3 d = c.pa - c.pb;
    r(3) = d.dot(normal) - edge;
    r.tail<3>() = d - d.dot(normal) * normal;
    return r;
  }
};

}  // namespace

std::vector<DlrPinch> find_dlr_pinches(const hand::Hand& hand, const LinkTipFit& tip_a,
                                       const LinkTipFit& tip_b,
                                       const std::vector<LinkTipSolve>& solves,
                                       const DlrPinchOptions& o) {
  if (!(std::isfinite(o.cube_edge) && o.cube_edge > 0.0)) {
    throw InvalidInput(fmt::format("dlr pinch: cube_edge: must be > 0, got {}", o.cube_edge));
  }
  if (o.starts < 1) throw InvalidInput(fmt::format("dlr pinch: starts: must be >= 1, got {}", o.starts));
  if (!(o.tolerance > 0.0)) {
    throw InvalidInput(fmt::format("dlr pinch: tolerance: must be > 0, got {}", o.tolerance));
  }
  Problem p;
  p.hand = &hand;
  p.link_a = hand.link_index(o.link_a);
  p.link_b = hand.link_index(o.link_b);
  p.edge = o.cube_edge;
  for (int d : finger_dofs(hand, p.link_a)) p.dofs.push_back(d);
  for (int d : finger_dofs(hand, p.link_b)) {
    if (std::find(p.dofs.begin(), p.dofs.end(), d) == p.dofs.end()) p.dofs.push_back(d);
  }
  p.base = Eigen::VectorXd(hand.num_dofs());
  for (Eigen::Index k = 0; k < hand.num_dofs(); ++k) {
    const hand::Dof& d = hand.dofs()[static_cast<std::size_t>(k)];
    p.base(k) = std::clamp(0.0, d.lower, d.upper);
  }
  p.tip_a = tip_frame(tip_a);
  p.tip_b = tip_frame(tip_b);
  // the links whose geometry may not enter the cube: the palm and the two fingers' links
  std::vector<int> checked = {hand.root_link()};
  for (int link : {p.link_a, p.link_b}) {
    for (int l = link; l >= 0;) {
      if (std::find(checked.begin(), checked.end(), l) == checked.end()) checked.push_back(l);
      const int j = hand.parent_joint(l);
      if (j < 0) break;
      l = hand.joints()[static_cast<std::size_t>(j)].parent_link;
    }
  }

  const auto n = static_cast<Eigen::Index>(p.dofs.size());
  std::vector<DlrPinch> out;
  for (const LinkTipSolve& solve : solves) {
    p.site = solve.site;
    DlrPinch best;
    best.location = solve.site.location;
    double best_cost = std::numeric_limits<double>::infinity();
    std::mt19937 rng(12345);  // deterministic starts, the same for every location
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int converged = 0;
    int collided = 0;
    double least_depth = std::numeric_limits<double>::infinity();  // over colliding solutions
    std::string least_link;
    for (int start = 0; start < o.starts; ++start) {
      Eigen::VectorXd u(n + 2);
      for (Eigen::Index k = 0; k < n; ++k) u(k) = start == 0 ? 0.0 : 1.2 * unit(rng);
      u(n) = std::numbers::pi * unit(rng);
      u(n + 1) = std::numbers::pi * unit(rng);
      // damped minimum-norm Gauss–Newton: lands on the solution family near the start
      double lambda = 1e-3;
      Eigen::Matrix<double, kResiduals, 1> r = p.residual(u);
      for (int it = 0; it < 200 && r.cwiseAbs().maxCoeff() > o.tolerance; ++it) {
        Eigen::Matrix<double, kResiduals, Eigen::Dynamic> jac(kResiduals, n + 2);
        for (Eigen::Index k = 0; k < n + 2; ++k) {
          Eigen::VectorXd v = u;
          v(k) += 1e-7;
          jac.col(k) = (p.residual(v) - r) / 1e-7;
        }
        const Eigen::MatrixXd jjt = jac * jac.transpose();
        const Eigen::VectorXd step =
            -jac.transpose() *
            (jjt + lambda * Eigen::MatrixXd::Identity(kResiduals, kResiduals)).ldlt().solve(r);
        const Eigen::VectorXd trial = u + step;
        const auto rt = p.residual(trial);
        if (rt.norm() < r.norm()) {
          u = trial;
          r = rt;
          lambda = std::max(1e-12, lambda * 0.3);
        } else {
          lambda *= 10.0;
          if (lambda > 1e6) break;
        }
      }
      if (r.cwiseAbs().maxCoeff() > o.tolerance) continue;
      ++converged;
      // the cube between the sites: x = the face normal toward A, y = A's across direction
      const Problem::Contacts c = p.contacts(u);
      const Vec3 x = (c.nb - c.na).normalized();  // N: out of the cube toward finger A
      Vec3 y = c.a.linear() * Vec3::UnitY();
      y = (y - y.dot(x) * x).normalized();
      Eigen::Isometry3d cube = Eigen::Isometry3d::Identity();
      cube.linear() << x, y, x.cross(y);
      cube.translation() = 0.5 * (c.pa + c.pb);
      const std::vector<Eigen::Isometry3d> poses =
          hand.link_poses(Eigen::Isometry3d::Identity(), p.dof_values(u));
      const Eigen::Isometry3d to_cube = cube.inverse();
      // the deepest hand vertex inside the cube (depth = distance to the nearest face)
      double depth = 0.0;
      std::string deepest;
      for (int l : checked) {
        for (const object::TriangleMesh& m : hand.links()[static_cast<std::size_t>(l)].geometry) {
          for (Eigen::Index i = 0; i < m.vertices().rows(); ++i) {
            const Vec3 v = to_cube * (poses[static_cast<std::size_t>(l)] *
                                      Vec3(m.vertices().row(i).transpose()));
            const double d = o.cube_edge / 2.0 - v.cwiseAbs().maxCoeff();
            if (d > depth) {
              depth = d;
              deepest = hand.links()[static_cast<std::size_t>(l)].name;
            }
          }
        }
      }
      if (depth > kPenetration) {
        ++collided;
        if (depth < least_depth) {
          least_depth = depth;
          least_link = deepest;
        }
        continue;
      }
      const double cost = u.head(n).squaredNorm();
      if (cost < best_cost) {
        best_cost = cost;
        best.found = true;
        best.dof_values = p.dof_values(u);
        best.azimuth_a = std::remainder(u(n), 2.0 * std::numbers::pi);
        best.azimuth_b = std::remainder(u(n + 1), 2.0 * std::numbers::pi);
        best.residual = r.cwiseAbs().maxCoeff();
        best.cube_in_palm = cube;
        best.tip_a_in_object = to_cube * c.a;
        best.tip_b_in_object = to_cube * c.b;
        const Vec3 aa = c.a.linear().col(0) - c.a.linear().col(0).dot(x) * x;
        const Vec3 ab = c.b.linear().col(0) - c.b.linear().col(0).dot(x) * x;
        best.axes_angle_on_face =
            std::atan2(aa.cross(ab).norm(), aa.dot(ab)) * 180.0 / std::numbers::pi;
      }
    }
    best.starts_tried = o.starts;
    best.starts_converged = converged;
    if (!best.found) {
      best.reason = converged == 0
                        ? fmt::format("no configuration of {} and {} within the joint limits "
                                      "puts both sites on opposite faces {} mm apart ({} starts)",
                                      o.link_a, o.link_b, o.cube_edge * 1e3, o.starts)
                        : fmt::format("each of the {} configurations found puts hand geometry "
                                      "inside the cube (the least: {} by {:.2f} mm)",
                                      collided, least_link, least_depth * 1e3);
    }
    out.push_back(std::move(best));
  }
  return out;
}

GridPad dlr_hand_grid_pad(const std::vector<DlrPinch>& pinches,
                          const std::vector<LinkTipSolve>& solves) {
  GridPad pad;
  pad.name = "graspit-hand";
  pad.description =
      "the GraspIt! DLR hand's thumb and middle-finger link3 tips (the graspit-link3 shape and "
      "FEM patches) placed by the configurations found per location";
  pad.offsets = false;
  for (std::size_t k = 0; k < solves.size(); ++k) {
    pad.normal_force = solves[k].normal_force;
    const DlrPinch& pinch = pinches.at(k);
    GridPatch g;
    if (pinch.found) {
      g = place_link_tip_patch(solves[k], pinch.tip_a_in_object, pinch.tip_b_in_object);
    } else {
      g.location = solves[k].site.location;
      g.angle = solves[k].site.angle;
      g.status = solves[k].result.status;
      g.missing = fmt::format("the hand does not reach this location: {}", pinch.reason);
    }
    pad.patches.push_back(std::move(g));
  }
  return pad;
}

}  // namespace softgrasp::studies
