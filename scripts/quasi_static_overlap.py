#!/usr/bin/env python3
"""How closely the drainage runs of a sweep follow their medium's own quasi-static path.

Usage: python3 scripts/quasi_static_overlap.py [--pfsph BIN] [--seeds N] SWEEP_DIR [...]
       (needs numpy and pillow; SWEEP_DIR is a `cargo xtask validate --out` folder)

At Ca -> 0 drainage is invasion percolation on the medium's entry pressures, whatever the
viscosities (Wilkinson & Willemsen 1983; Lenormand, Touboul & Zarcone 1988). For every
point of the sweep this script grows, on the point's own scene:

- IPT without noise (`pfsph baseline --model ipt --noise 0`): the entry pressures of this
  pore space alone, the quasi-static limit of this very medium;
- IPT at the default spread (eta = 0.3), seeds 1..N: the same statistics on other
  entry-pressure fields, the control.

and compares the run's `pattern.png` (its final state, 10 % of the breakthrough time past
breakthrough) with them cell by cell on the same grid (the porous region at dx): the
Jaccard index |A and B| / |A or B| of the invaded cells, and the share of the
quasi-static pattern the run invaded. If the run follows its medium's entry pressures,
its overlap with the noise-free IPT exceeds its overlap with the noisy ones.

It then prints, for every pair of points of a sweep at the same Ca and different M, the
Jaccard index of their patterns: in the quasi-static limit the path does not depend on M.
"""

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image


def invaded(png):
    """Invaded (blue) and pore (not black) cells of a pattern PNG (pfsph's palette)."""
    a = np.asarray(Image.open(png).convert("RGB")).astype(int)
    blue = (a[..., 0] == 0) & (a[..., 1] == 0) & (a[..., 2] == 255)
    black = (a[..., 0] == 0) & (a[..., 1] == 0) & (a[..., 2] == 0)
    return blue, ~black


def jaccard(a, b):
    return (a & b).sum() / max((a | b).sum(), 1)


def baseline(pfsph, scene, png, seed, noise):
    cmd = [pfsph, "baseline", "--model", "ipt", "--seed", str(seed), "--png", str(png)]
    if noise is not None:
        cmd += ["--noise", str(noise)]
    subprocess.run(cmd + [str(scene)], check=True, stdout=subprocess.DEVNULL)
    return invaded(png)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sweeps", nargs="+", type=Path)
    ap.add_argument("--pfsph", default="target/release/pfsph")
    ap.add_argument("--seeds", type=int, default=30)
    args = ap.parse_args()
    print("sweep | point | S run | S IPT(0) | J(run, IPT(0)) | IPT(0) invaded by the run "
          "| J(run, IPT(0.3)) median (max) | J(IPT(0.3), IPT(0)) median")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for sweep in args.sweeps:
            for point in sorted((sweep / "points").iterdir()):
                run_png = point / "run" / "pattern.png"
                if not run_png.exists():
                    print(f"{sweep.name} | {point.name} | no pattern.png", file=sys.stderr)
                    continue
                scene = point / "scene.toml"
                run, pore = invaded(run_png)
                q, _ = baseline(args.pfsph, scene, tmp / "q.png", 1, 0)
                if q.shape != run.shape:
                    sys.exit(f"{point}: IPT grid {q.shape} is not the run's {run.shape}")
                noisy = [baseline(args.pfsph, scene, tmp / "n.png", k, None)[0]
                         for k in range(1, args.seeds + 1)]
                jn = [jaccard(run, n) for n in noisy]
                jq = [jaccard(n, q) for n in noisy]
                print(f"{sweep.name} | {point.name} | {run.sum() / pore.sum():.3f} | "
                      f"{q.sum() / pore.sum():.3f} | {jaccard(run, q):.2f} | "
                      f"{(run & q).sum() / q.sum():.2f} | {np.median(jn):.2f} ({max(jn):.2f}) | "
                      f"{np.median(jq):.2f}")
        print("\nsweep | log Ca | points | J of their patterns")
        for sweep in args.sweeps:
            pts = {}
            for point in sorted((sweep / "points").iterdir()):
                png = point / "run" / "pattern.png"
                if png.exists() and "_logCa" in point.name:
                    pts.setdefault(point.name.split("_logCa")[1], []).append(point)
            for ca, group in sorted(pts.items()):
                for i, a in enumerate(group):
                    for b in group[i + 1:]:
                        ja = invaded(a / "run" / "pattern.png")[0]
                        jb = invaded(b / "run" / "pattern.png")[0]
                        print(f"{sweep.name} | {ca} | {a.name.split('_')[0]} / "
                              f"{b.name.split('_')[0]} | {jaccard(ja, jb):.2f}")


if __name__ == "__main__":
    main()
