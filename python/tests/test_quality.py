"""softgrasp.quality(spec) against the built CLI: the same dict, the same error messages."""
import json

import numpy as np
import pytest

import softgrasp as sg
from conftest import SOURCE_DIR, random_spec

EXAMPLE = SOURCE_DIR / "examples" / "cube_two_soft_fingers.json"


def cli_json(cli, path, *options):
    status, out, err = cli("quality", path, "--json", *options)
    assert status == 0, err
    return json.loads(out)


def test_example_file_identical_to_cli(cli):
    expected = cli_json(cli, EXAMPLE)
    # Exact equality: both go through the same C++ code and JSON round-trips doubles exactly.
    assert sg.quality(str(EXAMPLE)) == expected
    assert sg.quality(json.loads(EXAMPLE.read_text())) == expected
    # REFERENCES §2: eps_L1 of the continuous ellipsoid is c = e_z/rho = 0.046188; the
    # inscribed 40-point set is below it by < 0.1 %.
    c = 0.002 / (0.025 * np.sqrt(3))
    assert 0.999 * c <= expected["epsilon_l1"] <= c


@pytest.mark.parametrize("model", ["pcwf", "sfc", "finite_area"])
@pytest.mark.parametrize("options", [
    {},
    {"cone_edges": 6, "ellipsoid_points": 20},
    {"ellipsoid_pattern": "graspit20", "ellipsoid_points": 20},
    {"linearization": "circumscribed", "max_hull_points": 50},
])
def test_random_specs_identical_to_cli(cli, write_spec, model, options):
    spec = random_spec(11, model)
    options = {"max_hull_points": 200, **options}  # a small L∞ volume budget: fast
    flags = []
    for key, value in options.items():
        flags += ["--" + key.replace("_", "-"), value]
    expected = cli_json(cli, write_spec(spec), *flags)
    assert sg.quality(spec, **options) == expected


def test_numpy_arrays_in_spec():
    spec = random_spec(3, "sfc")
    as_numpy = {"contacts": [dict(c, position=np.array(c["position"]),
                                  normal=np.array(c["normal"]), mu=np.float64(c["mu"]))
                             for c in spec["contacts"]], "object": spec["object"]}
    assert sg.quality(as_numpy) == sg.quality(spec)


BAD_SPECS = {
    "unknown_field": {"contacts": [{"position": [0, 0, 0], "nromal": [1, 0, 0], "mu": 1,
                                    "model": "pcwf"}]},
    "missing_contacts": {"object": {}},
    "empty_contacts": {"contacts": []},
    "contacts_not_list": {"contacts": 3},
    "negative_mu": {"contacts": [{"position": [0, 0, 0], "normal": [1, 0, 0], "mu": -1,
                                  "model": "pcwf"}]},
    "bad_model": {"contacts": [{"position": [0, 0, 0], "normal": [1, 0, 0], "mu": 1,
                                "model": "soft"}]},
    "e_z_for_pcwf": {"contacts": [{"position": [0, 0, 0], "normal": [1, 0, 0], "mu": 1,
                                   "model": "pcwf", "e_z": 0.001}]},
    "missing_e_z": {"contacts": [{"position": [0, 0, 0], "normal": [1, 0, 0], "mu": 1,
                                  "model": "sfc"}]},
    "boundary_for_sfc": {"contacts": [{"position": [0, 0, 0], "normal": [1, 0, 0], "mu": 1,
                                       "model": "sfc", "e_z": 0.001, "boundary": []}]},
    "collinear_boundary": {"contacts": [{"position": [0, 0, 0], "normal": [1, 0, 0], "mu": 1,
                                         "model": "finite_area", "e_z": 0.001,
                                         "boundary": [[0, 0, 0], [0, 1, 0], [0, 2, 0]]}]},
    "zero_normal": {"contacts": [{"position": [0, 0, 0], "normal": [0, 0, 0], "mu": 1,
                                  "model": "pcwf"}]},
    "short_position": {"contacts": [{"position": [0, 0], "normal": [1, 0, 0], "mu": 1,
                                     "model": "pcwf"}]},
    "string_mu": {"contacts": [{"position": [0, 0, 0], "normal": [1, 0, 0], "mu": "x",
                                "model": "pcwf"}]},
    "bad_torque_scale": {"object": {"torque_scale": 0},
                         "contacts": [{"position": [0, 0, 0], "normal": [1, 0, 0], "mu": 1,
                                       "model": "pcwf"}]},
    "not_an_object": [1, 2, 3],
}


@pytest.mark.parametrize("name", sorted(BAD_SPECS))
def test_errors_match_cli(cli, write_spec, name):
    path = write_spec(BAD_SPECS[name])
    status, out, err = cli("quality", path, "--json")
    assert status == 2 and out == ""
    assert err.startswith("softgrasp: ")
    message = err[len("softgrasp: "):].rstrip("\n")
    assert str(path) in message
    # From the file: the CLI's message, character for character.
    with pytest.raises(sg.InvalidInput) as from_file:
        sg.quality(path)
    assert str(from_file.value) == message
    # From the dict: the same message with "spec" for the file name; still a ValueError.
    with pytest.raises(ValueError) as from_dict:
        sg.quality(BAD_SPECS[name])
    assert str(from_dict.value) == message.replace(str(path), "spec")


def test_unreadable_and_malformed_files(cli, write_spec, tmp_path):
    for path in (tmp_path / "missing.json", write_spec("{not json", "bad.json")):
        status, _, err = cli("quality", path)
        assert status == 2
        with pytest.raises(ValueError) as e:
            sg.quality(path)
        assert str(e.value) == err[len("softgrasp: "):].rstrip("\n")


@pytest.mark.parametrize("options, message", [
    ({"cone_edges": 2}, "cone_edges: must be in [3, 4096], got 2"),
    ({"ellipsoid_points": 4}, "ellipsoid_points: must be in [5, 4096], got 4"),
    ({"ellipsoid_pattern": "even20"},
     'ellipsoid_pattern: must be "even" or "graspit20", got "even20"'),
    ({"linearization": "inner"},
     'linearization: must be "inscribed" or "circumscribed", got "inner"'),
    ({"max_hull_points": 0}, "max_hull_points: must be > 0, got 0"),
])
def test_option_errors(options, message):
    with pytest.raises(sg.InvalidInput, match="^" + __import__("re").escape(message) + "$"):
        sg.quality(random_spec(1, "sfc"), **options)


def test_graspit20_needs_20_points():
    # The library's own rejection (the CLI defaults k to 20 for this pattern; Python does not).
    with pytest.raises(ValueError, match="20"):
        sg.quality(random_spec(1, "sfc"), ellipsoid_pattern="graspit20")


def test_unserializable_spec():
    with pytest.raises(TypeError):
        sg.quality({"contacts": [object()]})
