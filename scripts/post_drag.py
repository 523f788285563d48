#!/usr/bin/env python3
"""The drag of the posts on the fluid in a flow through a micromodel, term by term.

Reads a run's `snapshots.h5` (docs/io.md) and `summary.json`, and sums, over every pair of a
non-solid particle f and a fixed solid particle s of the porous region, the force on f from s
that pfsph's momentum equation applies (crates/pfsph-core/src/physics/momentum.rs, number-
density form; Tartakovsky & Meakin 2005, Morris, Fox & Zhu 1997, Adami, Hu & Adams 2012):

    pressure   -(P_f/n_f^2 + P_s/n_0^2) F(r) (r_f - r_s)
               split into the uniform background's part, -p_b (1/n_f^2 + 1/n_0^2) F(r) (r_f - r_s),
               which vanishes when the fluid sits symmetrically around each post, and the rest;
    viscous    (2 mu_f) (v_f - v_s) / (n_f n_0) F(r), with the no-slip ghost velocity
               v_s = -sum_f v_f W / sum_f W (walls.velocity = "extrapolated");
    pair-wise  s_fs cos(3 pi r / 2h) (r_f - r_s)/r  (s_fs from the summary's pair table),

where F(r) = W'(r)/r of the quintic kernel with support h, n_f = rho_f/m and solid particles
take the rest number density n_0. Internal fluid-fluid forces cancel in the sum, so in a
steady flow the total is the force that holds the fluid against the pressure drop. It is
reported as a drag per cell in Pa: minus the x-force per unit depth over the channel width
times the number of cells along the flow, comparable with the permeability check's ΔP
(`validation[0]` of `summary.json`, over its windows' distance L) times the cell length
over L. Also reported: how many fluid particles sit within
1.5 Δx of a post on its upstream faces (the kernel-weighted mean direction from the solid
neighbours to the particle within 45° of minus the flow) against the downstream faces, per
snapshot.

  python3 scripts/post_drag.py RUN [RUN ...] [--from T] [--to T] [--porous A,B] [--width W]
                               [--cells N] [--background P] [--by-cell] [--by-face]
                               [--by-part] [--cell-series] [--profile BIN]
  python3 scripts/post_drag.py --self-test

--porous (m) bounds the posts counted (default 4e-5,3.6e-4: the quick tier's medium between
its manifolds), --width is the channel width (default 2.4e-4 m), --cells the cells along the
flow (default 4), --from the first snapshot time (default: the second half of the run), --to the last,
--background the background pressure p_b (default: the run's scene.toml, else the set-up's
notes in the summary); --by-cell adds a table of the drag in each cell split into the
uniform background's part and the rest, --by-face one of that part in each cell split by
the face of the posts the fluid sits on (upstream, downstream, side), --by-part tables of
that part and of the whole drag in each cell split by the solid it acts on (the full posts,
the bottom side wall with its half posts, the top one; connected solid particles, linked
within 1.5 Δx, make one part, and a part longer than half the porous range is a side
wall), at the first snapshot (t = 0, after the initial relaxation) and over the snapshots
analysed, with each full post's share, --cell-series the drag in each cell snapshot by
snapshot with its mean and standard deviation, --profile BIN the
fluid's count, mean n/n0, pressure and u_x in bins of BIN m along the flow (from x = 0 to
the outlet manifold's end). numpy and h5py; docs/validation.md, "The
resistance of the pair-wise-force fluid".
"""
import argparse
import json
import math
import os
import re
import sys

import numpy as np

CHUNK = 400


def quintic(h):
    """W(r) and F(r) = W'(r)/r of the quintic spline with support h in 2D."""
    alpha = 63.0 / (478.0 * math.pi * h * h)

    def w(r):
        q = 3.0 * r / h
        a, b, c = (np.clip(k - q, 0.0, None) for k in (3.0, 2.0, 1.0))
        return alpha * (a**5 - 6.0 * b**5 + 15.0 * c**5)

    def f(r):
        q = 3.0 * r / h
        a, b, c = (np.clip(k - q, 0.0, None) for k in (3.0, 2.0, 1.0))
        dw = -15.0 * alpha / h * (a**4 - 6.0 * b**4 + 15.0 * c**4)
        return np.where(r > 0.0, dw / np.where(r > 0.0, r, 1.0), 0.0)

    return w, f


