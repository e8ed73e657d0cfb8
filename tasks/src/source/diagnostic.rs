//! A rustc-style error message about a source file, rendered by
//! [`annotate_snippets`] (the renderer rustc's own messages come from).

use std::fmt;
use std::path::{Path, PathBuf};

use annotate_snippets::{Annotation, AnnotationKind, Group, Level, Origin, Renderer, Snippet};

use super::file::SourceFile;
use super::location::Location;

/// A label is shown in the caret's excerpt when both lines are at most this
/// many chars long, or when it is at most [`NEAR_COLUMNS`] columns from the
/// caret. Otherwise it gets an excerpt of its own: the renderer cuts every
/// line of an excerpt by the same columns (to fit its 140-column width), so
/// a label far along a long line (a whole file written on one line) would
/// make it print the line whole.
const LONG_LINE: usize = 120;

/// See [`LONG_LINE`].
const NEAR_COLUMNS: usize = 60;

/// An error about a source file, rendered the way rustc renders its errors:
///
/// ```text
/// error: unknown node `MakeContcat`
///   --> tasks/library/x.task.ron:12:17
///    |
/// 12 |                 MakeContcat(speed: 0.004),
///    |                 ^
///    |
///    = help: did you mean `MakeContact`?
/// ```
///
/// Secondary labels ([`Diagnostic::with_label_at`]) are underlined with `-`
/// and their text; lines far apart are joined by `...`. A very long line is
/// cut around the caret. Without a location only `error: ...` and
/// `--> path` are printed, followed by the help line if there is one. The
/// rendering has no colours and no trailing newline.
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
    /// What is shown of the file. Boxed: a diagnostic is the error type of
    /// many `Result`s, which should stay small.
    shown: Box<Shown>,
}

/// The labels of a [`Diagnostic`] and the text of the lines it shows.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
struct Shown {
    /// Printed next to the caret.
    primary_label: Option<String>,
    /// Other places, each with its label.
    labels: Vec<(Location, String)>,
    /// The text of the lines shown (without line terminators), by line
    /// number: the primary one, the labels' ones, and a line between two
    /// shown lines one apart (which rustc prints rather than `...`).
    lines: Vec<(usize, String)>,
    /// A warning: printed, but does not stop the file from being used.
    warning: bool,
}

impl Diagnostic {
    /// An error at `loc` in `file`; the offending line is taken from the file.
    pub fn at(file: &SourceFile, loc: Location, message: impl Into<String>) -> Diagnostic {
        let mut d = Diagnostic {
            path: file.path.clone(),
            location: Some(loc),
            message: message.into(),
            help: None,
            shown: Box::default(),
        };
        d.keep_line(file, loc.line);
        d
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
            shown: Box::default(),
        }
    }

    /// Adds (or replaces) the help line.
    #[must_use]
    pub fn with_help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    /// Adds (or replaces) the text printed next to the caret.
    #[must_use]
    pub fn with_primary_label(mut self, label: impl Into<String>) -> Diagnostic {
        self.shown.primary_label = Some(label.into());
        self
    }

    /// Also points at `loc` in `file` (the file of the diagnostic), with
    /// `label`; the line of `loc` is taken from the file.
    #[must_use]
    pub fn with_label_at(
        mut self,
        file: &SourceFile,
        loc: Location,
        label: impl Into<String>,
    ) -> Diagnostic {
        // rustc prints the one line between two shown lines instead of `...`.
        let between: Vec<usize> = self
            .shown
            .lines
            .iter()
            .filter(|(line, _)| line.abs_diff(loc.line) == 2)
            .map(|(line, _)| (*line).min(loc.line) + 1)
            .collect();
        self.keep_line(file, loc.line);
        for line in between {
            self.keep_line(file, line);
        }
        self.shown.labels.push((loc, label.into()));
        self
    }

    /// Also points at `loc`, with `label`, on a line the diagnostic already
    /// shows (the primary line or that of a [`Diagnostic::with_label_at`]).
    /// A label on another line, whose text the diagnostic does not have, is
    /// printed as a note naming its place.
    #[must_use]
    pub fn with_label(mut self, loc: Location, label: impl Into<String>) -> Diagnostic {
        self.shown.labels.push((loc, label.into()));
        self
    }

    /// The text of the line at `location` (without its line terminator),
    /// shown under the message with a caret at the column; `None` without a
    /// location or past the end of the file.
    pub fn source_line(&self) -> Option<&str> {
        self.line_text(self.location?.line)
    }

    /// The text printed next to the caret, if any.
    pub fn primary_label(&self) -> Option<&str> {
        self.shown.primary_label.as_deref()
    }

    /// The other places the error involves, each with its label.
    pub fn labels(&self) -> &[(Location, String)] {
        &self.shown.labels
    }

    /// This diagnostic as a warning rather than an error.
    #[must_use]
    pub fn into_warning(mut self) -> Diagnostic {
        self.shown.warning = true;
        self
    }

    /// Whether it is a warning.
    pub fn is_warning(&self) -> bool {
        self.shown.warning
    }

    /// The rendered message, without colours; the same as its `Display`.
    pub fn render_plain(&self) -> String {
        self.to_string()
    }

    /// Stores the text of line `line` of `file`, unless it is already known.
    fn keep_line(&mut self, file: &SourceFile, line: usize) {
        if self.line_text(line).is_some() {
            return;
        }
        if let Some(text) = file.line(line) {
            self.shown.lines.push((line, text.to_owned()));
        }
    }

    /// The text of line `line`, if the diagnostic has it.
    fn line_text(&self, line: usize) -> Option<&str> {
        self.shown
            .lines
            .iter()
            .find(|(n, _)| *n == line)
            .map(|(_, text)| text.as_str())
    }
}

