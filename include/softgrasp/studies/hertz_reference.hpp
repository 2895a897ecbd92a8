#pragma once
/// @file
/// Hertz references of a fingertip contact study (REFERENCES §3): the two-body radius of a
/// finger against a plane, ball or cylinder, the force of a prescribed approach (the expected
/// force of the mesh grading), and the per-sample reference values the FEM is compared with.

#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"

namespace softgrasp::studies {

/// The Hertz radius R (m) of a finger of radius R1 (m, > 0) against a rigid body: a plane R1; a
/// ball of radius R2, 1/R = 1/R1 + 1/R2; a cylinder of radius Rc, √(R1 R') with
/// 1/R' = 1/R1 + 1/Rc (the circular approximation of the elliptical contact).
/// `body_radius` (m, > 0) is unused for a plane.
/// @throws InvalidInput for a radius that is not finite and > 0.
double two_body_radius(double finger_radius, fem::RigidSurfaceShape shape, double body_radius);

/// The force F (N) a prescribed approach δ (m, ≥ 0) gives by Hertz for a sphere of radius R (m)
/// on a plane: F = (4/3) E* √R δ^{3/2}, E* = E/(1 − ν²).
/// @throws InvalidInput unless R > 0, δ ≥ 0 (finite) and the material is valid.
double hertz_force_at_approach(double radius, const fem::ElasticMaterial& material, double delta);

/// The Hertz reference of one sample: circular (a finger of one radius against a plane or ball)
/// or elliptical (against a cylinder: R along the cylinder's axis = the finger's, across =
/// 1/(1/R1 + 1/Rc)).
struct HertzReference {
  bool elliptical = false;      ///< true: the cylinder's elliptical Hertz contact
  double radius = 0.0;          ///< circular: the two-body radius R (m)
  double radius_along_axis = 0.0;   ///< elliptical: R1 along the cylinder's axis (m)
  double radius_across_axis = 0.0;  ///< elliptical: 1/(1/R1 + 1/Rc) across it (m)
  double semi_axis_1 = 0.0;     ///< elliptical: semi-axis along the axis (m)
  double semi_axis_2 = 0.0;     ///< elliptical: semi-axis across it (m)
  /// Contact radius a (m); elliptical: √(semi_axis_1 · semi_axis_2).
  double contact_radius = 0.0;
  double approach = 0.0;        ///< δ (m)
  double peak_pressure = 0.0;   ///< p₀ (Pa)
  double max_torque = 0.0;      ///< circular: μ · τ_max/μ (N·m); 0 when elliptical
  double e_z = 0.0;             ///< circular: τ_max / (μ F) (m); 0 when elliptical
};

/// The Hertz reference at normal force F (N, > 0) of a finger of Hertz radius R1 (m) against
/// the rigid body `shape` of radius `body_radius` (m; unused for a plane), friction μ ≥ 0.
/// @throws InvalidInput for a radius, μ, material or force out of range (as two_body_radius and
///   fem::hertz_sphere_on_plane / hertz_elliptical).
HertzReference compute_hertz_reference(double finger_radius, fem::RigidSurfaceShape shape,
                                       double body_radius, const fem::ElasticMaterial& material,
                                       double mu, double force);

}  // namespace softgrasp::studies
