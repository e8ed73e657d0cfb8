//! The plants' scenario-file forms: read from RON text as the loader reads them, with
//! their defaults and range checks, and mapped onto the plants they build.

mod hand;
mod integrator;
mod rig;

use serde::de::DeserializeOwned;

/// The ron options the task loader reads files with.
fn options() -> ron::Options {
    ron::Options::default().with_default_extension(
        ron::extensions::Extensions::UNWRAP_VARIANT_NEWTYPES
            | ron::extensions::Extensions::IMPLICIT_SOME,
    )
}

/// `text` read as a `T`.
fn read<T: DeserializeOwned>(text: &str) -> T {
    options()
        .from_str(text)
        .unwrap_or_else(|e| panic!("{text}: {e}"))
}

/// The error of reading `text` as a `T`: its message and its 1-based line and column.
fn read_error<T: DeserializeOwned + std::fmt::Debug>(text: &str) -> (String, (usize, usize)) {
    let e = options().from_str::<T>(text).unwrap_err();
    (e.code.to_string(), (e.span.start.line, e.span.start.col))
}
