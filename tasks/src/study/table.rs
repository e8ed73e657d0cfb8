//! A sweep's results as a table: one row per trial (its number, seed, group, the varied
//! values, outcome, whether its expectations held, every metric and thesis row), written
//! as CSV and read back from CSV, so that merged shards give the very bytes the whole
//! sweep does.

use std::fmt::Write as _;

/// The columns before the varied values.
pub const LEADING: [&str; 3] = ["trial", "seed", "group"];

/// The columns between the varied values and the measured ones.
pub const OUTCOME: [&str; 2] = ["outcome", "passed"];

/// One trial's row.
#[derive(Clone, Debug, PartialEq)]
pub struct TrialRow {
    /// The trial's number.
    pub trial: u64,
    /// Its seed.
    pub seed: u64,
    /// Its group's label.
    pub group: String,
    /// How the run ended (`succeeded`, `failed: …`, `timed out`).
    pub outcome: String,
    /// Whether the scenario's expectations and thesis bands held.
    pub passed: bool,
    /// The varied values, then every measured value (NaN: not measured), in the
    /// table's column order.
    pub numbers: Vec<f64>,
}

impl TrialRow {
    /// Whether the run succeeded.
    pub fn succeeded(&self) -> bool {
        self.outcome == "succeeded"
    }
}

/// A sweep's table: its columns and rows (in trial order).
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// The names of the varied columns (their paths).
    pub varied: Vec<String>,
    /// The names of the measured columns.
    pub measured: Vec<String>,
    /// The rows.
    pub rows: Vec<TrialRow>,
}

impl Table {
    /// The header line's fields.
    pub fn header(&self) -> Vec<String> {
        (LEADING.iter().map(|s| (*s).to_owned()))
            .chain(self.varied.iter().cloned())
            .chain(OUTCOME.iter().map(|s| (*s).to_owned()))
            .chain(self.measured.iter().cloned())
            .collect()
    }

    /// The numeric columns' names, in [`TrialRow::numbers`] order.
    pub fn numeric_columns(&self) -> Vec<&str> {
        (self.varied.iter().chain(&self.measured))
            .map(String::as_str)
            .collect()
    }

    /// The table as CSV, with its header line.
    pub fn csv(&self) -> String {
        let mut out = String::new();
        let header: Vec<String> = self.header().iter().map(|h| quote(h)).collect();
        out.push_str(&header.join(","));
        out.push('\n');
        for row in &self.rows {
            let (varied, measured) = row.numbers.split_at(self.varied.len());
            let _ = write!(out, "{},{},{}", row.trial, row.seed, quote(&row.group));
            for x in varied {
                let _ = write!(out, ",{}", number(*x));
            }
            let _ = write!(out, ",{},{}", quote(&row.outcome), u8::from(row.passed));
            for x in measured {
                let _ = write!(out, ",{}", number(*x));
            }
            out.push('\n');
        }
        out
    }

