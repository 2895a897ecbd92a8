"""softgrasp.fem from Python: meshes, materials, solvers and sweeps, checked against closed forms
(tet volume, Hertz) and conservation (Σλ = F); non-convergence is a status; every rejection."""
import numpy as np
import pytest

import softgrasp as sg
from softgrasp import fem

E, NU, R = 1.0e6, 0.3, 0.01


@pytest.fixture(scope="module")
def sphere():
    """A coarse hemisphere (fast; accuracy is not the point here)."""
    a = fem.hertz_sphere_on_plane(R, E, NU, 0.5).contact_radius
    return fem.make_sphere_fingertip(fem.SphereFingertipOptions(
        radius=R, contact_radius=a, elements_across_contact=3.0))


def unit_tet():
    nodes = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    return nodes, np.array([[0, 1, 2, 3]])


def test_tet_mesh_from_numpy():
    nodes, tets = unit_tet()
    mesh = fem.TetMesh(nodes, tets, [0, 1, 2])
    assert mesh.volume() == pytest.approx(1 / 6, rel=1e-15)  # det = 1
    assert fem.signed_tet_volume(*nodes) == pytest.approx(1 / 6, rel=1e-15)
    assert mesh.boundary_faces.shape == (4, 3)
    assert mesh.fixed_nodes == [0, 1, 2] and mesh.is_fixed(1) and not mesh.is_fixed(3)
    assert not mesh.nodes.flags.owndata  # a view of the C++ mesh


def test_tet_mesh_errors():
    nodes, tets = unit_tet()
    with pytest.raises(ValueError, match=r"^nodes must have shape \(N, 3\), got \(4, 2\)$"):
        fem.TetMesh(nodes[:, :2], tets)
    with pytest.raises(ValueError, match=r"^tets must have shape \(N, 4\), got \(1, 3\)$"):
        fem.TetMesh(nodes, tets[:, :3])
    with pytest.raises(ValueError, match=r"^tets must be an integer array, got dtype float64$"):
        fem.TetMesh(nodes, tets.astype(float))
    with pytest.raises(ValueError, match=r"^tets\[0, 1\]: must be a node index >= 0, got -1$"):
        fem.TetMesh(nodes, np.array([[0, -1, 2, 3]]))
    with pytest.raises(ValueError):  # inverted tet: the library's message
        fem.TetMesh(nodes, np.array([[0, 2, 1, 3]]))
    with pytest.raises(ValueError):  # index out of range
        fem.TetMesh(nodes, np.array([[0, 1, 2, 4]]))


def test_read_gmsh(tmp_path):
    path = tmp_path / "tet.msh"
    path.write_text("""$MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
2
2 1 "fixed"
3 2 "body"
$EndPhysicalNames
$Nodes
4
1 0 0 0
2 0.01 0 0
3 0 0.01 0
4 0 0 0.01
$EndNodes
$Elements
2
1 2 2 1 1 1 2 3
2 4 2 2 1 1 2 3 4
$EndElements
""")
    tagged = fem.read_gmsh(str(path))
    assert tagged.mesh.num_tets == 1 and tagged.tet_tags == [2]
    assert tagged.mesh.fixed_nodes == [0, 1, 2]
    assert tagged.mesh.volume() == pytest.approx(1e-6 / 6, rel=1e-12)
    with pytest.raises(ValueError, match="missing.msh"):
        fem.read_gmsh(str(tmp_path / "missing.msh"))
    with pytest.raises(ValueError, match="nope"):
        fem.read_gmsh(str(path), fem.GmshReadOptions(fixed_group="nope"))


