//! `gvf-cli sweep`: run a scenario's `[sweep]` on every core, one CSV row per run, a summary
//! with outcome rates and their 95 % Wilson intervals.

use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use gvf_sim::figure::SweepFigure;
use gvf_sim::sweep::{Cell, Outcome, Summary};
use gvf_sim::{Sweep, log};
use indicatif::{ProgressBar, ProgressStyle};

use crate::output::{self, OutputError};
use crate::plot::Format;
use crate::{error, say};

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

/// Says `error: what: e`; exit status 1.
fn fail(what: &Path, e: impl std::fmt::Display) -> ExitCode {
    error(1, format_args!("{}: {e}", what.display()))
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
    let mut classes = Vec::new();
    for c in s.outcomes.iter().filter(|c| c.rate.count > 0) {
        let (name, n, share) = (c.outcome.as_str(), c.rate.count, 100.0 * c.rate.rate);
        let [lo, hi] = c.rate.wilson95.map(|x| 100.0 * x);
        classes.push(format!(
            "{name} {n} ({share:.1} %, 95 % CI {lo:.1}-{hi:.1})"
        ));
    }
    let (entries, runs) = (s.avoidable_entries.rate.count, s.completed);
    format!(
        "{}; avoidable entries {entries} of {runs} runs",
        classes.join(", ")
    )
}

/// Reads the sweep file at `path` (its `base` relative to the file).
fn load(path: &Path) -> Result<Sweep, ExitCode> {
    let dir = path.parent().unwrap_or(Path::new("."));
    crate::load(path, |text| Sweep::from_toml_in(text, dir))
}

/// `gvf-cli check` of a file with a `[sweep]` table: every run validated, none run.
pub(crate) fn check(path: &Path) -> Result<ExitCode, ExitCode> {
    let sweep = load(path)?;
    let invalid = |e: gvf_sim::ScenarioError| error(2, format_args!("{}: {e}", path.display()));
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
pub(crate) fn run(a: &Args) -> Result<ExitCode, ExitCode> {
    let sweep = load(&a.file)?;
    let format = a.plot.as_deref().map(Format::parse).transpose();
    let plot = a.plot.as_deref().zip(format.map_err(|e| error(2, e))?);
    // Bad output paths are refused before any work (the sweep file itself, twice the same
    // file, a FIFO or a device).
    let options = [
        ("--out", Some(a.out.as_path())),
        ("--summary", a.summary.as_deref()),
        ("--plot", a.plot.as_deref()),
    ];
    let outputs = output::check(&a.file, &options).map_err(OutputError::report)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.map_or(0, usize::from))
        .build()
        .map_err(|e| fail(Path::new("--threads"), e))?;
    let cancel = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&cancel);
    ctrlc::set_handler(move || flag.store(true, Ordering::Relaxed))
        .map_err(|e| fail(Path::new("SIGINT handler"), e))?;
    let n = sweep.len();
    let invalid = |e: gvf_sim::ScenarioError| error(2, format_args!("{}: {e}", a.file.display()));
    // Every run is checked before any runs.
    let checked = pool
        .install(|| sweep.validate(Some(&cancel)))
        .map_err(invalid)?;
    if checked && !a.quiet {
        say(format_args!(
            "{}: {n} runs checked, running on {} threads",
            sweep.name(),
            pool.current_num_threads()
        ));
    }
    let mut figure = plot
        .map(|_| SweepFigure::new(&sweep))
        .transpose()
        .map_err(invalid)?;
    let header: Vec<String> = sweep.columns().into_iter().map(|c| c.name).collect();
    // The table goes to a temporary beside it as the runs come (a reader never sees a torn
    // table), renamed onto it with the other outputs at the end.
    let cannot_write = |e| fail(&a.out, format_args!("cannot write: {e}"));
    let mut table =
        csv::Writer::from_writer(output::stage(&outputs[0]).map_err(OutputError::report)?);
    table
        .write_record(&header)
        .map_err(|e| cannot_write(e.into()))?;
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
                    let cells = row.cells();
                    write_error = table.write_record(cells.iter().map(Cell::to_csv)).err();
                }
            }
        })
    });
    bar.finish_and_clear();
    let complete = complete.map_err(|e| fail(&a.file, e))? && checked;
    let elapsed = started.elapsed().as_secs_f64();
    if let Some(e) = write_error {
        return Err(cannot_write(e.into()));
    }
    // Drawn before anything is written.
    let drawn = match (&figure, plot) {
        (Some(f), Some((path, format))) => Some(
            crate::plot::render(f, format)
                .map_err(|e| fail(path, format_args!("cannot draw: {e}")))?,
        ),
        _ => None,
    };
    let table = table
        .into_inner()
        .map_err(|e| cannot_write(e.into_error()))?;
    table.as_file().sync_all().map_err(cannot_write)?;
    let summary = sweep.summary(&acc);
    let json = a.summary.as_ref().map(|_| {
        let json = serde_json::to_string_pretty(&summary).expect("summary serialises");
        format!("{json}\n").into_bytes()
    });
    // The summary and the plot, in the order of the outputs given after the table.
    let files: Vec<_> = outputs[1..]
        .iter()
        .copied()
        .zip([json.as_deref(), drawn.as_deref()].into_iter().flatten())
        .collect();
    output::commit(vec![(outputs[0], table)], &files).map_err(OutputError::report)?;
    if !complete {
        let (done, out) = (acc.completed(), a.out.display());
        say(format_args!(
            "interrupted: {done} of {n} runs completed and written to {out}"
        ));
        return Ok(ExitCode::from(INTERRUPTED));
    }
    if let Some(dir) = &a.log_failures {
        write_logs(&sweep, &failures, dir, &cancel)?;
    }
    if !a.quiet {
        let (name, threads) = (sweep.name(), pool.current_num_threads());
        let rate = n as f64 / elapsed.max(1e-9);
        let outcomes = one_line(&summary);
        let mut lines = vec![
            format!(
                "{name}: {n} runs in {elapsed:.2} s ({rate:.0} runs/s, {threads} threads): {outcomes}"
            ),
            format!("table: {}", a.out.display()),
        ];
        lines.extend(output::listed(&outputs[1..]));
        if let Some(d) = &a.log_failures {
            let logged = failures.len();
            lines.push(format!("logs: {logged} run(s) in {}", d.display()));
        }
        crate::print_out(&(lines.join("\n") + "\n"))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Re-runs `runs` with signals and writes their MCAP logs into `dir`.
fn write_logs(
    sweep: &Sweep,
    runs: &[u64],
    dir: &Path,
    cancel: &AtomicBool,
) -> Result<(), ExitCode> {
    std::fs::create_dir_all(dir).map_err(|e| fail(dir, format_args!("cannot create: {e}")))?;
    for &i in runs {
        let s = sweep.scenario(i).map_err(|e| fail(dir, e))?;
        let options = gvf_sim::RunOptions {
            signals: true,
            cancel: Some(cancel),
        };
        let Some(result) = gvf_sim::run_with(&s, options) else {
            say("interrupted while writing the logs");
            return Err(ExitCode::from(INTERRUPTED));
        };
        let width = sweep.len().saturating_sub(1).to_string().len();
        let path = dir.join(format!("run-{i:0width$}.mcap"));
        log::write_mcap(&s, &result, &path).map_err(|e| fail(dir, e))?;
    }
    Ok(())
}
