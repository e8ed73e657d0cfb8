//! Documentation of file forms as data, so `deft list` shows every node, event, plant and
//! expectation with its fields, and the text cannot drift from the code.

/// One field of a file form.
#[derive(Clone, Copy, Debug)]
pub struct FieldDoc {
    /// Field name as written in files.
    pub name: &'static str,
    /// How a file writes its value (`number`, `(x, y, z)`, `[node, ...]`), from the
    /// field type's [`FormValue::syntax`](super::FormValue::syntax).
    pub syntax: fn() -> String,
    /// Default value as written in the source, or `None` if the field is required.
    pub default: Option<&'static str>,
    /// What it is, with its unit.
    pub doc: &'static str,
}

/// One item of a file: a node, event, plant, expectation, …
#[derive(Clone, Copy, Debug)]
pub struct ItemDoc {
    /// Name as written in files (`MoveTo`, `ForceAbove`).
    pub name: &'static str,
    /// What it does.
    pub doc: &'static str,
    /// How it is written when it is not a struct of named fields (`Serial([...])`), or
    /// `None` for `Name(field: value, ...)`.
    pub syntax: Option<&'static str>,
    /// Its named fields.
    pub fields: &'static [FieldDoc],
}

impl ItemDoc {
    /// An item written positionally (`Serial([node, ...])`, `Done`), without named fields.
    pub const fn positional(name: &'static str, syntax: &'static str, doc: &'static str) -> Self {
        ItemDoc {
            name,
            doc,
            syntax: Some(syntax),
            fields: &[],
        }
    }
}

/// A type with a file form and its documentation.
pub trait Documented {
    /// Its documentation.
    const DOC: ItemDoc;
}
