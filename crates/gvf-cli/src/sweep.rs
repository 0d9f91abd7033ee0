//! `gvf-cli sweep`: run a scenario's `[sweep]` on every core, one CSV row per run, a summary
//! with outcome rates and their 95 % Wilson intervals.

use std::io::{IsTerminal as _, Write as _};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use gvf_sim::figure::SweepFigure;
use gvf_sim::sweep::{Outcome, Row, Summary};
use gvf_sim::{Sweep, log};
use indicatif::{ProgressBar, ProgressStyle};

use crate::output::{self, Output};

/// Exit status when interrupted (128 + SIGINT).
const INTERRUPTED: u8 = 130;

/// `gvf-cli sweep` arguments.
#[derive(clap::Args)]
pub(crate) struct Args {
    /// The scenario file with a `[sweep]` table (TOML).
    file: PathBuf,
    /// The table to write: one CSV row per run.
    #[arg(long)]
    out: PathBuf,
    /// Also write the summary (outcome counts, rates, 95 % Wilson intervals) as JSON here.
    #[arg(long)]
    summary: Option<PathBuf>,
    /// Also draw the outcome map of the starts (a sweep of starts only) or each metric against
    /// the varied key (`.svg` or `.png`).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Write the MCAP log of runs that did not converge (or entered a repulsive area) into
    /// this directory, as `run-INDEX.mcap`.
    #[arg(long)]
    log_failures: Option<PathBuf>,
    /// At most this many logs with `--log-failures` (the first failing runs by index).
    #[arg(long, default_value_t = 10, requires = "log_failures")]
    max_logs: usize,
    /// Worker threads (default: every core).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
    /// Print nothing but errors.
    #[arg(long, short)]
    quiet: bool,
}

/// The table's CSV writer into a temporary file beside `path`, renamed onto it at the end so a
/// reader never sees a torn table.
struct Table {
    csv: csv::Writer<tempfile::NamedTempFile>,
}

impl Table {
    fn create(path: &Path, header: &[String]) -> std::io::Result<Self> {
        let dir = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let mut csv = csv::Writer::from_writer(gvf_sim::log::new_temporary(dir)?);
        csv.write_record(header)?;
        Ok(Self { csv })
    }

    fn write(&mut self, row: &Row) -> std::io::Result<()> {
        self.csv
            .write_record(row.cells().iter().map(gvf_sim::sweep::Cell::to_csv))?;
        Ok(())
    }

    fn persist(self, path: &Path) -> std::io::Result<()> {
        let file = self
            .csv
            .into_inner()
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        file.as_file().sync_all()?;
        file.persist(path).map_err(|e| e.error)?;
        Ok(())
    }
}

fn fail(what: &Path, e: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {}: {e}", what.display());
    ExitCode::FAILURE
}

fn progress(n: u64, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(n);
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} runs, {per_sec}, ETA {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar
}

fn one_line(s: &Summary) -> String {
    let classes: Vec<String> = s
        .outcomes
        .iter()
        .filter(|c| c.rate.count > 0)
        .map(|c| {
            format!(
                "{} {} ({:.1} %, 95 % CI {:.1}-{:.1})",
                c.outcome.as_str(),
                c.rate.count,
                100.0 * c.rate.rate,
                100.0 * c.rate.wilson95[0],
                100.0 * c.rate.wilson95[1]
            )
        })
        .collect();
    format!(
        "{}; avoidable entries {} of {} runs",
        classes.join(", "),
        s.avoidable_entries.rate.count,
        s.completed
    )
}

/// Reads and parses a sweep file (at most the size of a scenario file); exit 2 on error.
fn load(path: &Path) -> Result<Sweep, ExitCode> {
    let text = crate::read_scenario(path).map_err(|e| {
        crate::say(format_args!("error: {}: cannot read: {e}", path.display()));
        ExitCode::from(2)
    })?;
    Sweep::from_toml(&text).map_err(|e| {
        crate::say(format_args!("error: {}: {e}", path.display()));
        ExitCode::from(2)
    })
}

