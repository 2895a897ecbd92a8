"""softgrasp.studies: the contact study from Python gives exactly the numbers of `softgrasp
contact --json` (one code path: the CLI formats the same studies::run_contact_study result), and
invalid requests raise InvalidInput naming the request field."""
import json

import numpy as np
import pytest

import softgrasp as sg
from softgrasp import fem, studies

SPHERE = ["--finger", "sphere", "--radius", "0.01", "--youngs", "1e6", "--poisson", "0.3",
          "--mu", "0.5"]


def sphere_request(**fields):
    """The request of SPHERE (radius 10 mm, E = 1 MPa, ν = 0.3, μ = 0.5) with `fields` set."""
    r = studies.ContactStudyRequest(
        finger=studies.FingerSpec(kind=studies.FingerKind.kSphere, radius=0.01),
        material=fem.ElasticMaterial(1e6, 0.3), mu=0.5)
    for name, value in fields.items():
        setattr(r, name, value)
    return r


def same(cli_value, py_value, where):
    """Exact equality: JSON doubles round-trip (nlohmann::json writes the shortest text that
    reads back to the same double), so one code path gives == numbers, not approximately."""
    a = np.asarray(cli_value, dtype=float)
    b = np.asarray(py_value, dtype=float)
    assert a.shape == b.shape, where
    assert np.array_equal(a, b), f"{where}: CLI {cli_value} != Python {py_value}"


def check_sample(j, s, mu):
    p = s.result.patch
    same(j["normal_force"], s.force, "normal_force")
    for key in ("contact_radius", "peak_pressure", "max_torque", "e_z", "torsional_friction"):
        same(j[key], getattr(p, key), key)
    same(j["contact_area"], p.area, "contact_area")
    same(j["pressure_center"], p.pressure_center, "pressure_center")
    same(j["boundary"], p.hull_world, "boundary")
    same(j["boundary_plane"], p.hull_plane, "boundary_plane")
    same(j["tangent1"], p.tangent1, "tangent1")
    same(j["approach"], s.result.approach, "approach")
    same(j["residual"], s.result.residual, "residual")
    assert j["contact_nodes"] == len(p.nodes)
    assert j["iterations"] == s.result.iterations
    assert j["linear_solves"] == s.result.linear_solves
    assert j["status"] == fem.to_string(s.result.status) == "converged"
    assert (j.get("hertz") is None) == (s.hertz is None)
    if s.hertz is not None:
        h = s.hertz
        if h.elliptical:
            same(j["hertz"]["semi_axes"], [h.semi_axis_1, h.semi_axis_2], "hertz.semi_axes")
            same(j["hertz"]["radius_across_axis"], h.radius_across_axis, "hertz.radius_across")
        else:
            same(j["hertz"]["radius"], h.radius, "hertz.radius")
            same(j["hertz"]["max_torque"], h.max_torque, "hertz.max_torque")
            same(j["hertz"]["e_z"], h.e_z, "hertz.e_z")
        for key in ("contact_radius", "approach", "peak_pressure"):
            same(j["hertz"][key], getattr(h, key), "hertz." + key)


def check_study(j, study, mu):
    assert study.converged()
    assert len(j["samples"]) == len(study.samples)
    for js, s in zip(j["samples"], study.samples):
        check_sample(js, s, mu)
    mesh = study.mesh
    assert j["mesh"]["nodes"] == mesh.num_nodes and j["mesh"]["tets"] == mesh.num_tets
    assert j["mesh"]["fixed_nodes"] == len(mesh.fixed_nodes)
    for key, value in (("expected_contact_radius", study.finger.expected_contact_radius),
                       ("contact_zone_element_size", study.finger.zone_element_size)):
        assert (j["mesh"][key] is None) == (value is None)
        if value is not None:
            same(j["mesh"][key], value, key)
    same(j["plane"]["point"], study.plane.point, "plane.point")
    same(j["rigid_body"]["point"], study.rigid_body.point, "rigid_body.point")
    assert j["rigid_body"]["shape"] == fem.to_string(study.rigid_body.shape)
    assert j["solver"]["name"] == study.solver
    assert j["solver"]["sparse_solver"] == study.sparse_solver
    if len(study.samples) > 1:
        fit = j["fit"]
        same(fit["contact_radius"]["c"], study.fits.radius.coefficient, "fit.c")
        same(fit["contact_radius"]["gamma"], study.fits.radius.exponent, "fit.gamma")
        same(fit["max_torque"]["exponent"], study.fits.torque.exponent, "fit.exponent")
        same(fit["max_torque"]["k"], study.fits.torque.coefficient / mu, "fit.k")
    if study.finger.pad_site is not None:
        same(j["pad_site"]["effective_radius"], study.finger.pad_site.effective_radius, "site")
    assert ("mujoco" in j) == (study.mujoco is not None)
    if study.mujoco is not None:
        same(j["mujoco"]["torsional_friction"], study.mujoco.torsional_friction, "mujoco")
        assert j["mujoco"]["snippet"] == study.mujoco.snippet


