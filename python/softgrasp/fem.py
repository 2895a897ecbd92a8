"""softgrasp.fem: the fingertip FEM (C++ namespace softgrasp::fem; see docs/fem.md).

Tet meshes (``TetMesh``, ``read_gmsh``, ``read_tetgen``), the hemisphere and DLR-style pad
generators, materials, ``LinearContactSolver`` (condensed exact active set, one factorization)
and ``NewtonContactSolver`` (neo-Hookean, smoothed eq. 7), rigid planes/spheres/cylinders, force
sweeps, rotation friction, Hertz references and VTU output. Results carry numpy arrays and a
``status``; anything but ``SolveStatus.kConverged`` means the numbers must not be used.
"""
from . import _softgrasp as _ext

__doc__ = (__doc__ or "") + "\n" + (_ext.fem.__doc__ or "")
globals().update({k: v for k, v in vars(_ext.fem).items() if not k.startswith("__")})
__all__ = [k for k in vars(_ext.fem) if not k.startswith("_")]
