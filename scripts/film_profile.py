#!/usr/bin/env python3
"""Wetting films left by the invading fingers of a drainage run, against the film law.

Usage: python3 scripts/film_profile.py RUN_DIR [RUN_DIR ...]   (needs numpy)
       python3 scripts/film_profile.py --self-test

For each run directory (a `pfsph run` output with `final.csv`, `scene.toml` and
`summary.json`), over the fluid particles of the porous region (the region the run's own
analysis rasterised), it takes those near a finger (within half that analysis's pore
size 2A/P of an invading particle; for a slit of width w, 2A/P = w) and bins them by their
distance to the nearest solid particle, less Δx/2 (the wall surface lies half a spacing
outside the outermost solid particle), in bins Δx wide. It prints, per bin, the fraction
that is invading fluid, and three numbers:

- t_half (µm): the lower edge of the first bin at least half invading: on a lattice, the
  distance from the wall to the first invading layer, the film thickness;
- fill: the invading fraction of all the fluid near the fingers;
- reach: the share of the porous region's fluid near the fingers (saturation = reach ×
  fill).

The run's own analysis measures the same on its raster at breakthrough (`films` in
summary.json, pfsph-analysis `observables::films`); this script does it on the particles
of the final state, an independent estimate. It also prints what the film law gives for
the defending fluid's capillary number Ca_w = μ_w v/σ, with v the mean pore velocity of
the run: Aussillous & Quéré (2000), t/r = 1.34 Ca_w^(2/3) / (1 + 3.35 Ca_w^(2/3))
(Bretherton's 1.34 Ca^(2/3) at small Ca, the Taylor 1961 plateau at large Ca), with r half
the nominal throat. The law is for a long bubble in a tube; here it is an
order-of-magnitude reference for a finger in a channel, not a prediction to a few per cent.
"""

import json
import sys
import tomllib
from pathlib import Path

import numpy as np


def aussillous_quere(ca):
    c = ca ** (2.0 / 3.0)
    return 1.34 * c / (1.0 + 3.35 * c)


def nearest(points, targets, chunk=2048):
    """Distance from every point to the nearest target (brute force, chunked)."""
    out = np.empty(len(points))
    for i in range(0, len(points), chunk):
        p = points[i : i + chunk]
        d2 = ((p[:, None, :] - targets[None, :, :]) ** 2).sum(axis=2)
        out[i : i + chunk] = np.sqrt(d2.min(axis=1))
    return out


def film_stats(xy, kind, phase, dx, near_distance, x_range):
    """Film profile of one configuration: particles at `xy` (n × 2, m), `kind` 0 fluid /
    1 solid, `phase` 1 for the invading fluid; the porous region is `x_range` (m); fluid
    within `near_distance` (m) of an invading particle counts.

    Returns (rows, t_half, fill, reach): rows (bin lower edge (m), count, invading fraction) for
    bins of width Δx of the distance to the wall surface, t_half the lower edge of the first
    bin at least half invading (the film thickness on a lattice), fill the invading fraction
    of all the fluid near the fingers, reach the share of the porous region's fluid that is
    near them (saturation = reach × fill)."""
    solid = kind == 1
    fluid = kind == 0
    porous = fluid & (xy[:, 0] >= x_range[0]) & (xy[:, 0] <= x_range[1])
    inv = porous & (phase == 1)
    if not inv.any():
        return [], float("nan"), float("nan"), 0.0
    near = porous & (nearest(xy, xy[inv]) <= near_distance)
    # Distance to the wall surface, which lies Δx/2 outside the outermost solid particle.
    d = nearest(xy[near], xy[solid]) - 0.5 * dx
    is_inv = (phase == 1)[near]
    rows = []
    t_half = float("nan")
    for k in range(int(np.ceil((d.max() + 1e-9 * dx) / dx))):
        sel = (d >= k * dx - 1e-9 * dx) & (d < (k + 1) * dx - 1e-9 * dx)
        if not sel.any():
            continue
        f = float(is_inv[sel].mean())
        rows.append((k * dx, int(sel.sum()), f))
        if np.isnan(t_half) and f >= 0.5:
            t_half = k * dx
    return rows, t_half, float(is_inv.mean()), float(near.sum() / porous.sum())