/// One place to underline: where, the label, whether it is the primary one.
#[derive(Clone, Copy)]
struct Mark<'d> {
    loc: Location,
    label: Option<&'d str>,
    primary: bool,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let path = self.path.display().to_string();
        let mut marks: Vec<Mark> = Vec::new();
        if let Some(loc) = self.location {
            marks.push(Mark {
                loc,
                label: self.primary_label(),
                primary: true,
            });
        }
        let mut notes: Vec<String> = Vec::new();
        for (loc, label) in self.labels() {
            if self.line_text(loc.line).is_some() {
                marks.push(Mark {
                    loc: *loc,
                    label: Some(label),
                    primary: false,
                });
            } else {
                notes.push(format!("{label} ({path}:{loc})"));
            }
        }

        let level = if self.is_warning() {
            Level::WARNING
        } else {
            Level::ERROR
        };
        let mut group = Group::with_title(level.primary_title(&self.message));
        match self.location {
            None => group = group.element(Origin::path(&path)),
            Some(loc) if self.source_line().is_none() => {
                group = group.element(Origin::path(&path).line(loc.line).char_column(loc.col));
                // Its labels have no primary excerpt to join: each is shown alone.
                for mark in marks.drain(..).skip(1) {
                    group = group.element(self.snippet(&path, &[mark]));
                }
            }
            Some(_) => {}
        }
        // The primary excerpt first, with the labels that fit beside it; then
        // each label too far along a long line in an excerpt of its own.
        if let Some(&first) = marks.first() {
            let (near, far): (Vec<Mark>, Vec<Mark>) =
                marks.iter().partition(|mark| self.fits_beside(first, mark));
            group = group.element(self.snippet(&path, &near));
            for mark in far {
                group = group.element(self.snippet(&path, &[mark]));
            }
        }
        for note in &notes {
            group = group.element(Level::NOTE.message(note));
        }
        if let Some(help) = &self.help {
            group = group.element(Level::HELP.message(help));
        }
        f.write_str(&Renderer::plain().render(&[group]))
    }
}

impl Diagnostic {
    /// Whether `mark` can be shown in the same excerpt as `first` without
    /// printing a long line whole: the renderer cuts all lines of an excerpt
    /// by the same columns.
    fn fits_beside(&self, first: Mark, mark: &Mark) -> bool {
        let len = |loc: Location| self.line_text(loc.line).map_or(0, |t| t.chars().count());
        (len(first.loc) <= LONG_LINE && len(mark.loc) <= LONG_LINE)
            || first.loc.col.abs_diff(mark.loc.col) <= NEAR_COLUMNS
    }

