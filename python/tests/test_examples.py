"""The examples in python/examples/ run (small sizes: SOFTGRASP_EXAMPLE_QUICK=1)."""
import os
import pathlib
import subprocess
import sys

import softgrasp

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "python" / "examples"


def run_example(name, *args, cwd):
    # The package this test imported, by absolute path (the example runs in another cwd).
    package_root = str(pathlib.Path(softgrasp.__file__).resolve().parents[1])
    env = dict(os.environ, SOFTGRASP_EXAMPLE_QUICK="1", MPLBACKEND="Agg",
               PYTHONPATH=os.pathsep.join([package_root, os.environ.get("PYTHONPATH", "")]))
    r = subprocess.run([sys.executable, str(EXAMPLES / name), *args], capture_output=True,
                       text=True, timeout=120, env=env, cwd=cwd)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def test_random_box_grasps(tmp_path):
    out = run_example("random_box_grasps.py", "--grasps", "6", cwd=tmp_path)
    rows = {line.split()[0]: line.split() for line in out.splitlines()
            if line.split() and line.split()[0] in ("pcwf", "sfc", "finite_area")}
    assert set(rows) == {"pcwf", "sfc", "finite_area"}
    eps = {k: float(v[2]) for k, v in rows.items()}
    # Same contact points: the finite-area set is the soft-finger set plus the boundary normal
    # forces, so each L1 space contains the soft-finger one and epsilon cannot decrease.
    # (pcwf is not nested in sfc: its 8 cone edges are not among the ellipsoid's points.)
    assert eps["sfc"] <= eps["finite_area"]
    assert all(e >= 0.0 for e in eps.values())


def test_ez_vs_force_writes_png(tmp_path):
    png = tmp_path / "ez.png"
    out = run_example("ez_vs_force.py", "--out", str(png), cwd=tmp_path)
    assert "wrote" in out
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
