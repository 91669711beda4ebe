#!/usr/bin/env python3
"""Compare the world core's plume with pompy's, back to back on one machine.

pompy (Matt Graham's Python implementation of Farrell et al. 2002) is not part
of this project; fetch its public source yourself and pass the folder that
holds its `pompy/` package:

    git clone https://github.com/InsectRobotics/pompy /tmp/pompy
    apt-get install python3-numpy python3-scipy
    /usr/bin/python3 scripts/pompy_compare.py --pompy /tmp/pompy --build build   # the system Python, which has them

Both models run the paper profile (world/README.md): area [0,100]x[-50,50] m,
source (20, 0), 21 x 21 flow grid, mean flow 2 m/s, K = 10 m^2/s, corner noise
G = 20 per step at dt = 0.01 s (pompy: use_original_noise_updates=True),
10 filaments/s, R0^2 = 0.001 m^2, gamma = 0.001 m^2/s, centre-relative
dispersion 2 m/s per step, Q = 8.3e8, threshold 100 molecules/cm^3, probes on
the mean-flow line 20 m and 50 m downstream at the source depth; 60 s spin-up,
then the horizon at dt = 0.01 s. For each filament dispersion mode (pompy's
model_z_disp True / False, ours "3d" / "2d") it prints intermittency
(share of steps above threshold), encounters per minute and the mean width
(std of the time-mean cross-flow profile), and pompy's CPU time per step
(wind update + plume update + one concentration query) beside
build/bin/bench_world's BM_WorldStep/1 (one step + one concentration and one
flow query), measured right after.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import time


def pompy_run(pompy_dir, z_disp, seed, spin_up_s, horizon_s, downstream_m):
    sys.path.insert(0, pompy_dir)
    try:
        import numpy as np
        from pompy import models, processors
    except ImportError as e:
        sys.exit("pompy_compare: cannot import pompy from %s (%s); numpy and scipy are python3-numpy, "
                 "python3-scipy" % (pompy_dir, e))
    dt = 0.01
    rng = np.random.RandomState(seed)
    region = models.Rectangle(0.0, 100.0, -50.0, 50.0)
    wind = models.WindModel(region, 21, 21, u_av=2.0, v_av=0.0, k_x=10.0, k_y=10.0, noise_gain=20.0,
                            noise_damp=0.1, noise_bandwidth=0.2, use_original_noise_updates=True, rng=rng)
    plume = models.PlumeModel(region, (20.0, 0.0, 0.0), wind, model_z_disp=z_disp, centre_rel_diff_scale=2.0,
                              puff_init_rad=0.001 ** 0.5, puff_spread_rate=0.001, puff_release_rate=10,
                              init_num_puffs=0, max_num_puffs=4000, rng=rng)
    conc = processors.ConcentrationValueCalculator(8.3e8)
    per_cm3 = 1e-6
    threshold = 100.0
    for _ in range(int(round(spin_up_s / dt))):
        wind.update(dt)
        plume.update(dt)
    steps = int(round(horizon_s / dt))
    cross = np.arange(-40.0, 40.0 + 1e-9, 2.0)
    above = [0] * len(downstream_m)
    rises = [0] * len(downstream_m)
    was = [False] * len(downstream_m)
    profile = [np.zeros_like(cross) for _ in downstream_m]
    cpu_s = 0.0
    puffs = 0.0
    for s in range(steps):
        t0 = time.process_time()
        wind.update(dt)
        plume.update(dt)
        arr = plume.puff_array
        c_first = conc.calc_conc_point(arr, 20.0 + downstream_m[0], 0.0, 0.0) * per_cm3 if len(arr) else 0.0
        cpu_s += time.process_time() - t0
        puffs += len(arr)
        for p, d in enumerate(downstream_m):
            if not len(arr):
                c = 0.0
            elif p == 0:
                c = c_first
            else:
                c = conc.calc_conc_point(arr, 20.0 + d, 0.0, 0.0) * per_cm3
            now = bool(c > threshold)  # a numpy bool would not serialise
            above[p] += now
            rises[p] += now and not was[p]
            was[p] = now
            if (s + 1) % 10 == 0 and len(arr):
                profile[p] += conc.calc_conc_list(arr, np.full_like(cross, 20.0 + d), cross, 0.0) * per_cm3
    probes = []
    for p, d in enumerate(downstream_m):
        s0 = profile[p].sum()
        centroid = (profile[p] * cross).sum() / s0 if s0 > 0 else 0.0
        width = math.sqrt(max(0.0, (profile[p] * cross * cross).sum() / s0 - centroid ** 2)) if s0 > 0 else 0.0
        probes.append({"downstream_m": d, "intermittency": above[p] / steps, "encounters": rises[p],
                       "encounters_per_min": rises[p] / (steps * dt / 60.0), "centroid_m": centroid,
                       "width_m": width})
    return {"model": "pompy", "dispersion": "3d" if z_disp else "2d", "seed": seed, "spin_up_s": spin_up_s,
            "horizon_s": horizon_s, "mean_filaments": puffs / steps, "probes": probes,
            "cpu_s_per_step": cpu_s / steps}


def ours_runs(build, mode, seeds, spin_up_s, horizon_s, downstream_m):
    exe = os.path.join(build, "bin", "plume_stats")
    cmd = [exe, "--dispersion", mode, "--seeds", ",".join(str(s) for s in seeds), "--spin-up-s", str(spin_up_s),
           "--horizon-s", str(horizon_s), "--downstream-m", ",".join(str(d) for d in downstream_m)]
    try:
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit("pompy_compare: %s failed: %s" % (" ".join(cmd), e))
    return [json.loads(line) for line in out.splitlines() if line.strip()]


def ours_step_cpu_s(build):
    exe = os.path.join(build, "bin", "bench_world")
    cmd = [exe, "--benchmark_filter=^BM_WorldStep/1/", "--benchmark_format=json", "--benchmark_repetitions=3"]
    try:
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit("pompy_compare: %s failed: %s" % (" ".join(cmd), e))
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    # cpu_time is per iteration (one step) in the benchmark's time unit.
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    return min(b["cpu_time"] * scale[b["time_unit"]] for b in runs)


def fmt_range(values, digits):
    lo, hi = min(values), max(values)
    return ("%.*f" % (digits, lo)) if round(lo, digits) == round(hi, digits) else "%.*f–%.*f" % (digits, lo, digits, hi)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pompy", required=True, help="folder holding pompy's source (the one with pompy/models.py)")
    ap.add_argument("--build", default="build", help="this project's build folder (bin/plume_stats, bin/bench_world)")
    ap.add_argument("--pompy-seed", type=int, default=1, help="numpy seed of the pompy run (one run per mode)")
    ap.add_argument("--seeds", default="1,2,3", help="our plume seeds, comma separated")
    ap.add_argument("--spin-up-s", type=float, default=60.0)
    ap.add_argument("--horizon-s", type=float, default=600.0)
    ap.add_argument("--modes", default="3d,2d", help="3d, 2d or both")
    args = ap.parse_args()
    if not os.path.isfile(os.path.join(args.pompy, "pompy", "models.py")):
        sys.exit("pompy_compare: --pompy %s: expected a folder with pompy/models.py" % args.pompy)
    try:
        seeds = [int(s) for s in args.seeds.split(",")]
    except ValueError:
        sys.exit("pompy_compare: --seeds %s: expected integers separated by commas" % args.seeds)
    modes = args.modes.split(",")
    if not modes or any(m not in ("3d", "2d") for m in modes):
        sys.exit("pompy_compare: --modes %s: expected 3d, 2d or 3d,2d" % args.modes)
    if not (args.horizon_s > 0 and args.spin_up_s >= 0):
        sys.exit("pompy_compare: expected --horizon-s > 0 and --spin-up-s >= 0")
    downstream = [20.0, 50.0]

    rows = []
    pompy_cpu = []
    for mode in modes:
        t0 = time.time()
        p = pompy_run(args.pompy, mode == "3d", args.pompy_seed, args.spin_up_s, args.horizon_s, downstream)
        # On stderr at once: a pompy run takes minutes, a later failure must not lose it.
        print("pompy %s: %.0f s wall: %s" % (mode, time.time() - t0, json.dumps(p)), file=sys.stderr, flush=True)
        pompy_cpu.append(p["cpu_s_per_step"])
        ours = ours_runs(args.build, mode, seeds, args.spin_up_s, args.horizon_s, downstream)
        rows.append((mode, [p], ours))

    print("horizon %.0f s after a %.0f s spin-up; pompy seed %d, ours seeds %s\n" %
          (args.horizon_s, args.spin_up_s, args.pompy_seed, args.seeds))
    print("| dispersion | model | intermittency 20 m | 50 m | encounters/min 20 m | 50 m | mean width 20 m | 50 m "
          "| live filaments |")
    print("|---|---|---|---|---|---|---|---|---|")
    for mode, pompy, ours in rows:
        for name, runs in (("pompy", pompy), ("plume-swarm", ours)):
            cells = []
            for key, digits in (("intermittency", 3), ("encounters_per_min", 1), ("width_m", 1)):
                for k in range(len(downstream)):
                    cells.append(fmt_range([r["probes"][k][key] for r in runs], digits))
            cells.append(fmt_range([r["mean_filaments"] for r in runs], 0))
            print("| %s | %s | %s |" % (mode, name, " | ".join(cells)))
    sys.stdout.flush()
    step_s = ours_step_cpu_s(args.build)
    print("\nCPU time per step: pompy %s ms (%s), plume-swarm %.2f us (BM_WorldStep/1, 3d, best of 3); ratio %s" %
          (" / ".join("%.2f" % (c * 1e3) for c in pompy_cpu), " / ".join(modes), step_s * 1e6,
           " / ".join("%.0fx" % (c / step_s) for c in pompy_cpu)))


if __name__ == "__main__":
    main()
