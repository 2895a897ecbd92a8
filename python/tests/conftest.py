"""Shared fixtures: the built CLI (for identical-result checks) and small seeded inputs.

CTest sets PYTHONPATH to <build>/python and SOFTGRASP_CLI to <build>/softgrasp; run by hand as
    PYTHONPATH=<build>/python SOFTGRASP_CLI=<build>/softgrasp /usr/bin/python3 -m pytest python/tests
"""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("SOFTGRASP_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def cli():
    """Runs `softgrasp ARGS...`; returns (exit status, stdout, stderr)."""
    exe = os.environ.get("SOFTGRASP_CLI")
    if not exe:
        for module_dir in os.environ.get("PYTHONPATH", "").split(os.pathsep):
            candidate = pathlib.Path(module_dir).parent / "softgrasp"
            if candidate.is_file():
                exe = str(candidate)
    if not exe or not os.path.isfile(exe):
        pytest.fail("set SOFTGRASP_CLI to the built softgrasp executable")

    def run(*args):
        r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=120)
        return r.returncode, r.stdout, r.stderr

    return run


def random_spec(seed, model, count=4, mu=0.7, e_z=0.003):
    """A contacts spec (dict form of the quality file) with `count` seeded contacts on an
    ellipsoid, normals along the inward surface normal."""
    rng = np.random.default_rng(seed)
    axes = np.array([0.03, 0.02, 0.025])
    contacts = []
    for _ in range(count):
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        p = axes * d
        n = -(p / axes**2)
        n /= np.linalg.norm(n)
        c = {"position": p.tolist(), "normal": n.tolist(), "mu": mu, "model": model}
        if model != "pcwf":
            c["e_z"] = e_z
        if model == "finite_area":
            a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
            t1 = np.cross(n, a)
            t1 /= np.linalg.norm(t1)
            t2 = np.cross(n, t1)
            angles = np.linspace(0.0, 2 * np.pi, 6, endpoint=False) + 0.2
            c["boundary"] = [(p + 0.003 * (np.cos(t) * t1 + np.sin(t) * t2)).tolist()
                             for t in angles]
        contacts.append(c)
    return {"object": {"center": [0.0, 0.0, 0.0]}, "contacts": contacts}


@pytest.fixture
def write_spec(tmp_path):
    def write(spec, name="grasp.json"):
        path = tmp_path / name
        path.write_text(spec if isinstance(spec, str) else json.dumps(spec))
        return path

    return write
