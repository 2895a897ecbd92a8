#pragma once
/// @file
/// `softgrasp contact`: a soft fingertip (FEM) pressed on a rigid plane at one force or a force
/// sweep: contact patch, pressure, max torsional friction τ_max and e_z (paper §III-C, §IV-B,
/// Fig. 3), power-law fits, and exports for simulators (docs/cli.md).

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace softgrasp::cli {

/// Exit status when a contact solve did not converge (or inverted an element): the message names
/// the force, the solver status and its residual; nothing is printed on stdout or written.
inline constexpr int kExitNotConverged = 3;

/// The raw option strings of `softgrasp contact` (validated by run_contact, so every error names
/// its option and value in one line).
struct ContactArgs {
  std::string finger = "sphere";
  std::string core;     // --core FILE: inner surface of a .stl/.obj/.ply finger
  std::string fixed_plane;  // --fixed-plane X,Y,Z,NX,NY,NZ[,TOL]: instead of --core
  std::string surface;  // --surface plane|sphere:R|cylinder:R[:ax,ay,az]
  std::string radius;
  std::string location;
  std::string plane_normal;
  std::string youngs;
  std::string poisson;
  std::string material;
  std::string element;  // --element auto|linear-tet|anp
  std::string contact_method;
  std::string mu;
  std::string force;
  std::string forces;
  std::string approach;  // --approach D: prescribed approach instead of a force
  std::string resolution;
  std::string max_iterations;
  std::string load_steps;
  std::string smoothing;
  std::string vtu;
  std::string plot;
  std::string csv;
  std::string mujoco_force;
  bool json = false;
  bool coupled_friction = false;  // --coupled-friction: torsion with friction-coupled deformation
  bool limit_surface = false;     // --limit-surface: samples, ellipsoid fit, pure torsion
};

/// Registers the `contact` subcommand on `app`, storing the option strings in `args`.
CLI::App* add_contact_subcommand(CLI::App& app, ContactArgs& args);

/// Runs the command after parsing. Returns kExitOk, or kExitNotConverged after one line on `err`.
/// @throws InvalidInput (exit 2) naming the option and value, before anything is written.
int run_contact(const ContactArgs& args, std::ostream& out, std::ostream& err);

}  // namespace softgrasp::cli
