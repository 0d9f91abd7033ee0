#!/usr/bin/env bash
# Flash and stack of the float law on Cortex-M4F (thumbv7em-none-eabihf), at opt-level "s"
# and "3" (fat LTO, one codegen unit, panic = abort, as firmware is built):
#   * "C ABI, 2 kinds": libgvf_ffi.a (gvf-ffi without std, libm) with only the path kinds
#     circle and line and no hybrid mode (cargo features `libm,circle,line`: the rest is not
#     built), linked with --gc-sections from the roots gvf_f32_init, gvf_f32_update_states and
#     gvf_f32_evaluate;
#   * "2 kinds+hybrid": the same with the feature `hybrid`;
#   * "C ABI": all four path kinds and the hybrid mode (`libm,paths,hybrid`);
#   * "evaluate only": that library from the root gvf_f32_evaluate alone;
#   * "core law": crates/gvf-nostd-check (the core law with one path kind, two obstacles,
#     built and evaluated in one function, no ABI layer), from its root gvf_rate;
#   * "parametric law": the same crate with its feature `parametric` (gvf-core's), the
#     parametric law on a trefoil in a moving frame, from its root gvf_parametric_rate;
#   * "parametric ABI": libgvf_ffi.a with the features `libm,circle,line,parametric`, from the
#     roots gvf_f32_parametric_init and gvf_f32_parametric_evaluate (every GVF_PATH_PARAMETRIC_*
#     kind, in the plane and in space, both laws);
#   * "2 kinds+param.": that library from the level-set roots and the parametric ones.
# .text/.rodata come from llvm-size. The stack is the deepest call chain from the roots
# (scripts/stack-depth.py: frames from -Z emit-stack-sizes, so it needs a nightly toolchain,
# call graph from the disassembly; the law has no recursion); "n/a" without nightly.
# Needs rustup, python3, llvm-size, llvm-nm, llvm-readobj and llvm-objdump (Debian: llvm). Prints a
# Markdown table.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
target=thumbv7em-none-eabihf
rustup target add "$target" >/dev/null
lld=$(find "$(rustc --print sysroot)" -name rust-lld -type f | head -n 1)
nightly=no
if rustup run nightly rustc --version >/dev/null 2>&1 && rustup +nightly target add "$target" >/dev/null 2>&1; then
  nightly=yes
fi
# Keeps the .stack_sizes sections, which the linker would otherwise drop.
script=$(mktemp)
trap 'rm -f "$script"' EXIT
printf 'SECTIONS { .stack_sizes (INFO) : { KEEP(*(.stack_sizes)) } }\nINSERT AFTER .text;\n' >"$script"

build() { # opt toolchain manifest target-dir
  local opt=$1 toolchain=$2 manifest=$3 dir=$4 flags=""
  [ "$toolchain" = nightly ] && flags="-Z emit-stack-sizes"
  CARGO_PROFILE_RELEASE_OPT_LEVEL=$opt CARGO_PROFILE_RELEASE_LTO=fat \
    CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1 CARGO_PROFILE_RELEASE_PANIC=abort RUSTFLAGS="$flags" \
    cargo "+$toolchain" build -q --release --target "$target" --target-dir "$dir" \
    --manifest-path "$manifest" $5
}

measure() { # label lib elf roots...
  local label=$1 lib=$2 elf=$3
  shift 3
  local args=(-flavor gnu --gc-sections -T "$script" -e "$1")
  for r in "$@"; do args+=(-u "$r"); done
  "$lld" "${args[@]}" -o "$elf" "$lib"
  local text rodata stack=n/a
  text=$(llvm-size -A "$elf" | awk '$1 == ".text" {print $2}')
  rodata=$(llvm-size -A "$elf" | awk '$1 == ".rodata" {print $2}')
  if [ "$nightly" = yes ]; then
    stack=$(python3 scripts/stack-depth.py "$elf" "$@")
  fi
  printf '| %-14s | %-4s | %6s | %7s | %14s |\n' "$label" "$opt" "$text" "$rodata" "$stack"
  # The law has no panic path; a panic's message formatting (core::fmt) is kilobytes.
  if llvm-nm "$elf" | grep '4core3fmt' >/dev/null; then
    echo "warning: $label ($opt) links core::fmt (a panic path?)" >&2
  fi
}

toolchain=stable
[ "$nightly" = yes ] && toolchain=nightly
echo "toolchain: $(rustc "+$toolchain" --version)"
printf '| %-14s | %-4s | %6s | %7s | %14s |\n' what opt .text .rodata "stack"
printf '|%s|\n' "----------------|------|--------|---------|----------------"
for opt in s 3; do
  dir=target/size/$opt
  for features in libm,circle,line libm,circle,line,hybrid libm,paths,hybrid libm,circle,line,parametric; do
    build "$opt" "$toolchain" crates/gvf-ffi/Cargo.toml "$dir/ffi" "--no-default-features --features $features"
    cp "$dir/ffi/$target/release/libgvf_ffi.a" "$dir/libgvf_ffi-$features.a"
  done
  roots=(gvf_f32_evaluate gvf_f32_init gvf_f32_update_states)
  measure "C ABI, 2 kinds" "$dir/libgvf_ffi-libm,circle,line.a" "$dir/abi2.elf" "${roots[@]}"
  measure "2 kinds+hybrid" "$dir/libgvf_ffi-libm,circle,line,hybrid.a" "$dir/abi2h.elf" "${roots[@]}"
  lib=$dir/libgvf_ffi-libm,paths,hybrid.a
  measure "C ABI" "$lib" "$dir/abi.elf" "${roots[@]}"
  measure "evaluate only" "$lib" "$dir/evaluate.elf" gvf_f32_evaluate
  plib=$dir/libgvf_ffi-libm,circle,line,parametric.a
  proots=(gvf_f32_parametric_evaluate gvf_f32_parametric_init)
  measure "parametric ABI" "$plib" "$dir/pabi.elf" "${proots[@]}"
  measure "2 kinds+param." "$plib" "$dir/abi2p.elf" "${roots[@]}" "${proots[@]}"
  build "$opt" "$toolchain" crates/gvf-nostd-check/Cargo.toml "$dir/core" ""
  measure "core law" "$dir/core/$target/release/libgvf_nostd_check.a" "$dir/core.elf" gvf_rate
  build "$opt" "$toolchain" crates/gvf-nostd-check/Cargo.toml "$dir/parametric" "--features parametric"
  measure "parametric law" "$dir/parametric/$target/release/libgvf_nostd_check.a" "$dir/parametric.elf" gvf_parametric_rate
done
echo "(bytes)"