/// `gvf-cli check` of a file with a `[sweep]` table: every run validated, none run. `None`
/// when the file has no `[sweep]` table (or is not TOML: the scenario check says why).
pub(crate) fn check(path: &Path) -> Option<Result<ExitCode, ExitCode>> {
    let text = crate::read_scenario(path).ok()?;
    Sweep::is_sweep(&text).then(|| check_sweep(path))
}

fn check_sweep(path: &Path) -> Result<ExitCode, ExitCode> {
    let sweep = load(path)?;
    let invalid = |e: gvf_sim::ScenarioError| {
        crate::say(format_args!("error: {}: {e}", path.display()));
        ExitCode::from(2)
    };
    // Every run is valid or the first invalid one is named; the scenario of run 0 stands for
    // the rest in the description.
    sweep.validate(None).map_err(invalid)?;
    let first = sweep.scenario(0).map_err(invalid)?;
    crate::warn(&first);
    let seed = sweep
        .seed()
        .map_or_else(String::new, |s| format!(", seed {s}"));
    crate::print_out(&format!(
        "ok: sweep of {} runs ({}{seed}) over {}, every run valid; run 0: {}\n",
        sweep.len(),
        sweep.mode().as_str(),
        sweep.keys().join(", "),
        crate::summary(&first)
    ))?;
    Ok(ExitCode::SUCCESS)
}