def pair_forces(xf, vf, pf, nf, xs, ps, h, n0, mu, pb, s_fs, dx):
    """x-components of the force of the solids xs on the fluid xf, by term, and the counts
    of fluid particles near the posts' upstream and downstream faces."""
    w, f = quintic(h)
    # Ghost velocities of the solids (x only is needed), from every non-solid neighbour.
    num = np.zeros(len(xs))
    den = np.zeros(len(xs))
    for a in range(0, len(xf), CHUNK):
        d = xf[a:a + CHUNK, None, :] - xs[None, :, :]
        r = np.sqrt((d**2).sum(-1))
        wk = np.where(r < h, w(r), 0.0)
        num += (wk * vf[a:a + CHUNK, None, 0]).sum(0)
        den += wk.sum(0)
    vs = -num / np.where(den > 0.0, den, 1.0)
    out = dict(pressure=0.0, background=0.0, viscous=0.0, pairwise=0.0, up=0, down=0)
    per_solid = np.zeros(len(xs))  # x-force on the fluid from each solid particle, all terms
    # The uniform background's part of it, from the fluid on each face: up, down, side.
    per_solid_bg_face = np.zeros((3, len(xs)))
    k = 1.5 * math.pi / h
    for a in range(0, len(xf), CHUNK):
        sl = slice(a, a + CHUNK)
        d = xf[sl, None, :] - xs[None, :, :]  # r_f - r_s
        r = np.sqrt((d**2).sum(-1))
        inside = r < h
        fr = np.where(inside, f(r), 0.0)
        cf = 1.0 / nf[sl] ** 2
        pres = -((pf[sl] * cf)[:, None] + ps[None, :] / n0**2) * fr * d[..., 0]
        visc = 2.0 * mu * (vf[sl, None, 0] - vs[None, :]) / (nf[sl, None] * n0) * fr
        out["pressure"] += pres.sum()
        bg_pair = -(pb * (cf[:, None] + 1.0 / n0**2) * fr * d[..., 0])
        out["background"] += bg_pair.sum()
        out["viscous"] += visc.sum()
        per_solid += pres.sum(0) + visc.sum(0)
        if s_fs:
            shape = np.where(inside & (r > 0.0), np.cos(k * r), 0.0)
            pair = s_fs * shape * d[..., 0] / np.where(r > 0.0, r, 1.0)
            out["pairwise"] += pair.sum()
            per_solid += pair.sum(0)
        # The face a fluid particle sits on: the direction away from the solid, the
        # kernel-weighted mean of r_f - r_s (no tie between equidistant solids).
        wk = np.where(inside, w(r), 0.0)
        nvec = (wk[..., None] * d).sum(1)
        norm = np.sqrt((nvec**2).sum(-1))
        nx = nvec[:, 0] / np.where(norm > 0.0, norm, 1.0)
        face = np.where(nx < -math.sqrt(0.5), 0, np.where(nx > math.sqrt(0.5), 1, 2))
        near = r.min(1) < 1.5 * dx
        out["up"] += int((near & (face == 0)).sum())
        out["down"] += int((near & (face == 1)).sum())
        for side in range(3):
            per_solid_bg_face[side] += bg_pair[face == side].sum(0)
    out["per_solid"] = per_solid
    out["per_solid_bg_face"] = per_solid_bg_face
    out["per_solid_bg"] = per_solid_bg_face.sum(0)
    return out


def solid_parts(xs, dx):
    """Labels of the connected parts of the solid particles xs (two particles within 1.5 dx
    of each other are in one part), and the number of parts."""
    q = 0.5 * dx
    ij = np.round(xs / q).astype(int)
    cells = {}
    for n, k in enumerate(map(tuple, ij)):
        cells.setdefault(k, []).append(n)
    lab = np.full(len(xs), -1)
    parts = 0
    for seed in range(len(xs)):
        if lab[seed] >= 0:
            continue
        lab[seed] = parts
        stack = [seed]
        while stack:
            a = stack.pop()
            ia, ja = ij[a]
            for di in range(-3, 4):
                for dj in range(-3, 4):
                    for b in cells.get((ia + di, ja + dj), ()):
                        if lab[b] < 0 and ((xs[b] - xs[a]) ** 2).sum() <= (1.5 * dx) ** 2:
                            lab[b] = parts
                            stack.append(b)
        parts += 1
    return lab, parts


