#!/usr/bin/env bash
# Sweep throughput on paper case 2 from random starts (scenarios/sweeps/case2-random-starts.toml,
# 450 s runs): gvf-cli sweep's runs/s on 2, 1 and 3 threads over the whole file (10,000 runs,
# validation and CSV included), and the sweep's cost per run against a bare stepping loop
# (Unicycle::step only, no metrics, checks or rows) over the same runs, interleaved.
# Takes about 3 to 4 minutes on a quiet 2-core machine. Environment: SWEEP_RUNS (runs of the CLI
# sweeps, default 10000), PAIRED_RUNS (runs of each bare/sweep pair, default 500), PAIRS (3).
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
file=scenarios/sweeps/case2-random-starts.toml
runs=${SWEEP_RUNS:-10000}
cargo build --release --quiet -p gvf-cli
cargo build --release --quiet -p gvf-sim --example sweep_timing
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed "s/^samples = 10000$/samples = $runs/" "$file" >"$tmp/sweep.toml"
grep -q "^samples = $runs$" "$tmp/sweep.toml"

echo "== load: $(uptime)"
echo "== bare stepping loop vs the sweep's runs (same runs, alternating)"
target/release/examples/sweep_timing "$file" "${PAIRED_RUNS:-500}" "${PAIRS:-3}"
echo "== gvf-cli sweep, $runs runs"
for threads in 2 1 3; do
  /usr/bin/time -f "whole process: CPU %U s user + %S s system, wall %e s" \
    target/release/gvf-cli sweep "$tmp/sweep.toml" --out "$tmp/t$threads.csv" --threads "$threads" 2>&1 |
    grep -v "^table: "
done
cmp "$tmp/t1.csv" "$tmp/t2.csv" && cmp "$tmp/t1.csv" "$tmp/t3.csv" &&
  echo "tables on 1, 2 and 3 threads: identical bytes"
echo "== load: $(uptime)"