/// Runs the sweep.
pub(crate) fn main(a: &Args) -> ExitCode {
    let sweep = match load(&a.file) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let plot = match a
        .plot
        .as_deref()
        .map(crate::plot::Format::parse)
        .transpose()
    {
        Ok(p) => a.plot.as_deref().zip(p),
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    // Bad output paths are refused before any work (the sweep file itself, twice the same
    // file, a FIFO or a device).
    let mut outputs = vec![Output {
        option: "--out",
        path: &a.out,
    }];
    outputs.extend(a.summary.as_deref().map(|path| Output {
        option: "--summary",
        path,
    }));
    outputs.extend(a.plot.as_deref().map(|path| Output {
        option: "--plot",
        path,
    }));
    if let Err(e) = output::check(&a.file, &outputs) {
        eprintln!("error: {e}");
        return e.exit_code();
    }
    let pool = match rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.map_or(0, usize::from))
        .build()
    {
        Ok(p) => p,
        Err(e) => return fail(Path::new("--threads"), e),
    };
    let cancel = Arc::new(AtomicBool::new(false));
    {
        let cancel = Arc::clone(&cancel);
        if let Err(e) = ctrlc::set_handler(move || cancel.store(true, Ordering::Relaxed)) {
            return fail(Path::new("SIGINT handler"), e);
        }
    }
    let n = sweep.len();
    // Every run is checked before any runs.
    let checked = match pool.install(|| sweep.validate(Some(&cancel))) {
        Ok(checked) => checked,
        Err(e) => {
            eprintln!("error: {}: {e}", a.file.display());
            return ExitCode::from(2);
        }
    };
    if checked && !a.quiet {
        eprintln!(
            "{}: {n} runs checked, running on {} threads",
            sweep.name(),
            pool.current_num_threads()
        );
    }
    let mut figure = match plot.map(|_| SweepFigure::new(&sweep)).transpose() {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {}: {e}", a.file.display());
            return ExitCode::from(2);
        }
    };
    let header: Vec<String> = sweep.columns().into_iter().map(|c| c.name).collect();
    let mut table = match Table::create(&a.out, &header) {
        Ok(t) => t,
        Err(e) => return fail(&a.out, format!("cannot write: {e}")),
    };
    let bar = progress(n, a.quiet);
    bar.set_prefix(sweep.name().to_string());
    let started = Instant::now();
    let mut acc = sweep.summary_acc();
    let mut failures: Vec<u64> = Vec::new();
    let mut write_error = None;
    let tick = || bar.inc(1);
    let range = if checked { 0..n } else { 0..0 };
    let complete = pool.install(|| {
        sweep.run_range(range, Some(&cancel), &tick, |rows| {
            for row in &rows {
                acc.add(row);
                if let Some(f) = &mut figure {
                    f.add(row);
                }
                if row.outcome != Outcome::Converged && failures.len() < a.max_logs {
                    failures.push(row.index);
                }
                if write_error.is_none() {
                    write_error = table.write(row).err();
                }
            }
        })
    });
    bar.finish_and_clear();
    let complete = match complete {
        Ok(c) => c && checked,
        Err(e) => {
            eprintln!("error: {}: {e}", a.file.display());
            return ExitCode::FAILURE;
        }
    };
    let elapsed = started.elapsed().as_secs_f64();
    if let Some(e) = write_error {
        return fail(&a.out, format!("cannot write: {e}"));
    }
    // Drawn before anything is written, and written after the summary.
    let drawn = match (&figure, plot) {
        (Some(f), Some((path, format))) => match crate::plot::sweep::render(f, format) {
            Ok(bytes) => Some((path, bytes)),
            Err(e) => return fail(path, format!("cannot draw: {e}")),
        },
        _ => None,
    };
    if let Err(e) = table.persist(&a.out) {
        return fail(&a.out, format!("cannot write: {e}"));
    }
    let summary = sweep.summary(&acc);
    if let Some(path) = &a.summary {
        let json = serde_json::to_string_pretty(&summary).expect("summary serialises");
        let file = crate::output::Output {
            option: "--summary",
            path,
        };
        if let Err(e) = crate::output::commit(&[(file, format!("{json}\n").as_bytes())]) {
            eprintln!("error: {e}");
            return e.exit_code();
        }
    }
    let plot_file = |path| Output {
        option: "--plot",
        path,
    };
    if let Some((path, bytes)) = &drawn
        && let Err(e) = output::commit(&[(plot_file(path), bytes)])
    {
        eprintln!("error: {e}");
        return e.exit_code();
    }
    if !complete {
        eprintln!(
            "interrupted: {} of {n} runs completed and written to {}",
            acc.completed(),
            a.out.display()
        );
        return ExitCode::from(INTERRUPTED);
    }
    if let Some(dir) = &a.log_failures
        && let Err(code) = write_logs(&sweep, &failures, dir, &cancel)
    {
        return code;
    }
    if !a.quiet {
        let mut out = std::io::stdout().lock();
        let _ = writeln!(
            out,
            "{}: {n} runs in {elapsed:.2} s ({:.0} runs/s, {} threads): {}",
            sweep.name(),
            n as f64 / elapsed.max(1e-9),
            pool.current_num_threads(),
            one_line(&summary)
        );
        let _ = writeln!(out, "table: {}", a.out.display());
        if let Some(p) = &a.summary {
            let _ = writeln!(out, "summary: {}", p.display());
        }
        if let Some((p, _)) = &drawn {
            let _ = writeln!(out, "plot: {}", p.display());
        }
        if let Some(d) = &a.log_failures {
            let _ = writeln!(out, "logs: {} run(s) in {}", failures.len(), d.display());
        }
    }
    ExitCode::SUCCESS
}

/// Re-runs `runs` with signals and writes their MCAP logs into `dir`.
fn write_logs(
    sweep: &Sweep,
    runs: &[u64],
    dir: &Path,
    cancel: &AtomicBool,
) -> Result<(), ExitCode> {
    std::fs::create_dir_all(dir).map_err(|e| fail(dir, format!("cannot create: {e}")))?;
    for &i in runs {
        let s = sweep.scenario(i).map_err(|e| fail(dir, e))?;
        let Some(result) = gvf_sim::run_with(
            &s,
            gvf_sim::RunOptions {
                signals: true,
                cancel: Some(cancel),
            },
        ) else {
            eprintln!("interrupted while writing the logs");
            return Err(ExitCode::from(INTERRUPTED));
        };
        let width = sweep.len().saturating_sub(1).to_string().len();
        let path = dir.join(format!("run-{i:0width$}.mcap"));
        log::write_mcap(&s, &result, &path).map_err(|e| fail(dir, e))?;
    }
    Ok(())
}
