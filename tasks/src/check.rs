//! Checks of values after parsing (finite numbers, ranges, names), reported at the
//! exact line and column of the offending value through the file's [`SpanTree`].

use crate::source::{Diagnostic, Location, PathSeg, SourceFile, SpanTree};

/// One step of a path into a RON value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Seg {
    /// A named field.
    Field(&'static str),
    /// A positional item (list element, tuple item, newtype content).
    Index(usize),
}

/// Walks parsed specs keeping the path of the value being checked, and collects
/// diagnostics located through the span tree.
pub struct Checker<'a> {
    file: &'a SourceFile,
    spans: &'a SpanTree,
    path: Vec<Seg>,
    /// Everything found so far, in file order of discovery.
    pub errors: Vec<Diagnostic>,
}

impl<'a> Checker<'a> {
    /// A checker for values parsed from `file`.
    pub fn new(file: &'a SourceFile, spans: &'a SpanTree) -> Self {
        Checker {
            file,
            spans,
            path: Vec::new(),
            errors: Vec::new(),
        }
    }

    /// The file being checked.
    pub fn file(&self) -> &'a SourceFile {
        self.file
    }

    /// Runs `f` with `seg` appended to the path.
    pub fn at<R>(&mut self, seg: Seg, f: impl FnOnce(&mut Self) -> R) -> R {
        self.path.push(seg);
        let r = f(self);
        self.path.pop();
        r
    }

    /// Runs `f` on the named field.
    pub fn field<R>(&mut self, name: &'static str, f: impl FnOnce(&mut Self) -> R) -> R {
        self.at(Seg::Field(name), f)
    }

    /// Runs `f` on the positional item `i`.
    pub fn index<R>(&mut self, i: usize, f: impl FnOnce(&mut Self) -> R) -> R {
        self.at(Seg::Index(i), f)
    }

    /// The name of the innermost field on the path (for messages).
    pub fn field_name(&self) -> &'static str {
        self.path
            .iter()
            .rev()
            .find_map(|s| match s {
                Seg::Field(f) => Some(*f),
                Seg::Index(_) => None,
            })
            .unwrap_or("value")
    }

    /// Where the current value starts (or its deepest existing parent).
    pub fn location(&self) -> Location {
        let path: Vec<PathSeg> = self
            .path
            .iter()
            .map(|s| match *s {
                Seg::Field(f) => PathSeg::Field(f),
                Seg::Index(i) => PathSeg::Index(i),
            })
            .collect();
        self.spans.locate_prefix(&path)
    }

    /// Records an error at the current value.
    pub fn error(&mut self, message: impl Into<String>, help: Option<String>) {
        let mut d = Diagnostic::at(self.file, self.location(), message);
        if let Some(h) = help {
            d = d.with_help(h);
        }
        self.errors.push(d);
    }

    /// The identifier written at the current value (for values serde saw only as a
    /// unit, such as a bare `Succeed`).
    pub fn identifier_here(&self) -> String {
        let loc = self.location();
        let text = &self.file.text[loc.to_offset(&self.file.text)..];
        text.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    }
}

/// A parsed value that can check itself.
pub trait Check {
    /// Records every problem of `self` (and what it contains) in `c`.
    fn check(&self, c: &mut Checker);
}

impl Check for f64 {
    fn check(&self, c: &mut Checker) {
        if !self.is_finite() {
            let name = c.field_name();
            c.error(
                format!("`{name}` is {self}: every number must be finite"),
                Some("write a finite number in SI units".into()),
            );
        }
    }
}

macro_rules! check_nothing {
    ($($t:ty),*) => { $( impl Check for $t { fn check(&self, _: &mut Checker) {} } )* };
}
check_nothing!(u8, u64, usize, bool, String);

impl<T: Check> Check for Option<T> {
    fn check(&self, c: &mut Checker) {
        if let Some(v) = self {
            v.check(c);
        }
    }
}

impl<T: Check> Check for Vec<T> {
    fn check(&self, c: &mut Checker) {
        for (i, v) in self.iter().enumerate() {
            c.index(i, |c| v.check(c));
        }
    }
}

impl<A: Check, B: Check> Check for (A, B) {
    fn check(&self, c: &mut Checker) {
        c.index(0, |c| self.0.check(c));
        c.index(1, |c| self.1.check(c));
    }
}

impl<A: Check, B: Check, C: Check> Check for (A, B, C) {
    fn check(&self, c: &mut Checker) {
        c.index(0, |c| self.0.check(c));
        c.index(1, |c| self.1.check(c));
        c.index(2, |c| self.2.check(c));
    }
}

/// `#[check(positive)]`: the number must be > 0 (non-finite values are reported by the
/// finiteness check already).
pub fn positive(x: &f64, c: &mut Checker) {
    if x.is_finite() && *x <= 0.0 {
        let name = c.field_name();
        c.error(format!("`{name}` must be greater than 0, got {x}"), None);
    }
}

/// `#[check(positive_if_set)]`: an optional number, if given, must be > 0.
pub fn positive_if_set(x: &Option<f64>, c: &mut Checker) {
    if let Some(x) = x {
        positive(x, c);
    }
}

/// `#[check(non_negative)]`: the number must be ≥ 0.
pub fn non_negative(x: &f64, c: &mut Checker) {
    if x.is_finite() && *x < 0.0 {
        let name = c.field_name();
        let help = name
            .contains("gain")
            .then(|| "a negative gain drives away from the goal".to_owned());
        c.error(format!("`{name}` must not be negative, got {x}"), help);
    }
}

/// `#[check(non_empty)]`: the text must not be empty.
pub fn non_empty(s: &str, c: &mut Checker) {
    if s.trim().is_empty() {
        let name = c.field_name();
        c.error(format!("`{name}` must not be empty"), None);
    }
}

/// `#[check(nonzero_vector)]`: a direction must have a length.
pub fn nonzero_vector(v: &(f64, f64, f64), c: &mut Checker) {
    let norm = (v.0 * v.0 + v.1 * v.1 + v.2 * v.2).sqrt();
    if norm.is_finite() && norm < 1e-9 {
        let name = c.field_name();
        c.error(format!("`{name}` must be a non-zero direction"), None);
    }
}

/// `#[check(magnitude_at_most(limit))]`: the number must lie in [−limit, limit].
pub fn magnitude_at_most(limit: f64) -> impl Fn(&f64, &mut Checker) {
    move |x, c| {
        if x.is_finite() && x.abs() > limit {
            let name = c.field_name();
            c.error(
                format!("`{name}` must lie between -{limit} and {limit}, got {x}"),
                None,
            );
        }
    }
}

/// `#[check(at_most(limit))]`: the number must be ≤ `limit`.
pub fn at_most(limit: f64) -> impl Fn(&f64, &mut Checker) {
    move |x, c| {
        if x.is_finite() && *x > limit {
            let name = c.field_name();
            c.error(format!("`{name}` must be at most {limit}, got {x}"), None);
        }
    }
}
