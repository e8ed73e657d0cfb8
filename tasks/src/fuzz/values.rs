//! The values fields are filled with: mostly ordinary, sometimes extreme.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// Extreme numbers as RON writes them (`NaN` and `inf` are RON floats).
pub const EXTREME_NUMBERS: &[&str] = &[
    "0.0",
    "-0.0",
    "-1.0",
    "1e308",
    "-1e308",
    "1e-308",
    "5e-324",
    "-5e-324",
    "1e400",
    "NaN",
    "inf",
    "-inf",
    "18446744073709551615",
    "18446744073709551616",
    "-9223372036854775808",
    "340282366920938463463374607431768211456",
    "0",
    "-1",
    "1e-9",
    "1e9",
    "4294967296",
];

/// Ordinary numbers of the magnitudes deft's fields take (m, N, s, Hz, degrees).
const ORDINARY_NUMBERS: &[&str] = &[
    "0.0", "0.001", "0.005", "0.01", "0.02", "0.05", "0.1", "0.2", "0.5", "1.0", "2.0", "3.0",
    "10.0", "100.0", "1000.0", "-0.01", "-0.03", "0.0005", "0.0001", "45.0",
];

/// A number: ordinary four times in five, extreme otherwise.
pub fn number(rng: &mut ChaCha8Rng) -> String {
    if rng.random_bool(0.8) {
        (*pick(rng, ORDINARY_NUMBERS)).to_owned()
    } else {
        (*pick(rng, EXTREME_NUMBERS)).to_owned()
    }
}

/// A whole number: small mostly, sometimes extreme (negative, huge, a float).
pub fn whole(rng: &mut ChaCha8Rng) -> String {
    if rng.random_bool(0.8) {
        rng.random_range(0..8u32).to_string()
    } else {
        (*pick(rng, EXTREME_NUMBERS)).to_owned()
    }
}

/// Names that phases, stored values and task files share, so that a generated `start`
/// often names a generated phase.
const NAMES: &[&str] = &["a", "b", "grasp", "lift", "x", "approach"];

/// A quoted string: mostly one of a few shared names, sometimes empty, odd or huge.
pub fn string(rng: &mut ChaCha8Rng) -> String {
    match rng.random_range(0..20u32) {
        0 => "\"\"".to_owned(),
        1 => format!("\"{}\"", "x".repeat(rng.random_range(1000..200_000))),
        2 => "\"\\u{0}\\n\\\"é😀\"".to_owned(),
        3 => "\"grasp.task.ron\"".to_owned(),
        4 => "\"../reach_and_grasp.task.ron\"".to_owned(),
        _ => format!("\"{}\"", pick(rng, NAMES)),
    }
}

/// One element of `items`, uniformly.
pub fn pick<'a, T>(rng: &mut ChaCha8Rng, items: &'a [T]) -> &'a T {
    &items[rng.random_range(0..items.len())]
}
