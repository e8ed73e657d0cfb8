//! The comparison file format: named run sets (a scenario over a range of seeds) and
//! thesis rows whose metric is a statistic of a run metric over a run set's seeds, or
//! a ratio or difference of two such values.

use deft_framework::form::check::non_empty;
use deft_framework::form::{FormError, Seg};
use serde::Deserialize;

use crate::spec::{BandSpec, MetricSpec};

/// Most seeds one run set may name: a comparison runs every one of them each time
/// `deft reproduce` runs, so a typo such as `(1, 10000)` is refused rather than left
/// to run for hours.
pub const MAX_SEEDS_PER_RUN_SET: u64 = 1000;

deft_framework::form! {
    /// A file of thesis rows that combine several runs: statistics over seeded trials
    /// of one scenario, orderings between controllers, ratios across scenarios.
    ComparisonSpec as "Comparison" {
        /// Shown in the rows' scenario column.
        #[check(non_empty)]
        name: String,
        /// The plant the rows were measured on, as scenario files name it
        /// (`ZebraZero`): the rows' plant column.
        #[check(non_empty)]
        plant: String,
        /// The run sets the rows name, each run once per seed and shared by every
        /// row that names it.
        #[check(at_least_one)]
        runs: Vec<RunsSpec>,
        /// The rows.
        reproduces: Vec<ComparisonRowSpec>,
    }
}

deft_framework::form! {
    /// A named set of runs: one scenario at each seed of an inclusive range, the seed
    /// used instead of the scenario's own (as `deft reproduce --seeds` does).
    RunsSpec as "Runs" {
        /// The name rows give it in `run:`.
        #[check(non_empty)]
        name: String,
        /// The scenario file, relative to this file.
        #[check(non_empty)]
        scenario: String,
        /// First and last seed, both run: `(1, 5)` is five runs (at most 1000).
        #[check(seed_range)]
        seeds: (u64, u64),
    }
}

deft_framework::form! {
    /// One row of `deft reproduce` computed from several runs.
    ComparisonRowSpec as "Thesis" {
        /// Figure, section or table as the thesis writes it.
        #[check(non_empty)]
        figure: String,
        /// What is compared, with its unit.
        #[check(non_empty)]
        quantity: String,
        /// The thesis's value, as the thesis states it.
        #[check(non_empty)]
        thesis: String,
        /// The statistic compared (see Comparison metrics).
        metric: ComparisonMetric,
        /// The band the value is held to (from NUMBERS.md).
        band: BandSpec,
        /// Why deft does not reproduce this row yet ("" when it does). An open row is
        /// still computed and printed, marked `open`, but does not fail the run.
        open: String = String::new(),
    }
}

deft_framework::form! {
    /// A run metric over the seeds of one run set.
    OverRunsSpec as "OverRuns" {
        /// The run set, by its `name:` in `runs:`.
        #[check(non_empty)]
        run: String,
        /// The run metric, as a scenario's `Thesis(metric: ...)` writes it (see
        /// Metrics), measured in each run.
        of: MetricSpec,
    }
}

/// A value computed from several runs: a statistic of one run metric over a run set's
/// seeds, or a ratio or difference of two such values. A NaN in any run it reads
/// makes it NaN, so its row fails rather than passing on the runs that gave a number.
///
/// Written by hand rather than with `form_enum!`: `Ratio` and `Difference` hold two
/// values each, which `form_enum!`'s one-form variants cannot.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename = "comparison metric")]
pub enum ComparisonMetric {
    /// The mean over the seeds.
    Mean(OverRunsSpec),
    /// The sample standard deviation over the seeds (n − 1 in the denominator; at
    /// least two seeds).
    Sd(OverRunsSpec),
    /// The smallest value over the seeds.
    Min(OverRunsSpec),
    /// The largest value over the seeds.
    Max(OverRunsSpec),
    /// The mean of |value| over the seeds (a yaw error either way round).
    MeanAbs(OverRunsSpec),
    /// The first value over the second (NaN when the second is 0).
    Ratio(Box<ComparisonMetric>, Box<ComparisonMetric>),
    /// The first value minus the second (an ordering: `band: AtLeast(0.0)`).
    Difference(Box<ComparisonMetric>, Box<ComparisonMetric>),
}

deft_framework::form_value!(ComparisonMetric => "comparison metric");

/// The statistics a [`ComparisonMetric`] takes over a run set's seeds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Statistic {
    /// Mean.
    Mean,
    /// Sample standard deviation (n − 1).
    Sd,
    /// Smallest value.
    Min,
    /// Largest value.
    Max,
    /// Mean of |value|.
    MeanAbs,
}

impl ComparisonMetric {
    /// The statistic and its run set and metric, for the five statistics; `None` for
    /// `Ratio` and `Difference`.
    pub fn statistic(&self) -> Option<(Statistic, &OverRunsSpec)> {
        match self {
            ComparisonMetric::Mean(o) => Some((Statistic::Mean, o)),
            ComparisonMetric::Sd(o) => Some((Statistic::Sd, o)),
            ComparisonMetric::Min(o) => Some((Statistic::Min, o)),
            ComparisonMetric::Max(o) => Some((Statistic::Max, o)),
            ComparisonMetric::MeanAbs(o) => Some((Statistic::MeanAbs, o)),
            ComparisonMetric::Ratio(..) | ComparisonMetric::Difference(..) => None,
        }
    }

