//! A rustc-style error message about a source file.

use std::fmt;
use std::path::{Path, PathBuf};

use super::file::SourceFile;
use super::location::Location;

/// An error about a source file, rendered the way rustc renders its errors:
///
/// ```text
/// error: unknown node `MakeContcat`
///   --> tasks/library/x.task.ron:12:17
///    |
/// 12 |                 MakeContcat(speed: 0.004),
///    |                 ^
///    = help: did you mean `MakeContact`?
/// ```
///
/// Without a location only the first two lines (`error: ...` and
/// `  --> path`) are printed, followed by the help line if there is one.
/// The rendering has no trailing newline.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// The file the error is about, as it should be shown to the user.
    pub path: PathBuf,
    /// Where in the file, if the error is about one place in it.
    pub location: Option<Location>,
    /// What is wrong, in one line, lowercase, without a final period.
    pub message: String,
    /// An optional hint on how to fix it (`did you mean ...?`).
    pub help: Option<String>,
    /// The text of the line at `location` (without its line terminator),
    /// shown under the message with a caret at the column.
    pub source_line: Option<String>,
}

impl Diagnostic {
    /// An error at `loc` in `file`; the offending line is taken from the file.
    pub fn at(file: &SourceFile, loc: Location, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            path: file.path.clone(),
            location: Some(loc),
            message: message.into(),
            help: None,
            source_line: file.line(loc.line).map(str::to_owned),
        }
    }

    /// An error at byte offset `offset` of `file` (see [`Location::from_offset`]).
    pub fn at_offset(file: &SourceFile, offset: usize, message: impl Into<String>) -> Diagnostic {
        Diagnostic::at(file, file.location(offset), message)
    }

    /// An error about a whole file (cannot read it, too large, ...), with no
    /// location inside it.
    pub fn whole_file(path: impl AsRef<Path>, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            path: path.as_ref().to_path_buf(),
            location: None,
            message: message.into(),
            help: None,
            source_line: None,
        }
    }

    /// Adds (or replaces) the help line.
    #[must_use]
    pub fn with_help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    /// The rendered message, without colours; the same as its `Display`.
    pub fn render_plain(&self) -> String {
        self.to_string()
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "error: {}", self.message)?;
        let Some(loc) = self.location else {
            write!(f, "\n  --> {}", self.path.display())?;
            if let Some(help) = &self.help {
                write!(f, "\n   = help: {help}")?;
            }
            return Ok(());
        };
        let number = loc.line.to_string();
        let gutter = " ".repeat(number.len());
        write!(f, "\n{gutter}--> {}:{loc}", self.path.display())?;
        if let Some(line) = &self.source_line {
            // Reproduce tabs in the padding so the caret lines up however
            // wide the terminal renders a tab.
            let mut pad: String = line
                .chars()
                .take(loc.col.saturating_sub(1))
                .map(|c| if c == '\t' { '\t' } else { ' ' })
                .collect();
            let missing = loc
                .col
                .saturating_sub(1)
                .saturating_sub(pad.chars().count());
            pad.extend(std::iter::repeat_n(' ', missing));
            write!(f, "\n{gutter} |")?;
            if line.is_empty() {
                write!(f, "\n{number} |")?;
            } else {
                write!(f, "\n{number} | {line}")?;
            }
            write!(f, "\n{gutter} | {pad}^")?;
        }
        if let Some(help) = &self.help {
            write!(f, "\n{gutter} = help: {help}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostic {}

#[cfg(test)]
mod tests {
    use super::*;

    fn file() -> SourceFile {
        let mut text = String::new();
        for _ in 0..11 {
            text.push_str("    A,\n");
        }
        text.push_str("                MakeContcat(speed: 0.004),\n)");
        SourceFile::from_text("tasks/library/x.task.ron", text)
    }

    #[test]
    fn renders_like_rustc() {
        let d = Diagnostic::at(&file(), Location::new(12, 17), "unknown node `MakeContcat`")
            .with_help("did you mean `MakeContact`?");
        let expected = "\
error: unknown node `MakeContcat`
  --> tasks/library/x.task.ron:12:17
   |
12 |                 MakeContcat(speed: 0.004),
   |                 ^
   = help: did you mean `MakeContact`?";
        assert_eq!(d.render_plain(), expected);
        assert_eq!(d.to_string(), expected);
    }

    #[test]
    fn gutter_follows_the_line_number_width() {
        let f = SourceFile::from_text("a.ron", "Foo(\n\tx: -1,\n)");
        let d = Diagnostic::at(&f, Location::new(2, 5), "negative gain");
        assert_eq!(
            d.to_string(),
            "error: negative gain\n --> a.ron:2:5\n  |\n2 | \tx: -1,\n  | \t   ^"
        );
    }

    #[test]
    fn caret_past_the_end_of_the_line() {
        let f = SourceFile::from_text("a.ron", "Foo(");
        let d = Diagnostic::at(&f, Location::new(1, 7), "unexpected end");
        assert!(d.to_string().ends_with("1 | Foo(\n  |       ^"), "{d}");
    }

    #[test]
    fn whole_file_has_no_snippet() {
        let d = Diagnostic::whole_file("x.ron", "cannot read this file: denied");
        assert_eq!(
            d.to_string(),
            "error: cannot read this file: denied\n  --> x.ron"
        );
        let d = d.with_help("check the permissions");
        assert_eq!(
            d.to_string(),
            "error: cannot read this file: denied\n  --> x.ron\n   = help: check the permissions"
        );
    }

    #[test]
    fn location_without_source_line() {
        let f = SourceFile::from_text("a.ron", "x");
        let d = Diagnostic::at(&f, Location::new(5, 1), "beyond the end");
        assert_eq!(d.source_line, None);
        assert_eq!(d.to_string(), "error: beyond the end\n --> a.ron:5:1");
    }

    #[test]
    fn is_a_std_error() {
        let e: Box<dyn std::error::Error> = Box::new(Diagnostic::whole_file("a", "b"));
        assert!(e.to_string().starts_with("error: b"));
    }
}
