#!/usr/bin/env python3
"""Replay cooperative declaration rules on the swarm's LCDP streams.

Input: the JSON lines of build/bin/lcdp_stream (scenarios/studies/README.md)
for a swarm scenario whose cooperative declarator never declares, so every
vehicle flies as it would until the first cooperative declaration. Each rule
is replayed on the swarm's LCDPs in time order (every vehicle's, as the world
relays them) and declares at the first LCDP after which it holds; the figures
are the swarm table's: T_D from the first time any vehicle came within 10 m of
the source, the error of the declared point, the share within 10 m.

  scripts/cooperative_rules.py STREAM.jsonl [--rules NAME ...] [--source X Y]
  scripts/cooperative_rules.py STREAM.jsonl --check DECLARATOR=RULE
  scripts/cooperative_rules.py STREAM.jsonl --bound T_D ...

--check replays RULE on a stream whose vehicles ran DECLARATOR (and flew on
after it declared) and exits 1 unless every run's first declaration of
DECLARATOR is the replay's point, within the recording delay's rounding in
time: the replay is the declarator (tests/scenarios, CooperativeRulesReplay).

--bound gives, for each T_D, the error of the swarm LCDP nearest the source
among those that reached the queues by T_D after the swarm came within 10 m:
no rule that declares one of the swarm's LCDPs can be more accurate at that
time, so the figures bound every such rule by the behaviour that made them.
"""
import argparse
import json
import math
import statistics
import sys


def load_runs(path):
    runs = []
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            lcdps = []
            near = [v["near_source_t_s"] for v in r["vehicles"] if v["near_source_t_s"] is not None]
            for k, v in enumerate(r["vehicles"]):
                for t, x, y, flow, leaf in v["lcdps"]:
                    lcdps.append((t, x, y, flow, leaf, k))
            lcdps.sort(key=lambda l: (l[0], l[5]))
            runs.append({"run": r["run"], "near_s": min(near) if near else None, "lcdps": lcdps,
                         "end_s": r["end_t_s"], "vehicles": r["vehicles"]})
    return runs


def circular_mean(angles):
    s = sum(math.sin(a) for a in angles)
    c = sum(math.cos(a) for a in angles)
    return math.atan2(s, c)


def within(lcdps, centre, radius_m):
    r2 = radius_m * radius_m
    return [l for l in lcdps if (l[1] - centre[0]) ** 2 + (l[2] - centre[1]) ** 2 <= r2]


def mean_flow_front(lcdps):
    """vehicles/lcdp_front.h: the most up-flow LCDP along the LCDPs' circular
    mean flow (ties: the later)."""
    theta = circular_mean([l[3] for l in lcdps])
    ux, uy = -math.cos(theta), -math.sin(theta)
    best, key = None, -math.inf
    for l in lcdps:
        k = ux * l[1] + uy * l[2]
        if k >= key:
            best, key = l, k
    return best


def zone_holds(lcdps, epsilon_m, n_min):
    if not lcdps:
        return None
    p1 = mean_flow_front(lcdps)
    return p1 if len(within(lcdps, (p1[1], p1[2]), epsilon_m)) > n_min else None


class MeanFlowSizF:
    """swarm_siz_f_mean_flow: declares p1 when more than n_min LCDPs lie within
    epsilon_m of it."""
    ages_s = ()

    def __init__(self, epsilon_m, n_min):
        self.epsilon_m, self.n_min = epsilon_m, n_min

    def __call__(self, lcdps, t_s):
        p1 = zone_holds(lcdps, self.epsilon_m, self.n_min)
        return None if p1 is None else (p1[1], p1[2])