    /// The two values a `Ratio` or `Difference` combines; `None` for a statistic.
    pub fn operands(&self) -> Option<(&ComparisonMetric, &ComparisonMetric)> {
        match self {
            ComparisonMetric::Ratio(a, b) | ComparisonMetric::Difference(a, b) => Some((a, b)),
            _ => None,
        }
    }

    /// Every statistic this value reads, depth first, each with its path below the
    /// value (`[Index(1)]` for the second operand of a `Ratio`).
    pub fn leaves(&self) -> Vec<Leaf<'_>> {
        let mut out = Vec::new();
        collect_leaves(self, &mut Vec::new(), &mut out);
        out
    }
}

/// A statistic a comparison metric reads: its path below the metric, the statistic,
/// and the run set and run metric it is taken of.
pub type Leaf<'a> = (Vec<Seg>, Statistic, &'a OverRunsSpec);

/// Pushes every statistic below `m` onto `out`, depth first; `path` is `m`'s.
fn collect_leaves<'a>(m: &'a ComparisonMetric, path: &mut Vec<Seg>, out: &mut Vec<Leaf<'a>>) {
    if let Some((stat, over)) = m.statistic() {
        out.push((path.clone(), stat, over));
    } else if let Some((a, b)) = m.operands() {
        for (i, operand) in [a, b].into_iter().enumerate() {
            path.push(Seg::Index(i));
            collect_leaves(operand, path, out);
            path.pop();
        }
    }
}

/// `#[check(at_least_one)]`: a comparison names at least one run set.
fn at_least_one(name: &'static str, runs: &[RunsSpec]) -> Result<(), FormError> {
    if runs.is_empty() {
        Err(
            FormError::new(format!("`{name}` must name at least one run set")).with_help(
                "`runs: [Runs(name: \"a\", scenario: \"a.scenario.ron\", seeds: (1, 5))]`",
            ),
        )
    } else {
        Ok(())
    }
}

/// `#[check(seed_range)]`: first ≤ last, and at most [`MAX_SEEDS_PER_RUN_SET`] seeds.
fn seed_range(name: &'static str, seeds: &(u64, u64)) -> Result<(), FormError> {
    let (first, last) = *seeds;
    if first > last {
        return Err(FormError::new(format!(
            "`{name}` ({first}, {last}) is empty: the first seed is after the last"
        ))
        .with_help(format!("write the smaller seed first: ({last}, {first})")));
    }
    let count = u128::from(last - first) + 1;
    if count > u128::from(MAX_SEEDS_PER_RUN_SET) {
        return Err(FormError::new(format!(
            "`{name}` ({first}, {last}) is {count} seeds; a run set runs at most \
             {MAX_SEEDS_PER_RUN_SET}"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, ron::error::SpannedError> {
        crate::load::ron_options().from_str(text)
    }

    #[test]
    fn a_nested_metric_reads_and_lists_its_leaves_with_their_paths() {
        let m: ComparisonMetric = read(
            "Ratio(Max(run: \"touch\", of: PeakObjectForce), \
             Difference(Mean(run: \"a\", of: EndTime), Sd(run: \"b\", of: FinalObjectYaw)))",
        )
        .unwrap();
        let leaves: Vec<_> = m
            .leaves()
            .into_iter()
            .map(|(p, s, o)| (p, s, o.run.clone()))
            .collect();
        assert_eq!(
            leaves,
            [
                (vec![Seg::Index(0)], Statistic::Max, "touch".to_owned()),
                (
                    vec![Seg::Index(1), Seg::Index(0)],
                    Statistic::Mean,
                    "a".to_owned()
                ),
                (
                    vec![Seg::Index(1), Seg::Index(1)],
                    Statistic::Sd,
                    "b".to_owned()
                ),
            ]
        );
    }

    #[test]
    fn seeds_must_be_ordered_and_few_enough() {
        let runs = |seeds: &str| {
            read::<RunsSpec>(&format!(
                "Runs(name: \"a\", scenario: \"a.scenario.ron\", seeds: {seeds})"
            ))
        };
        assert_eq!(runs("(1, 5)").unwrap().seeds, (1, 5));
        assert_eq!(runs("(3, 3)").unwrap().seeds, (3, 3));
        let err = runs("(5, 1)").unwrap_err().code.to_string();
        assert!(err.contains("is empty"), "{err}");
        let err = runs("(1, 1001)").unwrap_err().code.to_string();
        assert!(err.contains("1001 seeds"), "{err}");
        assert!(runs("(0, 999)").is_ok());
        let err = runs(&format!("(0, {})", u64::MAX))
            .unwrap_err()
            .code
            .to_string();
        assert!(err.contains("at most 1000"), "{err}");
    }

    #[test]
    fn a_comparison_without_run_sets_is_refused() {
        let err = read::<ComparisonSpec>(
            "Comparison(name: \"c\", plant: \"Integrator\", runs: [], reproduces: [])",
        )
        .unwrap_err()
        .code
        .to_string();
        assert!(err.contains("at least one run set"), "{err}");
    }
}
