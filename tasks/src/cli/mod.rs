//! The `deft` command-line program.

#[macro_use]
mod output;
mod analyze;
mod batch;
mod check;
mod faults;
mod list;
mod node_test;
mod report;
mod reproduce;
mod run;
mod show;
mod summary;
mod sweep;
mod test;

pub use crate::format::number;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::sweep::SeedRange;

/// Exit codes of `deft`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Exit {
    /// Everything succeeded.
    Ok,
    /// A task failed or an expectation or thesis band was not met.
    Failed,
    /// Bad input: a malformed or impossible file, an unknown name, a bad argument.
    BadInput,
    /// A signal stopped the run (its number): exit status 128 + the number, 130 for
    /// SIGINT, as a shell reports a process the signal killed.
    Signal(i32),
}

impl From<Exit> for ExitCode {
    fn from(e: Exit) -> ExitCode {
        ExitCode::from(match e {
            Exit::Ok => 0,
            Exit::Failed => 1,
            Exit::BadInput => 2,
            Exit::Signal(n) => u8::try_from(128 + n.clamp(0, 127)).unwrap_or(255),
        })
    }
}

/// deft: compose vision and touch primitives into manipulation tasks and run them
/// against simulated robots.
#[derive(Debug, Parser)]
#[command(name = "deft", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run one scenario and print a summary.
    Run {
        /// The scenario file (`*.scenario.ron`).
        scenario: PathBuf,
        /// Write every tick to this file: `.csv`, `.jsonl`, or `.mcap` (for Foxglove).
        #[arg(long, value_name = "FILE")]
        trace: Option<PathBuf>,
        /// Print the summary as JSON.
        #[arg(long)]
        json: bool,
        /// Use this seed instead of the scenario's.
        #[arg(long)]
        seed: Option<u64>,
        /// Run for this long instead of the scenario's duration, seconds of simulated
        /// time (a long run: memory does not grow with it).
        #[arg(long, value_name = "SECONDS")]
        duration: Option<f64>,
    },
    /// Validate a task, scenario, analysis or comparison file and say what it found.
    Check {
        /// The file.
        file: PathBuf,
        /// For a task file: also check it against this plant.
        #[arg(long, value_name = "NAME")]
        plant: Option<String>,
    },
    /// Run every scenario under the paths and check its expectations.
    Test {
        /// Scenario files or folders (searched for `*.scenario.ron`).
        #[arg(required = true)]
        paths: Vec<PathBuf>,
    },
    /// Print every node, event, plant and expectation with its fields.
    List,
    /// Run each scenario under every fault class (sensor dropout, stuck, spikes,
    /// noise, latency, NaN samples, dead and saturated axes, gripper stall, a
    /// disturbance) at three strengths and each seed, and print how many runs
    /// succeeded, failed safely, or were unsafe (a true limit crossed, a non-finite
    /// command, a panic).
    Faults {
        /// Scenario files or folders (searched for `*.scenario.ron`).
        #[arg(required = true)]
        paths: Vec<PathBuf>,
        /// The seeds of each class and strength (`1..3`, inclusive).
        #[arg(long, value_name = "A..B", default_value = "1..3")]
        seeds: SeedRange,
        /// Print every run as JSON instead of the table.
        #[arg(long)]
        json: bool,
    },
    /// Run the shipped scenarios that reproduce thesis results; one row per quantity
    /// (then the rows of comparison files, over their own seeded runs, and of analysis
    /// files).
    Reproduce {
        /// Only rows whose figure or scenario (or comparison, or analysis) contains this
        /// text.
        filter: Option<String>,
        /// Print a JSON array of rows.
        #[arg(long)]
        json: bool,
        /// Run every row at each of these seeds (`1..100`, inclusive) and print its
        /// pass count and the min, median and max of deft's value; a row holds when at
        /// least 99 % of its seeds are in band.
        #[arg(long, value_name = "A..B")]
        seeds: Option<SeedRange>,
        /// Also write the HTML report of the shipped library to this file (as
        /// `deft report tasks/library -o FILE`).
        #[arg(long, value_name = "FILE")]
        html: Option<PathBuf>,
    },
    /// Run scenarios and write one self-contained HTML report: every thesis row's
    /// figure beside the thesis's value, phase timelines, task diagrams, tactile frames,
    /// and the command against the measured motion.
    Report {
        /// Scenario files or folders (searched for `*.scenario.ron`; the comparison and
        /// analysis files of a folder join the summary).
        #[arg(required = true)]
        paths: Vec<PathBuf>,
        /// The HTML file to write.
        #[arg(short, long, value_name = "FILE")]
        out: PathBuf,
    },
    /// Evaluate an analysis formula of chapter 5 (orientation uncertainty, stiffness
    /// error, insertion force, minimum stiffness, fingertip gain). SI flags unless the
    /// name says the unit.
    Analyze {
        #[command(subcommand)]
        analysis: analyze::Analysis,
    },
    /// Run a sweep file (`*.sweep.ron`): many trials of one scenario, seeds and numbers
    /// varied, on every core; one CSV row per trial and a summary per group (see the
    /// Sweeps section of `deft list`). `deft sweep merge` combines shards.
    #[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
    Sweep {
        #[command(subcommand)]
        action: Option<sweep::SweepAction>,
        /// The sweep file.
        #[arg(required = true)]
        file: Option<PathBuf>,
        /// Run only the K-th of N deterministic slices of the trials (`--shard 2/4`);
        /// `deft sweep merge` puts the slices back together.
        #[arg(long, value_name = "K/N")]
        shard: Option<crate::study::Shard>,
        /// The CSV to write (default: the sweep's name, `.csv`).
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// The summary JSON to write (default: the sweep's name, `.summary.json`).
        #[arg(long, value_name = "FILE")]
        summary: Option<PathBuf>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
    },
    /// Draw a task's tree (a task file, or a scenario's task): an indented text tree,
    /// or an SVG or Graphviz dot file.
    Show {
        /// The task or scenario file.
        file: PathBuf,
        /// Write the diagram as a self-contained SVG to this file.
        #[arg(long, value_name = "OUT.svg")]
        svg: Option<PathBuf>,
        /// Write the diagram as Graphviz dot to this file.
        #[arg(long, value_name = "OUT.dot")]
        dot: Option<PathBuf>,
    },
}

