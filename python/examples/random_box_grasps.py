#!/usr/bin/env python3
"""A batch of random 4-contact grasps on a box, with point, soft-finger and finite-area contacts.

The soft contacts come from the FEM, once: the DLR-style pad is pressed on a plane at one normal
force, and its contact patch (convex boundary about the pressure centre, and e_z) is mapped onto
every contact in the contact's own tangent frame. Each grasp is then evaluated with
  - point contacts with friction (pcwf),
  - soft-finger contacts with the FEM's e_z (sfc),
  - finite-area contacts: sfc at the centre + normal forces at the patch boundary,
in a thread pool (compute_grasp_quality releases the GIL).

    PYTHONPATH=<build>/python /usr/bin/python3 python/examples/random_box_grasps.py [--grasps N]

SOFTGRASP_EXAMPLE_QUICK=1 makes it small (the tests run it that way).
"""
import argparse
import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import softgrasp as sg
from softgrasp import fem

HALF_EXTENTS = np.array([0.04, 0.03, 0.02])  # box half sizes (m)
MU = 0.8


def pad_patch(force, quick):
    """(boundary in the patch plane (#B, 2) m, e_z m) of the flat pad location at `force` N."""
    options = fem.PadFingertipOptions(location=fem.PadLocation.kFlat, expected_force=force,
                                      elements_across_contact=2.0 if quick else 5.0)
    mesh = fem.make_pad_fingertip(options)
    site = fem.pad_contact_site(options, fem.PadLocation.kFlat)
    solver = fem.LinearContactSolver(mesh, options.material)
    result = solver.solve(site.plane, fem.PlaneContactOptions(normal_force=force,
                                                              friction_coefficient=MU))
    if result.status != fem.SolveStatus.kConverged:
        raise RuntimeError(f"pad solve did not converge: {fem.to_string(result.status)}, "
                           f"residual {result.residual:g}")
    return np.array(result.patch.hull_plane), result.patch.e_z


def random_contact_points(rng, count):
    """`count` (position, inward normal) pairs on random faces of the box."""
    points = []
    for _ in range(count):
        axis, side = rng.integers(3), rng.choice([-1.0, 1.0])
        p = rng.uniform(-0.8, 0.8, 3) * HALF_EXTENTS  # keep the patch on the face
        p[axis] = side * HALF_EXTENTS[axis]
        n = np.zeros(3)
        n[axis] = -side  # into the box
        points.append((p, n))
    return points


def grasp_of(points, model, hull_plane, e_z):
    contacts = []
    for p, n in points:
        if model == "pcwf":
            contacts.append(sg.Contact.point_with_friction(p, n, MU))
        elif model == "sfc":
            contacts.append(sg.Contact.soft_finger(p, n, MU, e_z))
        else:
            frame = sg.ContactFrame.from_normal(n)
            patch = p + hull_plane[:, :1] * frame.t1 + hull_plane[:, 1:] * frame.t2
            contacts.append(sg.Contact.finite_area(p, n, MU, e_z, patch))
    # Torque scale: the box's max radius, as GraspIt! does (REFERENCES §1).
    return sg.Grasp(contacts, np.zeros(3), float(np.linalg.norm(HALF_EXTENTS)))


def main():
    quick = os.environ.get("SOFTGRASP_EXAMPLE_QUICK") == "1"
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--grasps", type=int, default=12 if quick else 200)
    parser.add_argument("--force", type=float, default=5.0, help="pad normal force (N)")
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()

    hull_plane, e_z = pad_patch(args.force, quick)
    print(f"pad patch at {args.force:g} N: {len(hull_plane)} boundary vertices, "
          f"e_z = {e_z * 1e3:.3f} mm")
    rng = np.random.default_rng(args.seed)
    grasps = [random_contact_points(rng, 4) for _ in range(args.grasps)]
    options = sg.QualityOptions(epsilon_bounds=False, compute_volumes=False)

    print(f"{'model':<12} {'force closure':>14} {'mean eps_L1':>12} {'mean eps_Linf':>14}")
    for model in ("pcwf", "sfc", "finite_area"):
        with ThreadPoolExecutor(max_workers=os.cpu_count()) as pool:
            qualities = list(pool.map(
                lambda pts: sg.compute_grasp_quality(grasp_of(pts, model, hull_plane, e_z),
                                                     options), grasps))
        closure = np.mean([q.l1.epsilon.force_closure for q in qualities])
        eps_l1 = np.mean([q.l1.epsilon.epsilon for q in qualities])
        eps_linf = np.mean([q.linf.epsilon.epsilon for q in qualities])
        print(f"{model:<12} {closure:>13.0%} {eps_l1:>12.5f} {eps_linf:>14.5f}")


if __name__ == "__main__":
    main()
