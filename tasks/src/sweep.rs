//! Seed sweeps: every thesis row of some scenarios, run over a range of seeds, reduced
//! to a pass count and the spread (min, median, max) of the measured value.
//!
//! A row *holds* over a sweep when at least 99 % of its seeds land in its band: the
//! rule of NUMBERS.md ("at least 99 of 100 in band per row"). One seed in a hundred
//! may land outside, because a band two-sided around the thesis's one measured value
//! is a statement about the typical run, and the tails of a 100-draw sample reach
//! further than the thesis's single trial did.

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

use serde::Serialize;

use crate::evaluate::{ThesisRow, run};
use crate::load::Diagnostics;
use crate::parallel::map_in_order;
use crate::scenario::load_scenario;

/// Most seeds one sweep may run.
pub const MAX_SEEDS: u64 = 100_000;

/// Fraction of a sweep's seeds a row must pass to hold (NUMBERS.md: 99 of 100).
pub const REQUIRED_PASS_FRACTION: f64 = 0.99;

/// An inclusive range of seeds, written `A..B` (or `A..=B`, the same) or `N` for one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SeedRange {
    /// The first seed.
    pub first: u64,
    /// The last seed, included.
    pub last: u64,
}

impl SeedRange {
    /// The seeds in order.
    pub fn seeds(self) -> impl Iterator<Item = u64> {
        self.first..=self.last
    }

    /// How many seeds (at least one).
    pub fn count(self) -> u64 {
        self.last - self.first + 1
    }
}

impl FromStr for SeedRange {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let seed = |s: &str| {
            s.trim().parse::<u64>().map_err(|_| {
                format!(
                    "`{s}` is not a seed: seeds are whole numbers from 0 to {}",
                    u64::MAX
                )
            })
        };
        let (first, last) = match text.split_once("..") {
            Some((a, b)) => (seed(a)?, seed(b.strip_prefix('=').unwrap_or(b))?),
            None => {
                let n = seed(text)?;
                (n, n)
            }
        };
        if first > last {
            return Err(format!(
                "the seed range {first}..{last} is empty: write the smaller seed first"
            ));
        }
        if last - first >= MAX_SEEDS {
            return Err(format!(
                "{first}..{last} is {} seeds; a sweep runs at most {MAX_SEEDS}",
                u128::from(last - first) + 1
            ));
        }
        Ok(SeedRange { first, last })
    }
}

impl fmt::Display for SeedRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}..{}", self.first, self.last)
    }
}

/// One thesis row over a sweep.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RowSpread {
    /// Figure or table, as the thesis writes it.
    pub figure: String,
    /// The scenario that measured it.
    pub scenario: String,
    /// The plant it was measured on, as scenario files name it.
    pub plant: String,
    /// What is compared.
    pub quantity: String,
    /// The thesis's value.
    pub thesis: String,
    /// The band it is held to.
    pub band: String,
    /// Seeds run.
    pub seeds: u64,
    /// Seeds whose value landed in the band.
    pub passed: u64,
    /// Smallest measured value (null in JSON if no seed gave a number).
    pub min: f64,
    /// Median measured value.
    pub median: f64,
    /// Largest measured value.
    pub max: f64,
    /// The seeds outside the band, in order (a NaN counts as outside).
    pub failed_seeds: Vec<u64>,
    /// Why deft does not reproduce this row yet (null when it does).
    pub open: Option<String>,
}

impl RowSpread {
    /// Whether the row holds over the sweep: at least [`REQUIRED_PASS_FRACTION`] of
    /// its seeds in band.
    pub fn holds(&self) -> bool {
        self.passed as f64 >= REQUIRED_PASS_FRACTION * self.seeds as f64
    }

    /// Whether the row counts against the sweep: it does not hold and is not open.
    pub fn fails(&self) -> bool {
        !self.holds() && self.open.is_none()
    }

