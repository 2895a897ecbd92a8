"""softgrasp.grasp: the paper's cube experiment (C++ namespace softgrasp::grasp).

``run_paper_experiment(PaperExperimentOptions(...))`` presses the pad FEM on the cube faces at
each force and location and evaluates finite-area, soft-finger and point contacts (Table I,
Figs. 3, 5, 6).

Scenes and the grasp pipeline: ``read_scene_file(path)`` / ``parse_scene(json_text, label,
base_dir)`` give a ``Scene`` (docs/scene.md); ``analyze_grasp(scene)`` detects the contacts, solves
the pad FEM of each soft contact and evaluates every requested contact model, returning a
read-only ``GraspAnalysis`` (``softgrasp.grasp_scene`` gives the CLI's ``grasp --json`` dict).
"""
from . import _softgrasp as _ext

__doc__ = (__doc__ or "") + "\n" + (_ext.grasp.__doc__ or "")
globals().update({k: v for k, v in vars(_ext.grasp).items() if not k.startswith("__")})
__all__ = [k for k in vars(_ext.grasp) if not k.startswith("_")]
