//! Compiles the plain C reference with the system C compiler at `-O2`, as a first C
//! implementation would be built: no `-march`, no fast-math, no contraction into FMAs.

fn main() {
    println!("cargo:rerun-if-changed=c/plain_case2.c");
    println!("cargo:rerun-if-changed=c/plain_case2.h");
    cc::Build::new()
        .file("c/plain_case2.c")
        .include("c")
        .opt_level(2)
        .flag("-std=c99")
        .flag_if_supported("-ffp-contract=off")
        .warnings_into_errors(true)
        .compile("plain_case2");
}
