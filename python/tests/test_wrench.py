"""Contacts, wrench sets and grasp wrench spaces from numpy, checked against independent
numpy formulas, brute force, and the quality() dict."""
import numpy as np
import pytest

import softgrasp as sg
from conftest import random_spec


def contacts_of(spec):
    out = []
    for c in spec["contacts"]:
        if c["model"] == "pcwf":
            out.append(sg.Contact.point_with_friction(c["position"], c["normal"], c["mu"]))
        elif c["model"] == "sfc":
            out.append(sg.Contact.soft_finger(c["position"], c["normal"], c["mu"], c["e_z"]))
        else:
            out.append(sg.Contact.finite_area(c["position"], c["normal"], c["mu"], c["e_z"],
                                              np.array(c["boundary"])))
    return out


def test_contact_frame_is_canonical():
    n = np.array([0.3, -0.5, 0.8])
    f = sg.ContactFrame.from_normal(n)
    n = n / np.linalg.norm(n)
    # docs/notation.md: a = e_x unless |n_x| >= 0.9; t1 = n×a/|n×a|, t2 = n×t1 (1e-15: rounding).
    t1 = np.cross(n, [1, 0, 0])
    t1 /= np.linalg.norm(t1)
    np.testing.assert_allclose(f.normal, n, atol=1e-15)
    np.testing.assert_allclose(f.t1, t1, atol=1e-15)
    np.testing.assert_allclose(f.t2, np.cross(n, t1), atol=1e-15)


def test_pcwf_wrench_set_matches_formula():
    p, n, mu, m = np.array([0.02, 0.01, -0.005]), np.array([-1.0, 0.2, 0.1]), 0.6, 7
    c = sg.Contact.point_with_friction(p, n, mu)
    rho, ref = 0.03, np.array([0.001, 0.0, 0.0])
    w = sg.contact_wrench_set(c, ref, rho, sg.WrenchSetOptions(cone_edges=m))
    assert w.shape == (m, 6) and w.flags.c_contiguous
    # Row k: f = n + mu (cos θ t1 + sin θ t2), θ = 2πk/m; torque (p − c) × f / ρ.
    f = c.frame
    theta = 2 * np.pi * np.arange(m) / m
    forces = f.normal + mu * (np.cos(theta)[:, None] * f.t1 + np.sin(theta)[:, None] * f.t2)
    np.testing.assert_allclose(w[:, :3], forces, atol=1e-15)
    np.testing.assert_allclose(w[:, 3:], np.cross(p - ref, forces) / rho, atol=1e-14)


def test_soft_finger_loads_on_ellipsoid():
    frame = sg.ContactFrame.from_normal([0, 0, 1])
    loads = sg.soft_finger_loads(frame, 0.5, 0.004, 40)
    assert loads.shape == (40, 4)
    # Inscribed points lie on eq. 3's surface: f_x² + f_y² + τ²/e_z² = μ² f_n² (f_n = 1).
    lhs = loads[:, 0] ** 2 + loads[:, 1] ** 2 + (loads[:, 3] / 0.004) ** 2
    np.testing.assert_allclose(lhs, 0.25, rtol=1e-12)
    np.testing.assert_allclose(loads[:, 2], 1.0, rtol=1e-15)


@pytest.mark.parametrize("model", ["pcwf", "sfc", "finite_area"])
def test_space_from_numpy_equals_quality_dict(model):
    spec = random_spec(5, model)
    grasp = sg.Grasp(contacts_of(spec), np.zeros(3))
    sets = sg.compute_contact_wrench_sets(grasp)
    report = sg.quality(spec)
    assert [len(s) for s in sets] == report["wrenches_per_contact"]
    for type_, key in ((sg.GwsType.kL1, "l1"), (sg.GwsType.kLinf, "linf")):
        # The same wrench sets given back as plain numpy arrays give the same epsilon, bit for
        # bit (deterministic C++ code on the same input).
        gws = sg.GraspWrenchSpace([np.array(s) for s in sets], type_)
        eps = sg.compute_epsilon(gws)
        assert eps.epsilon == report["epsilon_" + key]
        # ... and so does the space built from the Grasp itself (wrench sets kept in C++)
        assert sg.compute_epsilon(sg.GraspWrenchSpace(grasp, type_)).epsilon == eps.epsilon
        assert sg.quality_status_name(eps.status) == report["epsilon_" + key + "_status"]
        assert list(eps.worst_direction) == report["worst_direction_" + key]


def test_epsilon_matches_brute_force_and_support():
    spec = random_spec(9, "sfc", count=3)
    grasp = sg.Grasp(contacts_of(spec), np.zeros(3))
    sets = sg.compute_contact_wrench_sets(grasp, sg.WrenchSetOptions(ellipsoid_points=12))
    gws = sg.GraspWrenchSpace(sets, sg.GwsType.kL1)
    exact, brute = sg.compute_epsilon(gws), sg.compute_epsilon_brute_force(gws)
    # Certified exact value vs one Qhull hull of the 36 points: agree to Qhull's rounding.
    assert exact.status == sg.QualityStatus.kExact
    assert abs(exact.epsilon - brute.epsilon) <= 1e-9 * max(1.0, brute.epsilon)
    # Support function: h(u) = max_w u·w over the union (L1), checked with numpy.
    u = np.array([0.3, -0.1, 0.5, 0.2, -0.7, 0.1])
    h, point = gws.support(u)
    all_w = np.vstack(sets)
    assert h == pytest.approx(np.max(all_w @ u), rel=1e-15)
    assert point @ u == pytest.approx(h, rel=1e-15)
    # L∞: Σ_i max(0, max_j u·w_ij).
    linf = sg.GraspWrenchSpace(sets, sg.GwsType.kLinf)
    h_inf, _ = linf.support(u)
    assert h_inf == pytest.approx(sum(max(0.0, np.max(s @ u)) for s in sets), rel=1e-14)
    # The L1 volume is one Qhull run over the same points (brute force): equal.
    assert sg.compute_volume(gws).volume == pytest.approx(
        sg.compute_volume_brute_force(gws).volume, rel=1e-12)