def part_of(xs, dx, porous, width):
    """Per solid particle: its category (0 a full post, 1 the bottom side wall with its half
    posts, 2 the top one) and its part's label."""
    lab, parts = solid_parts(xs, dx)
    cat = np.zeros(len(xs), int)
    for k in range(parts):
        m = lab == k
        if np.ptp(xs[m, 0]) > 0.5 * (porous[1] - porous[0]):
            cat[m] = 1 if xs[m, 1].mean() < 0.5 * width else 2
    return cat, lab


def background_of(run, setup, given):
    """The background pressure: --background, else the scene's first fluid's
    `background_pressure`, else the one the set-up derived (its notes)."""
    if given is not None:
        return given
    import tomllib

    try:
        scene = tomllib.load(open(f"{run}/scene.toml", "rb"))
        pb = scene.get("fluid", [{}])[0].get("background_pressure")
        if pb is not None:
            return float(pb)
    except OSError:
        pass
    for note in setup.get("notes", []):
        m = re.search(r"background pressure ([0-9.eE+-]+) Pa", note)
        if m:
            return float(m.group(1))
    sys.exit(f"post_drag.py: {run}: neither the scene nor the summary's notes state a background pressure: give --background")


def analyse(run, start, porous, width, cells, background, profile=None, by_part=False, stop=None,
            series=False):
    import h5py

    for needed in ("summary.json", "snapshots.h5"):
        if not os.path.isfile(f"{run}/{needed}"):
            sys.exit(f"post_drag.py: {run}: no {needed} (give the output folder of a `pfsph run`)")
    summary = json.load(open(f"{run}/summary.json"))
    setup = summary["setup"]
    h, dx, n0 = setup["h"], setup["dx"], setup["rest_number_density"]
    water = setup["phases"][0]
    mass, mu = water["particle_mass"], water["viscosity"]
    pb = background_of(run, setup, background)
    solid = next(i for i, p in enumerate(setup["phases"]) if p["density"] is None)
    s_fs = setup["pairwise"][0][solid] if setup.get("pairwise") else 0.0
    f = h5py.File(f"{run}/snapshots.h5", "r")
    steps = sorted((g for g in f if g.startswith("step_")), key=lambda g: f[g].attrs["time"])
    end = f[steps[-1]].attrs["time"]
    start = 0.5 * end if start is None else start
    rows = []
    parts = {}  # --by-part: per solid id, its category and part (from the first one analysed)
    first = None  # --by-part: the first snapshot's background part and all terms, by category and cell
    part_rows = []  # --by-part: per snapshot analysed, the same and each full post's
    times = []  # the snapshots analysed
    if profile:  # bins along the flow: fluid count, sum of n/n0, of p, of u_x
        edges = np.arange(0.0, porous[1] + porous[0] + 0.5 * profile, profile)
        prof = np.zeros((4, len(edges) - 1))

    def forces_of(g):
        """One snapshot's fields, its fixed solids s of the porous region (the buffers'
        support layers move), its non-solids fl, the solids' forces and their cells."""
        x, v = g["position"][()], g["velocity"][()]
        p, rho, kind = g["pressure"][()], g["density"][()], g["kind"][()]
        s = (kind == 1) & (np.abs(v).max(1) == 0.0) & (x[:, 0] > porous[0]) & (x[:, 0] < porous[1])
        fl = kind != 1
        row = pair_forces(x[fl], v[fl], p[fl], rho[fl] / mass, x[s], p[s], h, n0, mu, pb, s_fs, dx)
        cell = np.floor((x[s, 0] - porous[0]) / ((porous[1] - porous[0]) / cells)).astype(int)
        return x, v, p, rho, s, fl, row, np.clip(cell, 0, cells - 1)

    for name in steps:
        g = f[name]
        if g.attrs["time"] < start or (stop is not None and g.attrs["time"] > stop):
            continue
        x, v, p, rho, s, fl, row, cell = forces_of(g)
        if profile:
            b = np.digitize(x[fl, 0], edges) - 1
            ok = (b >= 0) & (b < len(edges) - 1)
            for q, wts in enumerate((None, rho[fl] / mass / n0, p[fl], v[fl, 0])):
                prof[q] += np.bincount(b[ok], weights=None if wts is None else wts[ok], minlength=len(edges) - 1)
        if by_part:
            vals = np.array([row["per_solid_bg"], row["per_solid"]])
            tab, posts, parts = by_parts(g, s, vals, cell, cells, parts, dx, porous, width)
            part_rows.append((tab, posts))
        row["cells"] = np.bincount(cell, weights=row.pop("per_solid"), minlength=cells)
        times.append(float(g.attrs["time"]))
        del row["per_solid_bg"]  # the faces' sum: the cells' background part is by_face's
        row["cells_bg_face"] = np.array(
            [np.bincount(cell, weights=w, minlength=cells) for w in row.pop("per_solid_bg_face")]
        )
        rows.append(row)
    if not rows:
        sys.exit(f"post_drag.py: {run}: no snapshot at or after t = {start} s")
    if by_part:
        g = f[steps[0]]
        t0 = float(g.attrs["time"])
        if times[0] == t0:  # the first snapshot was analysed: its table is already there
            first = part_rows[0][0]
        else:
            _, _, _, _, s, _, r0, cell = forces_of(g)
            vals = np.array([r0["per_solid_bg"], r0["per_solid"]])
            first, _, parts = by_parts(g, s, vals, cell, cells, parts, dx, porous, width)
        first = (t0, first * -1.0 / width)
    per_cell = -1.0 / (width * cells)
    mean = {k: float(np.mean([r[k] for r in rows])) for k in rows[0] if not k.startswith("cells")}
    by_cell = np.mean([r["cells"] for r in rows], axis=0) * -1.0 / width
    if series:
        per = np.array([r["cells"] for r in rows]) * -1.0 / width
        print(f"\n{run}: the drag in each cell (Pa), all terms, snapshot by snapshot")
        print("| t (ms) | " + " | ".join(f"cell {c + 1}" for c in range(cells)) + " |")
        print("|---|" + "---|" * cells)
        for t, r in zip(times, per):
            print(f"| {t * 1e3:.2f} | " + " | ".join(f"{v:.1f}" for v in r) + " |")
        print("| mean | " + " | ".join(f"{v:.1f}" for v in per.mean(0)) + " |")
        print("| standard deviation | " + " | ".join(f"{v:.1f}" for v in per.std(0)) + " |\n")
    by_face = np.mean([r["cells_bg_face"] for r in rows], axis=0) * -1.0 / width
    by_cell_bg = by_face.sum(0)
    total = np.array([r["pressure"] + r["viscous"] + r["pairwise"] for r in rows]) * per_cell
    # The check's ΔP is over L, between windows one period inside each end of the medium:
    # one cell of the quick tier's 4, more in a longer medium. Per cell: ΔP times cell / L.
    dp = "–"
    for entry in summary.get("validation", []):
        m = re.search(r"^permeability: .* over L = ([0-9.eE+-]+) m, ΔP = ([0-9.eE+-]+) Pa", entry["name"])
        if m:
            dp = f"{float(m.group(2)) * (porous[1] - porous[0]) / cells / float(m.group(1)):.2f}"
            break
    pairwise = f"{mean['pairwise'] * per_cell:.2f}" if s_fs else "–"
    print(
        f"| {run} | {pb:.0f} | {len(rows)} | {dp} | {mean['pressure'] * per_cell:.2f} "
        f"({mean['background'] * per_cell:.2f} + {(mean['pressure'] - mean['background']) * per_cell:.2f}) "
        f"| {mean['viscous'] * per_cell:.2f} | {pairwise} "
        f"| {total.mean():.2f} ± {total.std():.2f} | {' / '.join(f'{c:.2f}' for c in by_cell)} "
        f"| {mean['up']:.1f} / {mean['down']:.1f} |"
    )
    if profile:
        print(f"\n{run}: the fluid along the flow, mean over {len(rows)} snapshots")
        print("| x (µm) | fluid particles | n/n0 | p (Pa) | u_x (mm/s) |")
        print("|---|---|---|---|---|")
        for i in range(len(edges) - 1):
            c = prof[0, i]
            if c > 0:
                print(f"| {edges[i] * 1e6:.0f}–{edges[i + 1] * 1e6:.0f} | {c / len(rows):.1f} | "
                      f"{prof[1, i] / c:.5f} | {prof[2, i] / c:.2f} | {prof[3, i] / c * 1e3:.3f} |")
        print()
    part = None
    if by_part:
        one = part_rows[0][1]
        posts = {k: np.mean([r[1][k][2] for r in part_rows], axis=0) * -1.0 / width for k in one}
        part = dict(
            first=first,
            window=np.mean([r[0] for r in part_rows], axis=0) * -1.0 / width,
            posts=[(*one[k][:2], posts[k]) for k in sorted(one, key=lambda k: one[k][0])],
        )
    return run, by_cell_bg, by_cell - by_cell_bg, by_face, part


