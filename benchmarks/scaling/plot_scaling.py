#!/usr/bin/python3
"""Log-log plot of scaling_benchmark CSVs: time per step and throughput against N.

Usage:
    /usr/bin/python3 benchmarks/scaling/plot_scaling.py RESULTS.csv [MORE.csv ...] \\
        [-o scaling.png] [--title TEXT]

Reads one or more CSVs written by scaling_benchmark (rows of several files are pooled; a file may
hold several cards, dims and physics). Left panel: seconds per step against N (fluid and wall
particles) on log-log axes, one line per (dim, physics, card), with a dashed slope-1 reference
line (time proportional to N) through the geometric mean of the points. Right panel:
particle-steps per second against N. The legend gives the least-squares log-log slope of each
line (1: time per step linear in N); the slopes are printed as well. Saves a PNG (default: the
first CSV's name with .png).
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402
import numpy as np  # noqa: E402


def read_rows(paths):
    rows = []
    for p in paths:
        with open(p, newline="") as f:
            for r in csv.DictReader(f):
                try:
                    rows.append({
                        "dim": int(r["dim"]),
                        "physics": r["physics"],
                        "card": r["card"],
                        "backend": r["backend"],
                        "N": float(r["N"]),
                        "s": float(r["seconds_per_step"]),
                        "ps": float(r["particle_steps_per_s"]),
                        "h": r["h_over_dx"],
                        "precision": r["precision"],
                    })
                except (KeyError, ValueError) as e:
                    sys.exit(f"plot_scaling: {p}: not a scaling_benchmark CSV row ({e})")
    if not rows:
        sys.exit("plot_scaling: no rows in " + ", ".join(paths))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="+", help="scaling_benchmark CSV files")
    ap.add_argument("-o", "--out", help="PNG to write (default: first CSV with .png)")
    ap.add_argument("--title", default=None, help="figure title")
    a = ap.parse_args()
    out = a.out or os.path.splitext(a.csv[0])[0] + ".png"
    rows = read_rows(a.csv)

    series = {}
    for r in rows:
        series.setdefault((r["dim"], r["physics"], r["card"], r["backend"]), []).append(r)
    physics_order = ["single_phase", "two_phase", "two_phase_full"]
    keys = sorted(series, key=lambda k: (k[2], k[0], physics_order.index(k[1]) if k[1] in physics_order else 9, k[1]))
    cards = sorted({k[2] for k in keys})
    colours = {("single_phase", 2): "#1f77b4", ("two_phase", 2): "#2ca02c", ("two_phase_full", 2): "#d62728",
               ("single_phase", 3): "#6baed6", ("two_phase", 3): "#98df8a", ("two_phase_full", 3): "#ff9896"}
    styles = ["-", "--", ":", "-."]

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5.5))
    all_n, all_s = [], []
    for k in keys:
        dim, physics, card, backend = k
        pts = sorted(series[k], key=lambda r: r["N"])
        n = np.array([r["N"] for r in pts])
        s = np.array([r["s"] for r in pts])
        ps = np.array([r["ps"] for r in pts])
        all_n += list(n)
        all_s += list(s)
        slope = np.polyfit(np.log(n), np.log(s), 1)[0] if len(n) > 1 else float("nan")
        label = f"{dim}D {physics}, {card} ({backend})"
        print(f"{label}: N {n[0]:.3g}..{n[-1]:.3g}, log-log slope of s/step {slope:.2f}")
        colour = colours.get((physics, dim), None)
        style = styles[cards.index(card) % len(styles)]
        marker = "o" if dim == 2 else "s"
        ax1.plot(n, s, style, marker=marker, color=colour, label=f"{label}  slope {slope:.2f}")
        ax2.plot(n, ps, style, marker=marker, color=colour, label=label)

    # slope-1 reference through the geometric mean of all points
    n_lo, n_hi = min(all_n), max(all_n)
    n_mid = math.exp(np.mean(np.log(all_n)))
    s_mid = math.exp(np.mean(np.log(all_s)))
    nn = np.array([n_lo, n_hi])
    ax1.plot(nn, s_mid * nn / n_mid, "k--", lw=1, label="slope 1 (time ∝ N)")

    ax1.set_xscale("log")
    ax1.set_yscale("log")
    ax1.set_xlabel("particles N (fluid + walls)")
    ax1.set_ylabel("seconds per step (2 force evaluations)")
    ax1.set_title("time per step")
    ax1.grid(True, which="both", alpha=0.3)
    ax1.legend(fontsize=7)
    ax2.set_xscale("log")
    ax2.set_yscale("log")
    ax2.set_xlabel("particles N (fluid + walls)")
    ax2.set_ylabel("particle-steps per second")
    ax2.set_title("throughput")
    ax2.grid(True, which="both", alpha=0.3)
    ax2.legend(fontsize=7)
    for ax in (ax1, ax2):  # label the 2-9 ticks where a panel spans less than about two decades
        ax.yaxis.set_minor_formatter(ticker.LogFormatterSciNotation(labelOnlyBase=False, minor_thresholds=(2, 0.5)))
        ax.tick_params(axis="y", which="minor", labelsize=7)
    hs = ", ".join(sorted({r["h"] for r in rows}))
    precisions = ", ".join(sorted({r["precision"] for r in rows}))
    fig.suptitle(a.title or f"scaling_benchmark: {precisions}, h/dx {hs}; 2D dam break, 3D SPHERIC test 2")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote " + out)


if __name__ == "__main__":
    main()
