//! The files a command writes: checked before any work, written to temporaries beside them and
//! committed together, so that a failure or a signal leaves every destination as it was.
//!
//! - An output that is the scenario or another output is refused (bad usage, exit 2): `run s.toml
//!   -o s.toml` would replace the scenario with the log.
//! - An existing output that is not a regular file (a FIFO, a device, a directory, a symbolic
//!   link, dangling or not) is refused and left untouched (exit 1): replacing it by a regular file
//!   would destroy it (as root, `-o /dev/full` would replace the device node; the rename would
//!   replace a link, not write where it points).
//! - Every output is written to a `tempfile::NamedTempFile` in its destination's directory
//!   (`.gvf` and six random characters: it fits wherever the output's name fits), and renamed
//!   over the destinations only when every one was written.
//! - SIGINT, SIGTERM and SIGHUP remove the temporaries before the process ends by the signal;
//!   SIGXFSZ becomes an ordinary write error (`EFBIG`), cleaned like any other. Only SIGKILL can
//!   leave a `.gvf??????` file behind.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::{Mutex, PoisonError};

use tempfile::NamedTempFile;

/// One file a command writes: the option that named it (`--output`) and its path.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Output<'a> {
    /// The command-line option, for messages.
    pub(crate) option: &'static str,
    /// Where the file goes.
    pub(crate) path: &'a Path,
}

/// Why the outputs were not written.
#[derive(Debug, thiserror::Error)]
pub(crate) enum OutputError {
    /// The output would replace the scenario being read (bad usage).
    #[error("{0}: is the scenario file; choose another name")]
    IsScenario(String),
    /// Two options name the same file (bad usage).
    #[error("{0} and {1} name the same file")]
    Same(String, String),
    /// The output exists and is not a regular file; it was left untouched.
    #[error("{0}: exists and is not a regular file (left untouched)")]
    NotRegular(String),
    /// The directory an option names for its files cannot take them (bad usage): the message
    /// says why.
    #[error("{0}: {1}")]
    BadDirectory(String, String),
    /// Writing or renaming failed; no destination was changed.
    #[error("{0}: cannot write: {1}")]
    Io(String, io::Error),
}

impl OutputError {
    /// Says the error; returns the exit status: 2 for bad usage, 1 for a failure to write.
    pub(crate) fn report(self) -> ExitCode {
        let code = match self {
            Self::IsScenario(_) | Self::Same(..) | Self::BadDirectory(..) => 2,
            Self::NotRegular(_) | Self::Io(..) => 1,
        };
        crate::error(code, self)
    }
}

