#!/usr/bin/env python3
"""How closely the fluid particles pack, in windows of a run's snapshots (docs/validation.md).

Usage: python3 scripts/neighbour_spacing.py [--times-ms T1,T2,...] RUN_DIR [...]
       python3 scripts/neighbour_spacing.py --self-test
       (needs numpy and h5py; RUN_DIR is a `pfsph run --out` folder holding snapshots.h5
       and scene.toml)

For the snapshot nearest each time (default 0.8 and 1.0 ms) it takes every fluid particle
(kind 0), finds the distance to its nearest fluid neighbour and to its nearest solid or
buffer particle, in units of the scene's spacing dx, and prints the minimum, 5th
percentile and median of both over three windows:

- "post face": x in 20-47.5 um, y in 215-265 um, the water ahead of the first post of the
  full tier's inlet (docs/figures/drainage_full_kappa-4/inlet/);
- "porous": x in 100-600 um;
- "all": every fluid particle.

On the initial lattice every nearest fluid neighbour is 1 dx away. Particles that pair up
(a nearest neighbour well inside 0.5 dx) are the signature of a particle arrangement that
the pressure no longer holds apart.
"""

import argparse
import sys
import tempfile
import tomllib
from pathlib import Path

import numpy as np

WINDOWS = [
    ("post face", (20e-6, 47.5e-6, 215e-6, 265e-6)),
    ("porous", (100e-6, 600e-6, -np.inf, np.inf)),
    ("all", (-np.inf, np.inf, -np.inf, np.inf)),
]


def nearest(queries, points, chunk=512):
    """Distance from each query to its nearest point, excluding a point at distance 0."""
    out = np.empty(len(queries))
    for c in range(0, len(queries), chunk):
        q = queries[c:c + chunk]
        d = np.sqrt(((q[:, None, :] - points[None, :, :]) ** 2).sum(-1))
        d[d == 0.0] = np.inf
        out[c:c + chunk] = d.min(axis=1)
    return out


def spacing(run_dir, times_s):
    import h5py

    scene = Path(run_dir) / "scene.toml"
    try:
        dx = float(tomllib.loads(scene.read_text())["resolution"]["dx"])
    except (OSError, KeyError, ValueError, tomllib.TOMLDecodeError) as e:
        raise SystemExit(f"{scene}: cannot read [resolution] dx ({e})")
    rows = []
    with h5py.File(Path(run_dir) / "snapshots.h5", "r") as f:
        groups = [g for g in f if g.startswith("step_")]
        if not groups:
            raise SystemExit(f"{run_dir}: snapshots.h5 holds no snapshot")
        for t in times_s:
            g = min(groups, key=lambda g: abs(f[g].attrs["time"] - t))
            grp = f[g]
            pos = grp["position"][:]
            kind = grp["kind"][:]
            fluid = pos[kind == 0]
            other = pos[kind != 0]
            nf = nearest(fluid, fluid) / dx
            ns = nearest(fluid, other) / dx if len(other) else np.full(len(fluid), np.inf)
            for name, (x0, x1, y0, y1) in WINDOWS:
                m = (fluid[:, 0] > x0) & (fluid[:, 0] < x1) & (fluid[:, 1] > y0) & (fluid[:, 1] < y1)
                if not m.any():
                    rows.append((float(grp.attrs["time"]), name, 0, None, None))
                    continue
                stats = lambda a: (a[m].min(), np.percentile(a[m], 5), np.median(a[m]))
                rows.append((float(grp.attrs["time"]), name, int(m.sum()), stats(nf), stats(ns)))
    return rows


def report(run_dir, times_s):
    print(f"{run_dir}:")
    print("| t (ms) | window | fluid particles | nearest fluid (dx): min, p5, median "
          "| nearest solid (dx): min, p5, median |")
    print("|---|---|---|---|---|")
    for t, name, n, nf, ns in spacing(run_dir, times_s):
        if nf is None:
            print(f"| {t * 1e3:.2f} | {name} | 0 | - | - |")
            continue
        print(f"| {t * 1e3:.2f} | {name} | {n} | {nf[0]:.3f}, {nf[1]:.3f}, {nf[2]:.3f} "
              f"| {ns[0]:.3f}, {ns[1]:.3f}, {ns[2]:.3f} |")


def self_test():
    import h5py

    with tempfile.TemporaryDirectory() as tmp:
        dx = 5e-6
        (Path(tmp) / "scene.toml").write_text("[resolution]\ndx = 5.0e-6\n")
        xs = np.arange(0.0, 700e-6, dx)
        ys = np.arange(200e-6, 280e-6, dx)
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        lattice = np.stack([X.ravel(), Y.ravel()], axis=1)
        pos = lattice.copy()
        kind = np.zeros(len(pos), dtype=np.uint8)
        kind[pos[:, 0] >= 650e-6] = 1  # a solid block from x = 650 um
        # One pair in the post-face window: a particle moved to 0.2 dx from its neighbour.
        i = np.argmin(np.abs(pos[:, 0] - 30e-6) + np.abs(pos[:, 1] - 240e-6))
        pos[i, 0] += 0.8 * dx
        with h5py.File(Path(tmp) / "snapshots.h5", "w") as f:
            for k, t in enumerate([0.0, 1.0e-3]):
                g = f.create_group(f"step_{k:08d}")
                g.attrs["time"] = t
                g.create_dataset("position", data=pos if k else lattice)
                g.create_dataset("kind", data=kind)
        rows = {(round(t * 1e3, 3), name): (n, nf, ns) for t, name, n, nf, ns in
                spacing(tmp, [0.0, 1.0e-3])}
        n, nf, ns = rows[(0.0, "post face")]
        assert abs(nf[0] - 1.0) < 1e-9 and abs(nf[2] - 1.0) < 1e-9, nf
        n, nf, ns = rows[(1.0, "post face")]
        assert abs(nf[0] - 0.2) < 1e-9, nf
        assert abs(nf[2] - 1.0) < 1e-9, nf
        n_all, nf_all, ns_all = rows[(1.0, "all")]
        assert n_all == int((kind == 0).sum()), n_all
        # The nearest solid of the last fluid column (x = 645 um) is one spacing away.
        assert abs(ns_all[0] - 1.0) < 1e-9, ns_all
        try:
            spacing(tmp + "/missing", [0.0])
        except SystemExit as e:
            assert "cannot read" in str(e), e
        else:
            raise AssertionError("a missing scene.toml must fail")
    print("neighbour_spacing self-test: ok")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--times-ms", default="0.8,1.0")
    ap.add_argument("runs", nargs="*")
    a = ap.parse_args()
    if a.self_test:
        self_test()
        return
    if not a.runs:
        ap.error("give at least one RUN_DIR, or --self-test")
    try:
        times = [float(t) * 1e-3 for t in a.times_ms.split(",")]
    except ValueError:
        ap.error(f"--times-ms: not a comma-separated list of numbers: {a.times_ms!r}")
    for r in a.runs:
        report(r, times)


if __name__ == "__main__":
    sys.exit(main())
