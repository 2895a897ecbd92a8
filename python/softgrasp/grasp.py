"""softgrasp.grasp: the paper's cube experiment (C++ namespace softgrasp::grasp).

``run_paper_experiment(PaperExperimentOptions(...))`` presses the pad FEM on the cube faces at
each force and location and evaluates finite-area, soft-finger and point contacts (Table I,
Figs. 3, 5, 6). Scenes and the grasp pipeline will be added here as they land in C++.
"""
from . import _softgrasp as _ext

__doc__ = (__doc__ or "") + "\n" + (_ext.grasp.__doc__ or "")
globals().update({k: v for k, v in vars(_ext.grasp).items() if not k.startswith("__")})
__all__ = [k for k in vars(_ext.grasp) if not k.startswith("_")]