/// A line `report: r.json` for each of `outputs`, for the summary on stdout.
pub(crate) fn listed<'a>(outputs: &'a [Output<'_>]) -> impl Iterator<Item = String> + 'a {
    outputs
        .iter()
        .map(|o| format!("{}: {}", &o.option[2..], o.path.display()))
}

fn label(o: &Output<'_>) -> String {
    format!("{} {}", o.option, o.path.display())
}

/// The directory a file at `path` is in (`.` for a bare name).
fn directory(path: &Path) -> &Path {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

/// The directory entry that writing `path` replaces: its directory resolved (symlinks, `..`),
/// then its name. A path whose directory does not exist is taken as written (absolute); writing
/// it fails later anyway.
fn entry(path: &Path) -> PathBuf {
    match (fs::canonicalize(directory(path)), path.file_name()) {
        (Ok(dir), Some(name)) => dir.join(name),
        _ => std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf()),
    }
}

/// Whether `a` and `b` are one file (the same inode: a hard link or a symlink to it).
#[cfg(unix)]
fn same_file(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (fs::metadata(a), fs::metadata(b)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn same_file(a: &Path, b: &Path) -> bool {
    matches!((fs::canonicalize(a), fs::canonicalize(b)), (Ok(a), Ok(b)) if a == b)
}

/// The outputs among `options`, `(option, path)`, that were given; refuses those that would
/// destroy the scenario, each other, or a file that is not a regular file. Call it before the
/// work, so that bad usage costs nothing.
pub(crate) fn check<'a>(
    scenario: &Path,
    options: &[(&'static str, Option<&'a Path>)],
) -> Result<Vec<Output<'a>>, OutputError> {
    let given = |&(option, path): &(_, Option<_>)| {
        Some(Output {
            option,
            path: path?,
        })
    };
    let outputs: Vec<Output<'a>> = options.iter().filter_map(given).collect();
    let scenario_entry = fs::canonicalize(scenario).unwrap_or_else(|_| entry(scenario));
    let entries: Vec<PathBuf> = outputs.iter().map(|o| entry(o.path)).collect();
    for (i, o) in outputs.iter().enumerate() {
        if entries[i] == scenario_entry || same_file(o.path, scenario) {
            return Err(OutputError::IsScenario(label(o)));
        }
        if let Some(j) = (0..i).find(|&j| entries[j] == entries[i]) {
            return Err(OutputError::Same(label(&outputs[j]), label(o)));
        }
        check_regular(o)?;
    }
    Ok(outputs)
}

fn check_regular(o: &Output<'_>) -> Result<(), OutputError> {
    if is_other_than_regular(o.path) {
        return Err(OutputError::NotRegular(label(o)));
    }
    Ok(())
}

/// Whether an entry exists at `path` that is not a regular file (the last component not followed:
/// a symbolic link is such an entry).
fn is_other_than_regular(path: &Path) -> bool {
    fs::symlink_metadata(path).is_ok_and(|m| !m.is_file())
}

/// Checks, before any work, that `dir` (given by `option`) can take files named by `name(i)`,
/// for `i` from 0: it is a directory, or it does not exist yet and its nearest existing ancestor
/// is one; files can be created there; and no such name is taken by anything but a regular file.
pub(crate) fn check_log_dir(
    option: &'static str,
    dir: &Path,
    name: &dyn Fn(u64) -> String,
) -> Result<(), OutputError> {
    let bad = |why: String| OutputError::BadDirectory(format!("{option} {}", dir.display()), why);
    let mut existing = dir;
    loop {
        match fs::metadata(existing) {
            Ok(m) if m.is_dir() => break,
            Ok(_) if existing == dir => return Err(bad("exists and is not a directory".into())),
            Ok(_) => {
                let why = format!("{} is not a directory", existing.display());
                return Err(bad(why));
            }
            Err(_) => existing = directory(existing),
        }
        if existing.as_os_str().is_empty() {
            existing = Path::new(".");
        }
    }
    // A file created and removed at once (O_TMPFILE where there is one) says whether the
    // directory takes new files.
    tempfile::tempfile_in(existing).map_err(|e| {
        bad(format!(
            "cannot create files in {}: {e}",
            existing.display()
        ))
    })?;
    if existing != dir {
        return Ok(());
    }
    let entries = fs::read_dir(dir).map_err(|e| bad(format!("cannot read: {e}")))?;
    let width = name(0).len();
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(text) = file.to_str() else { continue };
        // One of the names (same width, the index parsed back to the same name).
        let index = text
            .strip_prefix("run-")
            .and_then(|t| t.strip_suffix(".mcap"))
            .and_then(|t| t.parse::<u64>().ok());
        if text.len() != width || index.is_none_or(|i| name(i) != text) {
            continue;
        }
        if is_other_than_regular(&entry.path()) {
            return Err(bad(format!(
                "{text} exists and is not a regular file (left untouched)"
            )));
        }
    }
    Ok(())
}

/// Temporaries not yet committed, removed by the signal handler. Held locked while the
/// temporaries are renamed, so a signal waits for the commit to finish.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn pending() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    PENDING.lock().unwrap_or_else(PoisonError::into_inner)
}

/// A temporary file beside the destination of `o`, for [`commit`] to rename onto it.
pub(crate) fn stage(o: &Output<'_>) -> Result<NamedTempFile, OutputError> {
    let io = |e| OutputError::Io(label(o), e);
    check_regular(o)?;
    let dir = directory(o.path);
    // Named in the message as the output's, not as tempfile's temporary.
    match fs::metadata(dir) {
        Ok(m) if !m.is_dir() => {
            return Err(io(io::Error::new(
                io::ErrorKind::NotADirectory,
                format!("{} is not a directory", dir.display()),
            )));
        }
        Err(e) => return Err(io(e)),
        Ok(_) => {}
    }
    let mut list = pending();
    let tmp = gvf_sim::log::new_temporary(dir).map_err(io)?;
    list.push(tmp.path().to_path_buf());
    Ok(tmp)
}

/// A temporary beside the destination of `o` holding `bytes`, for [`commit`].
pub(crate) fn stage_bytes(o: &Output<'_>, bytes: &[u8]) -> Result<NamedTempFile, OutputError> {
    let mut tmp = stage(o)?;
    // Through the `File`: tempfile's own `Write` names the temporary in its errors.
    let file = tmp.as_file_mut();
    file.write_all(bytes)
        .and_then(|()| file.sync_all())
        .map_err(|e| OutputError::Io(label(o), e))?;
    Ok(tmp)
}

