#!/usr/bin/env python3
"""e_z against the normal force f_n for the pad's contact locations (paper Fig. 3), as a PNG.

One force sweep per location with the FEM (one factorization each); the Hertz estimate for the
location's effective radius sqrt(rho1 rho2), e_z = 3 pi a / 16, is drawn dashed for comparison.

    PYTHONPATH=<build>/python /usr/bin/python3 python/examples/ez_vs_force.py [--out ez.png]

SOFTGRASP_EXAMPLE_QUICK=1 makes it small (the tests run it that way).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from softgrasp import fem  # noqa: E402


def main():
    quick = os.environ.get("SOFTGRASP_EXAMPLE_QUICK") == "1"
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default="ez_vs_force.png")
    parser.add_argument("--mu", type=float, default=1.0)
    args = parser.parse_args()

    locations = [fem.PadLocation.kRound] if quick else [
        fem.PadLocation.kFlat, fem.PadLocation.kIntermediate, fem.PadLocation.kRound]
    forces = fem.evenly_spaced_forces(0.5, 5.0, 3) if quick else \
        fem.evenly_spaced_forces(0.5, 25.0, 8)
    fig, ax = plt.subplots(figsize=(6, 4))
    for location in locations:
        options = fem.PadFingertipOptions(location=location, expected_force=max(forces),
                                          elements_across_contact=2.0 if quick else 5.0)
        site = fem.pad_contact_site(options, location)
        solver = fem.LinearContactSolver(fem.make_pad_fingertip(options), options.material)
        sweep = fem.sweep_forces(solver, site.plane, forces,
                                 fem.PlaneContactOptions(friction_coefficient=args.mu))
        if not sweep.all_converged():
            raise RuntimeError(f"{fem.to_string(location)}: a sweep point did not converge")
        f_n, e_z = sweep.column("normal_force"), sweep.column("e_z")
        line, = ax.plot(f_n, e_z * 1e3, "o-", label=f"{fem.to_string(location)} (FEM)")
        m = options.material
        hertz = [fem.hertz_sphere_on_plane(site.effective_radius, m.youngs_modulus,
                                           m.poissons_ratio, f).e_z for f in f_n]
        ax.plot(f_n, np.array(hertz) * 1e3, "--", color=line.get_color(),
                label=f"{fem.to_string(location)} (Hertz)")
        print(f"{fem.to_string(location):<13} e_z = " +
              ", ".join(f"{z * 1e3:.3f}" for z in e_z) + " mm")
    ax.set_xlabel("normal force $f_n$ (N)")
    ax.set_ylabel("$e_z$ (mm)")
    ax.set_title("Soft-finger parameter $e_z$ of the pad")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
