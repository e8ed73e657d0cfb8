//! `deft sweep SWEEP.ron [--shard K/N]` and `deft sweep merge SHARD.csv...`.

use std::path::{Path, PathBuf};

use clap::Subcommand;

use super::Exit;
use crate::study::{self, Shard, Table, summarise, summary_text};

/// What `deft sweep` does besides running a sweep file.
#[derive(Debug, Subcommand)]
pub enum SweepAction {
    /// Combine the CSV files of a sweep's shards into exactly what the whole sweep
    /// writes: its CSV and its summary.
    Merge {
        /// The shards' CSV files, in any order.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
        /// The merged CSV to write.
        #[arg(long, value_name = "FILE")]
        csv: PathBuf,
        /// The merged summary (JSON) to write.
        #[arg(long, value_name = "FILE")]
        summary: PathBuf,
    },
}

/// The default names of a sweep's outputs: `NAME.csv` and `NAME.summary.json`, with
/// `.shard-K-of-N` before the extension for a shard.
fn default_outputs(name: &str, shard: Shard) -> (PathBuf, PathBuf) {
    let stem = if shard == Shard::ALL {
        name.to_owned()
    } else {
        format!("{name}.shard-{}-of-{}", shard.index, shard.count)
    };
    (
        PathBuf::from(format!("{stem}.csv")),
        PathBuf::from(format!("{stem}.summary.json")),
    )
}

/// Runs a sweep file (or one shard of it), prints its summary, and writes its CSV and
/// summary JSON.
pub fn sweep(
    file: &Path,
    shard: Shard,
    csv: Option<&Path>,
    summary: Option<&Path>,
    quiet: bool,
) -> Exit {
    let plan = match study::load_sweep(file) {
        Ok(plan) => plan,
        Err(d) => {
            errln!("{d}");
            return Exit::BadInput;
        }
    };
    let (default_csv, default_summary) = default_outputs(&plan.spec.name, shard);
    let csv = csv.map_or(default_csv, Path::to_owned);
    let summary = summary.map_or(default_summary, Path::to_owned);
    let trials = (0..plan.trials()).filter(|&t| shard.holds(t)).count() as u64;
    let bar = if quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(trials)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg} [{bar:40}] {pos}/{len} trials, {per_sec}, {eta} left",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_message(plan.spec.name.clone());
    crate::interrupt::install();
    let stop = || crate::interrupt::received().is_some();
    let table = study::run(&plan, shard, stop, || bar.inc(1));
    bar.finish_and_clear();
    let table = match table {
        Ok(t) => t,
        Err(e) => {
            errln!("error: a trial's scenario did not load:\n{e}");
            return Exit::BadInput;
        }
    };
    let shard_note = if shard == Shard::ALL {
        String::new()
    } else {
        format!(", shard {}/{}", shard.index, shard.count)
    };
    outln!(
        "sweep      {} ({}): {} of {} trials{shard_note}",
        plan.spec.name,
        file.display(),
        table.rows.len(),
        plan.trials()
    );
    let interrupted = crate::interrupt::received();
    if let Some(signal) = interrupted {
        outln!(
            "interrupted by {} after {} of {trials} trials: the CSV and summary hold the \
             trials that finished",
            crate::interrupt::name(signal),
            table.rows.len()
        );
    }
    match write_outputs(&table, &csv, &summary, interrupted.is_some()) {
        Exit::Ok => interrupted.map_or(Exit::Ok, Exit::Signal),
        exit => exit,
    }
}

/// Merges shards' CSV files into the whole sweep's CSV and summary.
pub fn merge(shards: &[PathBuf], csv: &Path, summary: &Path) -> Exit {
    let mut tables = Vec::new();
    for path in shards {
        let table = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read it: {e}"))
            .and_then(|text| Table::parse_csv(&text));
        match table {
            Ok(t) => tables.push(t),
            Err(e) => {
                errln!("error: {}: {e}", path.display());
                return Exit::BadInput;
            }
        }
    }
    let table = match study::merge(tables) {
        Ok(t) => t,
        Err(e) => {
            errln!("error: cannot merge: {e}");
            return Exit::BadInput;
        }
    };
    outln!(
        "merged     {} shards: {} trials",
        shards.len(),
        table.rows.len()
    );
    write_outputs(&table, csv, summary, false)
}

/// Prints the summary of `table` and writes its CSV and summary JSON (`interrupted`:
/// a signal stopped the sweep, and the table holds only the trials that finished).
fn write_outputs(table: &Table, csv: &Path, summary: &Path, interrupted: bool) -> Exit {
    let groups = summarise(table);
    super::output::out(&summary_text(&groups));
    let mut json = serde_json::json!({ "trials": table.rows.len(), "groups": groups });
    if interrupted {
        json["interrupted"] = serde_json::Value::Bool(true);
    }
    let written = std::fs::write(csv, table.csv())
        .map_err(|e| (csv, e))
        .and_then(|()| std::fs::write(summary, format!("{json:#}\n")).map_err(|e| (summary, e)));
    if let Err((path, e)) = written {
        errln!("error: cannot write `{}`: {e}", path.display());
        return Exit::BadInput;
    }
    outln!("csv        {}", csv.display());
    outln!("summary    {}", summary.display());
    Exit::Ok
}
