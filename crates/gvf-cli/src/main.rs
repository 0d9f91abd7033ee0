//! `gvf-cli`: run a guidance scenario (TOML) and get a Foxglove MCAP log, a report of the
//! paper's objectives and, optionally, a plot.
//!
//! Exit status: 0 ran; 2 invalid or unreadable scenario, or bad usage; 1 a failure while
//! running or writing outputs; 3 (with `--strict`) an objective failed; 130 interrupted (a
//! sweep writes the runs that completed).

mod live;
mod output;
mod plot;
mod sweep;

use std::io::{self, Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use gvf_sim::{Scenario, Sweep};

use output::OutputError;
use plot::Format;

#[derive(Parser)]
#[command(
    name = "gvf-cli",
    version,
    about = "Guiding-vector-field guidance scenarios: run, log, report"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario: write the MCAP log, print the report.
    Run(RunArgs),
    /// Run a scenario's `[sweep]`: one CSV row per run, outcome rates in a summary.
    Sweep(sweep::Args),
    /// Validate a scenario (or every run of a sweep) without running it and print what would
    /// run.
    Check {
        /// The scenario file (TOML).
        scenario: PathBuf,
    },
}

/// `gvf-cli run` arguments.
#[derive(clap::Args)]
struct RunArgs {
    /// The scenario file (TOML).
    scenario: PathBuf,
    /// The MCAP log to write (default: `<scenario stem>.mcap` in the current directory).
    #[arg(long, short)]
    output: Option<PathBuf>,
    /// Also write the report as JSON here.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Also draw trajectories and φ(t) here (`.svg` or `.png`).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Exit with status 3 when an objective (O1, O2) fails.
    #[arg(long)]
    strict: bool,
    /// Print nothing but errors.
    #[arg(long, short)]
    quiet: bool,
    /// Also serve the run live over the Foxglove WebSocket protocol on 127.0.0.1 (open it
    /// in the Foxglove app); the run starts when a client subscribes.
    #[arg(long)]
    live: bool,
    /// With --live: simulated seconds per second (0: as fast as possible).
    #[arg(long, default_value_t = 1.0, requires = "live", value_parser = live::speed)]
    speed: f64,
    /// With --live: the TCP port (0: any free port, printed).
    #[arg(long, default_value_t = 8765, requires = "live")]
    port: u16,
}

/// The largest scenario file read, in bytes: a scenario is a few kB, and `check /dev/zero` must
/// end.
const MAX_SCENARIO_BYTES: u64 = 1 << 20;

/// Writes one line to stderr. A stderr that cannot be written (closed, a full device) is
/// ignored: the exit status still says what happened.
fn say(line: impl std::fmt::Display) {
    let _ = writeln!(io::stderr().lock(), "{line}");
}

/// Writes `text` to stdout; a closed pipe or a full device is an error (exit 1), not a panic.
fn print_out(text: &str) -> Result<(), ExitCode> {
    let mut out = io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| error(1, format_args!("cannot write to standard output: {e}")))
}

/// Says `error: {e}` on stderr and returns the exit status `code`.
fn error(code: u8, e: impl std::fmt::Display) -> ExitCode {
    say(format_args!("error: {e}"));
    ExitCode::from(code)
}

/// Reads at most [`MAX_SCENARIO_BYTES`] of UTF-8 text from `path`.
fn read_scenario(path: &Path) -> io::Result<String> {
    let mut bytes = Vec::new();
    std::fs::File::open(path)?
        .take(MAX_SCENARIO_BYTES + 1)
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_SCENARIO_BYTES {
        let message = format!("larger than {MAX_SCENARIO_BYTES} bytes");
        return Err(io::Error::other(message));
    }
    String::from_utf8(bytes).map_err(|_| io::Error::other("not UTF-8 text"))
}

/// Reads `path` and parses it with `parse` (a scenario or a sweep); exit 2 on error.
fn load<T, E: std::fmt::Display>(
    path: &Path,
    parse: impl FnOnce(&str) -> Result<T, E>,
) -> Result<T, ExitCode> {
    let text = read_scenario(path)
        .map_err(|e| error(2, format_args!("{}: cannot read: {e}", path.display())))?;
    parse(&text).map_err(|e| error(2, format_args!("{}: {e}", path.display())))
}

