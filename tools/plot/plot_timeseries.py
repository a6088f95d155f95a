#!/usr/bin/env python3
"""Line plot of CSV columns over time, one line per group: periskin's generic time-series
plot (used by plugins in their finish phase).

usage: plot_timeseries.py DATA.csv OUT.png --x t --y z [--y z2 ...] [--group name]
                          [--title TEXT] [--xlabel TEXT] [--ylabel TEXT] [--hline Y]
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("data")
    ap.add_argument("out")
    ap.add_argument("--x", required=True)
    ap.add_argument("--y", action="append", required=True)
    ap.add_argument("--group")
    ap.add_argument("--title", default="")
    ap.add_argument("--xlabel")
    ap.add_argument("--ylabel")
    ap.add_argument("--hline", type=float, action="append", default=[])
    a = ap.parse_args()

    series = {}
    with open(a.data, newline="") as f:
        reader = csv.DictReader(f)
        for col in [a.x] + a.y + ([a.group] if a.group else []):
            if col not in (reader.fieldnames or []):
                sys.exit(f"{a.data}: no column '{col}' (columns: {reader.fieldnames})")
        for row in reader:
            g = row[a.group] if a.group else ""
            for y in a.y:
                if row[y] == "":
                    continue
                key = (g + " " + y).strip() if len(a.y) > 1 else g
                xs, ys = series.setdefault(key, ([], []))
                xs.append(float(row[a.x]))
                ys.append(float(row[y]))

    fig, ax = plt.subplots(figsize=(8, 4.5), dpi=100)
    for key, (xs, ys) in series.items():
        ax.plot(xs, ys, label=key or None, linewidth=1.2)
    for y in a.hline:
        ax.axhline(y, color="k", linestyle="--", linewidth=0.8)
    ax.set_xlabel(a.xlabel or a.x)
    ax.set_ylabel(a.ylabel or ", ".join(a.y))
    ax.set_title(a.title)
    ax.grid(True, alpha=0.3)
    if 1 < len(series) <= 12:
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(a.out)


if __name__ == "__main__":
    main()
