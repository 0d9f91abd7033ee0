//! Runs a scenario file and prints its report: `cargo run --release -p gvf-sim --example report -- FILE`.
fn main() {
    let path = std::env::args()
        .nth(1)
        .expect("usage: report SCENARIO.toml");
    match gvf_sim::Scenario::from_path(std::path::Path::new(&path)) {
        Ok(s) => print!("{}", gvf_sim::run(&s).report.to_text()),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    }
}