fn warn(s: &Scenario) {
    for w in s.warnings() {
        say(format_args!("warning: {w}"));
    }
}

fn summary(s: &Scenario) -> String {
    let vehicles: Vec<&str> = s.vehicles().iter().map(|v| v.name.as_str()).collect();
    format!(
        "{}: {} steps of {} s ({} s), log every {} steps, path {}, {} vehicle(s) [{}], {} obstacle(s)",
        s.name(),
        s.steps(),
        s.dt(),
        s.duration(),
        s.log_every(),
        s.path_kind().name(),
        vehicles.len(),
        vehicles.join(", "),
        s.obstacles().len()
    )
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // Help, version or a usage error; a stdout or stderr that cannot take it is exit 1.
        Err(e) => {
            return match e.print() {
                Ok(()) => ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2)),
                Err(_) => ExitCode::from(1),
            };
        }
    };
    let result = match cli.command {
        // The sweep handles SIGINT itself (it writes the runs that completed).
        Command::Sweep(args) => sweep::run(&args),
        Command::Check { scenario } => check(&scenario),
        Command::Run(args) => run(&args),
    };
    result.unwrap_or_else(|code| code)
}

fn check(scenario: &Path) -> Result<ExitCode, ExitCode> {
    // A file with a `[sweep]` table checks every run (one that is not TOML: the scenario check
    // says why).
    if read_scenario(scenario).is_ok_and(|text| Sweep::is_sweep(&text)) {
        return sweep::check(scenario);
    }
    let s = load(scenario, Scenario::from_toml)?;
    warn(&s);
    print_out(&format!("ok: {}\n", summary(&s)))?;
    Ok(ExitCode::SUCCESS)
}

fn run(a: &RunArgs) -> Result<ExitCode, ExitCode> {
    output::clean_up_on_signals();
    let s = load(&a.scenario, Scenario::from_toml)?;
    let plot = a.plot.as_deref();
    let format = plot
        .map(Format::parse)
        .transpose()
        .map_err(|e| error(2, e))?;
    let log_path = a.output.clone().unwrap_or_else(|| {
        let stem = a
            .scenario
            .file_stem()
            .map_or_else(|| "run".into(), |s| s.to_string_lossy().into_owned());
        PathBuf::from(format!("{stem}.mcap"))
    });
    let options = [
        ("--output", Some(log_path.as_path())),
        ("--report", a.report.as_deref()),
        ("--plot", plot),
    ];
    let outputs = output::check(&a.scenario, &options).map_err(OutputError::report)?;
    warn(&s);

    let result = gvf_sim::run(&s);
    let log = if a.live {
        live::log_bytes(&s, &result, a.speed, a.port)
    } else {
        gvf_sim::log::mcap_bytes(&s, &result).map_err(|e| format!("building the log: {e}"))
    };
    let mut files = vec![log.map_err(|e| error(1, e))?];
    if a.report.is_some() {
        let json = serde_json::to_string_pretty(&result.report).expect("report serialises");
        files.push(format!("{json}\n").into_bytes());
    }
    if let (Some(path), Some(format)) = (plot, format) {
        let drawn = plot::render(&gvf_sim::figure::Figure::new(&s, &result), format);
        let cannot_draw = |e| error(1, format_args!("{}: cannot draw: {e}", path.display()));
        files.push(drawn.map_err(cannot_draw)?);
    }
    let size = files[0].len();
    // The files are in the order of the outputs given.
    let staged: Vec<_> = outputs
        .iter()
        .copied()
        .zip(files.iter().map(Vec::as_slice))
        .collect();
    output::commit(Vec::new(), &staged).map_err(OutputError::report)?;
    if !a.quiet {
        let mut lines = vec![format!("log: {} ({size} bytes)", log_path.display())];
        lines.extend(output::listed(&outputs[1..]));
        print_out(&format!(
            "{}{}\n",
            result.report.to_text(),
            lines.join("\n")
        ))?;
    }
    Ok(if a.strict && !result.report.all_objectives_met() {
        ExitCode::from(3)
    } else {
        ExitCode::SUCCESS
    })
}