class ConfirmedSizF(MeanFlowSizF):
    """swarm_siz_f_confirmed: swarm_siz_f_mean_flow's zone, confirmed either by
    the same zone over the LCDPs last detected at least confirm_s ago, or by
    core_n LCDPs (p1 included) within core_m of p1."""

    def __init__(self, epsilon_m, n_min, confirm_s, core_m, core_n):
        super().__init__(epsilon_m, n_min)
        self.confirm_s, self.core_m, self.core_n = confirm_s, core_m, core_n
        self.ages_s = (confirm_s,)

    def __call__(self, lcdps, t_s):
        p1 = zone_holds(lcdps, self.epsilon_m, self.n_min)
        if p1 is None:
            return None
        if self.core_n > 0 and len(within(lcdps, (p1[1], p1[2]), self.core_m)) >= self.core_n:
            return (p1[1], p1[2])
        # The replay checks at exactly l[0] + confirm_s, where the rounding of
        # t_s - confirm_s could drop l itself (the declarator checks on the
        # period grid, past that boundary): the same tolerance as an arrival.
        old = [l for l in lcdps if l[0] <= t_s - self.confirm_s + 1e-9]
        return (p1[1], p1[2]) if zone_holds(old, self.epsilon_m, self.n_min) is not None else None


RULES = {
    "mean_flow_7m_4": MeanFlowSizF(7.0, 4),  # swarm3_coop.json
}
for _c in (30, 45, 60, 75, 90):
    for _m, _n in ((1.0, 2), (1.0, 3)):
        RULES[f"confirmed_{_c}s_core_{_m:g}m_{_n}"] = ConfirmedSizF(7.0, 4, _c, _m, _n)
# Each confirmation alone: the time (no core), the core (a time longer than the mission).
RULES["confirmed_60s_no_core"] = ConfirmedSizF(7.0, 4, 60.0, 1.0, 0)
RULES["core_1m_3_only"] = ConfirmedSizF(7.0, 4, 1000.0, 1.0, 3)

# An LCDP is recorded T_above + T_below (0.5 + 3 s, the paper stack's) after
# its last detection, at the next control period: it reaches the swarm's
# queues that much later than its time.
RECORD_DELAY_S = 3.55


def replay(runs, rule, source):
    """The first time the rule holds before the run ends, checked whenever an
    LCDP arrives or one becomes as old as an age the rule looks at."""
    out = []
    for r in runs:
        lc = r["lcdps"]
        times = sorted(t for t in {l[0] + RECORD_DELAY_S for l in lc} | {l[0] + a for l in lc for a in rule.ages_s}
                       if t <= r["end_s"])
        hit = None
        for t in times:
            arrived = [l for l in lc if l[0] + RECORD_DELAY_S <= t + 1e-9]
            p = rule(arrived, t) if arrived else None
            if p is not None:
                hit = (t, p)
                break
        if hit is None or r["near_s"] is None:
            out.append((r["run"], None, None))
            continue
        t, p = hit
        out.append((r["run"], t - r["near_s"], math.hypot(p[0] - source[0], p[1] - source[1])))
    return out


def summarize(name, results):
    n = len(results)
    declared = [x for x in results if x[1] is not None]
    td = [x[1] for x in declared]
    err = [x[2] for x in declared]
    ok = sum(1 for e in err if e <= 10.0)
    print(f"{name:40s} declared {len(declared)}/{n}  T_D {statistics.mean(td):7.1f} s  "
          f"error {statistics.mean(err):5.2f} m (median {statistics.median(err):4.2f})  "
          f"within 10 m {ok}/{n}  >5 m {sum(1 for e in err if e > 5)}  >2 m {sum(1 for e in err if e > 2)}")


