#!/usr/bin/env python3
"""Draw a taxel's learned peripersonal-space landscape (paper Fig 2 style).

Input: the grid CSV (d,ttc,activation) and the bins CSV (histogram rows) written by
`periskin pps-plot` (plugins/pps/landscape_plot.h). Output: two PNGs, a 3D surface and a
2D heat map over D [m] x TTC [s] for 2D models; for distance-only (1D) models, the
activation curve and the eq. 3 estimates per bin.
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_grid(path):
    rows = list(csv.DictReader(open(path)))
    d = np.array([float(r["d"]) for r in rows])
    t = np.array([float(r["ttc"]) for r in rows])
    a = np.array([float(r["activation"]) for r in rows])
    return d, t, a


def read_bins(path):
    rows = list(csv.DictReader(open(path)))
    out = []
    for r in rows:
        p, n = int(r["positive"]), int(r["negative"])
        out.append((float(r["d_lo"]), float(r["d_hi"]), float(r["ttc_lo"]), float(r["ttc_hi"]),
                    p, n, p / (p + n) if p + n > 0 else 0.0))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--grid", required=True)
    ap.add_argument("--bins", required=True)
    ap.add_argument("--surface", required=True)
    ap.add_argument("--heatmap", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--modality", default="2d", choices=["1d", "2d"])
    args = ap.parse_args()
    d, t, a = read_grid(args.grid)
    bins = read_bins(args.bins)

    if args.modality == "1d":
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(d, a, "b-", label="activation (Parzen)")
        ax.set_xlabel("D [m]")
        ax.set_ylabel("activation")
        ax.set_ylim(0, 1.05)
        ax.set_title(args.title)
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.surface, dpi=120)
        fig, ax = plt.subplots(figsize=(6, 4))
        for lo, hi, _, _, p, n, r in bins:
            ax.bar((lo + hi) / 2, r, width=(hi - lo) * 0.9, color="tab:orange", alpha=0.6)
        ax.plot(d, a, "b-")
        ax.set_xlabel("D [m]")
        ax.set_ylabel("pos / (pos + neg)  and activation")
        ax.set_ylim(0, 1.05)
        ax.set_title(args.title + " (eq. 3 per bin)")
        fig.tight_layout()
        fig.savefig(args.heatmap, dpi=120)
        return 0

    ds = np.unique(d)
    ts = np.unique(t)
    A = np.zeros((len(ts), len(ds)))
    di = {v: i for i, v in enumerate(ds)}
    ti = {v: i for i, v in enumerate(ts)}
    for x, y, z in zip(d, t, a):
        A[ti[y], di[x]] = z
    D, T = np.meshgrid(ds, ts)

    fig = plt.figure(figsize=(7, 5))
    ax = fig.add_subplot(111, projection="3d")
    ax.plot_surface(D, T, A, cmap="jet", vmin=0, vmax=1, linewidth=0, antialiased=True)
    ax.set_xlabel("D [m]")
    ax.set_ylabel("TTC [s]")
    ax.set_zlabel("activation")
    ax.set_zlim(0, 1)
    ax.view_init(elev=30, azim=-120)
    ax.set_title(args.title)
    fig.tight_layout()
    fig.savefig(args.surface, dpi=120)

    fig, ax = plt.subplots(figsize=(6, 4.5))
    m = ax.pcolormesh(D, T, A, cmap="jet", vmin=0, vmax=1, shading="gouraud")
    fig.colorbar(m, ax=ax, label="activation")
    for lo, hi, tlo, thi, p, n, r in bins:
        if p + n > 0:
            ax.text((lo + hi) / 2, (tlo + thi) / 2, f"{p}/{p + n}", ha="center", va="center",
                    fontsize=6, color="white")
    ax.set_xlabel("D [m]")
    ax.set_ylabel("TTC [s]")
    ax.set_title(args.title + " (pos/total per bin)")
    fig.tight_layout()
    fig.savefig(args.heatmap, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