    /// `pass`, `FAIL`, `open`, or `open, holds` for an open row that now holds (its
    /// mark is out of date).
    pub fn result(&self) -> &'static str {
        match (&self.open, self.holds()) {
            (Some(_), true) => "open, holds",
            (Some(_), false) => "open",
            (None, true) => "pass",
            (None, false) => "FAIL",
        }
    }

    /// A row that does not depend on the seed (an analysis row): every seed of `seeds`
    /// has its one value.
    pub fn seed_independent(row: &ThesisRow, seeds: SeedRange) -> Self {
        let per_seed: Vec<(u64, &ThesisRow)> = seeds.seeds().map(|s| (s, row)).collect();
        RowSpread::of(row, &per_seed)
    }

    /// The spread of one row from its value at each seed.
    fn of(first: &ThesisRow, per_seed: &[(u64, &ThesisRow)]) -> Self {
        let mut values: Vec<f64> = per_seed
            .iter()
            .map(|(_, r)| r.measured)
            .filter(|v| v.is_finite())
            .collect();
        values.sort_by(f64::total_cmp);
        let median = match values.len() {
            0 => f64::NAN,
            n if n % 2 == 1 => values[n / 2],
            n => 0.5 * (values[n / 2 - 1] + values[n / 2]),
        };
        RowSpread {
            figure: first.figure.clone(),
            scenario: first.scenario.clone(),
            plant: first.plant.clone(),
            quantity: first.quantity.clone(),
            thesis: first.thesis.clone(),
            band: first.band.clone(),
            seeds: per_seed.len() as u64,
            passed: per_seed.iter().filter(|(_, r)| r.pass).count() as u64,
            min: values.first().copied().unwrap_or(f64::NAN),
            median,
            max: values.last().copied().unwrap_or(f64::NAN),
            failed_seeds: per_seed
                .iter()
                .filter(|(_, r)| !r.pass)
                .map(|&(seed, _)| seed)
                .collect(),
            open: first.open.clone(),
        }
    }
}

/// Runs every scenario in `paths` at every seed of `seeds`, all runs on every core,
/// and gives each scenario's thesis rows over the sweep, scenarios in the order given.
/// A file that does not load is returned with its diagnostics before anything runs.
/// `done` is called once per finished run.
pub fn sweep(
    paths: &[PathBuf],
    seeds: SeedRange,
    done: impl FnMut(),
) -> Result<Vec<RowSpread>, (PathBuf, Diagnostics)> {
    for path in paths {
        load_scenario(path).map_err(|d| (path.clone(), d))?;
    }
    let jobs: Vec<(PathBuf, u64)> = paths
        .iter()
        .flat_map(|p| seeds.seeds().map(move |seed| (p.clone(), seed)))
        .collect();
    let runs = map_in_order(
        jobs,
        |(path, seed)| match load_scenario(&path) {
            Ok(mut scenario) => Ok(run(&mut scenario, Some(seed)).thesis_rows),
            Err(d) => Err((path, d)),
        },
        done,
    );
    let mut spreads = Vec::new();
    let per_scenario = seeds.count() as usize;
    for scenario_runs in runs.chunks(per_scenario) {
        let mut rows = Vec::with_capacity(scenario_runs.len());
        for (seed, result) in seeds.seeds().zip(scenario_runs) {
            // The file loaded before the sweep; one that stops loading mid-sweep (it
            // was edited) is reported as it is now.
            rows.push((seed, result.as_ref().map_err(Clone::clone)?));
        }
        let Some((_, first)) = rows.first() else {
            continue;
        };
        for (i, row) in first.iter().enumerate() {
            let per_seed: Vec<(u64, &ThesisRow)> = rows
                .iter()
                .filter_map(|(s, r)| r.get(i).map(|r| (*s, r)))
                .collect();
            spreads.push(RowSpread::of(row, &per_seed));
        }
    }
    Ok(spreads)
}

#[cfg(test)]
mod tests {
    use super::SeedRange;

    #[test]
    fn ranges_are_inclusive_and_a_single_seed_is_a_range_of_one() {
        assert_eq!(
            "1..100".parse(),
            Ok(SeedRange {
                first: 1,
                last: 100
            })
        );
        assert_eq!(
            "1..=100".parse(),
            Ok(SeedRange {
                first: 1,
                last: 100
            })
        );
        assert_eq!("7".parse::<SeedRange>().map(SeedRange::count), Ok(1));
        assert_eq!("1..100".parse::<SeedRange>().map(SeedRange::count), Ok(100));
    }

    #[test]
    fn empty_huge_and_non_numeric_ranges_say_what_is_wrong() {
        let err = |s: &str| s.parse::<SeedRange>().unwrap_err();
        assert!(err("5..1").contains("empty"), "{}", err("5..1"));
        assert!(err("0..100000").contains("at most"), "{}", err("0..100000"));
        assert!(err("a..3").contains("`a` is not a seed"), "{}", err("a..3"));
        assert!(err("-1").contains("not a seed"), "{}", err("-1"));
        assert!(err("0..18446744073709551615").contains("at most"));
    }
}
