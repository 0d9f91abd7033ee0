#!/usr/bin/env bash
# Runs every check and test of the project: formatting, lints, docs, the Rust tests, the
# no_std build check (host and, when the target can be installed, Cortex-M4F), the C example
# against the static library (compared with the Rust runner), then builds the
# Python wheel into a local virtualenv (.venv) and runs the Python and end-to-end tests.
# Needs only the Rust toolchain (rustup) and Python 3.9+; installs everything else itself.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never

step() { printf '\n== %s\n' "$*"; }

step "the files speak of the project, not of the tracker"
# The brackets keep this line from matching its own pattern.
if git grep -nIiE 'issu[e][- ]?[0-9]|the issu[e]|befor[e] the fix'; then
  echo "error: the lines above speak of the tracker; say what the code is and does" >&2
  exit 1
fi

step "cargo fmt --check"
cargo fmt --all --check

step "cargo clippy (all targets, default and all features, warnings are errors)"
cargo clippy --workspace --all-targets --release -- -D warnings
cargo clippy --workspace --all-targets --all-features --release -- -D warnings

step "MSRV (the workspace's rust-version): no dependency declares a newer one"
# A toolchain of that version cannot be installed everywhere; where rustup has it, it builds the tree.
cargo metadata --format-version 1 --locked | python3 -c '
import json, sys
packages = json.load(sys.stdin)["packages"]
version = lambda v: tuple(int(x) for x in (v.split(".") + ["0"])[:2])
msrv = version(next(p["rust_version"] for p in packages if p["name"] == "gvf-core"))
newer = ["%s %s needs %s" % (p["name"], p["version"], p["rust_version"]) for p in packages
         if p.get("rust_version") and version(p["rust_version"]) > msrv]
sys.exit("\n".join(newer) if newer else 0)'
msrv=$(sed -n 's/^rust-version = "\(.*\)"/\1/p' Cargo.toml)
if rustup run "$msrv" rustc --version >/dev/null 2>&1; then
  cargo +"$msrv" check --workspace --all-targets --locked
fi

step "cargo doc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --release

step "cargo build + test (workspace, release, the CLI with its live view)"
# One feature set for everything (tests, examples, the CLI binary, the static library), so
# the steps below run what this step built instead of compiling the crates again.
built=(--workspace --release --features gvf-cli/live)
cargo build "${built[@]}" --lib --bins --examples --tests
cargo test "${built[@]}"

step "no_std check: gvf-core without std, linked into a #![no_std] staticlib (host)"
cargo build --manifest-path crates/gvf-nostd-check/Cargo.toml --release
if rustup target add thumbv7em-none-eabihf >/dev/null 2>&1; then
  step "no_std check: thumbv7em-none-eabihf (Cortex-M4F)"
  cargo build --manifest-path crates/gvf-nostd-check/Cargo.toml --release --target thumbv7em-none-eabihf
  step "C ABI for Cortex-M4F: gvf-ffi without std (libm, every path kind, hybrid), thumbv7em-none-eabihf"
  cargo build -p gvf-ffi --release --no-default-features --features libm,paths,hybrid --target thumbv7em-none-eabihf
else
  echo "note: 'rustup target add thumbv7em-none-eabihf' was refused here; skipping the Cortex-M4F build"
fi

step "C ABI: include/gvf.h as C++, examples/c/case2.c with the system cc, vs the Rust runner"
# The header's freshness is checked by cargo test (gvf-ffi, test `header`).
"${CXX:-c++}" -std=c++11 -fsyntax-only -Wall -Werror -x c++ include/gvf.h
"${CC:-cc}" -std=c99 -O2 -ffp-contract=off -Wall -Wextra -Werror -pedantic -Iinclude \
  examples/c/case2.c target/release/libgvf_ffi.a -lm -lpthread -ldl -o target/case2-c
target/case2-c > target/case2-c.txt
target/release/examples/c_matches_runner scenarios/paper-case2-moving-circle.toml target/case2-c.txt 1e-12

step "Python: fresh virtualenv .venv, wheel built from crates/gvf-py"
python3 -m venv .venv
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet --force-reinstall ./crates/gvf-py
# The log checker decodes with Foxglove's published protobuf descriptors, pinned to the version
# that matches the SDK's (foxglove 0.30.3); `websockets` is the live-view test's client.
.venv/bin/python -m pip install --quiet pytest tomli-w==1.2.0 numpy pandas xarray matplotlib mypy \
  mcap==1.6.0 mcap-protobuf-support==0.6.0 foxglove-schemas-protobuf==0.4.0 websockets==17.4 dask distributed pytest-xdist

step "pytest: Python module and end-to-end tests"
# Two workers, a test file each at a time (a file's tests share its fixtures and never race).
GVF_CLI="$PWD/target/release/gvf-cli" .venv/bin/python -m pytest -q -n 2 --dist loadfile crates/gvf-py/tests tests