def test_material_and_hertz_closed_forms():
    m = fem.ElasticMaterial(E, NU)
    assert m.shear_modulus() == pytest.approx(E / (2 * (1 + NU)), rel=1e-15)
    assert m.plane_strain_modulus() == pytest.approx(E / (1 - NU**2), rel=1e-15)
    h = fem.hertz_sphere_on_plane(R, E, NU, 2.0)
    a = (3 * 2.0 * R / (4 * E / (1 - NU**2))) ** (1 / 3)
    assert h.contact_radius == pytest.approx(a, rel=1e-14)
    assert h.e_z == pytest.approx(3 * np.pi * a / 16, rel=1e-14)
    el = fem.hertz_elliptical(R, R, E, NU, 2.0)  # equal radii: the circular case
    assert el.equivalent_radius == pytest.approx(a, rel=1e-6)
    with pytest.raises(ValueError, match="youngs_modulus"):
        fem.validate(fem.ElasticMaterial(-1.0, NU))
    with pytest.raises(ValueError):
        fem.hertz_sphere_on_plane(-R, E, NU, 1.0)
    with pytest.raises(ValueError):
        fem.parse_pad_location("side")


def test_sphere_contact_solve(sphere):
    solver = fem.LinearContactSolver(sphere, fem.ElasticMaterial(E, NU))
    plane = fem.RigidPlane([0, 0, -R], [0, 0, 1])
    force = 0.5
    r = solver.solve(plane, fem.PlaneContactOptions(normal_force=force, friction_coefficient=1.0))
    assert r.status == fem.SolveStatus.kConverged
    n = sphere.num_nodes
    assert r.displacement.shape == (n, 3) and r.traction.shape == (n,)
    assert r.in_contact.dtype == bool and r.in_contact.sum() == len(r.patch.nodes)
    # Prescribed force: Σλ_i = F to rounding; complementarity λ ≥ 0, g ≥ 0, exactly.
    assert r.traction.sum() == pytest.approx(force, rel=1e-10)
    assert r.traction.min() >= 0.0
    # Hertz within 20 %: a coarse mesh (3 elements across a) on a finite body.
    h = fem.hertz_sphere_on_plane(R, E, NU, force)
    assert r.patch.contact_radius == pytest.approx(h.contact_radius, rel=0.2)
    assert r.patch.e_z == pytest.approx(h.e_z, rel=0.2)
    # The patch feeds a finite-area contact directly.
    c = sg.Contact.finite_area(r.patch.pressure_center, [0, 0, 1], 1.0, r.patch.e_z,
                               r.patch.hull_world)
    assert len(c.boundary) >= 3

    # Non-convergence is a status with a residual, never an exception.
    r1 = solver.solve(plane, fem.PlaneContactOptions(normal_force=force, max_iterations=1))
    assert r1.status == fem.SolveStatus.kMaxIterations
    assert fem.to_string(r1.status) == "max_iterations" and r1.residual > 0

    sweep = fem.sweep_forces(solver, plane, [0.25, 0.5])
    assert sweep.all_converged()
    assert sweep.points[1].e_z == pytest.approx(r.patch.e_z, rel=1e-9)  # same solve
    np.testing.assert_array_equal(sweep.column("normal_force"), [0.25, 0.5])

    # Prescribed approach: the force solve's δ gives its force back (same equations: round-off);
    # the projected-CG route for large sets (direct_set_limit=0) gives the same contact to its
    # tolerance (1e-8 δ on the gaps, docs/fem.md).
    at = solver.solve(plane, fem.PlaneContactOptions(approach=r.approach))
    assert at.status == fem.SolveStatus.kConverged
    assert at.patch.normal_force == pytest.approx(force, rel=1e-9)
    cg = solver.solve(plane, fem.PlaneContactOptions(normal_force=force, direct_set_limit=0))
    assert cg.status == fem.SolveStatus.kConverged and cg.patch.nodes == r.patch.nodes
    assert cg.approach == pytest.approx(r.approach, rel=1e-7)
    assert fem.PlaneContactOptions().approach is None
    with pytest.raises(ValueError, match="sweep_forces: options.approach"):
        fem.sweep_forces(solver, plane, [0.25], fem.PlaneContactOptions(approach=r.approach))
    with pytest.raises(ValueError, match="does not reach the finger"):
        solver.solve(plane, fem.PlaneContactOptions(approach=-1e-3))

    with pytest.raises(ValueError):
        solver.solve(plane, fem.PlaneContactOptions(normal_force=-1.0))
    with pytest.raises(ValueError, match=r"^point must have shape \(3,\), got \(2,\)$"):
        fem.RigidPlane([0, 0], [0, 0, 1])
    with pytest.raises(ValueError):
        fem.sweep_forces(solver, plane, [])
    with pytest.raises(ValueError):
        fem.evenly_spaced_forces(1.0, 0.5, 3)


