#!/usr/bin/env python3
"""Roncone et al. 2016 Figs 10-11 from a timeline CSV (plugins/timeline): per taxel, the
stimulus distance D over time with the controller's speed shaded (top), and the taxel's
activation with the threshold line and the skin contacts of its part shaded (bottom).

usage: pps_timeline.py TIMELINE.csv OUT.png [--threshold 0.4] [--tmin S] [--tmax S]
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def spans(t, flags):
    """[start, end) intervals where flags is true."""
    out, start = [], None
    for i, f in enumerate(flags):
        if f and start is None:
            start = t[i]
        if not f and start is not None:
            out.append((start, t[i]))
            start = None
    if start is not None and t:
        out.append((start, t[-1]))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("data")
    ap.add_argument("out")
    ap.add_argument("--threshold", type=float, default=0.4)
    ap.add_argument("--tmin", type=float, default=-math.inf)
    ap.add_argument("--tmax", type=float, default=math.inf)
    a = ap.parse_args()
    need = ["t", "taxel", "distance_m", "activation", "part_contact", "controller_speed_mps"]
    rows = {}
    with open(a.data, newline="") as f:
        r = csv.DictReader(f)
        missing = [c for c in need if c not in (r.fieldnames or [])]
        if missing:
            sys.exit(f"{a.data}: missing columns {missing} (columns: {r.fieldnames})")
        for row in r:
            if a.tmin <= float(row["t"]) <= a.tmax:
                rows.setdefault(row["taxel"], []).append(row)
    if not rows:
        sys.exit(f"{a.data}: no rows")
    n = len(rows)
    fig, axes = plt.subplots(2, n, figsize=(5.5 * n, 6), squeeze=False, sharex="col")
    for k, (taxel, rs) in enumerate(rows.items()):
        t = [float(x["t"]) for x in rs]
        d = [float(x["distance_m"]) if x["distance_m"] != "" else math.nan for x in rs]
        act = [float(x["activation"]) for x in rs]
        speed = [float(x["controller_speed_mps"]) for x in rs]
        contact = [x["part_contact"] == "1" for x in rs]
        top, bottom = axes[0][k], axes[1][k]
        top.plot(t, d, color="tab:blue", lw=1.2, label="stimulus D")
        top.set_ylabel("distance D (m)")
        top.set_title(f"taxel {taxel}")
        twin = top.twinx()
        twin.fill_between(t, 0, speed, color="tab:orange", alpha=0.3, step="post", label="controller speed")
        twin.set_ylabel("controller speed (m/s)")
        twin.set_ylim(bottom=0)
        bottom.plot(t, act, color="tab:red", lw=1.2, label="activation")
        bottom.axhline(a.threshold, color="k", ls="--", lw=0.8, label=f"threshold {a.threshold:g}")
        for s, e in spans(t, contact):
            bottom.axvspan(s, e, color="tab:green", alpha=0.25, lw=0)
        bottom.set_ylim(-0.02, 1.02)
        bottom.set_ylabel("activation (green: skin contact)")
        bottom.set_xlabel("t (s)")
        bottom.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)


if __name__ == "__main__":
    main()
