//! Key paths as errors name them (`obstacles[0].reactive_radius`, `wind.velocity[1]`), and
//! setting one in a TOML document without disturbing the rest of it.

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
}

/// A parsed key path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct KeyPath {
    text: String,
    steps: Vec<Step>,
}

impl KeyPath {
    /// Parses `a.b[0].c[1]`: keys are letters, digits and `_`; indices are decimal.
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
                    return bad("an index is written [N]");
                };
                let Ok(i) = i.parse::<usize>() else {
                    return bad("an index is a whole number >= 0");
                };
                steps.push(Step::Index(i));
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
            };
        }
        if item.is_table_like() || item.is_array_of_tables() {
            return Err(format!("{here} is a table; a sweep sets single values"));
        }
        *item = Item::Value(value);
        Ok(())
    }
}
