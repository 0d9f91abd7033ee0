//! Key paths as errors name them (`obstacles[0].reactive_radius`, `wind.velocity[1]`), the
//! wildcard `obstacles[*].circulation` that stands for every entry, and setting or removing one
//! in a TOML document without disturbing the rest of it.

use std::fmt::Write as _;

use toml_edit::{DocumentMut, Item, Value};

use crate::error::dotted;

/// One step of a key path.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Step {
    /// A table key.
    Key(String),
    /// An index into an array (or array of tables).
    Index(usize),
    /// `[*]`: every index (only before [`KeyPath::expand`]).
    Each,
}

/// A parsed key path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct KeyPath {
    text: String,
    steps: Vec<Step>,
}

impl KeyPath {
    /// Parses `a.b[0].c[1]`: keys are letters, digits and `_`; indices are decimal or `*`.
    pub(crate) fn parse(text: &str) -> Result<Self, String> {
        let bad = |why: &str| Err(format!("{text:?} is not a key path ({why})"));
        let mut steps = Vec::new();
        for part in text.split('.') {
            let (name, mut rest) = part.split_at(part.find('[').unwrap_or(part.len()));
            if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                return bad("write keys like obstacles[0].reactive_radius");
            }
            steps.push(Step::Key(name.to_string()));
            while !rest.is_empty() {
                let Some((i, tail)) = rest.strip_prefix('[').and_then(|r| r.split_once(']')) else {
                    return bad("an index is written [N] or [*]");
                };
                if i == "*" {
                    steps.push(Step::Each);
                } else {
                    let Ok(i) = i.parse::<usize>() else {
                        return bad("an index is a whole number >= 0 or *");
                    };
                    steps.push(Step::Index(i));
                }
                rest = tail;
            }
        }
        Ok(Self {
            text: text.to_string(),
            steps,
        })
    }

    /// The path as written.
    pub(crate) fn as_str(&self) -> &str {
        &self.text
    }

    /// The paths without wildcards that this one stands for in `doc`, in index order: `[*]`
    /// takes every entry of the array found there (the keys below it need not exist yet). An
    /// error says where the array is missing, is not an array or is empty.
    pub(crate) fn expand(&self, doc: &DocumentMut) -> Result<Vec<Self>, String> {
        let mut out = Vec::new();
        expand(doc.as_item(), &self.steps, &mut Vec::new(), &mut out)?;
        Ok(out)
    }

    /// Removes the key from `doc` (nothing to do when it is not there); an array's entry cannot
    /// be removed.
    pub(crate) fn unset(&self, doc: &mut DocumentMut) -> Result<(), String> {
        let (Step::Key(k), parent) = self.steps.split_last().expect("a path has a step") else {
            return Err(format!(
                "{} is an entry of an array; only a key can be unset",
                self.text
            ));
        };
        let mut item: &mut Item = doc.as_item_mut();
        for step in parent {
            let next = match step {
                Step::Key(k) => item.get_mut(k.as_str()),
                Step::Index(i) => item.get_mut(*i),
                Step::Each => unreachable!("expanded at load"),
            };
            match next {
                Some(next) => item = next,
                None => return Ok(()),
            }
        }
        if let Some(table) = item.as_table_like_mut() {
            table.remove(k);
        }
        Ok(())
    }

    /// Sets the key in `doc` to `value`, creating missing tables and keys (the scenario's own
    /// validation then rejects a key it does not know); an index past the end is an error.
    pub(crate) fn set(&self, doc: &mut DocumentMut, value: Value) -> Result<(), String> {
        let mut item: &mut Item = doc.as_item_mut();
        let mut here = String::new();
        let last = self.steps.len() - 1;
        for (n, step) in self.steps.iter().enumerate() {
            item = match step {
                Step::Key(k) => {
                    let Some(table) = item.as_table_like_mut() else {
                        return Err(format!("{here} is not a table"));
                    };
                    if table.get(k).is_none() {
                        if matches!(self.steps.get(n + 1), Some(Step::Index(_))) {
                            return Err(format!(
                                "{} is not in the file; write it out so that its entries can be varied",
                                dotted(&here, k)
                            ));
                        }
                        // A placeholder that the value replaces below.
                        let new = if n == last {
                            Item::Value(false.into())
                        } else {
                            toml_edit::table()
                        };
                        table.insert(k, new);
                    }
                    here = dotted(&here, k);
                    table.get_mut(k).expect("inserted above")
                }
                Step::Index(i) => {
                    let len = match &*item {
                        Item::ArrayOfTables(a) => a.len(),
                        Item::Value(Value::Array(a)) => a.len(),
                        _ => return Err(format!("{here} is not an array")),
                    };
                    if *i >= len {
                        return Err(format!(
                            "index {i} is out of range: {here} has {len} entr{}",
                            if len == 1 { "y" } else { "ies" }
                        ));
                    }
                    let _ = write!(here, "[{i}]");
                    item.get_mut(*i).expect("index checked above")
                }
                Step::Each => unreachable!("expanded at load"),
            };
        }
        if item.is_table_like() || item.is_array_of_tables() {
            return Err(format!("{here} is a table; a sweep sets single values"));
        }
        *item = Item::Value(value);
        Ok(())
    }
}

/// The text of `steps`.
fn text(steps: &[Step]) -> String {
    let mut s = String::new();
    for step in steps {
        let _ = match step {
            Step::Key(k) if s.is_empty() => write!(s, "{k}"),
            Step::Key(k) => write!(s, ".{k}"),
            Step::Index(i) => write!(s, "[{i}]"),
            Step::Each => write!(s, "[*]"),
        };
    }
    s
}

/// [`KeyPath::expand`] below `item` (`None`: not in the document), `done` the steps taken.
fn expand(
    item: &Item,
    rest: &[Step],
    done: &mut Vec<Step>,
    out: &mut Vec<KeyPath>,
) -> Result<(), String> {
    let Some((step, tail)) = rest.split_first() else {
        out.push(KeyPath {
            text: text(done),
            steps: done.clone(),
        });
        return Ok(());
    };
    if !tail.contains(&Step::Each) && *step != Step::Each {
        // No wildcard left: the rest is taken as written (`set` checks it).
        let mut steps = done.clone();
        steps.extend_from_slice(rest);
        out.push(KeyPath {
            text: text(&steps),
            steps,
        });
        return Ok(());
    }
    let next = match step {
        Step::Key(k) => item.get(k.as_str()),
        Step::Index(i) => item.get(*i),
        Step::Each => {
            let here = text(done);
            let len = match item {
                Item::ArrayOfTables(a) => a.len(),
                Item::Value(Value::Array(a)) => a.len(),
                Item::None => return Err(format!("{here} is not in the file")),
                _ => return Err(format!("{here} is not an array, so [*] matches nothing")),
            };
            if len == 0 {
                return Err(format!("{here} is empty, so [*] matches nothing"));
            }
            for i in 0..len {
                done.push(Step::Index(i));
                expand(item.get(i).expect("in range"), tail, done, out)?;
                done.pop();
            }
            return Ok(());
        }
    };
    done.push(step.clone());
    let r = match next {
        Some(next) => expand(next, tail, done, out),
        None => expand(&Item::None, tail, done, out),
    };
    done.pop();
    r
}
