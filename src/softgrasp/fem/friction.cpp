#include "softgrasp/fem/friction.hpp"

#include <fmt/format.h>

#include <cmath>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {

FrictionSample compute_rotation_friction(const TetMesh& mesh, const PlaneContactResult& result,
                                         const Vec3& center_of_rotation, double mu) {
  if (result.status != SolveStatus::kConverged) {
    throw InvalidInput(fmt::format(
        "compute_rotation_friction: the contact solve did not converge (status {}); friction "
        "needs a valid patch",
        to_string(result.status)));
  }
  if (!std::isfinite(mu) || mu < 0.0) {
    throw InvalidInput(fmt::format("compute_rotation_friction: mu must be >= 0, got {}", mu));
  }
  if (!center_of_rotation.allFinite()) {
    throw InvalidInput("compute_rotation_friction: the centre of rotation must be finite");
  }
  if (result.displacement.rows() != mesh.num_nodes()) {
    throw InvalidInput(
        fmt::format("compute_rotation_friction: the result has {} nodes, the mesh {}",
                    result.displacement.rows(), mesh.num_nodes()));
  }
  const ContactPatch& p = result.patch;
  const Vec3 n = p.tangent1.cross(p.tangent2);
  const Vec3& cop = p.pressure_center;
  FrictionSample out;
  // the COR and the nodes projected on the contact plane through the COP
  const Vec3 c = center_of_rotation - n.dot(center_of_rotation - cop) * n;
  out.center_of_rotation = c;
  for (int node : p.nodes) {
    const Vec3 x = mesh.nodes().row(node).transpose() + result.displacement.row(node).transpose();
    const Vec3 r = x - n.dot(x - cop) * n;
    const Vec3 v = n.cross(r - c);
    const double speed = v.norm();
    if (!(speed > 0.0)) continue;
    const Vec3 f = mu * result.traction(node) * v / speed;
    out.force += f;
    out.torque += (r - cop).cross(f).dot(n);
  }
  out.force_t1 = out.force.dot(p.tangent1);
  out.force_t2 = out.force.dot(p.tangent2);
  return out;
}

std::vector<FrictionSample> sample_limit_surface(const TetMesh& mesh,
                                                 const PlaneContactResult& result,
                                                 const std::vector<Vec3>& centers, double mu) {
  std::vector<FrictionSample> out;
  out.reserve(centers.size());
  for (const Vec3& c : centers) out.push_back(compute_rotation_friction(mesh, result, c, mu));
  return out;
}

}  // namespace softgrasp::fem
