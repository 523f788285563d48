#!/usr/bin/env python3
"""Time-averaged profiles across a layered scene at rest (docs/validation.md, issue 8).

Usage: python3 scripts/slab_profile.py [--from-ms T] [--edges-um E0,E1,...] RUN_DIR [...]
       python3 scripts/slab_profile.py --self-test
       (needs numpy and h5py; RUN_DIR is a `pfsph run --out` folder holding snapshots.h5
       and scene.toml)

For every snapshot at t >= T (default 1 ms) it bins the fluid particles (kind 0) by x into
the bins whose edges are given in micrometres (default 0,20,40,60,75,85,100: the oil slab,
its last 10 um before the interface at 85 um and the water film of the film scenes in
docs/figures/drainage_full_kappa-4/inlet/), and prints per bin, averaged over those
snapshots:

- n: the number of particles in the bin;
- rho/rho0 - 1: the mean density deviation (rho0 = 1000 kg/m^3 unless --rho0 is given);
- p mean: the mean equation-of-state pressure (Pa; the background pressure included);
- p min: the lowest particle pressure in the bin.

Per run it also prints the spread of the particle count over columns one spacing wide
(min-max over the columns of the last snapshot): on the initial lattice every column holds
the same number, so a spread measures how far the particles have rearranged.
"""

import argparse
import sys
import tempfile
import tomllib
from pathlib import Path

import numpy as np


def profile(run_dir, from_s, edges, rho0):
    import h5py

    with h5py.File(Path(run_dir) / "snapshots.h5", "r") as f:
        groups = [g for g in f if g.startswith("step_")]
        groups.sort(key=lambda g: f[g].attrs["time"])
        chosen = [g for g in groups if f[g].attrs["time"] >= from_s]
        if not chosen:
            raise SystemExit(f"{run_dir}: no snapshot at t >= {from_s} s")
        nb = len(edges) - 1
        acc = np.zeros((nb, 4))
        for g in chosen:
            grp = f[g]
            fluid = grp["kind"][:] == 0
            x = grp["position"][:, 0][fluid]
            rho = grp["density"][:][fluid]
            p = grp["pressure"][:][fluid]
            idx = np.digitize(x, edges) - 1
            for b in range(nb):
                sel = idx == b
                if not sel.any():
                    raise SystemExit(f"{run_dir}, {g}: no fluid particle in bin {b}")
                acc[b] += [sel.sum(), rho[sel].mean() / rho0 - 1.0, p[sel].mean(), p[sel].min()]
        acc /= len(chosen)
        last = f[chosen[-1]]
        fluid = last["kind"][:] == 0
        x = last["position"][:, 0][fluid]
    scene = Path(run_dir) / "scene.toml"
    try:
        dx = float(tomllib.loads(scene.read_text())["resolution"]["dx"])
    except (OSError, KeyError, ValueError, tomllib.TOMLDecodeError) as e:
        raise SystemExit(f"{scene}: cannot read [resolution] dx ({e})")
    columns = np.arange(edges[0], edges[-1] + 0.5 * dx, dx)
    counts = np.histogram(x, bins=columns)[0]
    return len(chosen), acc, (int(counts.min()), int(counts.max()))


def report(run_dir, from_s, edges, rho0):
    n, acc, (cmin, cmax) = profile(run_dir, from_s, edges, rho0)
    print(f"{run_dir}: {n} snapshots at t >= {from_s * 1e3:g} ms; "
          f"particles per column one spacing wide (last snapshot): {cmin}-{cmax}")
    print("| x (um) | n | rho/rho0 - 1 | p mean (Pa) | p min (Pa) |")
    print("|---|---|---|---|---|")
    for b in range(len(edges) - 1):
        c, d, pm, pn = acc[b]
        print(f"| {edges[b] * 1e6:.0f}-{edges[b + 1] * 1e6:.0f} | {c:.1f} | {d:+.4f} | "
              f"{pm:.0f} | {pn:.0f} |")


def self_test():
    import h5py

    with tempfile.TemporaryDirectory() as tmp:
        dx = 5e-6
        xs = np.arange(dx / 2, 1e-4, dx)
        ys = np.arange(dx / 2, 2e-5, dx)
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        pos = np.stack([X.ravel(), Y.ravel()], axis=1)
        n = len(pos)
        (Path(tmp) / "scene.toml").write_text("[resolution]\ndx = 5.0e-6\n")
        with h5py.File(Path(tmp) / "snapshots.h5", "w") as f:
            for k, t in enumerate([0.5e-3, 1.0e-3, 1.5e-3]):
                g = f.create_group(f"step_{k:08d}")
                g.attrs["time"] = t
                g.create_dataset("position", data=pos)
                # Pressure 1000 x[um] Pa plus 100 Pa per snapshot index; density 1 % high.
                g.create_dataset("pressure", data=1000.0 * pos[:, 0] * 1e6 + 100.0 * k)
                g.create_dataset("density", data=np.full(n, 1010.0))
                kind = np.zeros(n, dtype=np.uint8)
                kind[0] = 1  # a solid particle at x = 2.5 um, p 2500 Pa: must be left out
                g.create_dataset("kind", data=kind)
        edges = np.array([0.0, 50e-6, 100e-6])
        count, acc, (cmin, cmax) = profile(tmp, 1.0e-3, edges, 1000.0)
        assert count == 2, count
        # Bin 0: columns at 2.5..47.5 um (10 columns x 4 rows, one solid left out).
        assert abs(acc[0, 0] - 39.0) < 1e-9, acc[0, 0]
        assert abs(acc[0, 1] - 0.01) < 1e-12, acc[0, 1]
        mean0 = (1000.0 * (np.mean(xs[:10]) * 40 - xs[0]) / 39.0) * 1e6 + 150.0
        assert abs(acc[0, 2] - mean0) < 1e-6, (acc[0, 2], mean0)
        assert abs(acc[0, 3] - (1000.0 * xs[0] * 1e6 + 150.0)) < 1e-6, acc[0, 3]
        assert abs(acc[1, 2] - (1000.0 * np.mean(xs[10:]) * 1e6 + 150.0)) < 1e-6
        assert (cmin, cmax) == (3, 4), (cmin, cmax)
        try:
            profile(tmp, 2.0e-3, edges, 1000.0)
        except SystemExit as e:
            assert "no snapshot" in str(e), e
        else:
            raise AssertionError("a start after the last snapshot must fail")
    print("slab_profile self-test: ok")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--from-ms", type=float, default=1.0)
    ap.add_argument("--edges-um", default="0,20,40,60,75,85,100")
    ap.add_argument("--rho0", type=float, default=1000.0)
    ap.add_argument("runs", nargs="*")
    a = ap.parse_args()
    if a.self_test:
        self_test()
        return
    if not a.runs:
        ap.error("give at least one RUN_DIR, or --self-test")
    try:
        edges = np.array([float(e) * 1e-6 for e in a.edges_um.split(",")])
    except ValueError:
        ap.error(f"--edges-um: not a comma-separated list of numbers: {a.edges_um!r}")
    if len(edges) < 2 or np.any(np.diff(edges) <= 0):
        ap.error(f"--edges-um: need at least two increasing edges, got {a.edges_um!r}")
    for r in a.runs:
        report(r, a.from_ms * 1e-3, edges, a.rho0)


if __name__ == "__main__":
    sys.exit(main())
