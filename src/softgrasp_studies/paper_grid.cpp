#include "softgrasp/studies/paper_grid.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <system_error>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/io/graspit.hpp"

namespace softgrasp::studies {
namespace {

// One link's surfaces as one mesh (the fit looks for the tip among its components).
object::TriangleMesh link_surface(const hand::Hand& hand, const std::string& name) {
  const hand::Link& link = hand.links()[static_cast<std::size_t>(hand.link_index(name))];
  if (link.geometry.size() != 1) {
    throw InvalidInput(fmt::format("link '{}' has {} surfaces, expected one", name,
                                   link.geometry.size()));
  }
  return link.geometry.front();
}

}  // namespace

std::filesystem::path dlr_link_tip_file(const std::filesystem::path& graspit_models) {
  return graspit_models / "models" / "robots" / "DLR" / "iv" / "link3.iv";
}

std::filesystem::path dlr_hand_file(const std::filesystem::path& graspit_models) {
  return graspit_models / "models" / "robots" / "DLR" / "DLR.xml";
}

PaperGrid run_paper_grid(const grasp::PaperExperimentResult& experiment,
                         const std::optional<std::filesystem::path>& graspit_models,
                         const SensitivityGridOptions& options) {
  PaperGrid out;
  std::vector<GridPad> pads = {built_in_grid_pad(experiment)};
  const char* link_tip = "the pad shape of the GraspIt! DLR link3.iv";
  const char* hand_pad = "configurations of the GraspIt! DLR hand";
  std::error_code ec;
  if (!graspit_models) {
    out.not_in_grid.push_back(fmt::format("{}: no GraspIt! models folder given", link_tip));
    out.not_in_grid.push_back(fmt::format("{}: no GraspIt! models folder given", hand_pad));
  } else if (!std::filesystem::is_regular_file(dlr_link_tip_file(*graspit_models), ec)) {
    const std::string why = fmt::format("{} not found", dlr_link_tip_file(*graspit_models).string());
    out.not_in_grid.push_back(fmt::format("{}: {}", link_tip, why));
    out.not_in_grid.push_back(fmt::format("{}: {}", hand_pad, why));
  } else if (experiment.options.material != grasp::PadMaterial::kLinear) {
    const char* why = "solved with the linear pad only (the report runs neo-Hookean)";
    out.not_in_grid.push_back(fmt::format("{}: {}", link_tip, why));
    out.not_in_grid.push_back(fmt::format("{}: {}", hand_pad, why));
  } else {
    const auto start = std::chrono::steady_clock::now();
    std::vector<LinkTipSolve> solves;
    try {
      fem::CapsuleFingertipOptions meshing;
      meshing.thickness = experiment.options.pad.thickness;  // the built-in pad's layer
      // the mesh follows the experiment's resolution: 3 mm / n at the site (0.6 mm at n = 5,
      // where refining to 0.4 mm moved e_z by 0.3 %)
      meshing.fine_size = 3e-3 / experiment.options.pad.elements_across_contact;
      meshing.element_size = std::max(meshing.element_size, meshing.fine_size);
      LinkTipFit fit = fit_link_tip(dlr_link_tip_file(*graspit_models), meshing);
      LinkTipPadOptions o;
      o.normal_force = experiment.options.table_force;
      o.material = {experiment.options.youngs_modulus, experiment.options.poissons_ratio};
      // e_z = τ_max/(μ f_n) does not depend on μ; μ = 0 only has no τ_max to divide
      o.friction_coefficient = experiment.options.friction_coefficient > 0.0
                                   ? experiment.options.friction_coefficient
                                   : 1.0;
      o.max_iterations = experiment.options.max_iterations;
      o.cube_edge = experiment.options.cube_edge;
      o.locations = experiment.options.locations;
      solves = solve_link_tip(fit, o);
      pads.push_back(link_tip_grid_pad(fit, solves, o.cube_edge));
      out.link_tip = std::move(fit);
    } catch (const std::exception& e) {
      out.not_in_grid.push_back(fmt::format("{}: {}", link_tip, e.what()));
      out.not_in_grid.push_back(fmt::format("{}: needs the link3 pad", hand_pad));
    }
    if (out.link_tip) {
      try {
        const hand::Hand hand = io::read_graspit_robot(dlr_hand_file(*graspit_models));
        DlrPinchOptions po;
        po.cube_edge = experiment.options.cube_edge;
        const LinkTipFit a = fit_link_tip(link_surface(hand, po.link_a), po.link_a,
                                          out.link_tip->capsule);
        const LinkTipFit b = fit_link_tip(link_surface(hand, po.link_b), po.link_b,
                                          out.link_tip->capsule);
        out.pinches = find_dlr_pinches(hand, a, b, solves, po);
        pads.push_back(dlr_hand_grid_pad(out.pinches, solves));
        for (const DlrPinch& p : out.pinches) {
          if (!p.found) {
            out.not_in_grid.push_back(fmt::format("{} at the {} location: {}", hand_pad,
                                                  fem::to_string(p.location), p.reason));
          }
        }
      } catch (const std::exception& e) {
        out.not_in_grid.push_back(fmt::format("{}: {}", hand_pad, e.what()));
      }
    }
    out.link_tip_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  // the baseline row is the report's own setting: its μ first, then the registered values
  SensitivityGridOptions grid_options = options;
  const double mu = experiment.options.friction_coefficient;
  if (mu > 0.0) {
    std::vector<double> mus = {mu};
    for (double m : options.friction_coefficients) {
      if (m != mu) mus.push_back(m);
    }
    grid_options.friction_coefficients = mus;
  } else {
    out.not_in_grid.push_back(
        "a baseline at the report's μ = 0: the built-in pad's e_z = τ_max/(μ f_n) is undefined "
        "there (0 in its patches), so its soft-finger and finite-area rows have no torsion");
  }
  out.grid = compute_sensitivity_grid(pads, experiment.torque_scale, experiment.options.cube_edge,
                                      grid_options);
  return out;
}

}  // namespace softgrasp::studies