def by_parts(g, s, vals, cell, cells, parts, dx, porous, width):
    """Per-solid values vals (rows: the background's part, all terms) of the solids s of
    snapshot g summed by category (full posts, bottom wall, top wall) and cell, and by full
    post (its centre, its particles' x-extent + dx, and its sums); the parts are found once
    and followed by particle id."""
    ids = g["id"][()][s]
    xs = g["position"][()][s]
    if not parts:
        cat, lab = part_of(xs, dx, porous, width)
        parts = {int(i): (int(c), int(k)) for i, c, k in zip(ids, cat, lab)}
    cat = np.array([parts[int(i)][0] for i in ids])
    lab = np.array([parts[int(i)][1] for i in ids])
    table = np.array([[np.bincount(cell[cat == c], weights=v[cat == c], minlength=cells) for c in range(3)]
                      for v in vals])
    posts = {}
    for k in np.unique(lab[cat == 0]):
        m = lab == k
        centre = xs[m].mean(0)
        posts[int(k)] = (tuple(centre), float(np.ptp(xs[m, 0]) + dx), vals[:, m].sum(1))
    return table, posts, parts


def self_test():
    """A lattice of fluid around a lattice post: a uniform pressure gives no force, a
    linear one P = P0 - G x the post's share of it, -G A (A its area: the continuum's
    -∫_post ∇P dA), and fluid moving at a uniform velocity is held back by the no-slip
    post, by a force that doubles with the velocity."""
    dx, h = 5e-6, 2e-5
    n0 = 1.0 / dx**2
    ij = np.array([(i, j) for i in range(-30, 31) for j in range(-30, 31)], float)
    x = ij * dx
    rad = 6.2 * dx
    in_post = np.hypot(x[:, 0], x[:, 1]) < rad
    # Keep the fluid within 20 dx of the centre, so every post particle sees a full support.
    xf = x[~in_post & (np.abs(x).max(1) < 20.0 * dx)]
    xs = x[in_post]
    area = len(xs) * dx**2
    zero = np.zeros((len(xf), 2))
    nf = np.full(len(xf), n0)
    p0, g = 1.0e4, 2.0e6
    u = pair_forces(xf, zero, np.full(len(xf), p0), nf, xs, np.full(len(xs), p0), h, n0, 1e-3, p0, 0.0, dx)
    assert abs(u["pressure"]) < 1e-9 * p0 * dx, u
    assert abs(u["background"]) < 1e-9 * p0 * dx, u
    assert u["up"] == u["down"] > 0, u
    lin = pair_forces(
        xf, zero, p0 - g * xf[:, 0], nf, xs, p0 - g * xs[:, 0], h, n0, 1e-3, p0, 0.0, dx
    )
    ratio = lin["pressure"] / (-g * area)
    assert abs(lin["per_solid"].sum() - lin["pressure"] - lin["viscous"]) < 1e-12 * abs(lin["pressure"]), lin
    assert abs(lin["per_solid_bg"].sum() - lin["background"]) < 1e-9 * p0 * dx, lin
    # Fluid on the upstream side only: the background pushes it back, and the split by
    # solid particle (as binned into cells) and by face keeps every part of it.
    half = xf[:, 0] < 0.0
    one = pair_forces(xf[half], zero[half], np.full(half.sum(), p0), nf[half], xs,
                      np.full(len(xs), p0), h, n0, 1e-3, p0, 0.0, dx)
    assert one["background"] < -1e-3 * p0 * dx, one
    assert abs(one["per_solid_bg"].sum() - one["background"]) < 1e-12 * abs(one["background"]), one
    two = np.bincount((xs[:, 0] > 0.0).astype(int), weights=one["per_solid_bg"], minlength=2)
    assert abs(two.sum() - one["background"]) < 1e-12 * abs(one["background"]) and two[0] < 0.0, two
    assert abs(one["per_solid_bg_face"].sum() - one["background"]) < 1e-12 * abs(one["background"]), one
    # The faces split the background's part without loss; on a symmetric post the fluid
    # upstream is pushed back (-x), the fluid downstream forwards, by as much to 1 % (the
    # lattice's particles at exactly 45 degrees fall to one side or the other by rounding).
    faces = u["per_solid_bg_face"].sum(1)
    assert abs(faces.sum() - u["background"]) < 1e-9 * p0 * dx, faces
    assert faces[0] < 0.0 < faces[1] and abs(faces[0] + faces[1]) < 1e-2 * faces[1], faces
    assert abs(ratio - 1.0) < 0.02, ratio
    # The background's part of a linear field is still zero: the arrangement is symmetric.
    assert abs(lin["background"]) < 1e-9 * p0 * dx, lin
    u1 = np.tile([1e-3, 0.0], (len(xf), 1))
    v1 = pair_forces(xf, u1, np.full(len(xf), p0), nf, xs, np.full(len(xs), p0), h, n0, 1e-3, p0, 0.0, dx)
    v2 = pair_forces(xf, 2.0 * u1, np.full(len(xf), p0), nf, xs, np.full(len(xs), p0), h, n0, 1e-3, p0, 0.0, dx)
    assert v1["viscous"] < 0.0 and abs(v2["viscous"] / v1["viscous"] - 2.0) < 1e-12, (v1, v2)
    # Solid parts: a long strip (a side wall, with a half disc on it) and two discs, one
    # 3 dx from the strip's half disc (apart: the link is 1.5 dx) and one 1 dx away (joined).
    grid = np.array([(i, j) for i in range(0, 81) for j in range(-2, 40)], float) * dx
    strip = grid[:, 1] <= 0.0
    half = np.hypot(grid[:, 0] - 20 * dx, grid[:, 1]) <= 6.0 * dx
    disc = np.hypot(grid[:, 0] - 60 * dx, grid[:, 1] - 20 * dx) <= 5.0 * dx
    near = np.hypot(grid[:, 0] - 20 * dx, grid[:, 1] - 12 * dx) <= 5.2 * dx
    far = np.hypot(grid[:, 0] - 20 * dx, grid[:, 1] - 15.0 * dx) <= 5.0 * dx
    for other, parts_expected in ((far, 3), (near, 2)):
        xs2 = grid[strip | half | disc | other]
        lab, nparts = solid_parts(xs2, dx)
        assert nparts == parts_expected, (nparts, parts_expected)
        cat, _ = part_of(xs2, dx, (0.0, 80 * dx), 40 * dx)
        on_strip = xs2[:, 1] <= 0.0
        assert (cat[on_strip] == 1).all() and (cat[np.hypot(xs2[:, 0] - 60 * dx, xs2[:, 1] - 20 * dx) <= 5 * dx] == 0).all(), cat
    # The whole reading on a synthetic run folder: two snapshots of the lattice post in a
    # uniform pressure. The face counts are per snapshot (they were once divided by the
    # number of snapshots again), and the parts' background sums are the cells'.
    import contextlib
    import io
    import tempfile

    import h5py

    shift = np.array([40.0 * dx, 40.0 * dx])
    keep = np.abs(x).max(1) < 20.0 * dx
    pos = x[keep] + shift
    kind = np.where(in_post[keep], 1, 0).astype(np.uint8)
    fluid = kind == 0
    mass = 1e-9
    with tempfile.TemporaryDirectory() as tmp:
        setup = dict(h=h, dx=dx, rest_number_density=n0,
                     phases=[dict(particle_mass=mass, viscosity=1e-3, density=1000.0),
                             dict(particle_mass=mass, viscosity=None, density=None)])
        json.dump(dict(setup=setup, validation=[]), open(f"{tmp}/summary.json", "w"))
        with h5py.File(f"{tmp}/snapshots.h5", "w") as h5:
            for k, t in enumerate((0.0, 1e-3)):
                grp = h5.create_group(f"step_{k:08d}")
                grp.attrs["time"] = t
                grp["position"] = pos
                grp["velocity"] = np.zeros_like(pos)
                grp["pressure"] = np.full(len(pos), p0)
                grp["density"] = np.where(fluid, mass * n0, 0.0)
                grp["kind"] = kind
                grp["id"] = np.arange(len(pos))
        porous = (pos[:, 0].min() - dx, pos[:, 0].max() + dx)
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            _, bg_cells, _, _, part = analyse(tmp, 0.0, porous, 20 * dx, 2, p0, by_part=True, series=True)
        row = next(line for line in out.getvalue().splitlines() if line.startswith(f"| {tmp} |"))
        up, down = (float(v) for v in row.rstrip(" |").split("|")[-1].split("/"))
        assert (up, down) == (u["up"], u["down"]), (row, u["up"], u["down"])
        assert abs(part["window"][0].sum(0) - bg_cells).max() <= 1e-9 * p0, (part, bg_cells)
        assert (part["window"][0][1:] == 0.0).all() and len(part["posts"]) == 1, part
        assert "| standard deviation |" in out.getvalue(), out.getvalue()
    print(f"post_drag.py --self-test: uniform pressure force {u['pressure']:.1e} N/m, "
          f"linear field {ratio:.4f} of -G A; ok")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="*")
    ap.add_argument("--from", dest="start", type=float)
    ap.add_argument("--to", dest="stop", type=float, help="the last snapshot time analysed (default: the run's end)")
    ap.add_argument("--porous", default="4e-5,3.6e-4")
    ap.add_argument("--width", type=float, default=2.4e-4)
    ap.add_argument("--cells", type=int, default=4)
    ap.add_argument("--background", type=float)
    ap.add_argument("--by-cell", action="store_true",
                    help="also print the drag in each cell split into the uniform background's part and the rest")
    ap.add_argument("--by-face", action="store_true",
                    help="also print each cell's background part split by the face the fluid sits on")
    ap.add_argument("--cell-series", action="store_true",
                    help="also print each snapshot's drag in each cell, with their mean and standard deviation")
    ap.add_argument("--by-part", action="store_true",
                    help="also print each cell's background part split into the full posts and each side wall, at t = 0 and over the window")
    ap.add_argument("--profile", type=float, metavar="BIN",
                    help="also print the fluid's count, n/n0, pressure and u_x in bins of BIN m along the flow")
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        self_test()
        return
    if not a.runs:
        ap.error("give a run folder, or --self-test")
    porous = tuple(float(v) for v in a.porous.split(","))
    print("| run | p_b (Pa) | snapshots | ΔP per cell (check) | pressure drag (background + rest) | viscous | pair-wise | total drag per cell (Pa) | drag in each cell along the flow (Pa) | fluid at upstream / downstream faces |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    split = [analyse(run, a.start, porous, a.width, a.cells, a.background, a.profile, a.by_part, a.stop,
                     a.cell_series) for run in a.runs]
    if a.by_cell:
        print()
        print("| run | uniform background's part of the drag, each cell (Pa) | the rest (pressure, viscous, pair-wise), each cell (Pa) |")
        print("|---|---|---|")
        for run, bg, rest, _, _ in split:
            print(f"| {run} | {' / '.join(f'{c:.2f}' for c in bg)} | {' / '.join(f'{c:.2f}' for c in rest)} |")
    if a.by_face:
        print()
        print("| run | cell | background's part from the fluid on the posts' upstream / downstream / side faces (Pa) | sum (Pa) |")
        print("|---|---|---|---|")
        for run, _, _, face, _ in split:
            for c in range(face.shape[1]):
                print(f"| {run} | {c + 1} | {' / '.join(f'{v:.1f}' for v in face[:, c])} | {face[:, c].sum():.2f} |")
    if a.by_part:
        print()
        for q, what in enumerate(("the uniform background's part of the drag", "the drag, all terms")):
            print(f"| run | snapshots | {what}: full posts, each cell (Pa) | bottom side wall, each cell (Pa) | top side wall, each cell (Pa) | all (Pa) |")
            print("|---|---|---|---|---|---|")
            for run, _, _, _, part in split:
                t0, first = part["first"]
                for label, tab in ((f"t = {t0:g} s", first[q]), ("analysed", part["window"][q])):
                    cols = " | ".join(" / ".join(f"{v:.2f}" for v in tab[c]) for c in range(3))
                    print(f"| {run} | {label} | {cols} | {' / '.join(f'{v:.2f}' for v in tab.sum(0))} |")
            print()
        print("| run | full post at (x, y) (µm) | its particles' x-extent + Δx (µm) | background's part, analysed (Pa) | all terms, analysed (Pa) |")
        print("|---|---|---|---|---|")
        for run, _, _, _, part in split:
            for (cx, cy), d, v in part["posts"]:
                print(f"| {run} | ({cx * 1e6:.1f}, {cy * 1e6:.1f}) | {d * 1e6:.0f} | {v[0]:.2f} | {v[1]:.2f} |")


if __name__ == "__main__":
    main()
