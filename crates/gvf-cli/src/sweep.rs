//! `gvf-cli sweep`: run a scenario's `[sweep]` on every core, one CSV row per run, a summary
//! with outcome rates and their 95 % Wilson intervals.

use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

use gvf_sim::figure::SweepFigure;
use gvf_sim::sweep::{Cell, Outcome, Summary, SummaryAcc};
use gvf_sim::{Sweep, log};
use indicatif::{ProgressBar, ProgressStyle};
use tempfile::NamedTempFile;

use crate::output::{self, OutputError};
use crate::plot::Format;
use crate::{error, say};

/// The signals that stop a sweep: the runs that completed are written, then the process exits
/// with 128 + the signal's number.
#[cfg(unix)]
const STOP_SIGNALS: [i32; 3] = [
    signal_hook::consts::SIGINT,
    signal_hook::consts::SIGTERM,
    signal_hook::consts::SIGHUP,
];
#[cfg(not(unix))]
const STOP_SIGNALS: [i32; 2] = [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM];

/// What the signal handlers set: the flag the runs look at and the signal that came.
struct Stop {
    cancel: Arc<AtomicBool>,
    signal: Arc<AtomicUsize>,
}

impl Stop {
    /// Installs the handlers (before any work, so that a signal at any moment is handled).
    fn install() -> Result<Self, ExitCode> {
        let stop = Self {
            cancel: Arc::new(AtomicBool::new(false)),
            signal: Arc::new(AtomicUsize::new(0)),
        };
        for sig in STOP_SIGNALS {
            // The signal's number first: whoever sees the flag finds it set.
            signal_hook::flag::register_usize(sig, Arc::clone(&stop.signal), sig as usize)
                .and_then(|_| signal_hook::flag::register(sig, Arc::clone(&stop.cancel)))
                .map_err(|e| fail(Path::new("signal handler"), e))?;
        }
        Ok(stop)
    }

    /// The exit status after the signal: 128 + its number.
    fn status(&self) -> ExitCode {
        let sig = self.signal.load(Ordering::Relaxed);
        ExitCode::from(u8::try_from(128 + sig).unwrap_or(130))
    }
}

/// Parses `--threads`: 1 to [`gvf_sim::sweep::MAX_THREADS`].
fn threads(text: &str) -> Result<usize, String> {
    let t: usize = text.parse().map_err(|e| format!("{e}"))?;
    gvf_sim::sweep::threads_for(Some(t), 1).map(|_| t)
}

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
    /// Worker threads, 1 to 1024 (default: every core); never more than there are runs.
    #[arg(long, value_parser = threads)]
    threads: Option<usize>,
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

/// The most distinct warnings `check` prints for a sweep.
const MAX_WARNINGS: usize = 20;

/// `runs 0-3, 7` (at most ten ranges), or `every run`.
fn runs_text(runs: &[std::ops::Range<u64>], n: u64) -> String {
    if let [only] = runs
        && *only == (0..n)
    {
        return "every run".to_string();
    }
    let mut parts: Vec<String> = runs
        .iter()
        .take(10)
        .map(|r| match r.end - r.start {
            1 => r.start.to_string(),
            _ => format!("{}-{}", r.start, r.end - 1),
        })
        .collect();
    if runs.len() > 10 {
        parts.push("...".to_string());
    }
    let count: u64 = runs.iter().map(|r| r.end - r.start).sum();
    format!("{count} of {n} runs: {}", parts.join(", "))
}