    /// An excerpt of the file showing the lines of `marks` (all known), each
    /// underlined at its column. The first mark names the excerpt's place.
    fn snippet<'d>(&'d self, path: &'d str, marks: &[Mark<'d>]) -> Snippet<'d, Annotation<'d>> {
        let first = marks.iter().map(|m| m.loc.line).min().unwrap_or(1);
        let last = marks.iter().map(|m| m.loc.line).max().unwrap_or(1);
        // The lines between are folded away by the renderer (or printed, if
        // there is just one, whose text `with_label_at` stored): unknown ones
        // are left empty.
        let mut source = String::new();
        let mut starts = Vec::with_capacity(last - first + 1);
        for line in first..=last {
            if line > first {
                source.push('\n');
            }
            starts.push(source.len());
            source.push_str(self.line_text(line).unwrap_or(""));
        }
        let annotations = marks.iter().map(|mark| {
            let start = starts[mark.loc.line - first];
            let text = self.line_text(mark.loc.line).unwrap_or("");
            let span = char_span(text, mark.loc.col);
            let kind = if mark.primary {
                AnnotationKind::Primary
            } else {
                AnnotationKind::Context
            };
            kind.span(start + span.start..start + span.end)
                .label(mark.label)
        });
        Snippet::source(source)
            .line_start(first)
            .path(path)
            .annotations(annotations.collect::<Vec<_>>())
    }
}

