//! [`FormError`]: what is wrong with a value of a file, and where, as a path from the
//! item that found it.

use std::fmt;

/// One step of a path into a file's value: a named field or a positional item.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Seg {
    /// A named field.
    Field(&'static str),
    /// A positional item (list element, tuple item, newtype content).
    Index(usize),
}

/// A problem with a value of a file, found while reading or building it. The loader
/// places it at the line and column of the value it is about (`at`, relative to the item
/// that reported it) and shows every `also` place with its label.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FormError {
    /// Where, relative to the item that found it (empty: the item itself).
    pub at: Vec<Seg>,
    /// What is wrong, in one line, lowercase, without a final period.
    pub message: String,
    /// How to fix it, if there is something to say.
    pub help: Option<String>,
    /// Other places the problem involves, each with a short label (the other child of
    /// an overlap), relative to the same item.
    pub also: Vec<(Vec<Seg>, String)>,
}

impl FormError {
    /// The text that separates message and help when a form error travels through
    /// serde as a custom error message (the loader splits it again).
    pub const HELP_SEPARATOR: &'static str = "\n= help: ";

    /// A problem with the item itself.
    pub fn new(message: impl Into<String>) -> Self {
        FormError {
            at: Vec::new(),
            message: message.into(),
            help: None,
            also: Vec::new(),
        }
    }

    /// Adds a help line.
    #[must_use]
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    /// Moves the problem to `seg` below where it is now.
    #[must_use]
    pub fn under(mut self, seg: Seg) -> Self {
        self.at.insert(0, seg);
        for (path, _) in &mut self.also {
            path.insert(0, seg);
        }
        self
    }

    /// Places the problem at `path` (relative to the reporting item).
    #[must_use]
    pub fn at(mut self, path: &[Seg]) -> Self {
        self.at = path.to_vec();
        self
    }

    /// Also points at `path`, labelled.
    #[must_use]
    pub fn also_at(mut self, path: &[Seg], label: impl Into<String>) -> Self {
        self.also.push((path.to_vec(), label.into()));
        self
    }

    /// The error as a serde custom error (message and help; the place is where the
    /// deserialiser is).
    pub fn into_de<E: serde::de::Error>(self) -> E {
        E::custom(self)
    }
}

impl fmt::Display for FormError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)?;
        if let Some(help) = &self.help {
            write!(f, "{}{help}", Self::HELP_SEPARATOR)?;
        }
        Ok(())
    }
}

impl std::error::Error for FormError {}