/// Runs `deft` with the process's arguments.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print(); // clap writes its own message and help
            return if e.use_stderr() {
                Exit::BadInput
            } else {
                Exit::Ok
            }
            .into();
        }
    };
    let exit = match cli.command {
        Command::Run {
            scenario,
            trace,
            json,
            seed,
            duration,
        } => run::run(&scenario, trace.as_deref(), json, seed, duration),
        Command::Check { file, plant } => check::check(&file, plant.as_deref()),
        Command::Test { paths } => test::test(&paths),
        Command::List => list::list(),
        Command::Faults { paths, seeds, json } => faults::faults(&paths, seeds, json),
        Command::Reproduce {
            filter,
            json,
            seeds,
            html,
        } => {
            let rows = reproduce::reproduce(filter.as_deref(), json, seeds);
            match html {
                Some(out) => rows.max(report::report(&[reproduce::library()], &out)),
                None => rows,
            }
        }
        Command::Report { paths, out } => report::report(&paths, &out),
        Command::Analyze { analysis } => analyze::analyze(analysis),
        Command::Sweep {
            action:
                Some(sweep::SweepAction::Merge {
                    shards,
                    csv,
                    summary,
                }),
            ..
        } => sweep::merge(&shards, &csv, &summary),
        Command::Sweep {
            action: None,
            file,
            shard,
            csv,
            summary,
            quiet,
        } => match file {
            Some(file) => sweep::sweep(
                &file,
                shard.unwrap_or(crate::study::Shard::ALL),
                csv.as_deref(),
                summary.as_deref(),
                quiet,
            ),
            None => Exit::BadInput,
        },
        Command::Show { file, svg, dot } => show::show(&file, svg.as_deref(), dot.as_deref()),
    };
    exit.into()
}
