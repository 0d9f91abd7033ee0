//! The committed `include/gvf.h` equals a fresh cbindgen generation from this crate.
//!
//! The entry points are stamped out by macros (one definition for `float` and `double`), which
//! cbindgen does not expand: it reads the crate after macro expansion, `rustc
//! -Zunpretty=expanded` (as `cargo expand` does, allowed on a stable toolchain by
//! `RUSTC_BOOTSTRAP=1`), built in a target directory of its own.

use std::path::Path;
use std::process::Command;

/// The crate's source with every macro expanded, in one file under `target/`.
fn expanded_source(crate_dir: &Path) -> std::path::PathBuf {
    let target = crate_dir.join("../../target/header");
    let output = Command::new(option_env!("CARGO").unwrap_or("cargo"))
        .args([
            "rustc",
            "--quiet",
            "--lib",
            "--profile=check",
            "--manifest-path",
        ])
        .arg(crate_dir.join("Cargo.toml"))
        .args(["--", "-Zunpretty=expanded"])
        .env("RUSTC_BOOTSTRAP", "1")
        .env("CARGO_TARGET_DIR", &target)
        .output()
        .expect("cargo runs");
    assert!(
        output.status.success(),
        "expanding the crate failed:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let file = target.join("gvf_ffi_expanded.rs");
    std::fs::write(&file, &output.stdout).unwrap();
    file
}

#[test]
fn header_is_fresh() {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(crate_dir.join("cbindgen.toml")).unwrap();
    let mut fresh = Vec::new();
    cbindgen::Builder::new()
        .with_src(expanded_source(crate_dir))
        .with_config(config)
        .generate()
        .expect("cbindgen generates the header")
        .write(&mut fresh);
    let header = crate_dir.join("../../include/gvf.h");
    if std::env::var_os("GVF_BLESS").is_some() {
        std::fs::write(&header, &fresh).unwrap();
    }
    let committed = std::fs::read(&header).unwrap_or_default();
    assert!(
        committed == fresh,
        "include/gvf.h is stale: regenerate with \
         `GVF_BLESS=1 cargo test --release -p gvf-ffi --test lib header`"
    );
}
