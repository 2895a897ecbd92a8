#include "softgrasp/wrench/grasp_matrix.hpp"

#include <Eigen/SVD>

#include "softgrasp/wrench/contact_wrench_set.hpp"

namespace softgrasp {

Eigen::Matrix<double, 6, Eigen::Dynamic> compute_grasp_matrix(const std::vector<Contact>& contacts,
                                                              const Vec3& reference,
                                                              double torque_scale) {
  Eigen::Index columns = 0;
  for (const Contact& c : contacts) {
    columns += c.model() == ContactModel::kPointWithFriction ? 3 : 4;
  }
  Eigen::Matrix<double, 6, Eigen::Dynamic> G(6, columns);
  Eigen::Index j = 0;
  for (const Contact& c : contacts) {
    const ContactFrame& frame = c.frame();
    for (const Vec3& d : {frame.t1(), frame.t2(), frame.normal()}) {
      G.col(j++) = object_wrench(d, c.position(), 0.0, frame.normal(), reference, torque_scale);
    }
    if (c.model() != ContactModel::kPointWithFriction) {
      // A torsion of ρ N·m: one unit in the scaled wrench coordinates, like the unit forces.
      G.col(j++) = object_wrench(Vec3::Zero(), c.position(), torque_scale, frame.normal(),
                                 reference, torque_scale);
    }
  }
  return G;
}

GraspMatrixMeasures compute_grasp_matrix_measures(const std::vector<Contact>& contacts,
                                                  const Vec3& reference, double torque_scale) {
  const Eigen::MatrixXd G = compute_grasp_matrix(contacts, reference, torque_scale);
  GraspMatrixMeasures m;
  if (G.cols() == 0) return m;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(G);
  const Eigen::VectorXd& s = svd.singularValues();
  m.sigma_max = s[0];
  const double threshold = 1e-12 * std::max(m.sigma_max, 1e-300);
  while (m.rank < s.size() && s[m.rank] > threshold) ++m.rank;
  m.sigma_min = m.rank == 6 ? s[5] : 0.0;
  m.isotropy = m.sigma_max > 0.0 ? m.sigma_min / m.sigma_max : 0.0;
  return m;
}

}  // namespace softgrasp
