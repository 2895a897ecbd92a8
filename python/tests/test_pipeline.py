"""Scenes and the grasp pipeline: softgrasp.grasp_scene against `softgrasp grasp --json`, the
read-only GraspAnalysis objects against that dict, error messages, threads."""
import json
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import softgrasp as sg
from softgrasp import fem, grasp

# The built-in DLR-style hand closing on a 50 mm cube: two soft pads touch the ±x faces at their
# intermediate location. Coarse FEM (2 elements across the contact) and 20 ellipsoid points keep
# one analysis near 1.5 s here; the second pad's solve is reused (mirror image).
SCENE = {
    "softgrasp_scene": 1,
    "hand": {"builtin": "dlr_two_finger"},
    "object": {"primitive": "box", "size": [0.05, 0.05, 0.05]},
    "object_pose": {"position": [0, 0, 0.1626068154608]},
    "joints": {"close_until_contact": True},
    "contact_tolerance": 1e-4,
    "fem": {"elements_across_contact": 2},
    "quality": {"volumes": False, "ellipsoid_points": 20},
}
TIMING_KEYS = ("seconds", "fem_seconds", "quality_seconds")


def without_timings(value):
    """The report without wall times (seconds, fem_seconds, quality_seconds at any depth)."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMING_KEYS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


@pytest.fixture(scope="module")
def scene_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("pipeline") / "pinch.json"
    path.write_text(json.dumps(SCENE))
    return path


@pytest.fixture(scope="module")
def cli_report(cli, scene_file):
    status, out, err = cli("grasp", scene_file, "--json", "--quiet")
    assert status == 0, err
    return json.loads(out)


@pytest.fixture(scope="module")
def report():
    return sg.grasp_scene(SCENE)


@pytest.fixture(scope="module")
def scene():
    return grasp.parse_scene(json.dumps(SCENE), "spec", ".")


@pytest.fixture(scope="module")
def analysis_and_progress(scene):
    lines = []
    return grasp.analyze_grasp(scene, progress=lines.append), lines


def test_scene_gives_two_converged_soft_contacts(cli_report):
    assert cli_report["complete"] is True
    contacts = cli_report["contacts"]
    assert [c["link"] for c in contacts] == ["f0_distal", "f1_distal"]
    for c, side in zip(contacts, (1.0, -1.0)):
        # On the ±x faces of the 50 mm cube (half edge 25 mm), normal into the object; the
        # detection tolerance is 1e-4 m, the face itself is exact (closest-point query).
        assert c["position"][0] == pytest.approx(0.025 * side, abs=1e-12)
        assert c["normal"] == pytest.approx([-side, 0.0, 0.0], abs=1e-12)
        assert 0.0 <= c["distance"] < 1e-4
        assert c["soft"] and c["pad_location"] == "intermediate"
        # Default grip: 10 N total split equally; μ = 1 (plastic on the pads' rubber).
        assert c["normal_force"] == 5.0
        f = c["fem"]
        assert f["status"] == "converged" and f["surface"] == "plane"
        # Eq. 3: e_z = τ_max / (μ f_n), to rounding.
        assert f["e_z"] == pytest.approx(f["max_torque"] / (c["mu"] * 5.0), rel=1e-12)
        # Everything of the patch lies on the face x = ±25 mm.
        assert np.allclose(np.array(f["boundary"])[:, 0], 0.025 * side, atol=1e-12)
    # Mirror symmetry of the pinch (x → −x, y → −y): equal e_z, mirrored pressure centres.
    a, b = (c["fem"] for c in contacts)
    assert a["e_z"] == pytest.approx(b["e_z"], rel=1e-9)
    assert a["pressure_center"][0] == pytest.approx(-b["pressure_center"][0], abs=1e-12)
    models = {e["model"]: e["quality"] for e in cli_report["evaluations"]}
    # Two point contacts cannot resist torque about the line through them: ε = 0 exactly.
    assert models["pcwf"]["epsilon_l1"] == 0.0
    assert models["sfc_fem"]["epsilon_l1"] > 0.0 and models["finite_area"]["epsilon_l1"] > 0.0


def test_grasp_scene_equals_cli_json(cli_report, report, scene_file):
    # Exact equality: the same C++ code writes both, and JSON round-trips doubles exactly.
    expected = without_timings(cli_report)
    assert without_timings(report) == expected
    assert without_timings(sg.grasp_scene(str(scene_file))) == expected
    assert set(report) == set(cli_report)  # timing keys present in both


def test_numpy_values_in_scene_dict(report):
    spec = dict(SCENE, object_pose={"position": np.array([0, 0, 0.1626068154608])},
                contact_tolerance=np.float64(1e-4))
    assert without_timings(sg.grasp_scene(spec)) == without_timings(report)


def test_scene_properties(scene, report):
    assert scene.name == report["scene"] == "scene"
    assert scene.hand_name == report["hand"]
    assert scene.object_name == report["object"]
    assert scene.close_until_contact
    assert scene.grip_total == 10.0 and scene.grip_per_link == {}
    assert [grasp.to_string(m.model) for m in scene.models] == [
        e["model"] for e in report["evaluations"]] == ["pcwf", "sfc_fem", "finite_area"]
    assert scene.contact_tolerance == 1e-4 and not scene.compute_volumes
    assert scene.friction_coefficient is None
    assert sorted(scene.dof_names) == sorted(report["dof_values"])
    assert scene.dof_values.shape in ((0,), (len(scene.dof_names),))
    with pytest.raises(AttributeError):
        scene.name = "other"


def test_analysis_objects_agree_with_dict(scene, analysis_and_progress, report):
    a, lines = analysis_and_progress
    assert a.complete() is report["complete"] is True
    assert a.torque_scale == report["torque_scale"]
    assert a.torque_scale_source == report["torque_scale_source"]
    assert np.array_equal(a.reference_point, report["reference_point"])
    assert a.warnings == report["warnings"]
    assert a.normal_forces == [c["normal_force"] for c in report["contacts"]]
    assert a.friction_coefficients == [c["mu"] for c in report["contacts"]]
    dofs = dict(zip(scene.dof_names, a.detection.dof_values))
    assert dofs == report["dof_values"]
    assert a.detection.steps == report["detection"]["steps"] and a.detection.missed == []
    assert len(a.contacts) == len(a.fem) == len(report["contacts"]) == 2
    for c, f, cj in zip(a.contacts, a.fem, report["contacts"]):
        assert c.link_name == cj["link"] and c.soft == cj["soft"]
        assert np.array_equal(c.position, cj["position"])
        assert np.array_equal(c.normal, cj["normal"])
        assert c.pad_angle == cj["pad_angle_deg"]
        assert fem.to_string(c.pad_location) == cj["pad_location"]
        fj = cj["fem"]
        assert f.surface == fj["surface"] and f.mesh_nodes == fj["mesh_nodes"]
        s = f.solution
        assert s.converged() and fem.to_string(s.status) == fj["status"]
        assert s.e_z == fj["e_z"] and s.max_torque == fj["max_torque"]
        assert s.contact_radius == fj["contact_radius"]
        assert np.array_equal(s.pressure_center, fj["pressure_center"])
        assert s.boundary.shape == (len(fj["boundary"]), 3)
        assert np.array_equal(s.boundary, fj["boundary"])
        assert not s.boundary.flags.writeable  # read-only view of the C++ result
    assert [e.model for e in a.evaluations] == [e["model"] for e in report["evaluations"]]
    for e, ej in zip(a.evaluations, report["evaluations"]):
        assert e.quality is not None and e.reason == ""
        assert e.quality.l1.epsilon.epsilon == ej["quality"]["epsilon_l1"]
        assert e.quality.linf.epsilon.epsilon == ej["quality"]["epsilon_linf"]
        assert len(e.contacts) == 2
    # One progress line per stage: detection, one per FEM contact, one per model.
    assert len(lines) >= 1 + 2 + 3 and all(isinstance(l, str) for l in lines)


def test_read_scene_file(scene_file, scene):
    from_file = grasp.read_scene_file(scene_file)
    assert (from_file.hand_name, from_file.object_name, from_file.contact_tolerance) == (
        scene.hand_name, scene.object_name, scene.contact_tolerance)


BAD_SCENES = {
    "unknown_field": ({"grip_froce": 3}, "/grip_froce: unknown field"),
    "version": ({"softgrasp_scene": 2}, "/softgrasp_scene: unsupported version 2"),
    "builtin_hand": ({"hand": {"builtin": "nope"}}, "/hand/builtin: unknown built-in hand 'nope'"),
    "box_size": ({"object": {"primitive": "box", "size": [0.05, -0.05, 0.05]}},
                 "box size.y: must be finite and > 0 (m), got -0.05"),
    "grip_force": ({"grip_force": {"total": -1}}, "grip_force.total: must be > 0"),
    "model_name": ({"models": ["xyz"]}, "/models/0: contact model: unknown name 'xyz'"),
    "missing_hand": ({"hand": None}, "/hand: missing required field"),
    "missed_finger": ({"object_pose": {"position": [0, 0, 1]}},
                      "reached its joint limits without touching object"),
}


@pytest.mark.parametrize("name", sorted(BAD_SCENES))
def test_bad_scenes_raise_the_cli_message(cli, tmp_path, name):
    change, message = BAD_SCENES[name]
    spec = {k: v for k, v in {**SCENE, **change}.items() if v is not None}
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(spec))
    status, _, err = cli("grasp", path, "--json", "--quiet")
    assert status == 2 and message in err
    with pytest.raises(sg.InvalidInput) as from_file:
        sg.grasp_scene(path)
    assert err.strip() == "softgrasp: " + str(from_file.value)  # the CLI's line, word for word
    with pytest.raises(ValueError) as from_dict:
        sg.grasp_scene(spec)
    # The same message with the label "spec" in place of the file name.
    assert str(from_dict.value) == str(from_file.value).replace(str(path), "spec")


def test_unknown_field_message():
    with pytest.raises(ValueError, match="spec:/grip_froce: unknown field"):
        sg.grasp_scene(dict(SCENE, grip_froce=10))
    with pytest.raises(ValueError, match="label:/grip_froce: unknown field"):
        grasp.parse_scene(json.dumps(dict(SCENE, grip_froce=10)), "label", ".")


def test_two_threads_give_identical_epsilons(scene, analysis_and_progress):
    def epsilons(a):
        return [(e.quality.l1.epsilon.epsilon, e.quality.linf.epsilon.epsilon)
                for e in a.evaluations] + [f.solution.e_z for f in a.fem]

    serial = epsilons(analysis_and_progress[0])
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda s: epsilons(grasp.analyze_grasp(s)), [scene, scene]))
    assert results == [serial, serial]  # exact: floats compared with ==
