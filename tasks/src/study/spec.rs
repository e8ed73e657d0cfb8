//! The sweep file format (`*.sweep.ron`): a base scenario, the seeds, what varies, and
//! what to report.

use deft_framework::form::check::{non_empty, non_negative};

use crate::spec::MetricSpec;

deft_framework::form! {
    /// A sweep: many trials of one scenario, each at a seed and with some of the
    /// scenario's numbers varied, run on every core (`deft sweep FILE`). Trials are the
    /// grid points (every combination of the `Grid` values) times the seeds; random
    /// draws (`Uniform`, `Normal`) are made afresh for each trial, seeded by
    /// `draw_seed` and the trial's number, so a trial's values never depend on the
    /// worker count, the order trials finish in, or the shard that runs it. One group
    /// per grid point is summarised.
    SweepSpec as "Sweep" {
        /// The sweep's name (the default name of its output files).
        #[check(non_empty)]
        name: String,
        /// The base scenario file, relative to this file.
        #[check(non_empty)]
        scenario: String,
        /// The seeds each grid point runs at.
        seeds: SeedsSpec,
        /// What varies: `Grid(...)`, `Uniform(...)`, `Normal(...)`, each naming a
        /// number the scenario file writes by its path.
        vary: Vec<VarySpec> = Vec::new(),
        /// Seed of the random draws.
        draw_seed: u64 = 0,
        /// Metrics to report for each trial besides the run's own metrics and thesis
        /// rows (any of the Metrics section).
        report: Vec<MetricSpec> = Vec::new(),
    }
}

deft_framework::form! {
    /// An inclusive range of seeds: `Seeds(first: 1, last: 1000)`.
    SeedsSpec as "Seeds" {
        /// The first seed.
        first: u64 = 1,
        /// The last seed, included (at least `first`).
        last: u64 = 1,
    }
}

deft_framework::form_enum! {
    /// One number the sweep varies.
    VarySpec as "vary" {
        Grid(GridSpec),
        Uniform(UniformSpec),
        Normal(NormalSpec),
    }
}

deft_framework::form! {
    /// Each of these values in turn, every one a group of trials:
    /// `Grid(path: "plant.object.friction", values: [0.3, 0.5, 0.8])`.
    GridSpec as "Grid" {
        /// The number's path in the scenario file: fields by name, list and tuple
        /// items by `[index]` (`plant.object.friction`, `plant.tool_position[2]`).
        #[check(non_empty)]
        path: String,
        /// The values, in the file's unit (at least one).
        values: Vec<f64>,
    }
}

deft_framework::form! {
    /// A value drawn for each trial, uniform between `low` and `high`:
    /// `Uniform(path: "plant.object.mass", low: 0.05, high: 0.2)`.
    UniformSpec as "Uniform" {
        /// The number's path in the scenario file (as `Grid`'s).
        #[check(non_empty)]
        path: String,
        /// Smallest value.
        low: f64,
        /// Largest value (at least `low`).
        high: f64,
    }
}

deft_framework::form! {
    /// A value drawn for each trial from a normal distribution:
    /// `Normal(path: "plant.tool_yaw_deg", mean: 20.0, sd: 2.0)`.
    NormalSpec as "Normal" {
        /// The number's path in the scenario file (as `Grid`'s).
        #[check(non_empty)]
        path: String,
        /// Its mean.
        mean: f64,
        /// Its standard deviation.
        #[check(non_negative)]
        sd: f64,
    }
}

impl VarySpec {
    /// The path of the number it varies.
    pub fn path(&self) -> &str {
        match self {
            VarySpec::Grid(g) => &g.path,
            VarySpec::Uniform(u) => &u.path,
            VarySpec::Normal(n) => &n.path,
        }
    }
}