def profile(run):
    run = Path(run)
    scene = tomllib.loads((run / "scene.toml").read_text())
    summary = json.loads((run / "summary.json").read_text())
    dx = scene["resolution"]["dx"]
    throat = scene["geometry"]["medium"]["throat"]
    sigma = scene["interface"]["sigma"]
    fluids = {f["name"]: f for f in scene["fluid"]}
    mu_w = fluids[scene["interface"]["wetting"]]["viscosity"]
    m = fluids[scene["interface"]["nonwetting"]]["viscosity_ratio"]
    ca = summary["drainage"]["ca_measured"]
    a = np.genfromtxt(run / "final.csv", delimiter=",", names=True)
    xy = np.column_stack([a["x"], a["y"]])
    kind = a["kind"].astype(int)
    phase = a["phase"].astype(int)
    # The region and the "near" distance of the run's own analysis: the porous region it
    # rasterised and half its pore size 2A/P (`films` in summary.json uses the same).
    d = summary["drainage"]
    grid = (d.get("at_breakthrough") or d["at_end"])["grid"]
    x0 = grid["origin"][0]
    x_range = (x0, x0 + grid["nx"] * grid["cell_size"])
    near = 0.5 * grid["pore_size"]
    rows, t_half, fill, reach = film_stats(xy, kind, phase, dx, near, x_range)
    ca_w = ca / m
    law = aussillous_quere(ca_w) * 0.5 * throat
    return {
        "run": str(run),
        "dx_um": dx * 1e6,
        "ca": ca,
        "m": m,
        "ca_w": ca_w,
        "mu_w": mu_w,
        "sigma": sigma,
        "rows": rows,
        "t_half_um": t_half * 1e6,
        "fill": fill,
        "reach": reach,
        "law_um": law * 1e6,
        "law_fill_plane": 1.0 - 2.0 * law / throat,
    }


def self_test():
    """A plane channel 12 Δx wide between solid walls, the middle 6 rows invading: the film is
    3 Δx thick on each side, so t_half = 3 Δx, fill = 1 − t/r = 0.5 and reach = 1."""
    dx = 1e-6
    pts, kind, phase = [], [], []
    for i in range(40):
        x = (i + 0.5) * dx
        for k in range(12):
            pts.append((x, (k + 0.5) * dx))
            kind.append(0)
            phase.append(1 if 3 <= k <= 8 else 0)
        for j in range(4):
            for y in (-(j + 0.5) * dx, 12 * dx + (j + 0.5) * dx):
                pts.append((x, y))
                kind.append(1)
                phase.append(2)
    rows, t_half, fill, reach = film_stats(
        np.array(pts), np.array(kind), np.array(phase), dx, 6 * dx, (0.0, 40 * dx)
    )
    assert abs(t_half - 3 * dx) < 1e-12, (t_half, rows)
    assert abs(fill - 0.5) < 1e-12, fill
    assert abs(reach - 1.0) < 1e-12, reach
    assert [round(r[2], 12) for r in rows] == [0.0, 0.0, 0.0, 1.0, 1.0, 1.0], rows
    # The law: Bretherton at small Ca, the Taylor plateau at large Ca.
    assert abs(aussillous_quere(1e-3) - 0.0134 / 1.0335) < 1e-6
    assert abs(aussillous_quere(1e9) - 0.4) < 1e-4
    print("film_profile self-test: passed (t_half = 3 Δx, fill = 0.5 on a 12 Δx channel)")


def main(argv):
    if argv[1:] == ["--self-test"]:
        self_test()
        return 0
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    print(
        "run | Δx (µm) | Ca | M | Ca_w | t_half (µm) | fill | reach | law t (µm) | law fill (plane channel)"
    )
    for run in argv[1:]:
        try:
            p = profile(run)
        except (OSError, KeyError, ValueError) as e:
            print(f"{run}: cannot read the run: {e}", file=sys.stderr)
            return 1
        print(
            f"{p['run']} | {p['dx_um']:.2f} | {p['ca']:.4g} | {p['m']:.4g} | {p['ca_w']:.4g} | "
            f"{p['t_half_um']:.2f} | {p['fill']:.3f} | {p['reach']:.3f} | {p['law_um']:.2f} | {p['law_fill_plane']:.3f}"
        )
        for lo, n, f in p["rows"]:
            print(f"    d from {lo * 1e6:6.2f} µm  n = {n:5d}  invading {f:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
