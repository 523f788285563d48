"""PySPH's own Poiseuille example, swept over resolution: the peer of issue 9, measured here.

Runs `pysph.examples.poiseuille` (transport-velocity formulation, Adami et al. 2013;
Re = 0.0125, plates y = 0 and 1, nu = 0.01, t_f = 100: the set-up `cargo xtask converge`
copies, in other units) unchanged except for the module-level particle spacing dx = 1/N
(and h0 = dx, ghost_extent = 5 dx, which the example derives from it), serial (one thread),
no output files. Each resolution runs in a fresh interpreter: a short warm-up run (t_f = 1)
compiles PySPH's generated extension for the example or loads it from its cache
(~/.pysph), then the timed run to t_f = 100. The error is the
relative L2 norm over the fluid particles of u against the start-up series solution at t_f
(Morris et al. 1997, eq. 21; the steady parabola to 5e-5 of v_max by then), as in
`xtask/src/converge.rs`.

Usage: python pysph_poiseuille.py <csv out> N [N ...]
"""
import csv
import json
import math
import subprocess
import sys
import tempfile
import time

import numpy as np
import pysph.examples.poiseuille as ex


def exact(y, t, fx, nu, L):
    v = fx / (2 * nu) * y * (L - y)
    for n in range(200):
        k = 2 * n + 1
        v -= (4 * fx * L * L / (nu * math.pi**3 * k**3)
              * np.sin(math.pi * y * k / L)
              * math.exp(-k * k * math.pi**2 * nu * t / (L * L)))
    return v


TF = 100.0


def run(n):
    ex.dx = 1.0 / n
    ex.h0 = ex.hdx * ex.dx
    ex.ghost_extent = 5 * ex.dx
    out = tempfile.mkdtemp(prefix=f"pysph_poiseuille_{n}_")
    app = ex.PoiseuilleFlow(output_dir=out)
    t0 = time.perf_counter()
    app.run(["--disable-output", "-q", "--tf", str(TF)])
    wall = time.perf_counter() - t0
    fluid = [pa for pa in app.particles if pa.name == "fluid"][0]
    real = fluid.tag == 0  # not the periodic ghosts
    y, u = fluid.y[real], fluid.u[real]
    t = app.solver.t
    ue = exact(y, t, app.fx, app.nu, app.Ly)
    l2 = float(np.sqrt(np.sum((u - ue) ** 2) / np.sum(ue**2)))
    mean_ratio = float(np.sum(u) / np.sum(ue))
    return dict(n=n, particles=int(real.sum()),
                steps=app.solver.count, t=t, wall_s=wall, l2=l2,
                mean_ratio=mean_ratio)


def main():
    if sys.argv[1] == "--one":
        # Child: one resolution in a fresh interpreter (PySPH run twice in one process was
        # measured up to 3.5x slower the second time), after a short warm-up run that
        # compiles or loads the generated extension.
        global TF
        n = int(sys.argv[2])
        TF = 1.0
        warm = run(n)
        TF = 100.0
        r = run(n)
        r["warm_up_s"] = warm["wall_s"]
        print("ROW " + json.dumps(r), flush=True)
        return
    path = sys.argv[1]
    rows = []
    for n in [int(a) for a in sys.argv[2:]]:
        out = subprocess.run([sys.executable, __file__, "--one", str(n)],
                             capture_output=True, text=True, check=True).stdout
        r = json.loads([l for l in out.splitlines() if l.startswith("ROW ")][-1][4:])
        print(f"N {n}: {r['particles']} fluid particles, {r['steps']} steps, "
              f"{r['wall_s']:.2f} s (warm-up {r['warm_up_s']:.2f} s), "
              f"L2 {100 * r['l2']:.3f} %, mean u / exact {r['mean_ratio']:.4f}",
              flush=True)
        rows.append(r)
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
