#!/usr/bin/env python3
"""SymPy peer of the n-link planar pendulum on a cart (development cross-check only).

SymPy's own benchmark model, `sympy.physics.mechanics.models.n_link_pendulum_on_cart(n)`
(Kane's method, point masses m1..mn at the link ends, a cart of mass m0, a specified
lateral force F on the cart, angles absolute from the upward vertical), timed per stage:

  derive     n_link_pendulum_on_cart(n) (builds the model and runs kanes_equations);
             fetch kane.mass_matrix and kane.forcing (the dynamic equations only,
             (n+1) x (n+1) and n+1, without the kinematic rows of *_full); replace
             q_i(t) -> q_i, u_i(t) -> q_i_dot (the kinematic equations are q' = u),
             F(t) -> F
  jacobians  Jacobians of the residual M u' - F with respect to u', u, q and F, then
             u = u' = 0 and F = 0 substituted (q stays symbolic): M0, C0, K0, B0
  cse        sympy.cse(list(M) + list(F)), default options

The cse'd program is dumped as out/pendulum_<n>_cse.txt in the plain grammar of
README.md (printer, verifier and count rule shared with peer.py), for
`derivation/tests/op_counts.rs` to count by the Rust rule.

Usage:  nice python3 pendulum_peer.py [--sizes 1,2,5,10,20] [--cap 300] [--reps 3]
"""

import argparse
import json
import os
import platform
import statistics
import sys
import time

import sympy as sp
from sympy.core.cache import clear_cache
from sympy.physics.mechanics import dynamicsymbols
from sympy.physics.mechanics.models import n_link_pendulum_on_cart

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import peer  # noqa: E402  (printer, dump, verifier and count rule are shared)

t = dynamicsymbols._t


def run_once(n):
    tm = {}
    t0 = time.perf_counter()
    kane = n_link_pendulum_on_cart(n, cart_force=True, joint_torques=False)
    M = kane.mass_matrix
    F = kane.forcing
    t1 = time.perf_counter()
    q = list(kane.q)
    u = list(kane.u)
    force = dynamicsymbols("F")
    smap = {}
    for i, (qi, ui) in enumerate(zip(q, u)):
        name = qi.func.__name__
        smap[ui.diff(t)] = sp.Symbol(name + "_ddot")
        smap[ui] = sp.Symbol(name + "_dot")
        smap[qi] = sp.Symbol(name)
    smap[force] = sp.Symbol("F")
    M_p = M.applyfunc(lambda e: e.xreplace(smap))
    F_p = F.applyfunc(lambda e: e.xreplace(smap))
    t2 = time.perf_counter()
    tm["derive_kane_s"] = t1 - t0
    tm["derive_to_symbols_s"] = t2 - t1
    tm["derive_s"] = t2 - t0

    t0 = time.perf_counter()
    qs = [smap[f] for f in q]
    qd = [smap[f] for f in u]
    qdd = [smap[f.diff(t)] for f in u]
    fs = smap[force]
    eom = M_p * sp.Matrix(qdd) - F_p
    zero = {s: 0 for s in qd + qdd + [fs]}
    M0 = eom.jacobian(qdd).xreplace(zero)
    C0 = eom.jacobian(qd).xreplace(zero)
    K0 = eom.jacobian(qs).xreplace(zero)
    B0 = eom.jacobian([fs]).xreplace(zero)
    t1 = time.perf_counter()
    tm["jacobians_s"] = t1 - t0

    exprs = list(M_p) + list(F_p)
    t0 = time.perf_counter()
    repl, reduced = sp.cse(exprs)
    t1 = time.perf_counter()
    tm["cse_s"] = t1 - t0
    tm["total_s"] = tm["derive_s"] + tm["jacobians_s"] + tm["cse_s"]
    art = dict(q=q, M=M_p, F=F_p, M0=M0, C0=C0, K0=K0, B0=B0, repl=repl, reduced=reduced)
    return tm, art


