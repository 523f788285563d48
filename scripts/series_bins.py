#!/usr/bin/env python3
"""Side-by-side binned maxima of runs' `series.csv` (docs/validation.md, issue 8).

For each run, the time axis is cut into bins of `--width-ms` milliseconds (bin k holds the
rows whose time rounds to k × width), and each bin reports the largest `max_speed [m/s]`,
the largest `max_density_deviation [1]` and the last `saturation_phase1 [1]` in it. Runs
are printed in columns, one row per bin; a run that ended earlier shows `-`.

    python3 scripts/series_bins.py [--width-ms W] [--until-ms T] LABEL=path/series.csv ...
    python3 scripts/series_bins.py --self-test

Only the standard library is used.
"""

import csv
import sys

SPEED = "max_speed [m/s]"
DENSITY = "max_density_deviation [1]"
SATURATION = "saturation_phase1 [1]"
TIME = "time [s]"


def bins(rows, width_ms):
    """{bin: [max speed, max density deviation, last saturation]} of `rows` (dicts)."""
    out = {}
    for r in rows:
        t = float(r[TIME]) * 1e3
        k = round(t / width_ms)
        b = out.setdefault(k, [0.0, 0.0, 0.0])
        b[0] = max(b[0], float(r[SPEED]))
        b[1] = max(b[1], float(r[DENSITY]))
        b[2] = float(r[SATURATION])
    return out


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for key in (TIME, SPEED, DENSITY, SATURATION):
        if rows and key not in rows[0]:
            raise SystemExit(f"series_bins: {path} has no column `{key}`")
    return rows


def table(runs, width_ms, until_ms=None):
    """The lines of the side-by-side table of `runs` [(label, rows)]."""
    binned = [(label, bins(rows, width_ms)) for label, rows in runs]
    keys = sorted(set().union(*(b.keys() for _, b in binned)))
    if until_ms is not None:
        keys = [k for k in keys if k * width_ms <= until_ms + 1e-12]
    head = "t (ms)  " + " | ".join(f"{label}: v_max (m/s) dev sat" for label, _ in binned)
    lines = [head]
    for k in keys:
        cells = []
        for _, b in binned:
            if k in b:
                v, d, s = b[k]
                cells.append(f"{v:.3f} {d:.4f} {s:.4f}")
            else:
                cells.append("-")
        lines.append(f"{k * width_ms:6.3f}  " + " | ".join(cells))
    return lines


def self_test():
    rows = [
        {TIME: "0.0", SPEED: "0.1", DENSITY: "0.01", SATURATION: "0.0"},
        {TIME: "0.00002", SPEED: "0.3", DENSITY: "0.02", SATURATION: "0.0"},
        {TIME: "0.00005", SPEED: "0.2", DENSITY: "0.05", SATURATION: "0.01"},
        {TIME: "0.00011", SPEED: "1.5", DENSITY: "0.10", SATURATION: "0.02"},
    ]
    b = bins(rows, 0.05)
    # 0 and 0.02 ms round to bin 0; 0.05 ms to bin 1; 0.11 ms to bin 2.
    assert b == {0: [0.3, 0.02, 0.0], 1: [0.2, 0.05, 0.01], 2: [1.5, 0.10, 0.02]}, b
    lines = table([("a", rows), ("b", rows[:2])], 0.05)
    assert lines[1] == " 0.000  0.300 0.0200 0.0000 | 0.300 0.0200 0.0000", lines[1]
    assert lines[3].endswith("| -"), lines[3]
    assert len(table([("a", rows)], 0.05, until_ms=0.05)) == 3
    print("series_bins: self-test passed")


def main(argv):
    if argv == ["--self-test"]:
        self_test()
        return
    width, until, runs = 0.05, None, []
    it = iter(argv)
    for a in it:
        if a == "--width-ms":
            width = float(next(it))
            if not width > 0:
                raise SystemExit("series_bins: --width-ms must be positive")
        elif a == "--until-ms":
            until = float(next(it))
        elif "=" in a:
            label, path = a.split("=", 1)
            runs.append((label, read(path)))
        else:
            raise SystemExit(f"series_bins: `{a}`: expected LABEL=path/series.csv")
    if not runs:
        raise SystemExit(__doc__)
    print("\n".join(table(runs, width, until)))


if __name__ == "__main__":
    main(sys.argv[1:])
