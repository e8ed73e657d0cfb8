//! [`Checker`]: places errors found after a file was read (checks across values, and
//! what building finds) at the line and column of the value they are about, through the
//! file's [`SpanTree`]. Checks of single values run while the file is read (see
//! [`deft_framework::form`](mod@deft_framework::form)).

use deft_framework::form::{FormError, Seg};

use crate::source::{Diagnostic, Location, PathSeg, SourceFile, SpanTree};

/// Keeps the path of the value being looked at, and collects located diagnostics.
pub struct Checker<'a> {
    file: &'a SourceFile,
    spans: &'a SpanTree,
    path: Vec<Seg>,
    /// Everything found so far, in order of discovery.
    pub errors: Vec<Diagnostic>,
    /// Warnings: printed, but the file is still used.
    pub warnings: Vec<Diagnostic>,
}

impl<'a> Checker<'a> {
    /// A checker for values read from `file`.
    pub fn new(file: &'a SourceFile, spans: &'a SpanTree) -> Self {
        Checker {
            file,
            spans,
            path: Vec::new(),
            errors: Vec::new(),
            warnings: Vec::new(),
        }
    }

    /// Goes one step down.
    pub fn push(&mut self, seg: Seg) {
        self.path.push(seg);
    }

    /// Goes one step back up.
    pub fn pop(&mut self) {
        self.path.pop();
    }

    /// Runs `f` on the named field.
    pub fn field<R>(&mut self, name: &'static str, f: impl FnOnce(&mut Self) -> R) -> R {
        self.push(Seg::Field(name));
        let r = f(self);
        self.pop();
        r
    }

    /// Where the value at `at` below the current one starts (or its deepest existing
    /// parent).
    pub fn location_of(&self, at: &[Seg]) -> Location {
        let path: Vec<PathSeg> = self
            .path
            .iter()
            .chain(at)
            .map(|s| match *s {
                Seg::Field(f) => PathSeg::Field(f),
                Seg::Index(i) => PathSeg::Index(i),
            })
            .collect();
        self.spans.locate_prefix(&path)
    }

    /// The path of the current value.
    pub fn path(&self) -> &[Seg] {
        &self.path
    }

    /// Records a warning at its place below the current value.
    pub fn warn(&mut self, e: FormError) {
        let before = self.errors.len();
        self.report(e);
        let warning = self.errors.remove(before).into_warning();
        self.warnings.push(warning);
    }

    /// Records an error at the current value.
    pub fn error(&mut self, message: impl Into<String>, help: Option<String>) {
        let mut e = FormError::new(message);
        e.help = help;
        self.report(e);
    }

    /// Records a form's error at its place below the current value, with its other
    /// places as secondary labels.
    pub fn report(&mut self, e: FormError) {
        let primary = self.location_of(&e.at);
        let mut d = Diagnostic::at(self.file, primary, e.message);
        for (at, label) in &e.also {
            let loc = self.location_of(at);
            d = if loc == primary {
                d.with_primary_label(label.clone())
            } else {
                d.with_label_at(self.file, loc, label.clone())
            };
        }
        if let Some(help) = e.help {
            d = d.with_help(help);
        }
        self.errors.push(d);
    }

    /// The identifier written at `at` below the current value (for values serde saw
    /// only as a unit, such as a bare `Succeed`).
    pub fn identifier_at(&self, at: &[Seg]) -> String {
        let loc = self.location_of(at);
        let text = &self.file.text[loc.to_offset(&self.file.text)..];
        text.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    }
}
