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

/// What each field of the C ABI's `GvfEvaluation` carries of the evaluation's fields
/// (`gvf_sim::evaluation_fields!`), in the struct's order: the published ABI stays as it is,
/// and this table says where each field went.
const C_FIELDS: &[(&str, &[&str])] = &[
    ("rate", &["rate"]),
    ("rate_unlimited", &["rate_unlimited"]),
    ("r_pd", &["r_pd"]),
    ("r_od", &["r_od"]),
    ("s_p", &["w_p"]),
    ("phi", &["phi"]),
    // `|phi| / grad_norm`.
    ("grad_norm", &["distance"]),
    // The heading error is `atan2(m_pd x m_pr, m_pd . m_pr)`, left to the caller.
    ("m_pd", &["m_pd", "heading_error"]),
    ("m_pr", &["m_pr", "heading_error"]),
    ("dominant", &["dominant"]),
    // One `GVF_FLAG_*` bit each.
    (
        "flags",
        &["singular", "infeasible", "saturated", "filtered"],
    ),
];

/// Fields the C ABI does not carry: the mode switches are seen by a caller that steps (it
/// compares the obstacle states `gvf_*_update_states` writes).
const NOT_IN_C: &[&str] = &["switched"];

/// The field names of `typedef struct NAME { ... } NAME;` in `header`.
fn c_struct_fields(header: &str, name: &str) -> Vec<String> {
    let body = header
        .split(&format!("typedef struct {name} {{"))
        .nth(1)
        .and_then(|b| b.split(&format!("}} {name};")).next())
        .unwrap_or_else(|| panic!("{name} is in the header"));
    body.lines()
        .map(str::trim)
        .filter(|l| l.ends_with(';'))
        .map(|l| {
            let decl = l.trim_end_matches(';');
            let last = decl.split_whitespace().last().expect("a declaration");
            last.split('[').next().unwrap_or(last).to_string()
        })
        .collect()
}

#[test]
fn the_c_evaluation_carries_the_evaluation_fields() {
    let header = include_str!("../../../../include/gvf.h");
    let names: Vec<&str> = C_FIELDS.iter().map(|f| f.0).collect();
    for ty in ["GvfEvaluationF32", "GvfEvaluationF64"] {
        assert_eq!(c_struct_fields(header, ty), names, "{ty}");
    }
    let mut carried: Vec<&str> = C_FIELDS.iter().flat_map(|f| f.1.iter().copied()).collect();
    carried.extend(NOT_IN_C);
    for field in gvf_sim::sample::EVALUATION_FIELDS {
        assert!(
            carried.contains(&field.name),
            "{}: not in GvfEvaluation and not listed as left out",
            field.name
        );
        if field.kind == "flag" && !NOT_IN_C.contains(&field.name) {
            let define = format!("#define GVF_FLAG_{} ", field.name.to_uppercase());
            assert!(header.contains(&define), "{define}");
        }
    }
    for name in &carried {
        assert!(
            gvf_sim::sample::EVALUATION_FIELDS
                .iter()
                .any(|f| f.name == *name),
            "{name} is no evaluation field"
        );
    }
}
