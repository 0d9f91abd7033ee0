//! `base = "FILE"`: a sweep file written as another scenario file plus what differs. The file's
//! tables are merged into the base's key by key (at every depth); any other value, an array of
//! tables such as `[[obstacles]]` included, replaces the base's whole. A base may have a base.

use std::path::{Path, PathBuf};

use toml_edit::{DocumentMut, TableLike};

use crate::ScenarioError;
use crate::error::one_line;

/// `text` (of a file in `dir`) with its bases merged in, `base` removed.
pub(crate) fn resolve(text: &str, dir: &Path) -> Result<DocumentMut, ScenarioError> {
    resolve_from(text, dir, &mut Vec::new())
}

/// [`resolve`], `seen` the files already on the way (a cycle is an error).
fn resolve_from(
    text: &str,
    dir: &Path,
    seen: &mut Vec<PathBuf>,
) -> Result<DocumentMut, ScenarioError> {
    let mut doc: DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| ScenarioError::new("", one_line(e.message())))?;
    let Some(base) = doc.remove("base") else {
        return Ok(doc);
    };
    let Some(name) = base.as_str() else {
        return Err(ScenarioError::new(
            "base",
            "must be the path of a scenario file (a string)",
        ));
    };
    let path = dir.join(name);
    let bad = |m: String| ScenarioError::new("base", format!("{}: {m}", path.display()));
    let real = path
        .canonicalize()
        .map_err(|e| bad(format!("cannot read: {e}")))?;
    if seen.contains(&real) {
        return Err(bad("is a base of itself (a cycle of base files)".into()));
    }
    let base_text = std::fs::read_to_string(&real).map_err(|e| bad(format!("cannot read: {e}")))?;
    seen.push(real.clone());
    let parent = real.parent().unwrap_or(Path::new("."));
    let mut merged = resolve_from(&base_text, parent, seen)
        .map_err(|e| bad(format!("{}{}", prefix(&e.key), e.message)))?;
    seen.pop();
    merge(merged.as_table_mut(), doc.as_table());
    Ok(merged)
}

/// `key: ` (nothing for an error of the whole file).
fn prefix(key: &str) -> String {
    if key.is_empty() {
        String::new()
    } else {
        format!("{key}: ")
    }
}

/// Merges `over` into `base`: tables key by key, anything else replaced.
fn merge(base: &mut dyn TableLike, over: &dyn TableLike) {
    for (k, item) in over.iter() {
        match (base.get_mut(k), item.as_table_like()) {
            (Some(b), Some(o)) if b.is_table_like() => {
                merge(b.as_table_like_mut().expect("a table"), o);
            }
            _ => {
                base.insert(k, item.clone());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_merge_and_other_values_replace() {
        let mut base: DocumentMut =
            "a = 1\n[t]\nx = 1\ny = [1, 2]\n[t.u]\nz = 1\n[[arr]]\nq = 1\n[[arr]]\nq = 2\n"
                .parse()
                .unwrap();
        let over: DocumentMut = "b = 2\n[t]\ny = [3]\n[t.u]\nw = 2\n[[arr]]\nq = 9\n"
            .parse()
            .unwrap();
        merge(base.as_table_mut(), over.as_table());
        let back: toml::Table = base.to_string().parse().unwrap();
        let want: toml::Table =
            "a = 1\nb = 2\n[t]\nx = 1\ny = [3]\n[t.u]\nz = 1\nw = 2\n[[arr]]\nq = 9\n"
                .parse()
                .unwrap();
        assert_eq!(back, want);
    }
}
