#!/usr/bin/env bash
# gvf against the plain C reference of the case-2 law (crates/gvf-plain-c/c/plain_case2.c,
# system cc -O2) on the same 1,000,000 states: the time per evaluation of each, alternated in
# one process (crates/gvf-plain-c/benches/versus_c.rs), then the instructions per evaluation of
# each entry point, counted by valgrind's callgrind on 100,000 states (exact, whatever the
# machine's load). Needs valgrind (callgrind_annotate) and python3. Environment: STATES,
# ROUNDS (of the timing).
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
command -v valgrind >/dev/null || { echo "error: valgrind is needed (e.g. apt install valgrind)" >&2; exit 2; }
echo "== load: $(uptime)"
cargo bench -q -p gvf-plain-c --bench versus_c
echo "== load: $(uptime)"
bin=$(cargo bench -q -p gvf-plain-c --bench versus_c --no-run --message-format=json 2>/dev/null |
  python3 -c 'import json,sys
for l in sys.stdin:
    m = json.loads(l)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "versus_c" and m.get("executable"):
        print(m["executable"])')
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=100000
printf '| %-10s | %-18s | %10s |\n' pass function "instr/eval"
printf '|%s|\n' "------------|--------------------|------------"
for pass in plain_c:plain_case2_rate c_abi_f64:gvf_f64_evaluate rust_f64:core_rate rust_f32:core_rate; do
  name=${pass%%:*} function=${pass#*:}
  STATES=$n ROUNDS=1 ONLY=$name valgrind --tool=callgrind --callgrind-out-file="$tmp/$name" "$bin" >/dev/null 2>&1
  # Annotated into a file first: `grep -m1` on the pipe would end callgrind_annotate with SIGPIPE,
  # which pipefail turns into this script's failure.
  callgrind_annotate --inclusive=yes --threshold=100 "$tmp/$name" >"$tmp/$name.txt"
  total=$(grep -m1 ":[^ ]*$function" "$tmp/$name.txt" | awk '{gsub(",", "", $1); print $1}')
  printf '| %-10s | %-18s | %10.1f |\n' "$name" "$function" "$(python3 -c "print($total / $n)")"
done
