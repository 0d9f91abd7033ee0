#!/usr/bin/env bash
# Instructions per run of the case-2 sweep (scenarios/sweeps/case2-random-starts.toml, 450 s
# runs, 22,500 RK4 steps each), counted by valgrind's callgrind (exact, whatever the machine's
# load): `gvf-cli sweep` on one thread over the first FEW and the first MANY runs, the
# difference over MANY - FEW runs (validation, start-up and the CSV's set-up cancel out; the
# rows stay). Needs valgrind. Environment: FEW (default 2), MANY (default 6).
#   bash scripts/sweep-instructions.sh
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
command -v valgrind >/dev/null || { echo "error: valgrind is needed (e.g. apt install valgrind)" >&2; exit 2; }
few=${FEW:-2}
many=${MANY:-6}
file=scenarios/sweeps/case2-random-starts.toml
cargo build --release --quiet -p gvf-cli
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
count() { # runs
  sed "s/^samples = 10000$/samples = $1/" "$file" >"$tmp/sweep$1.toml"
  grep -q "^samples = $1$" "$tmp/sweep$1.toml"
  valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/gvf-cli sweep \
    "$tmp/sweep$1.toml" --out "$tmp/t$1.csv" --threads 1 2>&1 >/dev/null |
    awk '/Collected :/ {print $4}'
}
a=$(count "$few")
b=$(count "$many")
python3 -c "
per_run = ($b - $a) / ($many - $few)
print(f'instructions per run {per_run:,.0f}, per RK4 step {per_run / 22500:,.1f} ({$many - $few} runs: $many - $few)')"
