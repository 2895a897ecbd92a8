"""The viewer's document: softgrasp.view_document against the file of `softgrasp export-scene`
(the same library calls), for a scene file, its dict form and with a grip sweep."""
import json

import pytest

import softgrasp as sg
from conftest import SOURCE_DIR

# The built-in scene with coarse pads (0.5 s per analysis), as the C++ viewer tests use it.
SCENE_FILE = SOURCE_DIR / "tests" / "viewer" / "data" / "dlr_cube_coarse.json"


def without_run_details(document):
    """The document without what names the producer or measures wall time."""
    return {k: v for k, v in document.items() if k not in ("generator", "timing")}


@pytest.fixture(scope="module")
def cli_sweep_document(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("view") / "sweep.json"
    status, _, err = cli("export-scene", SCENE_FILE, "--out", out, "--sweep", "3", "--quiet")
    assert status == 0, err
    return json.loads(out.read_text())


@pytest.fixture(scope="module")
def sweep_document():
    return sg.view_document(SCENE_FILE, sweep=3)


def test_view_document_equals_export_scene(cli_sweep_document, sweep_document):
    assert sweep_document["format"] == "softgrasp.view" and sweep_document["version"] == 1
    assert sweep_document["generator"].endswith(" python")
    assert cli_sweep_document["generator"].endswith(" export-scene")
    assert sweep_document["scene"]["source"] == str(SCENE_FILE)
    assert without_run_details(sweep_document) == without_run_details(cli_sweep_document)
    # 0.1, 1.3 and 2.5 times the scene's 10 N
    assert sweep_document["sweep"]["normal_force"] == pytest.approx([1.0, 13.0, 25.0], rel=1e-15)
    assert set(sweep_document["timing"]) == {"detection_seconds", "fem_seconds",
                                             "quality_seconds"}


def test_dict_spec_and_no_sweep(cli, tmp_path, sweep_document):
    spec = json.loads(SCENE_FILE.read_text())
    document = sg.view_document(spec)
    assert document["sweep"] is None
    assert document["scene"]["source"] == "spec"
    out = tmp_path / "plain.json"
    status, _, err = cli("export-scene", SCENE_FILE, "--out", out, "--quiet")
    assert status == 0, err
    expected = without_run_details(json.loads(out.read_text()))
    expected["scene"]["source"] = "spec"
    assert without_run_details(document) == expected
    # the grasp itself is the one the sweep started from
    assert document["models"] == sweep_document["models"]


def test_bad_input_raises_the_library_message(cli, tmp_path):
    with pytest.raises(sg.InvalidInput, match=r"sweep: must be 0 or in \[2, 20\], got 1"):
        sg.view_document(SCENE_FILE, sweep=1)
    with pytest.raises(ValueError, match="spec:/grip_froce: unknown field"):
        sg.view_document(dict(json.loads(SCENE_FILE.read_text()), grip_froce=10))
    missing = tmp_path / "no_such_scene.json"
    status, _, err = cli("export-scene", missing, "--out", tmp_path / "x.json")
    assert status == 2
    with pytest.raises(sg.InvalidInput) as raised:
        sg.view_document(missing)
    assert err.strip() == "softgrasp: " + str(raised.value)  # the CLI's line, word for word
