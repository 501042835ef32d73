#!/usr/bin/env python3
"""How far a change of the abstraction moved the Pareto fronts, in units of sampling error.

Usage: scripts/front-shift.py OLD_OUT NEW_OUT [SCENARIO...]
OLD_OUT and NEW_OUT hold one output directory per scenario (as `make paper OUT=...` writes).
For each scenario it compares
  - sigma_on and sigma_off (the same schedules, evaluated on both MDPs): P_targ, P_coll and
    E_energy;
  - the fronts as curves: the upper envelope of (E_energy, P_targ) and the lower envelope of
    (E_energy, P_coll) over the vertices (what mixing vertices achieves), at every vertex energy
    of either front inside the energies both cover.
Probabilities are reported in units of their sampling error sqrt(p (1 - p) / N) (N the
particles per belief, from mdp.json), energies in percent. Two independent abstractions differ
by about sqrt(2) sampling errors at one standard deviation.
"""
import json
import math
import os
import sys


def load(out, name):
    with open(os.path.join(out, name, "pareto.json")) as f:
        pareto = json.load(f)
    with open(os.path.join(out, name, "mdp.json")) as f:
        particles = json.load(f)["particles"]
    return pareto, particles


def envelope(points, upper):
    """Concave (upper) or convex (lower) envelope of (x, y) points, sorted by x."""
    pts = sorted(set(points))
    hull = []
    for p in pts:
        while len(hull) >= 2:
            (x1, y1), (x2, y2) = hull[-2], hull[-1]
            cross = (x2 - x1) * (p[1] - y1) - (y2 - y1) * (p[0] - x1)
            if (cross >= 0) if upper else (cross <= 0):
                hull.pop()
            else:
                break
        hull.append(p)
    return hull


def at(hull, x):
    for (x1, y1), (x2, y2) in zip(hull, hull[1:]):
        if x1 <= x <= x2:
            return y1 if x2 == x1 else y1 + (y2 - y1) * (x - x1) / (x2 - x1)
    if len(hull) == 1 and abs(hull[0][0] - x) < 1e-9:
        return hull[0][1]
    return None


def se(p, n):
    return math.sqrt(max(p * (1 - p), 1.0 / n) / n)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    old_out, new_out = sys.argv[1], sys.argv[2]
    names = sys.argv[3:] or sorted(d for d in os.listdir(new_out)
                                   if os.path.exists(os.path.join(new_out, d, "pareto.json")))
    print("| scenario | vertices old / new | sigma_on P_targ / P_coll [SE], E [%] | sigma_off P_targ / P_coll [SE], E [%] "
          "| front P_targ: max shift [SE] | front P_coll: max shift [SE] |")
    print("|---|---:|---|---|---:|---:|")
    for name in names:
        old, n = load(old_out, name)
        new, _ = load(new_out, name)
        cells = []
        for sched in ("sigma_on", "sigma_off"):
            a, b = old[sched]["values"], new[sched]["values"]
            cells.append("%+.1f / %+.1f, %+.2f" % (
                (b["P_targ"] - a["P_targ"]) / se(a["P_targ"], n),
                (b["P_coll"] - a["P_coll"]) / se(a["P_coll"], n),
                100 * (b["E_energy"] / a["E_energy"] - 1)))
        shifts = []
        for key, upper in (("P_targ", True), ("P_coll", False)):
            ho = envelope([(v["values"]["E_energy"], v["values"][key]) for v in old["vertices"]], upper)
            hn = envelope([(v["values"]["E_energy"], v["values"][key]) for v in new["vertices"]], upper)
            lo, hi = max(ho[0][0], hn[0][0]), min(ho[-1][0], hn[-1][0])
            worst = 0.0
            for x in sorted({p[0] for p in ho + hn}):
                if lo <= x <= hi:
                    yo, yn = at(ho, x), at(hn, x)
                    if yo is not None and yn is not None:
                        d = (yn - yo) / se(yo, n)
                        worst = d if abs(d) > abs(worst) else worst
            shifts.append("%+.1f" % worst)
        print("| %s | %d / %d | %s | %s | %s | %s |" % (name, len(old["vertices"]), len(new["vertices"]),
                                                   cells[0], cells[1], shifts[0], shifts[1]))


if __name__ == "__main__":
    main()
