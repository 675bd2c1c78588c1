"""Line plots of the examples' CSV output, each measured curve beside its reference."""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def read_csv(path):
    """A CSV with a header row as a numpy structured array ('#' lines are comments)."""
    data = np.genfromtxt(path, delimiter=",", names=True, comments="#", dtype=float, encoding="utf-8")
    if data.size == 0:
        raise ValueError(f"{path} holds no rows")
    return np.atleast_1d(data)


def _finish(fig, out, dpi=150):
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    return out


def plot_cloud(cloud_csv, out, summary_json=None):
    """Sand dump: front descent, cloud width and peak fraction against time.

    The reference beside the measured descent is the single-grain settling velocity ω_s (from
    summary.json), the speed the swarm phase tends to once the thermal phase has spent its
    momentum."""
    d = read_csv(cloud_csv)
    t, descent = d["t"], d["front_z"][0] - d["front_z"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), constrained_layout=True)
    axes[0].plot(t, descent, "o-", ms=3, label="measured (lowest particle with $\\alpha_s \\geq 0.01\\,\\alpha_{s0}$)")
    if summary_json and Path(summary_json).exists():
        omega = json.loads(Path(summary_json).read_text()).get("omega_s")
        if omega:
            axes[0].plot(t, omega * t, "k--", label=f"single grain at $\\omega_s$ = {omega:.3g} m/s")
    axes[0].set_xlabel("t (s)")
    axes[0].set_ylabel("front descent since release (m)")
    axes[0].legend(fontsize=8)
    axes[1].plot(t, 2 * d["half_width"], "o-", ms=3, color="C1")
    axes[1].set_xlabel("t (s)")
    axes[1].set_ylabel(r"cloud width $4\sigma_x$ (m)")
    axes[2].plot(t, d["alpha_max"], "o-", ms=3, color="C2")
    axes[2].set_xlabel("t (s)")
    axes[2].set_ylabel(r"largest $\alpha_s$ (-)")
    fig.suptitle("sand dump: cloud against time")
    return _finish(fig, out)


def plot_dam_break_front(front_csv, reference_csv, out, n2=None):
    """Dam break: surge front Z = x/a against T = t sqrt(2g/a) (or the scaling in front.csv)
    beside the Martin & Moyce (1952) series of the reference file."""
    d = read_csv(front_csv)
    fig, ax = plt.subplots(figsize=(6.5, 4.5), constrained_layout=True)
    ax.plot(d["T"], d["Z"], "-", lw=2, label="SPH (this run)")
    ref = np.genfromtxt(reference_csv, delimiter=",", names=True, comments="#", dtype=None, encoding="utf-8")
    if n2 is not None:
        ref = ref[np.isclose(ref["n2"], n2)]
    for series in np.unique(ref["series"]):
        rows = ref[ref["series"] == series]
        ax.plot(rows["T"], rows["Z"], "o", ms=5, mfc="none", label=f"Martin & Moyce (1952), {series}")
    ax.set_xlabel(r"$T = t\,n\sqrt{g/a}$ (-)")
    ax.set_ylabel(r"surge front $Z = x/a$ (-)")
    ax.legend(fontsize=8)
    ax.set_title("dam break: surge front")
    return _finish(fig, out)


def plot_settling_profiles(profiles_csv, out, max_times=6):
    """Settling column: α_s(z) at several times beside the exact solution (form C column)."""
    d = read_csv(profiles_csv)
    times = np.unique(d["t"])
    if len(times) > max_times:
        times = times[np.linspace(0, len(times) - 1, max_times).round().astype(int)]
    fig, ax = plt.subplots(figsize=(6.5, 5), constrained_layout=True)
    for k, t in enumerate(times):
        rows = d[d["t"] == t]
        ax.plot(rows["alpha_s"], rows["z"], "o", ms=3, color=f"C{k}", label=f"SPH, t = {t:.2f} s")
        if "form_C" in d.dtype.names and np.isfinite(rows["form_C"]).any():
            ax.plot(rows["form_C"], rows["z"], "-", color=f"C{k}", lw=1)
    ax.plot([], [], "k-", lw=1, label="exact (lines)")
    ax.set_xlabel(r"sediment fraction $\alpha_s$ (-)")
    ax.set_ylabel("z (m)")
    ax.legend(fontsize=8)
    ax.set_title("settling column: sediment fraction profiles")
    return _finish(fig, out)


def plot_sedimentation_interfaces(interfaces_csv, out):
    """Dense sedimentation: top of suspension and top of deposit beside the measured ones."""
    d = read_csv(interfaces_csv)
    fig, ax = plt.subplots(figsize=(6.5, 4.5), constrained_layout=True)
    t = d["t_exp_s"]
    ax.plot(t, d["top_of_suspension_m"], "-", color="C0", label="top of suspension, SPH")
    ax.plot(t, d["top_of_deposit_m"], "-", color="C1", label="top of deposit, SPH")
    ax.plot(t, d["data_top_of_suspension_m"], "o", color="C0", mfc="none", label="top of suspension, measured")
    ax.plot(t, d["data_top_of_deposit_m"], "s", color="C1", mfc="none", label="top of deposit, measured")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("height (m)")
    ax.legend(fontsize=8)
    ax.set_title("sedimentation column: interfaces")
    return _finish(fig, out)


def plot_gauge_heights(heights_csv, out):
    """SPHERIC test 2: water heights H2 and H4 beside the measured records."""
    d = read_csv(heights_csv)
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True, constrained_layout=True)
    for ax, g in zip(axes, ("H2", "H4")):
        ax.plot(d["t"], d[f"{g}_sph"], "-", label=f"{g}, SPH")
        if np.isfinite(d[f"{g}_measured"]).any():
            ax.plot(d["t"], d[f"{g}_measured"], "k.", ms=3, label=f"{g}, Kleefsman et al. (2005)")
        ax.set_ylabel(f"{g} water height (m)")
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("t (s)")
    return _finish(fig, out)
