#!/usr/bin/env python3
"""The README's pendulum table from one side-by-side run (development tool).

Reads the criterion medians of `cargo bench -p derivation --bench pendulum`
(target/criterion/pendulum_<stage>/<n>/new/estimates.json), SymPy's Kane peer
(out/pendulum_summary.json) and our operation counts (pinned by
derivation/tests/pendulum_op_counts.rs, passed here as --ours n=ops,...), and prints
the markdown table with the speed-ups, op-count ratios and the growth exponents
(least-squares slope of log time against log n).

Usage: python3 pendulum_table.py --ours 1=16,2=49,5=261,10=1121,20=5641
"""

import argparse
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
STAGES = ["check", "derive_split", "linearize", "cse", "all_stages"]


def median_s(stage, n):
    path = os.path.join(ROOT, "target", "criterion", f"pendulum_{stage}", str(n), "new",
                        "estimates.json")
    with open(path) as fh:
        return json.load(fh)["median"]["point_estimate"] * 1e-9


def slope(points):
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def fmt(t):
    if t >= 1:
        return f"{t:.2f} s"
    if t >= 1e-3:
        return f"{t * 1e3:.3g} ms"
    return f"{t * 1e6:.3g} µs"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ours", required=True, help="our op counts, n=ops,...")
    args = ap.parse_args()
    ours = {int(k): int(v) for k, v in (p.split("=") for p in args.ours.split(","))}
    with open(os.path.join(HERE, "out", "pendulum_summary.json")) as fh:
        sympy = {r["links"]: r for r in json.load(fh)["results"]}
    sizes = sorted(ours)
    print("| n | dof | check | derive + split | linearize | CSE | all stages | SymPy total "
          "| speed-up | ops ours | ops SymPy | ops ratio |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n in sizes:
        t = {s: median_s(s, n) for s in STAGES}
        r = sympy.get(n)
        theirs_t = r["median"]["total_s"] if r else None
        theirs_ops = r["verify"]["text_ops_total"] if r else None
        row = [str(n), str(n + 1)] + [fmt(t[s]) for s in STAGES]
        row += [fmt(theirs_t) if r else "-",
                f"{theirs_t / t['all_stages']:.0f}×" if r else "-",
                str(ours[n]), str(theirs_ops) if r else "-",
                f"{ours[n] / theirs_ops:.2f}" if r else "-"]
        print("| " + " | ".join(row) + " |")
    big = [n for n in sizes if n >= 5]
    print()
    for s in STAGES:
        print(f"growth exponent {s} (n = {big[0]}..{big[-1]}): "
              f"{slope([(n, median_s(s, n)) for n in big]):.2f}")
    print(f"growth exponent SymPy total (n = {big[0]}..{big[-1]}): "
          f"{slope([(n, sympy[n]['median']['total_s']) for n in big if n in sympy]):.2f}")


if __name__ == "__main__":
    main()
