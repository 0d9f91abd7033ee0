#!/usr/bin/env bash
# Peak memory of a sweep of 1,000,000 runs (a sweep keeps no time series, so memory does
# not grow with the runs): paper case 2 from random starts, shortened to 10 steps
# so that the runs are cheap; the maximum resident set size from /usr/bin/time -v (GNU time).
# The table (about 0.5 GB) goes to a temporary directory, deleted at the end. Environment:
# RUNS (default 1000000).
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
runs=${RUNS:-1000000}
cargo build --release --quiet -p gvf-cli
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed -e "s/^samples = 10000$/samples = $runs/" -e "s/^duration = 450.0$/duration = 0.2/" \
  scenarios/sweeps/case2-random-starts.toml >"$tmp/sweep.toml"
grep -q "^duration = 0.2$" "$tmp/sweep.toml"
echo "== load: $(uptime)"
/usr/bin/time -v target/release/gvf-cli sweep "$tmp/sweep.toml" --out "$tmp/t.csv" \
  --summary "$tmp/s.json" 2>"$tmp/time.txt" | head -1
grep -E "Maximum resident set size|Elapsed \(wall clock\)|User time|System time" "$tmp/time.txt"
rss_kb=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$tmp/time.txt")
echo "rows: $(($(wc -l <"$tmp/t.csv") - 1)), table $(du -h "$tmp/t.csv" | cut -f1), peak RSS $((rss_kb / 1024)) MB"