/// `gvf-cli check` of a file with a `[sweep]` table: every run validated, none run; each
/// distinct warning is said once with the runs it applies to.
pub(crate) fn check(path: &Path) -> Result<ExitCode, ExitCode> {
    let sweep = load(path)?;
    let invalid = |e: gvf_sim::ScenarioError| error(2, format_args!("{}: {e}", path.display()));
    let n = sweep.len();
    let warnings = sweep.warnings().map_err(invalid)?;
    for (w, runs) in warnings.iter().take(MAX_WARNINGS) {
        say(format_args!("warning: {w} ({})", runs_text(runs, n)));
    }
    if warnings.len() > MAX_WARNINGS {
        let more = warnings.len() - MAX_WARNINGS;
        say(format_args!("warning: and {more} other distinct warnings"));
    }
    // The scenario of run 0 stands for the rest in the description.
    let first = sweep.scenario(0).map_err(invalid)?;
    let seed = sweep
        .seed()
        .map_or_else(String::new, |s| format!(", seed {s}"));
    crate::print_out(&format!(
        "ok: sweep of {n} runs ({}{seed}) over {}, every run valid; run 0: {}\n",
        sweep.mode().as_str(),
        sweep.keys().join(", "),
        crate::summary(&first)
    ))?;
    Ok(ExitCode::SUCCESS)
}

