"""Every public function, class, method and property has a docstring; names mirror the C++."""
import inspect

import softgrasp as sg
from softgrasp import fem, grasp


def doc_text(obj):
    """The docstring without pybind11's leading signature lines."""
    doc = inspect.getdoc(obj) or ""
    lines = [l for l in doc.splitlines()
             if not l.startswith(getattr(obj, "__name__", "\0") + "(")
             and not l.startswith("Overloaded function.") and not l.strip().isdigit()
             and not l.lstrip("0123456789. ").startswith(getattr(obj, "__name__", "\0") + "(")]
    return "\n".join(lines).strip()


def public_members(module):
    for name in dir(module):
        if name.startswith("_") or name in ("fem", "grasp"):
            continue
        yield name, getattr(module, name)


def test_every_public_callable_is_documented():
    missing = []
    for module in (sg, fem, grasp):
        for name, obj in public_members(module):
            if inspect.ismodule(obj) or isinstance(obj, (int, float, str)):
                continue
            if not doc_text(obj):
                missing.append(f"{module.__name__}.{name}")
            if inspect.isclass(obj) and not issubclass(obj, BaseException):
                for attr, member in vars(obj).items():
                    if attr.startswith("_") or attr in ("name", "value"):
                        continue
                    if callable(member) or isinstance(member, property):
                        if not doc_text(member if not hasattr(member, "__func__")
                                        else member.__func__):
                            missing.append(f"{module.__name__}.{name}.{attr}")
    assert not missing, "undocumented: " + ", ".join(missing)


def test_docstrings_come_from_the_headers():
    # The text of include/softgrasp/wrench/contact_wrench_set.hpp's comment, generated at build.
    assert "unit normal force" in sg.contact_wrench_set.__doc__
    assert "Hertz" in fem.hertz_sphere_on_plane.__doc__
    assert "(m)" in fem.SphereFingertipOptions.radius.__doc__


def test_names_mirror_the_cpp_library():
    for name in ("Contact", "ContactFrame", "ContactModel", "Grasp", "GraspWrenchSpace",
                 "GwsType", "compute_epsilon", "compute_volume", "compute_grasp_quality",
                 "contact_wrench_set", "friction_cone_edges", "soft_finger_loads",
                 "compute_polytope_depth", "InvalidInput", "quality"):
        assert hasattr(sg, name), name
    for name in ("TetMesh", "LinearContactSolver", "NewtonContactSolver", "make_pad_fingertip",
                 "make_sphere_fingertip", "read_gmsh", "read_tetgen", "sweep_forces",
                 "RigidSurface", "hertz_sphere_on_plane", "compute_rotation_friction"):
        assert hasattr(fem, name), name
    assert hasattr(grasp, "run_paper_experiment")
    assert issubclass(sg.InvalidInput, ValueError)
    assert sg.fem is fem and sg.grasp is grasp