def test_not_force_closure_is_a_status():
    # Two opposing point contacts cannot resist torsion about their axis: epsilon 0 + reason.
    c = [sg.Contact.point_with_friction([s * 0.025, 0, 0], [-s, 0, 0], 1.0) for s in (1, -1)]
    q = sg.compute_grasp_quality(sg.Grasp(c))
    assert not q.l1.epsilon.force_closure
    assert q.l1.epsilon.epsilon == 0.0 and q.l1.epsilon.reason


def test_grasp_matrix_rank_and_measures():
    spec = random_spec(4, "sfc")
    contacts = contacts_of(spec)
    G = sg.compute_grasp_matrix(contacts, np.zeros(3), 0.03)
    assert G.shape == (6, 4 * 4)
    s = np.linalg.svd(G, compute_uv=False)
    m = sg.compute_grasp_matrix_measures(contacts, np.zeros(3), 0.03)
    # Independent SVD (LAPACK vs Eigen): agree to rounding.
    assert m.sigma_min == pytest.approx(s[-1], rel=1e-10)
    assert m.sigma_max == pytest.approx(s[0], rel=1e-10)
    assert m.rank == 6


def test_polytope_depth_of_a_cube():
    # The cube [-1, 2]³ has h(u) = Σ max(-u_i, 2 u_i); the origin's depth is 1 (face x = -1).
    def support(u):
        point = np.where(u > 0, 2.0, -1.0)
        return float(point @ u), point

    seeds = np.array([[-1, -1, -1], [2, -1, -1], [-1, 2, -1], [-1, -1, 2.0]])
    r = sg.compute_polytope_depth(support, seeds)
    assert r.status == sg.DepthStatus.kConverged
    assert r.depth == pytest.approx(1.0, abs=1e-9)
    assert r.upper_bound >= r.depth


def test_shape_errors():
    with pytest.raises(ValueError, match=r"^position must have shape \(3,\), got \(2,\)$"):
        sg.Contact.point_with_friction([0, 0], [1, 0, 0], 1.0)
    with pytest.raises(ValueError, match=r"^normal must have shape \(3,\), got \(2, 3\)$"):
        sg.Contact.soft_finger([0, 0, 0], np.ones((2, 3)), 1.0, 0.001)
    with pytest.raises(ValueError, match=r"^patch must have shape \(N, 3\), got \(5, 4\)$"):
        sg.Contact.finite_area([0, 0, 0], [1, 0, 0], 1.0, 0.001, np.zeros((5, 4)))
    with pytest.raises(ValueError, match=r"^contact_sets\[1\] must have shape \(N, 6\), got "
                                         r"\(3, 5\)$"):
        sg.GraspWrenchSpace([np.ones((2, 6)), np.ones((3, 5))], sg.GwsType.kL1)
    with pytest.raises(ValueError, match=r"^u must have shape \(6,\), got \(3,\)$"):
        sg.GraspWrenchSpace([np.ones((2, 6))], sg.GwsType.kL1).support(np.ones(3))
    with pytest.raises(ValueError, match=r"^seeds must have shape \(N, 3\) or \(N, 6\)"):
        sg.compute_polytope_depth(lambda u: (0.0, u), np.ones((4, 2)))
    with pytest.raises(ValueError, match=r"^reference must have shape \(3,\), got \(4,\)$"):
        sg.Grasp([sg.Contact.point_with_friction([0, 0, 0], [1, 0, 0], 1.0)], np.zeros(4))


def test_library_errors_are_value_errors_with_the_message():
    with pytest.raises(sg.InvalidInput) as e:
        sg.Contact.point_with_friction([0, 0, 0], [1, 0, 0], -0.5)
    assert isinstance(e.value, ValueError)
    assert str(e.value).startswith("mu:") and "-0.5" in str(e.value)
    with pytest.raises(ValueError, match="normal"):
        sg.ContactFrame.from_normal([0, 0, 0])
    with pytest.raises(ValueError, match="model"):
        sg.parse_contact_model("soft")
    with pytest.raises(ValueError):
        sg.Grasp([])
    with pytest.raises(ValueError):
        sg.GraspWrenchSpace([], sg.GwsType.kL1)
    with pytest.raises(ValueError):
        sg.friction_cone_edges(sg.ContactFrame.from_normal([0, 0, 1]), 0.5, 2)
    with pytest.raises(ValueError):
        sg.ellipsoid_directions(4)
    with pytest.raises(ValueError, match="above the limit of 10"):
        sg.GraspWrenchSpace([np.eye(6)] * 8, sg.GwsType.kLinf).enumerate_generating_points(10)
    with pytest.raises(TypeError, match="unknown field 'cone_edge'"):
        sg.WrenchSetOptions(cone_edge=3)


def test_results_are_numpy_views_of_the_cpp_object():
    c = sg.Contact.finite_area([0, 0, 0], [0, 0, 1], 1.0, 0.001,
                               [[0.001, 0, 0], [0, 0.001, 0], [-0.001, 0, 0], [0, -0.001, 0]])
    b = c.boundary
    # Zero-copy: the array points into the Contact (no owned data, read-only).
    assert not b.flags.owndata and not b.flags.writeable
    assert b.shape == (4, 3)
    assert np.shares_memory(b, c.boundary)
