#!/usr/bin/env python3
"""Strong and weak scaling of the decomposed dam break (examples/07_mpi_dam_break) over MPI ranks.

Runs `mpiexec -np P mpi_dam_break ...` for every P, reads each run's summary.json and writes one
CSV row per run: mode (strong: fixed N; weak: fixed N per rank, dx scaled by P^(-1/dim)), ranks,
particles, steps, stepping wall seconds, particle-steps per second, parallel efficiency
(strong: T1 / (P TP); weak: T1 / TP, both per step), migrations, largest ghost count, memory.
With --plot, draws efficiency against ranks (matplotlib). --overlap 1,0 runs every point with
the ghost exchange overlapped with the interior work and without (the `overlap` column); the
efficiency is always against the first overlap setting's one-rank run.

  mpi_scaling.py --exe build/examples/mpi_dam_break --ranks 1,2,4 --dim 2 --dx 0.0073 \
      --t-end 0.1 --csv benchmarks/results/mpi_scaling_host.csv [--plot out.png] [--overlap 1,0]
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile


def run(exe, ranks, dim, dx, t_end, out, mpiexec, extra_env, overlap):
    env = dict(os.environ, **extra_env)
    cmd = [mpiexec, "-np", str(ranks), "--oversubscribe", exe, "--dim", str(dim), "--dx", repr(dx),
           "--t-end", repr(t_end), "--output-every", "10", "--overlap", str(overlap), "--out", out]
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"mpi_scaling: {' '.join(cmd)} failed ({r.returncode}):\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--exe", required=True)
    ap.add_argument("--ranks", default="1,2,4")
    ap.add_argument("--dim", type=int, default=2)
    ap.add_argument("--dx", type=float, default=0.0073)
    ap.add_argument("--t-end", type=float, default=0.1)
    ap.add_argument("--modes", default="strong,weak")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--plot")
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--threads", type=int, default=1, help="OpenMP threads per rank")
    ap.add_argument("--repeats", type=int, default=2,
                    help="runs per point, interleaved over the points; the fastest is kept (shared machines are noisy)")
    ap.add_argument("--overlap", default="1", help="comma list of 1 (overlapped exchange) and 0 (exchange first)")
    args = ap.parse_args()
    ranks = [int(p) for p in args.ranks.split(",")]
    env = {"OMP_NUM_THREADS": str(args.threads), "OMP_WAIT_POLICY": "PASSIVE", "OMPI_ALLOW_RUN_AS_ROOT": "1",
           "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1", "OMPI_MCA_btl_vader_single_copy_mechanism": "none"}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        overlaps = [int(v) for v in args.overlap.split(",")]
        points = [(mode, ov, p) for mode in args.modes.split(",") for ov in overlaps for p in ranks]
        best = {}
        # repeats outermost: a burst of load on a shared machine then hits every point alike
        for k in range(args.repeats):
            for mode, ov, p in points:
                dx = args.dx if mode == "strong" else args.dx * p ** (-1.0 / args.dim)
                r = run(args.exe, p, args.dim, dx, args.t_end, os.path.join(tmp, f"{mode}{p}_{ov}_{k}"), args.mpiexec,
                        env, ov)
                r["dx"] = dx
                if (mode, ov, p) not in best or r["stepping_wall_seconds"] < best[(mode, ov, p)]["stepping_wall_seconds"]:
                    best[(mode, ov, p)] = r
        base = {}
        for mode, ov, p in points:
            s = best[(mode, ov, p)]
            per_step = s["stepping_wall_seconds"] / max(1, s["steps"])
            base.setdefault(mode, per_step)
            eff = base[mode] / (p * per_step) if mode == "strong" else base[mode] / per_step
            rows.append({"mode": mode, "overlap": ov, "ranks": p, "dim": args.dim, "dx": s["dx"], "particles": s["particles"],
                         "steps": s["steps"], "stepping_wall_seconds": s["stepping_wall_seconds"],
                         "seconds_per_step": per_step, "particle_steps_per_second": s["particle_steps_per_second"],
                         "efficiency": eff, "particles_migrated": s["particles_migrated"],
                         "ghosts_max": max(s["ghosts_max_per_rank"]),
                         "memory_bytes_max_rank": s["memory_bytes_max_rank"], "device_system": s["device_system"]})
            print(f"{mode:6s} overlap {ov} P={p}: N={s['particles']}, {per_step * 1e3:.3f} ms/step, efficiency {eff:.2f}")
    os.makedirs(os.path.dirname(os.path.abspath(args.csv)), exist_ok=True)
    with open(args.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        for mode in args.modes.split(","):
            for ov in overlaps:
                rs = [r for r in rows if r["mode"] == mode and r["overlap"] == ov]
                label = f"{mode} scaling" + ("" if len(overlaps) == 1 else (", overlapped" if ov else ", exchange first"))
                ax.plot([r["ranks"] for r in rs], [r["efficiency"] for r in rs], "o-" if ov else "s--", label=label)
        ax.axhline(1.0, color="grey", lw=0.8)
        ax.set_xlabel("ranks")
        ax.set_ylabel("parallel efficiency")
        ax.set_xticks(ranks)
        ax.set_ylim(0, 1.2)
        ax.set_title(f"decomposed {args.dim}D dam break, {rows[0]['device_system']}")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
    print(f"mpi_scaling: wrote {args.csv}" + (f" and {args.plot}" if args.plot else ""))


if __name__ == "__main__":
    main()