    /// Reads a table from CSV as [`Table::csv`] writes it; `varied` is how many varied
    /// columns it has (found from the header: the columns between `group` and
    /// `outcome`).
    pub fn parse_csv(text: &str) -> Result<Table, String> {
        let mut lines = text.lines().enumerate();
        let (_, header) = lines.next().ok_or("the file is empty")?;
        let header = split(header).map_err(|e| format!("line 1: {e}"))?;
        let outcome_at = (header.iter().position(|h| h == "outcome"))
            .ok_or("line 1: no `outcome` column: not a sweep's CSV")?;
        if header.get(..3) != Some(&LEADING.map(str::to_owned)[..])
            || header.get(outcome_at + 1).map(String::as_str) != Some("passed")
        {
            return Err("line 1: not the header of a sweep's CSV".into());
        }
        let varied = header[3..outcome_at].to_vec();
        let measured = header[outcome_at + 2..].to_vec();
        let mut rows = Vec::new();
        for (i, line) in lines {
            let at = |e: String| format!("line {}: {e}", i + 1);
            let fields = split(line).map_err(at)?;
            if fields.len() != header.len() {
                return Err(at(format!(
                    "{} fields, the header has {}",
                    fields.len(),
                    header.len()
                )));
            }
            let whole = |s: &str| {
                s.parse::<u64>()
                    .map_err(|_| at(format!("`{s}` is not a whole number")))
            };
            let float = |s: &str| -> Result<f64, String> {
                if s.is_empty() {
                    Ok(f64::NAN)
                } else {
                    s.parse::<f64>()
                        .map_err(|_| at(format!("`{s}` is not a number")))
                }
            };
            let mut numbers = Vec::with_capacity(varied.len() + measured.len());
            for s in fields[3..outcome_at]
                .iter()
                .chain(&fields[outcome_at + 2..])
            {
                numbers.push(float(s)?);
            }
            rows.push(TrialRow {
                trial: whole(&fields[0])?,
                seed: whole(&fields[1])?,
                group: fields[2].clone(),
                outcome: fields[outcome_at].clone(),
                passed: match fields[outcome_at + 1].as_str() {
                    "1" => true,
                    "0" => false,
                    other => return Err(at(format!("`passed` is `{other}`, not 0 or 1"))),
                },
                numbers,
            });
        }
        Ok(Table {
            varied,
            measured,
            rows,
        })
    }
}

/// A number as the CSV writes it: the shortest text that reads back the same `f64`,
/// empty for NaN.
fn number(x: f64) -> String {
    if x.is_nan() {
        String::new()
    } else {
        format!("{x}")
    }
}

/// A CSV field, quoted if it holds a comma, a quote or a line break.
fn quote(field: &str) -> String {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_owned()
    }
}

/// Splits a CSV line into its fields (quoted fields may hold commas and `""`).
fn split(line: &str) -> Result<Vec<String>, String> {
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut chars = line.chars().peekable();
    let mut quoted = false;
    let mut was_quoted = false;
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            (true, '"') => quoted = false,
            (true, c) => field.push(c),
            (false, '"') if field.is_empty() && !was_quoted => {
                quoted = true;
                was_quoted = true;
            }
            (false, ',') => {
                fields.push(std::mem::take(&mut field));
                was_quoted = false;
            }
            (false, c) => field.push(c),
        }
    }
    if quoted {
        return Err("a quoted field is not closed".into());
    }
    fields.push(field);
    Ok(fields)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_reads_back_from_its_csv_exactly() {
        let table = Table {
            varied: vec!["plant.object.friction".into()],
            measured: vec!["end_time_s".into(), "thesis: Fig 4.7, final (N)".into()],
            rows: vec![
                TrialRow {
                    trial: 0,
                    seed: 1,
                    group: "plant.object.friction=0.5".into(),
                    outcome: "failed: safety stop, a \"limit\"".into(),
                    passed: false,
                    numbers: vec![0.5, 0.1 + 0.2, f64::NAN],
                },
                TrialRow {
                    trial: 1,
                    seed: 2,
                    group: "all".into(),
                    outcome: "succeeded".into(),
                    passed: true,
                    numbers: vec![1e-300, -3.0, f64::INFINITY],
                },
            ],
        };
        let back = Table::parse_csv(&table.csv()).unwrap();
        assert_eq!(back.csv(), table.csv());
        assert_eq!(back.rows[0].numbers[1], 0.1 + 0.2);
        assert!(back.rows[0].numbers[2].is_nan());
        assert_eq!(back.measured, table.measured);
    }

    #[test]
    fn a_csv_that_is_not_a_sweeps_says_where() {
        assert!(Table::parse_csv("").unwrap_err().contains("empty"));
        assert!(Table::parse_csv("a,b\n").unwrap_err().contains("line 1"));
        let bad = "trial,seed,group,outcome,passed,x\n0,1,all,succeeded,1\n";
        assert!(Table::parse_csv(bad).unwrap_err().contains("line 2"));
    }
}
