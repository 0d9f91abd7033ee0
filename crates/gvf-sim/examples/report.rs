//! Runs a scenario file, prints its report and optionally writes its log:
//! `cargo run --release -p gvf-sim --example report -- FILE.toml [LOG.mcap]`.
fn main() {
    let mut args = std::env::args().skip(1);
    let path = args.next().expect("usage: report SCENARIO.toml [LOG.mcap]");
    let s = match gvf_sim::Scenario::from_path(std::path::Path::new(&path)) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    let result = gvf_sim::run(&s);
    print!("{}", result.report.to_text());
    if let Some(log) = args.next() {
        match gvf_sim::log::write_mcap(&s, &result, std::path::Path::new(&log)) {
            Ok(n) => println!("log: {log} ({n} bytes)"),
            Err(e) => {
                eprintln!("error: {e}");
                std::process::exit(1);
            }
        }
    }
}