/// Writes every `(output, bytes)` of `files` to a temporary beside it, then renames all of them,
/// after the temporaries `written` (from [`stage`], already written), over their destinations.
/// On any failure no destination has changed and no temporary is left.
pub(crate) fn commit<'a>(
    written: Vec<(Output<'a>, NamedTempFile)>,
    files: &[(Output<'a>, &[u8])],
) -> Result<(), OutputError> {
    let result = write_and_rename(written, files);
    pending().clear();
    result
}

fn write_and_rename<'a>(
    mut staged: Vec<(Output<'a>, NamedTempFile)>,
    files: &[(Output<'a>, &[u8])],
) -> Result<(), OutputError> {
    for &(o, bytes) in files {
        staged.push((o, stage_bytes(&o, bytes)?));
    }
    let mut list = pending();
    for (o, tmp) in staged {
        tmp.persist(o.path)
            .map_err(|e| OutputError::Io(label(&o), e.error))?;
    }
    list.clear();
    Ok(())
}

/// Installs the handlers: SIGINT, SIGTERM and SIGHUP remove the pending temporaries and then end
/// the process as the signal would have; SIGXFSZ (file size limit) makes the write fail with
/// `EFBIG` instead of killing the process.
pub(crate) fn clean_up_on_signals() {
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM, SIGXFSZ};
        use std::sync::Arc;
        use std::sync::atomic::AtomicBool;

        let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
            return;
        };
        std::thread::spawn(move || {
            if let Some(sig) = signals.forever().next() {
                let list = pending();
                for p in list.iter() {
                    let _ = fs::remove_file(p);
                }
                let _ = signal_hook::low_level::emulate_default_handler(sig);
                std::process::exit(128 + sig);
            }
        });
        let _ = signal_hook::flag::register(SIGXFSZ, Arc::new(AtomicBool::new(false)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // The scenario given again (`./s.toml`), two options naming one file (`sub/../a.mcap`) and
    // the refusals of the outputs at all are tested from the command line in
    // tests/test_cli_faults.py.
    #[test]
    fn a_hard_link_is_the_scenario_and_a_namesake_elsewhere_is_not_a_duplicate() {
        let dir = tempfile::tempdir().unwrap();
        let s = dir.path().join("s.toml");
        fs::write(&s, "x").unwrap();
        let sub = dir.path().join("sub");
        fs::create_dir(&sub).unwrap();
        let (a, b) = (dir.path().join("a.mcap"), sub.join("a.mcap"));
        let options = [
            ("--output", Some(a.as_path())),
            ("--report", Some(b.as_path())),
        ];
        assert!(check(&s, &options).is_ok());
        #[cfg(unix)]
        {
            let link = dir.path().join("hard.toml");
            fs::hard_link(&s, &link).unwrap();
            let e = check(&s, &[("--output", Some(link.as_path()))]).unwrap_err();
            assert!(matches!(e, OutputError::IsScenario(_)), "{e}");
        }
        assert_eq!(fs::read_to_string(&s).unwrap(), "x");
    }

    #[test]
    fn non_regular_outputs_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let s = dir.path().join("s.toml");
        let e = check(&s, &[("--output", Some(dir.path()))]).unwrap_err();
        assert!(matches!(e, OutputError::NotRegular(_)), "{e}");
        #[cfg(unix)]
        {
            let e = check(&s, &[("--output", Some(Path::new("/dev/null")))]).unwrap_err();
            assert!(matches!(e, OutputError::NotRegular(_)), "{e}");
            let file = dir.path().join("file.csv");
            fs::write(&file, "kept").unwrap();
            for (name, to) in [
                ("link.csv", file.as_path()),
                ("dangling.csv", Path::new("no/x")),
            ] {
                let link = dir.path().join(name);
                std::os::unix::fs::symlink(to, &link).unwrap();
                let e = check(&s, &[("--output", Some(link.as_path()))]).unwrap_err();
                assert!(matches!(e, OutputError::NotRegular(_)), "{e}");
                assert!(fs::symlink_metadata(&link).unwrap().is_symlink());
            }
            assert_eq!(fs::read_to_string(&file).unwrap(), "kept");
        }
    }
}
