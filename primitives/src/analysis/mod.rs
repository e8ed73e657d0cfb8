//! Analysis formulas of the thesis, as functions.

pub mod transient;
