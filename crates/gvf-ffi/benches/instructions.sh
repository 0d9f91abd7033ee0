#!/usr/bin/env bash
# Instructions per evaluation of each benchmark of benches/abi.rs, counted by valgrind's
# callgrind (exact and independent of the machine's load, as a time is not; `perf stat -e
# instructions` needs hardware counters, which a virtual machine may not have). Each benchmark
# runs PASSES passes over the 1024 states and once with none; the difference over
# PASSES x 1024 is the cost of one evaluation. Needs valgrind and python3.
#   bash crates/gvf-ffi/benches/instructions.sh [PASSES] [NAME...]
set -euo pipefail
cd "$(dirname "$0")/../../.."
command -v valgrind >/dev/null || { echo "error: valgrind is needed (e.g. apt install valgrind)" >&2; exit 2; }
passes=${1:-200}
shift || true
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(rust_inlined_f64 rust_f64 c_abi_f64 rust_inlined_f64_rate rust_f64_rate
  c_abi_f64_rate rust_inlined_f32 rust_f32 c_abi_f32 rust_inlined_f32_rate rust_f32_rate c_abi_f32_rate)
bin=$(cargo bench -q -p gvf-ffi --bench abi --no-run --message-format=json 2>/dev/null |
  python3 -c 'import json,sys
for l in sys.stdin:
    m = json.loads(l)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "abi" and m.get("executable"):
        print(m["executable"])')
instructions() { # name passes
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" --count "$1" "$2" 2>&1 >/dev/null |
    awk '/Collected :/ {print $4}'
}
printf '| %-22s | %10s |\n' benchmark "instr/eval"
printf '|%s|\n' "------------------------|------------"
for n in "${names[@]}"; do
  base=$(instructions "$n" 0)
  full=$(instructions "$n" "$passes")
  printf '| %-22s | %10.1f |\n' "$n" "$(python3 -c "print(($full - $base) / ($passes * 1024))")"
done