/// The byte range of the char at 1-based column `col` of `line`: empty at
/// the end of the line for a column past it.
fn char_span(line: &str, col: usize) -> std::ops::Range<usize> {
    match line.char_indices().nth(col.max(1) - 1) {
        Some((start, c)) => start..start + c.len_utf8(),
        None => line.len()..line.len(),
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
   |
   = help: did you mean `MakeContact`?";
        assert_eq!(d.render_plain(), expected);
        assert_eq!(d.to_string(), expected);
    }

    #[test]
    fn tabs_are_expanded_so_the_caret_lines_up() {
        let f = SourceFile::from_text("a.ron", "Foo(\n\tx: -1,\n)");
        let d = Diagnostic::at(&f, Location::new(2, 5), "negative gain");
        assert_eq!(
            d.to_string(),
            "error: negative gain\n --> a.ron:2:5\n  |\n2 |     x: -1,\n  |        ^"
        );
    }

    #[test]
    fn caret_at_the_end_of_the_line() {
        let f = SourceFile::from_text("a.ron", "Foo(");
        let d = Diagnostic::at(&f, Location::new(1, 5), "unexpected end");
        assert!(d.to_string().ends_with("1 | Foo(\n  |     ^"), "{d}");
        // Past the end: the caret stays at the end.
        let d = Diagnostic::at(&f, Location::new(1, 7), "unexpected end");
        assert!(d.to_string().ends_with("1 | Foo(\n  |     ^"), "{d}");
    }

    #[test]
    fn wide_characters_are_underlined_whole() {
        let f = SourceFile::from_text("a.ron", "(é: \"日本\")");
        let d = Diagnostic::at(&f, Location::new(1, 6), "bad name");
        assert_eq!(
            d.to_string(),
            "error: bad name\n --> a.ron:1:6\n  |\n1 | (é: \"日本\")\n  |      ^^"
        );
    }

    #[test]
    fn labels_on_the_same_and_other_lines() {
        let text = "Orthogonal([\n  Hold(a: 1),\n  Hold(a: 2),\n  Hold(a: 3),\n  Hold(a: 4),\n])";
        let f = SourceFile::from_text("o.ron", text);
        let d = Diagnostic::at(&f, Location::new(2, 3), "regions overlap")
            .with_primary_label("this region")
            .with_label_at(&f, Location::new(5, 3), "overlaps this one")
            .with_label(Location::new(2, 11), "here")
            .with_help("give them different axes");
        assert_eq!(
            d.to_string(),
            "\
error: regions overlap
 --> o.ron:2:3
  |
2 |   Hold(a: 1),
  |   ^       - here
  |   |
  |   this region
...
5 |   Hold(a: 4),
  |   - overlaps this one
  |
  = help: give them different axes"
        );
        // Two lines apart: the line between is printed, not `...`.
        let d = Diagnostic::at(&f, Location::new(2, 3), "regions overlap").with_label_at(
            &f,
            Location::new(4, 3),
            "overlaps this one",
        );
        assert_eq!(
            d.to_string(),
            "\
error: regions overlap
 --> o.ron:2:3
  |
2 |   Hold(a: 1),
  |   ^
3 |   Hold(a: 2),
4 |   Hold(a: 3),
  |   - overlaps this one"
        );
    }

    #[test]
    fn label_on_an_unknown_line_is_a_note() {
        let f = SourceFile::from_text("a.ron", "A(\n  x: 1,\n)");
        let d = Diagnostic::at(&f, Location::new(2, 6), "bad")
            .with_label(Location::new(3, 1), "closed here");
        assert_eq!(
            d.to_string(),
            "error: bad\n --> a.ron:2:6\n  |\n2 |   x: 1,\n  |      ^\n  |\n  = note: closed here (a.ron:3:1)"
        );
    }

    #[test]
    fn long_lines_are_cut_around_the_caret() {
        let mut text = "(".to_owned();
        for i in 0..5000 {
            text.push_str(&format!("a{i}: 1, "));
        }
        text.push(')');
        assert!(text.len() > 40_000);
        let f = SourceFile::from_text("one-line.ron", text.as_str());
        let at = |needle: &str| f.location(text.find(needle).unwrap());
        let d = Diagnostic::at(&f, at("a2500:"), "bad field").with_label_at(
            &f,
            at("a10:"),
            "first one",
        );
        let rendered = d.to_string();
        assert!(rendered.len() < 1000, "{rendered}");
        assert!(
            rendered.starts_with("error: bad field\n --> one-line.ron:1:"),
            "{rendered}"
        );
        assert!(
            rendered.contains(&format!(":{}\n", at("a2500:").col)),
            "{rendered}"
        );
        let lines: Vec<&str> = rendered.lines().collect();
        let caret_line = lines
            .iter()
            .position(|l| l.trim_end().ends_with('^'))
            .unwrap();
        let shown = lines[caret_line - 1];
        let caret = lines[caret_line].find('^').unwrap();
        assert!(shown.contains("..."), "{rendered}");
        assert_eq!(&shown[caret..caret + 5], "a2500", "{rendered}");
        // The far label gets its own excerpt, cut too.
        assert!(rendered.contains(" ::: one-line.ron:1:"), "{rendered}");
        assert!(rendered.contains("- first one"), "{rendered}");
    }

    #[test]
    fn odd_text_and_places_never_panic() {
        let pieces = [
            "a",
            "\r",
            "\t",
            "\u{0}",
            "\u{1b}[31m",
            "é",
            "日",
            "e\u{301}",
            "\u{202e}",
            "\u{200b}",
            "\n",
            " ",
            "(",
        ];
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = move |n: usize| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % n as u64) as usize
        };
        for _ in 0..500 {
            let text: String = (0..next(40)).map(|_| pieces[next(pieces.len())]).collect();
            let f = SourceFile::from_text("odd.ron", text);
            let mut at = || Location::new(next(6), next(12));
            let d = Diagnostic::at(&f, at(), "odd")
                .with_primary_label("here")
                .with_label_at(&f, at(), "there")
                .with_label(at(), "elsewhere")
                .with_help("h");
            assert!(d.to_string().starts_with("error: odd"));
        }
    }

    #[test]
    fn whole_file_has_no_snippet() {
        let d = Diagnostic::whole_file("x.ron", "cannot read this file: denied");
        assert_eq!(
            d.to_string(),
            "error: cannot read this file: denied\n--> x.ron"
        );
        let d = d.with_help("check the permissions");
        assert_eq!(
            d.to_string(),
            "error: cannot read this file: denied\n--> x.ron\n = help: check the permissions"
        );
    }

    #[test]
    fn location_without_source_line() {
        let f = SourceFile::from_text("a.ron", "x");
        let d = Diagnostic::at(&f, Location::new(5, 1), "beyond the end");
        assert_eq!(d.source_line(), None);
        assert_eq!(d.to_string(), "error: beyond the end\n--> a.ron:5:1");
    }

    #[test]
    fn is_a_std_error() {
        let e: Box<dyn std::error::Error> = Box::new(Diagnostic::whole_file("a", "b"));
        assert!(e.to_string().starts_with("error: b"));
    }
}
