//! A sweep's summary: per group, how many trials succeeded and passed, and for each
//! numeric column the count of finite values, mean ± sample standard deviation, min,
//! median and max. Computed from the table alone, so merged shards summarise alike.

use std::fmt::Write as _;

use serde::Serialize;

use super::table::Table;
use crate::format::number;

/// One column's spread over a group's trials (NaN values left out; null in JSON when
/// no value is finite).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Spread {
    /// The column.
    pub column: String,
    /// How many trials gave a finite value.
    pub n: usize,
    /// Their mean.
    pub mean: f64,
    /// Their sample standard deviation (0 for one value).
    pub sd: f64,
    /// The smallest.
    pub min: f64,
    /// The median.
    pub median: f64,
    /// The largest.
    pub max: f64,
}

/// One group's summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroupSummary {
    /// The group's label (its grid values; `all` without a grid).
    pub group: String,
    /// Trials run.
    pub trials: usize,
    /// Trials whose task succeeded.
    pub succeeded: usize,
    /// `succeeded / trials`.
    pub success_rate: f64,
    /// Trials whose expectations and thesis bands held.
    pub passed: usize,
    /// `passed / trials`.
    pub pass_rate: f64,
    /// Every numeric column's spread.
    pub columns: Vec<Spread>,
}

/// The summary of every group, in the order the groups' first trials come.
pub fn summarise(table: &Table) -> Vec<GroupSummary> {
    let mut order: Vec<&str> = Vec::new();
    for row in &table.rows {
        if !order.contains(&row.group.as_str()) {
            order.push(&row.group);
        }
    }
    let columns = table.numeric_columns();
    order
        .into_iter()
        .map(|group| {
            let rows: Vec<_> = table.rows.iter().filter(|r| r.group == group).collect();
            let succeeded = rows.iter().filter(|r| r.succeeded()).count();
            let passed = rows.iter().filter(|r| r.passed).count();
            let spreads = (columns.iter().enumerate())
                .map(|(i, name)| spread(name, rows.iter().map(|r| r.numbers[i])))
                .collect();
            GroupSummary {
                group: group.to_owned(),
                trials: rows.len(),
                succeeded,
                success_rate: succeeded as f64 / rows.len() as f64,
                passed,
                pass_rate: passed as f64 / rows.len() as f64,
                columns: spreads,
            }
        })
        .collect()
}

/// The spread of the finite values among `values`.
fn spread(column: &str, values: impl Iterator<Item = f64>) -> Spread {
    let mut v: Vec<f64> = values.filter(|x| x.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let mean = v.iter().sum::<f64>() / n as f64;
    let sd = match n {
        0 => f64::NAN,
        1 => 0.0,
        _ => (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt(),
    };
    let median = match n {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    };
    Spread {
        column: column.to_owned(),
        n,
        mean,
        sd,
        min: v.first().copied().unwrap_or(f64::NAN),
        median,
        max: v.last().copied().unwrap_or(f64::NAN),
    }
}

/// The summary as a person reads it: per group its rates, then per column
/// `mean ± sd [min, median, max] (n)`.
pub fn text(groups: &[GroupSummary]) -> String {
    let mut s = String::new();
    for g in groups {
        let _ = writeln!(
            s,
            "group      {}: {} trials, {} succeeded ({:.1} %), {} passed ({:.1} %)",
            g.group,
            g.trials,
            g.succeeded,
            100.0 * g.success_rate,
            g.passed,
            100.0 * g.pass_rate
        );
        let width = g
            .columns
            .iter()
            .map(|c| c.column.chars().count())
            .max()
            .unwrap_or(0);
        for c in &g.columns {
            let _ = writeln!(
                s,
                "           {:<width$}  {} ± {}  [{}, {}, {}]  (n {})",
                c.column,
                number(c.mean),
                number(c.sd),
                number(c.min),
                number(c.median),
                number(c.max),
                c.n
            );
        }
    }
    s
}
