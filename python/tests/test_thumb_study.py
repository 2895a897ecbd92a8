"""softgrasp.studies: the human thumb experiment from Python gives exactly the numbers of
`softgrasp thumb` (one code path: the CLI's summary.json formats the same
studies::run_thumb_experiment result), the press measures are consistent with their definitions,
and the human fingerpad reader reads the shipped data and rejects a bad file by name."""
import json
import math
import re

import numpy as np
import pytest

import softgrasp as sg
from softgrasp import fem, studies

from conftest import SOURCE_DIR

HUMAN_DATA = SOURCE_DIR / "data" / "human_fingerpad.json"
FORCES = [0.5, 1.0]


def same(cli_value, py_value, where):
    """Exact equality: summary.json is nlohmann::json's dump(2), whose doubles are the shortest
    text that reads back to the same double (round-trip), so one code path gives ==."""
    a = np.asarray(cli_value, dtype=float)
    b = np.asarray(py_value, dtype=float)
    assert a.shape == b.shape, where
    assert np.array_equal(a, b), f"{where}: CLI {cli_value} != Python {py_value}"


@pytest.fixture(scope="module")
def human_data():
    return studies.read_human_fingerpad(str(HUMAN_DATA))


@pytest.fixture(scope="module")
def thumb(cli, human_data, tmp_path_factory):
    """`softgrasp thumb --forces 0.5,1 --fit data/human_fingerpad.json` (level 0, the defaults)
    and the same run from Python: (summary.json, stderr, ThumbExperiment, progress lines)."""
    out = tmp_path_factory.mktemp("thumb")
    status, stdout, stderr = cli("thumb", "--forces", "0.5,1", "--fit", HUMAN_DATA,
                                 "--out", out)
    assert status == 0, stderr
    summary = json.loads((out / "summary.json").read_text())
    lines = []
    options = studies.ThumbStudyOptions(forces=FORCES)
    experiment = studies.run_thumb_experiment(options, human_data, progress=lines.append)
    return summary, stderr, experiment, lines


def test_python_gives_the_cli_numbers(thumb):
    summary, _, e, _ = thumb
    points = e.press.points
    assert [p["force"] for p in summary["points"]] == FORCES == [p.force for p in points]
    for j, p in zip(summary["points"], points):
        assert j["status"] == fem.to_string(p.status) == "converged"
        assert j["iterations"] == p.iterations
        assert j["contact_nodes"] == p.contact_nodes
        assert j["element"] == fem.to_string(p.element)
        for key, value in (("contact_area", p.contact_area), ("approach", p.approach),
                           ("e_z", p.e_z), ("contact_radius", p.contact_radius),
                           ("max_torque", p.max_torque), ("residual", p.residual),
                           ("peak_pressure", p.peak_pressure), ("side_bulge", p.side_bulge),
                           ("volume_change", p.volume_change)):
            same(j[key], value, f"F = {p.force}: {key}")
    mesh = e.thumb.mesh
    assert summary["mesh"]["nodes"] == mesh.num_nodes
    assert summary["mesh"]["tets"] == mesh.num_tets
    assert summary["mesh"]["fixed_nodes"] == len(mesh.fixed_nodes)
    same(summary["mesh"]["volume"], mesh.volume(), "mesh.volume")
    same(summary["mesh"]["pad_point"], e.thumb.pad_point, "mesh.pad_point")
    same(summary["mesh"]["pad_normal"], e.thumb.pad_normal, "mesh.pad_normal")
    material = summary["material"]
    same(material["youngs_modulus"], e.options.material.youngs_modulus, "youngs_modulus")
    same(material["poissons_ratio"], e.options.material.poissons_ratio, "poissons_ratio")
    same(material["friction_coefficient"], e.options.friction_coefficient, "mu")
    assert material["layers"] == [{"name": "tissue", "youngs_modulus": 1e5,
                                   "poissons_ratio": 0.49, "tets": mesh.num_tets}]
    # the shipped data has no contact-area point in [0.25, 5] N: no fit, said so
    assert e.fit_attempted and summary["fit"]["status"] == "no_data"
    assert summary["fit"]["note"] == e.fit_note and e.fit_note.startswith("no fit")
    assert summary["fit"]["points"] == len(e.fit_data.forces) == 0
    assert e.skin is None and e.options.skin is None