def check(runs, declarator, rule, source):
    replayed = {x[0]: x for x in replay(runs, rule, source)}
    worst_dt = 0.0
    bad = 0
    for r in runs:
        firsts = [(d[1], d[2], d[3]) for v in r["vehicles"] for d in v["declarations"] if d[0] == declarator]
        got = min(firsts) if firsts else None
        run, t_d, err = replayed[r["run"]]
        lc = r["lcdps"]
        if got is None and t_d is None:
            continue
        if got is None or t_d is None:
            print(f"run {run}: {declarator} {'declared' if got else 'did not declare'}, the replay "
                  f"{'did not' if t_d is None else 'did'}")
            bad += 1
            continue
        t_replay = t_d + r["near_s"]
        err_got = math.hypot(got[1] - source[0], got[2] - source[1])
        dt = got[0] - t_replay
        worst_dt = max(worst_dt, abs(dt))
        if abs(err_got - err) > 1e-9 or abs(dt) > 0.15:
            print(f"run {run}: {declarator} at t {got[0]:.2f} s error {err_got:.6f} m, replay t {t_replay:.2f} s "
                  f"error {err:.6f} m")
            bad += 1
    print(f"check {declarator} = replay: {len(runs) - bad} of {len(runs)} runs agree "
          f"(largest time difference {worst_dt:.3f} s)")
    return bad == 0


def nearest_lcdp_bound(runs, t_d_s, source):
    """Per run with a near-source time: the distance from the source of the
    nearest LCDP that arrived by near_s + t_d_s (None if none had), and the
    nearest any vehicle's track had passed by then."""
    out = []
    for r in runs:
        if r["near_s"] is None:
            continue
        by_s = r["near_s"] + t_d_s
        arrived = [l for l in r["lcdps"] if l[0] + RECORD_DELAY_S <= by_s + 1e-9]
        lcdp = min((math.hypot(l[1] - source[0], l[2] - source[1]) for l in arrived), default=None)
        passed = min((math.hypot(p[1] - source[0], p[2] - source[1])
                      for v in r["vehicles"] for p in v["track"] if p[0] <= by_s), default=None)
        out.append((lcdp, passed))
    return out


def summarize_bound(t_d_s, bounds):
    made = [b[0] for b in bounds if b[0] is not None]
    far = [b for b in bounds if b[0] is not None and b[0] > 2.0]
    passed = sum(1 for b in far if b[1] is not None and b[1] <= 1.0)
    print(f"nearest LCDP by T_D {t_d_s:6.1f} s  runs {len(bounds)}  with an LCDP {len(made)}  "
          f"error mean {statistics.mean(made):5.2f} m  median {statistics.median(made):4.2f} m  "
          f"within 0.75 m {sum(1 for e in made if e <= 0.75)}  within 1 m {sum(1 for e in made if e <= 1.0)}  "
          f"beyond 2 m {len(far)} (a vehicle passed within 1 m of the source in {passed})")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("stream")
    ap.add_argument("--rules", nargs="*", default=None)
    ap.add_argument("--source", nargs=2, type=float, default=[20.0, 0.0])
    ap.add_argument("--dump", help="write per-run results of the first rule to this file")
    ap.add_argument("--check", metavar="DECLARATOR=RULE")
    ap.add_argument("--bound", nargs="+", type=float, metavar="T_D")
    a = ap.parse_args()
    runs = load_runs(a.stream)
    if a.bound:
        for t_d_s in a.bound:
            summarize_bound(t_d_s, nearest_lcdp_bound(runs, t_d_s, a.source))
        return
    if a.check:
        declarator, _, name = a.check.partition("=")
        if name not in RULES:
            sys.exit(f"cooperative_rules.py: no rule {name!r}; the rules are {', '.join(RULES)}")
        sys.exit(0 if check(runs, declarator, RULES[name], a.source) else 1)
    names = a.rules or list(RULES)
    for name in names:
        if name not in RULES:
            sys.exit(f"cooperative_rules.py: no rule {name!r}; the rules are {', '.join(RULES)}")
        res = replay(runs, RULES[name], a.source)
        summarize(name, res)
        if a.dump and name == names[0]:
            with open(a.dump, "w") as f:
                for x in res:
                    f.write(json.dumps(x) + "\n")


if __name__ == "__main__":
    main()