def bench(n, reps, do_verify):
    times = []
    art = None
    for r in range(reps):
        clear_cache()
        tm, art = run_once(n)
        times.append(tm)
        if r == 0 and tm["total_s"] > 5.0:
            break
    keys = times[0].keys()
    med = {k: statistics.median(tt[k] for tt in times) for k in keys}
    best = {k: min(tt[k] for tt in times) for k in keys}
    dof = n + 1
    ops, by_kind = peer.ops_stats(art["repl"], art["reduced"])
    name = f"pendulum_{n}"
    path = os.path.join(peer.OUT, f"{name}_cse.txt")
    peer.dump_program(path, art["repl"], art["reduced"], dof)
    res = dict(system=name, links=n, dof=dof, runs=len(times), median=med, best=best,
               count_ops_after_cse=ops, count_ops_after_cse_by_kind=by_kind,
               cse_temporaries=len(art["repl"]),
               linearization_nonzero_entries={k: sum(1 for e in art[k] if e != 0)
                                              for k in ("M0", "C0", "K0", "B0")},
               dump=os.path.relpath(path, HERE))
    if do_verify:
        t0 = time.perf_counter()
        art["q"] = [None] * dof
        err, counts, sym_err = peer.verify(path, art, dof)
        res["verify"] = dict(max_rel_err=err, mass_symmetry_rel_err=sym_err,
                             text_ops=counts, text_ops_total=sum(counts.values()),
                             seconds=time.perf_counter() - t0)
        if not (err < 1e-9 and sym_err < 1e-9):
            print(f"!! verification failed for {name}: err={err} sym={sym_err}", file=sys.stderr)
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="1,2,5,10,20", help="link counts n (default 1,2,5,10,20)")
    ap.add_argument("--cap", type=float, default=300.0,
                    help="skip larger n once one took longer than this many seconds")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--no-verify", action="store_true")
    args = ap.parse_args()
    os.makedirs(peer.OUT, exist_ok=True)
    sizes = [int(s) for s in args.sizes.split(",")]
    results, skipped = [], []
    prev = 0.0
    for n in sizes:
        if prev > args.cap:
            skipped.append(n)
            print(f"-- skipping n={n}: previous took {prev:.1f} s > cap {args.cap:.0f} s", flush=True)
            continue
        print(f"-- pendulum n={n} ...", flush=True)
        res = bench(n, args.reps, not args.no_verify)
        results.append(res)
        prev = res["median"]["total_s"]
        m = res["median"]
        v = res.get("verify", {})
        print(f"   derive {m['derive_s']:.3f}  jac {m['jacobians_s']:.3f}  cse {m['cse_s']:.3f}  "
              f"total {m['total_s']:.3f} s  ops {res['count_ops_after_cse']}  "
              f"text_ops {v.get('text_ops_total')}  (runs {res['runs']}, "
              f"verify err {v.get('max_rel_err', float('nan')):.1e})", flush=True)
        write(results, skipped, args)


def write(results, skipped, args):
    summary = dict(tool="sympy", sympy_version=sp.__version__, python=platform.python_version(),
                   machine=platform.machine(), cpu_count=os.cpu_count(),
                   model="sympy.physics.mechanics.models.n_link_pendulum_on_cart(n), KanesMethod",
                   cap_s=args.cap, skipped=skipped, results=results)
    with open(os.path.join(peer.OUT, "pendulum_summary.json"), "w") as fh:
        json.dump(summary, fh, indent=2)
    lines = ["| n | dof | derive_s | jacobians_s | cse_s | total_s | count_ops_after_cse | text_ops |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in results:
        m = r["median"]
        lines.append(f"| {r['links']} | {r['dof']} | {m['derive_s']:.3f} | {m['jacobians_s']:.3f} | "
                     f"{m['cse_s']:.3f} | {m['total_s']:.3f} | {r['count_ops_after_cse']} | "
                     f"{r.get('verify', {}).get('text_ops_total', '')} |")
    for n in skipped:
        lines.append(f"| {n} | {n + 1} | skipped (cap) | | | | | |")
    table = "\n".join(lines)
    with open(os.path.join(peer.OUT, "pendulum_table.md"), "w") as fh:
        fh.write(table + "\n")
    print(table, flush=True)


if __name__ == "__main__":
    main()