def run_both(cli, args, request, mu):
    status, out, err = cli("contact", *args, "--json")
    assert status == 0, err
    study = studies.run_contact_study(request)
    check_study(json.loads(out), study, mu)
    return study


def test_sphere_sweep_with_mujoco_export_is_the_cli(cli):
    # --forces F0:F1:N is fem.evenly_spaced_forces (its 0.04 is 0.039999999999999994)
    forces = list(fem.evenly_spaced_forces(0.02, 0.06, 3))
    forces[-1] = 0.06  # as the CLI: the last force is F1 exactly
    request = sphere_request(forces=forces, mujoco_force=0.03, resolution=0.0004)
    seen = []
    study = studies.run_contact_study(request, progress=lambda p: seen.append(p.sample_done))
    assert seen == [False, True, True, True]
    status, out, err = cli("contact", *SPHERE, "--forces", "0.02:0.06:3", "--mujoco-force",
                           "0.03", "--resolution", "0.0004", "--json")
    assert status == 0, err
    check_study(json.loads(out), study, 0.5)
    assert study.mujoco.snippet.startswith('<geom condim="4" friction="0.5 ')


def test_pad_intermediate_is_the_cli(cli):
    request = studies.ContactStudyRequest(
        finger=studies.FingerSpec(kind=studies.FingerKind.kPad,
                                  location=fem.PadLocation.kIntermediate),
        forces=[0.5])
    study = run_both(cli, ["--finger", "pad", "--location", "intermediate", "--force", "0.5"],
                     request, 1.0)
    assert study.finger.pad_site is not None
    assert study.finger.description.startswith("pad (intermediate")


def test_curved_rigid_sphere_is_the_cli(cli):
    request = sphere_request(forces=[0.05], resolution=0.0004)
    request.rigid_body = studies.RigidBodySpec(shape=fem.RigidSurfaceShape.kSphere, radius=0.02)
    study = run_both(cli, [*SPHERE, "--surface", "sphere:0.02", "--force", "0.05",
                           "--resolution", "0.0004"], request, 0.5)
    assert study.rigid_body.shape == fem.RigidSurfaceShape.kSphere
    assert study.samples[0].hertz.radius == pytest.approx(1 / (1 / 0.01 + 1 / 0.02), rel=1e-15)


def test_prescribed_approach_is_the_cli(cli):
    request = sphere_request(forces=[], approach=2e-5, resolution=0.0004)
    study = run_both(cli, [*SPHERE, "--approach", "2e-05", "--resolution", "0.0004"], request,
                     0.5)
    s = study.samples[0]
    assert s.force == s.result.patch.normal_force > 0.0


def test_non_convergence_is_a_status():
    study = studies.run_contact_study(studies.ContactStudyRequest(
        forces=[0.05], resolution=0.0005, max_iterations=1))
    assert not study.converged()
    assert study.status == studies.ContactStudyStatus.kContactNotConverged
    assert study.failure.message.startswith("solver did not converge at F = 0.05 N")
    assert study.samples == []


def test_rejections_name_the_request_field():
    with pytest.raises(sg.InvalidInput, match=r"^finger\.radius: must be > 0 \(m\), got -1"):
        studies.run_contact_study(sphere_request(finger=studies.FingerSpec(radius=-1.0)))
    with pytest.raises(sg.InvalidInput, match=r"^resolution: too fine"):
        studies.run_contact_study(sphere_request(resolution=1e-6))
    with pytest.raises(sg.InvalidInput, match=r"^finger\.file: "):
        studies.run_contact_study(studies.ContactStudyRequest(finger=studies.FingerSpec(
            kind=studies.FingerKind.kMeshFile, file="/nonexistent/finger.msh")))
    with pytest.raises(ValueError, match=r"^mujoco_force: must lie within"):
        studies.validate(sphere_request(mujoco_force=2.0))
    with pytest.raises(ValueError, match=r"axis must have shape \(3,\)"):
        studies.RigidBodySpec(axis=[1.0, 0.0])
