#!/usr/bin/env python3
"""Roofline-style reading of a throughput benchmark: each run's pair loop against the measured
ceilings of the same machine.

Usage:
  /usr/bin/python3 benchmarks/roofline/roofline.py --bench benchmarks/results/two_phase_gpu_h100.csv \
      --ceilings benchmarks/results/ceilings_gpu_h100.csv [--plot roofline.png] [--markdown out.md]

--bench takes CSVs of dam_break_3d_benchmark or scaling_benchmark (columns physics, N,
h_over_dx, wall_s, steps, real_interactions_per_s, checked_interactions_per_s,
bytes_per_particle, t_rates); --ceilings a CSV of ceilings_benchmark (stream, gather, fma).

What a pair loop costs, counted from the code (operators/*.hpp, closures/*.hpp, kernels/):
  every candidate b of the 3^D cells: load x_b (12 B in 3D), r_ab with the periodic shift and r²
      and the test: 12 flops.
  every neighbour (r² < support²), per force evaluation, float, 3D, Wendland C2:
    single_phase<> (artificial viscosity, Fourtakas delta-SPH): sqrt, grad factor, continuity,
      pressure gradient, Tait sound speed, artificial viscosity, Fourtakas term (one pow, ~10):
      about 90 flops (a division or square root counted as one); loads u_b, m_b, rho_b, p_b,
      kind_b: 25 B.
    two_phase<> (drag, Rusanov flux, Shepard): continuity of both phases, pressure over rho_f0 and
      rho_s, water viscosity on intrinsic densities, mixture sound speed, upwind flux and
      momentum flux: about 150 flops; loads u_f, u_s, q, m, p, alpha, kind: 45 B.
    two_phase<contact+collision, damped Smagorinsky> adds in the rates pass the log ratio
      (one log, ~10), the sediment stress and Morris Laplacian and the SPS stress sum
      (6 components of b, 24 B): about 260 flops, 85 B; and a stress pass (velocity gradients of
      both phases: 2 x 9 products and sums, ~60 flops; loads u_f, u_s, m, q: 32 B).
These are estimates from reading the code, not instruction counts: Nsight Compute's executed
instruction counts (scripts/gpu.sh profile) replace them once measured.

What each row reports:
  pair GFLOP/s   (checked x 12 + real x pair flops [+ stress pass]) per second of the rates phase
  cache GB/s     bytes the pair loop loads per second (candidate positions + neighbour fields):
                 against the gather ceiling (scattered 4-byte loads from cache)
  DRAM GB/s      each particle's fields streamed once per force evaluation (bytes_per_particle
                 x N x 2 evaluations per step): a lower bound on DRAM traffic, against stream
"""
import argparse
import csv
import sys

PAIR_COST = {  # physics -> (flops per neighbour, bytes per neighbour, stress pass flops, stress pass bytes)
    "base": (90, 25, 0, 0),
    "single_phase": (90, 25, 0, 0),
    "two_phase": (150, 45, 0, 0),
    "two_phase_no_filter": (150, 45, 0, 0),
    "two_phase_contact": (200, 60, 60, 32),
    "two_phase_sps": (220, 70, 60, 32),
    "two_phase_full": (260, 85, 60, 32),
}
CANDIDATE_FLOPS, CANDIDATE_BYTES = 12, 12


def read_rows(paths):
    rows = []
    for p in paths:
        with open(p, newline="") as f:
            rows.extend(csv.DictReader(f))
    return rows


def ceilings(path):
    out = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            out[r["ceiling"]] = float(r["value"])
    for k in ("stream", "gather", "fma"):
        if k not in out:
            sys.exit(f"roofline.py: {path} has no '{k}' ceiling (run ceilings_benchmark)")
    return out


def analyse(r, ceil):
    physics = r["physics"]
    key = physics.removesuffix("_batched")  # the same pair loop with batched visits
    if key not in PAIR_COST:
        return None
    flops_nb, bytes_nb, stress_flops, stress_bytes = PAIR_COST[key]
    n = float(r["N"])
    steps = float(r["steps"])
    wall = float(r["wall_s"])
    evals_per_s = 2.0 * steps / wall
    real = float(r["real_interactions_per_s"])
    checked = float(r["checked_interactions_per_s"])
    # fraction of the step spent in the rates phase (phase-timed run): scale rates to that phase
    t_rates = float(r.get("t_rates", 0) or 0)
    step_time = wall / steps
    share = min(1.0, t_rates / step_time) if t_rates > 0 else 1.0
    passes = 2 if stress_flops else 1
    flops = checked * CANDIDATE_FLOPS * passes + real * (flops_nb + stress_flops)
    loads = checked * CANDIDATE_BYTES * passes + real * (bytes_nb + stress_bytes)
    dram = float(r["bytes_per_particle"]) * n * evals_per_s * passes
    gflops = flops / share / 1e9
    cache = loads / share / 1e9
    dram_gb = dram / share / 1e9
    return {
        "physics": physics,
        "h_over_dx": r["h_over_dx"],
        "N": int(n),
        "card": r.get("card", ""),
        "gflops": gflops,
        "fma_frac": gflops / ceil["fma"],
        "cache": cache,
        "gather_frac": cache / ceil["gather"],
        "dram": dram_gb,
        "stream_frac": dram_gb / ceil["stream"],
        "intensity": flops / max(loads, 1.0),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", nargs="+", required=True)
    ap.add_argument("--ceilings", required=True)
    ap.add_argument("--plot")
    ap.add_argument("--markdown")
    a = ap.parse_args()
    ceil = ceilings(a.ceilings)
    res = [x for x in (analyse(r, ceil) for r in read_rows(a.bench)) if x]
    if not res:
        sys.exit("roofline.py: no rows with a known physics in " + ", ".join(a.bench))
    lines = [
        f"Ceilings: stream {ceil['stream']:.0f} GB/s, gather {ceil['gather']:.0f} GB/s, FP32 FMA {ceil['fma']:.0f} GFLOP/s",
        "",
        "| physics | h/dx | N | pair GFLOP/s | of FP32 | cache loads GB/s | of gather | DRAM GB/s (lower bound) | of stream |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for x in res:
        lines.append(
            f"| {x['physics']} | {x['h_over_dx']} | {x['N']} | {x['gflops']:.0f} | {100 * x['fma_frac']:.1f} % | "
            f"{x['cache']:.0f} | {100 * x['gather_frac']:.0f} % | {x['dram']:.0f} | {100 * x['stream_frac']:.1f} % |"
        )
    text = "\n".join(lines)
    print(text)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(text + "\n")
    if a.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.5, 4.5))
        ai = [10 ** (k / 20) for k in range(-20, 61)]
        ax.loglog(ai, [min(ceil["fma"], ceil["gather"] * i) for i in ai], "k-", label="ceiling: min(FP32, gather x intensity)")
        ax.loglog(ai, [min(ceil["fma"], ceil["stream"] * i) for i in ai], "k:", label="ceiling: min(FP32, stream x intensity)")
        for x in res:
            ax.loglog(x["intensity"], x["gflops"], "o", label=f"{x['physics']} h/dx {x['h_over_dx']} N {x['N']:.1e}")
        ax.set_xlabel("flops per byte loaded by the pair loop (estimated from the code)")
        ax.set_ylabel("pair-loop GFLOP/s")
        ax.set_title("Pair loops against the measured ceilings")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=130)
        print("wrote", a.plot)


if __name__ == "__main__":
    main()
