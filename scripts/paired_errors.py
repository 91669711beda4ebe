#!/usr/bin/env python3
"""Run-for-run comparison of two declarators on the same worlds.

  scripts/paired_errors.py A/runs.jsonl DECLARATOR_A B/runs.jsonl DECLARATOR_B

For every run in which both declared (each declarator's first declaration
over the folder's vehicles), the error of B minus the error of A: its mean
with a 95 % normal interval (the runs are independent worlds), and in how
many runs B was nearer the source. The two folders must hold the same runs
of the same worlds (the same master seed; a swarm and a single vehicle on
paper_table1.json share the worlds, README "Swarm").
"""
import json
import math
import statistics
import sys


def first_declarations(path, declarator):
    first = {}
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            if r["declarator"] != declarator or r["t_s"] is None:
                continue
            if r["run"] not in first or r["t_s"] < first[r["run"]]["t_s"]:
                first[r["run"]] = r
    return first


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    a = first_declarations(sys.argv[1], sys.argv[2])
    b = first_declarations(sys.argv[3], sys.argv[4])
    runs = sorted(set(a) & set(b))
    if len(runs) < 2:
        sys.exit(f"paired_errors.py: {len(runs)} runs in which both declared; need at least 2")
    diff = [b[k]["error_m"] - a[k]["error_m"] for k in runs]
    mean = statistics.mean(diff)
    half = 1.96 * statistics.stdev(diff) / math.sqrt(len(diff))
    print(f"{len(runs)} runs where both declared: error {sys.argv[4]} - {sys.argv[2]} = {mean:+.3f} m "
          f"[{mean - half:+.3f}, {mean + half:+.3f}] (95 %); {sys.argv[4]} nearer in "
          f"{sum(1 for d in diff if d < 0)}, farther in {sum(1 for d in diff if d > 0)}")


if __name__ == "__main__":
    main()
