"""softgrasp.studies: the library calls behind the CLI commands (C++ namespace softgrasp::studies).

``run_contact_study(ContactStudyRequest(...))`` is ``softgrasp contact``: a fingertip (sphere,
pad, a .msh mesh or a surface file meshed by gmsh) pressed by a rigid plane, ball or cylinder at
each force or at a prescribed approach; per sample the contact patch (``fem.PlaneContactResult``),
optional friction-coupled torsion and limit surface, and the Hertz reference; over the sweep the
power-law fits and the MuJoCo export. The CLI formats the same ``ContactStudy``, so the numbers
are identical. Non-convergence is ``ContactStudy.status`` (with ``failure``), never an exception;
invalid requests raise ``softgrasp.InvalidInput`` naming the field ("finger.radius: ...").

``run_thumb_experiment(ThumbStudyOptions(...), data=None)`` is ``softgrasp thumb``: the
parametric human thumb (``ThumbModel``) pressed by a rigid plane at each force
(``ThumbExperiment.press``, a ``TissuePress`` of ``TissuePressPoint``: status, force, approach,
contact_area, contact_radius, e_z, max_torque, ...), optionally after fitting the tissue modulus
to the contact areas of a ``HumanFingerpadData`` (``read_human_fingerpad``) in [0.25, 5] N
(``ThumbExperiment.fit``, a ``ModulusFitResult``). Non-convergence is a status per force.
"""
from . import _softgrasp as _ext

__doc__ = (__doc__ or "") + "\n" + (_ext.studies.__doc__ or "")
globals().update({k: v for k, v in vars(_ext.studies).items() if not k.startswith("__")})
__all__ = [k for k in vars(_ext.studies) if not k.startswith("_")]
