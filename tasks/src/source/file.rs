//! A source file held in memory, with its path for error messages.

use std::path::PathBuf;

use super::location::Location;

/// The default size limit for task and scenario files: 1 MiB.
pub const MAX_SOURCE_BYTES: u64 = 1 << 20;

/// The text of a source file and the path it was read from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SourceFile {
    /// The path as it should appear in error messages.
    pub path: PathBuf,
    /// The whole text of the file.
    pub text: String,
}

impl SourceFile {
    /// A source file from text already in memory (tests, stdin, generated text).
    pub fn from_text(path: impl Into<PathBuf>, text: impl Into<String>) -> SourceFile {
        SourceFile {
            path: path.into(),
            text: text.into(),
        }
    }

    /// Line `line` (1-based) without its line terminator (`\n` or `\r\n`),
    /// or `None` past the last line. An empty text has one empty line.
    pub fn line(&self, line: usize) -> Option<&str> {
        let text = line
            .checked_sub(1)
            .and_then(|n| self.text.split('\n').nth(n))?;
        Some(text.strip_suffix('\r').unwrap_or(text))
    }

    /// The location of byte `offset` (see [`Location::from_offset`]).
    pub fn location(&self, offset: usize) -> Location {
        Location::from_offset(&self.text, offset)
    }
}