/// Runs the sweep.
pub(crate) fn run(a: &Args) -> Result<ExitCode, ExitCode> {
    let stop = Stop::install()?;
    let cancel = &stop.cancel;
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
    let n = sweep.len();
    if let Some(dir) = &a.log_failures {
        output::check_log_dir("--log-failures", dir, &log_names(n)).map_err(OutputError::report)?;
    }
    let threads = gvf_sim::sweep::threads_for(a.threads, n).map_err(|e| error(2, e))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| fail(Path::new("--threads"), e))?;
    let invalid = |e: gvf_sim::ScenarioError| error(2, format_args!("{}: {e}", a.file.display()));
    // Every run is checked before any runs.
    let checked = pool
        .install(|| sweep.validate(Some(cancel)))
        .map_err(invalid)?;
    if checked && !a.quiet {
        say(format_args!(
            "{}: {n} runs checked, running on {} threads",
            sweep.name(),
            pool.current_num_threads()
        ));
    }
    let figure = plot
        .map(|_| SweepFigure::new(&sweep))
        .transpose()
        .map_err(invalid)?;
    // The table goes to a temporary beside it as the runs come (a reader never sees a torn
    // table), renamed onto it with the other outputs at the end.
    let staged = output::stage(&outputs[0]).map_err(OutputError::report)?;
    let ran = run_rows(a, &sweep, &pool, checked, cancel, staged, figure)?;
    // Drawn before anything is written.
    let drawn = match (&ran.figure, plot) {
        (Some(f), Some((path, format))) => Some(
            crate::plot::render(f, format)
                .map_err(|e| fail(path, format_args!("cannot draw: {e}")))?,
        ),
        _ => None,
    };
    let summary = sweep.summary(&ran.acc);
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
    let names = log_names(n);
    let log_paths: Vec<PathBuf> = match (&a.log_failures, ran.complete) {
        (Some(dir), true) => ran.failures.iter().map(|&i| dir.join(names(i))).collect(),
        _ => Vec::new(),
    };
    // The logs are staged beside the other outputs and committed with them: all or nothing.
    let mut staged = vec![(outputs[0], ran.table)];
    let logged = match (&a.log_failures, ran.complete) {
        (Some(dir), true) => stage_logs(&sweep, &ran.failures, dir, &log_paths, cancel)?,
        _ => Some(Vec::new()),
    };
    let interrupted_in_logs = logged.is_none();
    staged.extend(logged.into_iter().flatten());
    output::commit(staged, &files).map_err(OutputError::report)?;
    if !ran.complete || interrupted_in_logs {
        let (done, out) = (ran.acc.completed(), a.out.display());
        let logs = if interrupted_in_logs {
            " (no logs written)"
        } else {
            ""
        };
        say(format_args!(
            "interrupted: {done} of {n} runs completed and written to {out}{logs}"
        ));
        return Ok(stop.status());
    }
    if !a.quiet {
        let threads = pool.current_num_threads();
        let mut lines = vec![done_line(&sweep, &summary, ran.elapsed, threads)];
        lines.push(format!("table: {}", a.out.display()));
        lines.extend(output::listed(&outputs[1..]));
        if let Some(d) = &a.log_failures {
            let logged = ran.failures.len();
            lines.push(format!("logs: {logged} run(s) in {}", d.display()));
        }
        crate::print_out(&(lines.join("\n") + "\n"))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// What the runs of a sweep leave.
struct Ran {
    /// The summary's tally of the rows.
    acc: SummaryAcc,
    /// The figure, the rows added, when `--plot` is given.
    figure: Option<SweepFigure>,
    /// The first failing runs (at most `--max-logs`), by index.
    failures: Vec<u64>,
    /// The table, written and synced, not yet renamed onto `--out`.
    table: NamedTempFile,
    /// Whether every run completed (none cancelled, every run checked).
    complete: bool,
    /// How long the runs took, s.
    elapsed: f64,
}

/// Runs every run of `sweep` on `pool` (none unless `checked`), a progress bar ticking, and
/// writes each row to the CSV table `staged` in index order as it comes.
fn run_rows(
    a: &Args,
    sweep: &Sweep,
    pool: &rayon::ThreadPool,
    checked: bool,
    cancel: &AtomicBool,
    staged: NamedTempFile,
    mut figure: Option<SweepFigure>,
) -> Result<Ran, ExitCode> {
    let n = sweep.len();
    let header: Vec<String> = sweep.columns().into_iter().map(|c| c.name).collect();
    let cannot_write = |e| fail(&a.out, format_args!("cannot write: {e}"));
    let mut table = csv::Writer::from_writer(staged);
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
        sweep.run_range(range, Some(cancel), &tick, |rows| {
            for row in &rows {
                acc.add(row)
                    .expect("run_range hands the rows over in index order");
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
    let table = table
        .into_inner()
        .map_err(|e| cannot_write(e.into_error()))?;
    table.as_file().sync_all().map_err(cannot_write)?;
    Ok(Ran {
        acc,
        figure,
        failures,
        table,
        complete,
        elapsed,
    })
}

/// The line said when a sweep of `summary` ends: its runs, time, rate, threads and outcomes.
fn done_line(sweep: &Sweep, summary: &Summary, elapsed: f64, threads: usize) -> String {
    let (name, n) = (sweep.name(), sweep.len());
    let rate = n as f64 / elapsed.max(1e-9);
    let outcomes = one_line(summary);
    format!("{name}: {n} runs in {elapsed:.2} s ({rate:.0} runs/s, {threads} threads): {outcomes}")
}

/// The name of run `i`'s log in a sweep of `n` runs (`run-07.mcap`: as wide as the last index).
fn log_names(n: u64) -> impl Fn(u64) -> String {
    let width = n.saturating_sub(1).to_string().len();
    move |i| format!("run-{i:0width$}.mcap")
}

/// Re-runs `runs` with signals and writes their MCAP logs to temporaries beside `paths` (in
/// `dir`, created if need be), for [`output::commit`]; `None` when cancelled.
#[allow(clippy::type_complexity)]
fn stage_logs<'a>(
    sweep: &Sweep,
    runs: &[u64],
    dir: &Path,
    paths: &'a [PathBuf],
    cancel: &AtomicBool,
) -> Result<Option<Vec<(output::Output<'a>, tempfile::NamedTempFile)>>, ExitCode> {
    let option = "--log-failures";
    std::fs::create_dir_all(dir).map_err(|e| fail(dir, format_args!("cannot create: {e}")))?;
    let mut staged = Vec::with_capacity(paths.len());
    for (&i, path) in runs.iter().zip(paths) {
        let s = sweep.scenario(i).map_err(|e| fail(dir, e))?;
        let options = gvf_sim::RunOptions {
            signals: true,
            cancel: Some(cancel),
        };
        let Some(result) = gvf_sim::run_with(&s, options) else {
            return Ok(None);
        };
        let o = output::Output { option, path };
        let bytes = log::mcap_bytes(&s, &result).map_err(|e| fail(path, e))?;
        staged.push((
            o,
            output::stage_bytes(&o, &bytes).map_err(OutputError::report)?,
        ));
    }
    Ok(Some(staged))
}