def test_progress_lines_are_the_cli_stderr(thumb):
    _, stderr, _, lines = thumb
    drop_time = lambda line: re.sub(r", [0-9.]+ s$", "", line)  # noqa: E731 (wall times differ)
    cli_lines = [drop_time(l) for l in stderr.splitlines() if l.startswith("thumb:")]
    assert [drop_time(l) for l in lines] == cli_lines
    assert len(lines) == 1 + 1 + len(FORCES)  # mesh, fit note, one per force
    assert "nodes" in lines[0] and "skin" not in lines[0]


def test_press_measures_follow_their_definitions(thumb):
    _, _, e, _ = thumb
    press = e.press
    assert press.all_converged() and len(press.solutions) == len(FORCES)
    mu = e.options.friction_coefficient
    assert mu == 1.0 and e.options.forces == FORCES
    for p in press.points:
        assert p.status == fem.SolveStatus.kConverged
        assert p.contact_radius == pytest.approx(math.sqrt(p.contact_area / math.pi), rel=1e-12)
        assert p.e_z == pytest.approx(p.max_torque / (mu * p.force), rel=1e-12)
        assert p.force_balance < 1e-6
        # a nearly incompressible pad: ≤ 5 % volume change (the ν = 0.49 design goal)
        assert abs(p.relative_volume_change) < 0.05
        assert 0.0 < p.e_z < p.contact_radius  # τ_max/(μF) is a mean lever arm in the patch
    small, large = press.points
    assert large.contact_area > small.contact_area > 0.0
    assert large.approach > small.approach > 0.0
    same(press.column("contact_area"), [p.contact_area for p in press.points], "column")
    # the section at 1 N (v = −n·(x − pad point) grows into the pad): the rest outline starts at
    # v = 0 at the pad point, the deformed one is pushed to the plane at v = approach and stays
    # behind it, the bone lies deeper
    section = studies.thumb_cross_section(e, 1)
    assert section.rest.shape[1] == 4 and len(section.rest) > 10 and len(section.bone) > 4
    rest_v = section.rest[:, [1, 3]]
    deformed_v = section.deformed[:, [1, 3]]
    assert rest_v.min() == pytest.approx(0.0, abs=1e-9)
    assert deformed_v.min() >= large.approach * (1 - 1e-6)
    assert deformed_v.min() == pytest.approx(large.approach, rel=1e-3)
    assert section.bone[:, [1, 3]].min() > deformed_v.min()
    k = studies.thumb_profile_point(press)
    assert k == 1  # the largest converged force ≤ 5 N with a profile
    with pytest.raises(sg.InvalidInput, match="no kept solution"):
        studies.thumb_cross_section(e, 2)


def test_read_human_fingerpad(human_data):
    raw = json.loads(HUMAN_DATA.read_text())
    assert human_data.sources and set(human_data.sources) == set(raw["sources"])
    for key, text in human_data.sources.items():
        assert str(raw["sources"][key]["year"]) in text
    assert len(human_data.contact_area) == len(raw["contact_area"])
    assert len(human_data.force_displacement) == len(raw["force_displacement"])
    assert human_data.not_found == raw["not_found"]
    in_range = [p.force for p in human_data.contact_area
                if studies.kThumbFitLow <= p.force <= studies.kThumbFitHigh]
    assert studies.thumb_fit_data(human_data).forces == in_range


def test_read_human_fingerpad_rejects_a_bad_format_tag(tmp_path):
    raw = json.loads(HUMAN_DATA.read_text())
    raw["format"] = "softgrasp-human-fingerpad-0"
    path = tmp_path / "bad_fingerpad.json"
    path.write_text(json.dumps(raw))
    with pytest.raises(sg.InvalidInput) as info:
        studies.read_human_fingerpad(str(path))
    message = str(info.value)
    assert str(path) in message and "/format" in message
    assert "softgrasp-human-fingerpad-0" in message


def test_options_are_checked():
    with pytest.raises(TypeError, match="ThumbStudyOptions.*nope"):
        studies.ThumbStudyOptions(nope=1)
    options = studies.ThumbStudyOptions(level=0, forces=[1.0], skin=studies.ThumbSkin(
        material=fem.ElasticMaterial(1e6, 0.49), thickness=1e-3))
    assert options.skin.thickness == 1e-3 and options.keep_solutions
    options.skin = None
    assert options.skin is None
    with pytest.raises(sg.InvalidInput):
        studies.run_thumb_experiment(studies.ThumbStudyOptions(level=3))
