//! Reading task and scenario files: size bound, ron parse with friendly errors, then
//! value checks located at the offending line and column.

use std::fmt;
use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;

use crate::check::Checker;
use crate::source::{Diagnostic, MAX_SOURCE_BYTES, SourceFile, SpanTree, from_source};

/// How deep ron may nest values before it refuses (nodes, phases, tuples and lists all
/// count); keeps a hostile file from exhausting the stack.
pub const MAX_RON_DEPTH: usize = 128;

/// One or more diagnostics: what bad input gets, instead of a panic.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostics(pub Vec<Diagnostic>);

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
                writeln!(f)?;
            }
            write!(f, "{d}")?;
        }
        if self.0.len() > 1 {
            write!(f, "\n\n{} errors", self.0.len())?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostics {}

impl From<Diagnostic> for Diagnostics {
    fn from(d: Diagnostic) -> Self {
        Diagnostics(vec![d])
    }
}

/// A parsed, value-checked file.
pub struct Parsed<T> {
    /// What it says.
    pub spec: T,
    /// Its text, for locating later errors.
    pub file: SourceFile,
    /// Where each value starts.
    pub spans: SpanTree,
}

impl<T> Parsed<T> {
    /// A checker over this file, for checks after parsing.
    pub fn checker(&self) -> Checker<'_> {
        Checker::new(&self.file, &self.spans)
    }
}

/// The ron options of every deft file: newtype variants are written without their
/// extra parentheses (`MoveTo(target: …)`, not `MoveTo((target: …))`), an `Option`
/// field takes its value without `Some(…)`, and nesting is bounded.
pub fn ron_options() -> ron::Options {
    use ron::extensions::Extensions;
    ron::Options::default()
        .with_default_extension(Extensions::UNWRAP_VARIANT_NEWTYPES | Extensions::IMPLICIT_SOME)
        .with_recursion_limit(MAX_RON_DEPTH)
}

/// Reads `path` (at most [`MAX_SOURCE_BYTES`]) and parses it.
pub fn load<T: DeserializeOwned>(path: &Path) -> Result<Parsed<T>, Diagnostics> {
    parse(SourceFile::load(path, MAX_SOURCE_BYTES)?)
}

/// Parses text already read; every value is checked as it is read.
pub fn parse<T: DeserializeOwned>(file: SourceFile) -> Result<Parsed<T>, Diagnostics> {
    let spec: T = from_source(&file, &ron_options())?;
    let spans = SpanTree::parse(&file.text);
    Ok(Parsed { spec, file, spans })
}

/// What kind of file a text holds, from its top-level name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// `Task(...)`.
    Task,
    /// `Scenario(...)`.
    Scenario,
    /// `NodeTest(...)`: a unit test of one node or event.
    NodeTest,
}

/// Tells a task file from a scenario file by the first identifier of the text.
pub fn sniff(file: &SourceFile) -> Result<FileKind, Diagnostic> {
    let mut rest = file.text.as_str();
    loop {
        rest = rest.trim_start();
        if let Some(after) = rest.strip_prefix("//") {
            rest = after.split_once('\n').map_or("", |(_, r)| r);
        } else if let Some(after) = rest.strip_prefix("/*") {
            rest = after.split_once("*/").map_or("", |(_, r)| r);
        } else if rest.starts_with("#!") {
            rest = rest.split_once(']').map_or("", |(_, r)| r);
        } else {
            break;
        }
    }
    let word: String = rest
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect();
    match word.as_str() {
        "Task" => Ok(FileKind::Task),
        "Scenario" => Ok(FileKind::Scenario),
        "NodeTest" => Ok(FileKind::NodeTest),
        _ => {
            let offset = file.text.len() - rest.len();
            let found = if word.is_empty() {
                "something else".to_owned()
            } else {
                format!("`{word}`")
            };
            let mut d = Diagnostic::at_offset(
                file,
                offset,
                format!("expected `Task(...)`, `Scenario(...)` or `NodeTest(...)`, found {found}"),
            );
            if let Some(help) =
                crate::source::did_you_mean(&word, &["Task", "Scenario", "NodeTest"])
            {
                d = d.with_help(help);
            }
            Err(d)
        }
    }
}

/// Pushes every file under `dir`, at any depth, that `keep` accepts onto `out`, in the
/// order the directory gives (callers sort); a folder that cannot be read adds nothing.
/// How the library's scenarios, node tests, analysis and comparison files are found.
pub fn files_under(dir: &Path, keep: &dyn Fn(&Path) -> bool, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            files_under(&path, keep, out);
        } else if keep(&path) {
            out.push(path);
        }
    }
}