def test_curved_surface_and_newton(sphere):
    mat = fem.ElasticMaterial(E, NU)
    solver = fem.LinearContactSolver(sphere, mat)
    ball = fem.RigidSurface.sphere([0, 0, -2 * R], R)
    r = solver.solve(ball, fem.SurfaceContactOptions(normal_force=0.2))
    assert r.status == fem.SolveStatus.kConverged
    assert r.contact_normal.shape == (sphere.num_nodes, 3)
    sp = fem.closest_surface_point(ball, [0, 0, 0])
    assert sp.signed_distance == pytest.approx(R, rel=1e-15)
    with pytest.raises(ValueError, match="radius"):
        fem.validate(fem.RigidSurface.sphere([0, 0, 0], -1.0))
    with pytest.raises(ValueError, match="radius"):  # checked before use
        fem.closest_surface_point(fem.RigidSurface.sphere([0, 0, 0], -1.0), [0, 0, 0])

    newton = fem.NewtonContactSolver(sphere, mat)
    lin = fem.NewtonContactOptions(normal_force=0.2, material_model=fem.MaterialModel.kLinear)
    rn = newton.solve(fem.RigidPlane([0, 0, -R], [0, 0, 1]), lin)
    assert rn.status == fem.SolveStatus.kConverged
    rl = solver.solve(fem.RigidPlane([0, 0, -R], [0, 0, 1]),
                      fem.PlaneContactOptions(normal_force=0.2))
    # Two different linear solvers on the same problem: same patch to solver tolerance.
    assert rn.patch.e_z == pytest.approx(rl.patch.e_z, rel=1e-6)
    # Prescribed approach in the Newton and the curved solves: the force comes back to solver
    # tolerance (Newton 1e-9 F per DoF; curved geometry tolerance 1e-10).
    at = newton.solve(fem.RigidPlane([0, 0, -R], [0, 0, 1]),
                      fem.NewtonContactOptions(approach=rn.approach,
                                               material_model=fem.MaterialModel.kLinear))
    assert at.status == fem.SolveStatus.kConverged
    assert at.patch.normal_force == pytest.approx(0.2, rel=1e-6)
    rb = solver.solve(ball, fem.SurfaceContactOptions(approach=r.approach))
    assert rb.status == fem.SolveStatus.kConverged
    assert rb.patch.normal_force == pytest.approx(r.patch.normal_force, rel=1e-7)
    with pytest.raises(ValueError):
        newton.solve(fem.RigidPlane(), fem.NewtonContactOptions(load_steps=0))
    with pytest.raises(ValueError):  # no fixed nodes
        fem.LinearContactSolver(fem.TetMesh(*unit_tet()), mat)


def test_pad_site_matches_documented_radii():
    site = fem.pad_contact_site(fem.PadFingertipOptions(), fem.PadLocation.kRound)
    # pad_fingertip.hpp's table: round location ρ1 = 3.46 mm, ρ2 = 5.50 mm (3 digits).
    assert site.radius_along == pytest.approx(3.46e-3, abs=5e-6)
    assert site.radius_across == pytest.approx(5.50e-3, abs=5e-6)
    assert fem.to_string(site.location) == "round"
