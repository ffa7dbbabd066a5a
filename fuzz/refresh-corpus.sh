#!/usr/bin/env bash
# Refreshes the regression corpus that tests/tests/fuzz_corpus.rs replays on stable, from the
# corpus a fuzzing run grew in fuzz/corpus/<target>/:
#   tests/fuzz-corpus/<target>/ = the seeds (fuzz/seeds/extract.py: the repository's own
#   models, fixtures and test strings) + every crash-*/known-* input already kept there + a
#   sample of SAMPLE files of the libFuzzer-minimized corpus (`-merge=1`: the smallest set
#   with the same coverage features), taken in name (hash) order, at most MAX_LEN bytes each.
# The sample keeps the stable test well under its time budget (CI, 2 cores); the whole
# minimized corpus is hundreds to thousands of files. Of the sampled files that take the
# fuzz binary more than SLOW_MS (default 100 ms: the csv inputs that reach the fit), only the
# KEEP_SLOW (default 8) quickest are kept: the debug-build test runs them many times slower.
#
# Usage: fuzz/refresh-corpus.sh <target> [SAMPLE=150] [MAX_LEN=4096]
# Needs the target built (cargo +nightly fuzz build <target>; FUZZ_BIN_DIR overrides where).
set -euo pipefail
cd "$(dirname "$0")"
target=$1
sample=${2:-150}
max_len=${3:-4096}
bin=${FUZZ_BIN_DIR:-target/x86_64-unknown-linux-gnu/release}/$target
out=../tests/fuzz-corpus/$target
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

mkdir -p "$tmp/merged" "$tmp/seeds" "$out"
"$bin" -merge=1 -max_len="$max_len" "$tmp/merged" "corpus/$target" >/dev/null 2>&1
python3 seeds/extract.py "$tmp/seeds" >/dev/null
find "$out" -maxdepth 1 -type f ! -name 'crash-*' ! -name 'known-*' -delete
cp "$tmp/seeds/$target"/* "$out/"
n=0
for f in $(ls "$tmp/merged" | sort); do
    [ "$n" -ge "$sample" ] && break
    cp "$tmp/merged/$f" "$out/min-$f"
    n=$((n + 1))
done
slow_ms=${SLOW_MS:-100}
keep_slow=${KEEP_SLOW:-8}
for f in "$out"/min-*; do
    s=$(date +%s%N)
    "$bin" "$f" >/dev/null 2>&1 || true
    echo "$((($(date +%s%N) - s) / 1000000)) $f"
done | sort -n | awk -v ms="$slow_ms" '$1 > ms { print $2 }' | tail -n +"$((keep_slow + 1))" | xargs -r rm -f
echo "$target: $(ls "$out" | wc -l) files, $(cat "$out"/* | wc -c) bytes"
