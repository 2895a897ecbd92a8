"""softgrasp: grasp analysis with deformable fingers (Ciocarlie, Miller & Allen, IROS 2005).

The C++ library from numpy, with the same names: contact models and their wrench sets
(``Contact``, ``contact_wrench_set``), grasp wrench spaces and metrics (``GraspWrenchSpace``,
``compute_epsilon``, ``compute_volume``, ``compute_grasp_quality``), the FEM fingertip
(``softgrasp.fem``: meshes, materials, contact solvers, force sweeps) and the paper's experiment
(``softgrasp.grasp``), with scenes and the grasp pipeline (``softgrasp.grasp.read_scene_file``,
``analyze_grasp``; ``softgrasp.grasp_scene`` gives the dict of ``softgrasp grasp --json``,
``softgrasp.view_document`` the viewer's document of ``softgrasp export-scene``). SI units (m, N, Pa) throughout; arrays are float64, one point or wrench per
row: (N, 3) points, (N, 6) wrenches [f; tau/rho].

Errors: invalid input raises ``softgrasp.InvalidInput``, a ``ValueError`` with the C++ library's
(and the CLI's) message; solver non-convergence is a ``status`` on the result, never an exception.
Long computations release the GIL, so a thread pool evaluates grasps in parallel.
"""
import json as _json
import os as _os

from . import _softgrasp
from ._softgrasp import *  # noqa: F401,F403  (the C++ names, bound one to one)
from ._softgrasp import InvalidInput  # noqa: F401  (explicit: not picked up by * otherwise)
import importlib as _importlib

# The package's fem.py / grasp.py / studies.py (not the extension's submodule objects of the
# same names).
fem = _importlib.import_module(".fem", __name__)
grasp = _importlib.import_module(".grasp", __name__)
studies = _importlib.import_module(".studies", __name__)

__version__ = "0.1.0"


def _to_json(value):
    """json.dumps fallback: numpy arrays and scalars as plain lists and numbers."""
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"spec: {type(value).__name__} is not JSON serializable")


def quality(spec, cone_edges=8, ellipsoid_points=40, *, ellipsoid_pattern="even",
            linearization="inscribed", max_hull_points=1000):
    """Grasp quality of a contacts spec: the dict that ``softgrasp quality --json`` prints.

    spec: the dict form of the ``quality`` contacts file (docs/cli.md: ``{"object": {"center",
    "torque_scale"}, "contacts": [{"position", "normal", "mu", "model", "e_z", "boundary"}]}``,
    metres; numpy arrays allowed), or the path of such a file (str or os.PathLike).
    cone_edges: friction-cone edges m in [3, 4096]; ellipsoid_points: soft-finger points k in
    [5, 4096] (20 for ellipsoid_pattern="graspit20"); linearization: "inscribed" or
    "circumscribed"; max_hull_points: largest point set for one volume hull (> 0).

    Returns a dict with the same keys and values as the CLI (the CLI's own code computes it):
    epsilon_l1/linf (N per unit normal force), their status, upper bound and [inscribed,
    circumscribed] bounds, worst directions, volumes (None with a reason when intractable),
    force_closure, torque_scale (m), sigma_min, isotropy, grasp_matrix_rank, ...

    Raises InvalidInput (a ValueError) with the CLI's message, e.g.
    "spec:/contacts/0/mu: must be finite and >= 0, got -1" (a path: the file's name instead of
    "spec"). Releases the GIL while computing.
    """
    if isinstance(spec, (str, bytes, _os.PathLike)):
        text, path = "", _os.fsdecode(spec)
    else:
        text, path = _json.dumps(spec, default=_to_json, allow_nan=False), ""
    report = _softgrasp._quality_json(text, path, "spec", int(cone_edges), int(ellipsoid_points),
                                      str(ellipsoid_pattern), str(linearization),
                                      int(max_hull_points))
    return _json.loads(report)


def grasp_scene(spec):
    """One grasp end to end: the dict that ``softgrasp grasp SCENE --json`` prints.

    spec: the dict form of a scene file (docs/scene.md: ``{"softgrasp_scene": 1, "hand": {...},
    "object": {...}, "object_pose", "joints", "grip", "models", "fem", "quality", ...}``, metres;
    numpy arrays allowed; relative file references resolve against the current directory), or
    the path of a scene file (str or os.PathLike; references resolve against its folder).

    Returns a dict with the same keys and values as the CLI (the CLI's own code computes it):
    scene, hand, object, dof_values, detection, contacts (link, position, normal, soft,
    normal_force, mu, pad angle and location, fem: status, e_z, max_torque, contact_radius,
    pressure_center, boundary, ...), torque_scale, evaluations (model, quality as
    ``softgrasp.quality`` reports it, or None with a reason), warnings, complete, timings.

    Raises InvalidInput (a ValueError) with the CLI's message, e.g.
    "spec:/grip_froce: unknown field" (a path: the file's name instead of "spec"). FEM
    non-convergence is a status in the dict, never an exception. Releases the GIL while
    computing; ``softgrasp.grasp.analyze_grasp`` gives the same results as objects.
    """
    if isinstance(spec, (str, bytes, _os.PathLike)):
        text, path = "", _os.fsdecode(spec)
    else:
        text, path = _json.dumps(spec, default=_to_json, allow_nan=False), ""
    report = _softgrasp.grasp._grasp_json(text, path, "spec", _os.getcwd())
    return _json.loads(report)


def view_document(spec=None, sweep=0):
    """The view document of the browser viewer: the dict that ``softgrasp export-scene`` writes.

    spec: a scene as for ``grasp_scene`` (the dict form of a scene file, or its path), or None
    for the built-in scene (the DLR-style hand closing on a 50 mm cube, as ``export-scene``
    without a scene file). sweep: 0, or re-evaluate the grasp at that many grip totals (2 to 20)
    from 0.1 to 2.5 times the scene's, joints held (``export-scene --sweep``).

    Returns the "softgrasp.view" version 1 document (docs/viewer.md; the CLI's own code computes
    it): scene, object and hand (meshes, poses, DOFs) in the world frame, grip, contacts, pads
    (FEM displacement and pressure), models (quality, worst wrench, GWS hulls), sweep (None
    without one), warnings, complete, timing. Its "generator" names "python" instead of the
    command and "scene.source" is the path, "spec" for a dict, or "built-in".

    Raises InvalidInput (a ValueError) with the CLI's message for a bad scene, or for a sweep
    count out of range. Releases the GIL while computing.
    """
    if spec is None:
        text, path = "", ""
    elif isinstance(spec, (str, bytes, _os.PathLike)):
        text, path = "", _os.fsdecode(spec)
    else:
        text, path = _json.dumps(spec, default=_to_json, allow_nan=False), ""
    document = _softgrasp.grasp._view_json(text, path, "spec", _os.getcwd(), int(sweep))
    return _json.loads(document)
