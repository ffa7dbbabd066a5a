#!/bin/sh
# The pendulum table of the README, measured side by side in one run (development tool):
# the criterion benchmark of every stage (n = 1..20), then SymPy's Kane peer for the same
# sizes, back to back on the same machine, then the one-shot scale example (n = 1..60, pool
# size and peak heap). Logs go to out/pendulum_side_by_side/. About 10 minutes on 2 cores.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
out="$here/out/pendulum_side_by_side"
mkdir -p "$out"
cd "$root"
{ date -u; uptime; } > "$out/load_before.txt"
nice cargo bench -p derivation --bench pendulum -- --noplot > "$out/criterion.log" 2>&1
{ date -u; uptime; } > "$out/load_between.txt"
(cd "$here" && nice python3 pendulum_peer.py --sizes 1,2,5,10,20 > "$out/sympy.log" 2>&1)
{ date -u; uptime; } > "$out/load_after.txt"
nice cargo run --release -q -p derivation --example pendulum_scale -- 1 2 5 10 20 40 60 \
    > "$out/scale.log" 2>&1
{ date -u; uptime; } > "$out/load_end.txt"
