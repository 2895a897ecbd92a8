"""Long computations release the GIL: a thread pool gives the serial numbers, bit for bit."""
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import softgrasp as sg
from softgrasp import fem
from conftest import random_spec


def test_quality_in_threads_equals_serial():
    specs = [random_spec(seed, model) for seed in range(3)
             for model in ("pcwf", "sfc", "finite_area")]

    def report(spec):  # a small L∞ volume budget keeps this fast
        return sg.quality(spec, max_hull_points=50)

    serial = [report(s) for s in specs]
    with ThreadPoolExecutor(max_workers=4) as pool:
        parallel = list(pool.map(report, specs))
    assert parallel == serial  # exact: floats compared with ==


def test_grasp_quality_objects_in_threads_equal_serial():
    grasps = []
    for seed in range(8):
        spec = random_spec(100 + seed, "sfc")
        grasps.append(sg.Grasp([sg.Contact.soft_finger(c["position"], c["normal"], c["mu"],
                                                       c["e_z"]) for c in spec["contacts"]]))

    def summary(g):
        q = sg.compute_grasp_quality(g)
        return (q.l1.epsilon.epsilon, q.linf.epsilon.epsilon, tuple(q.l1.epsilon.worst_direction),
                q.l1.volume.volume, q.grasp_matrix.sigma_min)

    serial = [summary(g) for g in grasps]
    with ThreadPoolExecutor(max_workers=4) as pool:
        assert list(pool.map(summary, grasps)) == serial


def test_fem_solves_in_threads_equal_serial():
    a = fem.hertz_sphere_on_plane(0.01, 1e6, 0.3, 0.5).contact_radius
    mesh = fem.make_sphere_fingertip(fem.SphereFingertipOptions(contact_radius=a,
                                                                elements_across_contact=3.0))
    plane = fem.RigidPlane([0, 0, -0.01], [0, 0, 1])
    forces = [0.3, 0.5]

    def solve(force):
        # One solver per task (a shared solver would serialise on its lock).
        solver = fem.LinearContactSolver(mesh, fem.ElasticMaterial(1e6, 0.3))
        r = solver.solve(plane, fem.PlaneContactOptions(normal_force=force))
        return r.status, r.patch.e_z, r.approach, np.array(r.displacement)

    serial = [solve(f) for f in forces]
    with ThreadPoolExecutor(max_workers=2) as pool:
        parallel = list(pool.map(solve, forces))
    for (s0, e0, d0, u0), (s1, e1, d1, u1) in zip(serial, parallel):
        assert s0 == s1 == fem.SolveStatus.kConverged
        # Not bit for bit: CHOLMOD's BLAS (OpenBLAS) picks its own thread split per call, so
        # with two solves at once its sums can round differently (seen: 1 ulp of e_z). 1e-12
        # relative is far below the solver's own tolerance.
        assert e1 == pytest.approx(e0, rel=1e-12) and d1 == pytest.approx(d0, rel=1e-12)
        np.testing.assert_allclose(u1, u0, rtol=1e-10, atol=1e-18)


def test_shared_solver_is_safe_from_threads():
    a = fem.hertz_sphere_on_plane(0.01, 1e6, 0.3, 0.5).contact_radius
    mesh = fem.make_sphere_fingertip(fem.SphereFingertipOptions(contact_radius=a,
                                                                elements_across_contact=3.0))
    solver = fem.LinearContactSolver(mesh, fem.ElasticMaterial(1e6, 0.3))
    plane = fem.RigidPlane([0, 0, -0.01], [0, 0, 1])

    def e_z(force):
        return solver.solve(plane, fem.PlaneContactOptions(normal_force=force)).patch.e_z

    with ThreadPoolExecutor(max_workers=3) as pool:
        parallel = list(pool.map(e_z, [0.5] * 4))
    # The solver's column cache changes the work, not the answer: equal to rounding.
    np.testing.assert_allclose(parallel, e_z(0.5), rtol=1e-12)
