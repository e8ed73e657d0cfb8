//! A sweep file loaded and checked, and its trials: which seed and which values each
//! trial runs with, and which group it belongs to.

use std::path::{Path, PathBuf};

use deft_framework::form::Seg;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::spec::{SweepSpec, VarySpec};
use super::vary::{NumberSpot, find_number, format_number, substitute};
use crate::load::{Diagnostics, Parsed, load};
use crate::scenario::load_scenario_source;
use crate::source::{MAX_SOURCE_BYTES, SourceFile, SpanTree};

/// Most trials one sweep may run.
pub const MAX_TRIALS: u64 = 10_000_000;

/// A sweep ready to run.
#[derive(Clone, Debug)]
pub struct SweepPlan {
    /// What the sweep file says.
    pub spec: SweepSpec,
    /// The base scenario's file, as read.
    pub scenario: SourceFile,
    /// Where each varied number is written in it, in `vary` order.
    pub spots: Vec<NumberSpot>,
    /// How many grid points (1 with no `Grid`).
    pub groups: u64,
}

/// One trial: its number, seed, group and values.
#[derive(Clone, Debug, PartialEq)]
pub struct Trial {
    /// Its number, from 0, in the sweep's order: grid points in turn (the first
    /// `Grid` varying slowest), each over its seeds.
    pub index: u64,
    /// Its seed.
    pub seed: u64,
    /// Its grid point, from 0.
    pub group: u64,
    /// Each varied number's value, in `vary` order.
    pub values: Vec<f64>,
}

impl SweepPlan {
    /// How many seeds each grid point runs at.
    pub fn seeds(&self) -> u64 {
        self.spec.seeds.last - self.spec.seeds.first + 1
    }

    /// How many trials the sweep runs.
    pub fn trials(&self) -> u64 {
        self.groups * self.seeds()
    }

    /// The trial of number `index` (below [`SweepPlan::trials`]).
    pub fn trial(&self, index: u64) -> Trial {
        let group = index / self.seeds();
        let seed = self.spec.seeds.first + index % self.seeds();
        // Each trial's draws come from its own stream, so that they do not depend on
        // which trials ran before it (or on which worker or shard runs it).
        let mut rng = ChaCha8Rng::seed_from_u64(mix(self.spec.draw_seed, index));
        let mut grid_rest = group;
        let grid_sizes: Vec<u64> = (self.spec.vary.iter())
            .filter_map(|v| match v {
                VarySpec::Grid(g) => Some(g.values.len() as u64),
                _ => None,
            })
            .collect();
        let mut grid_i = 0;
        let values = (self.spec.vary.iter())
            .map(|v| match v {
                VarySpec::Grid(g) => {
                    // Mixed radix, the first grid the most significant digit.
                    let below: u64 = grid_sizes[grid_i + 1..].iter().product();
                    let digit = grid_rest / below;
                    grid_rest %= below;
                    grid_i += 1;
                    g.values[digit as usize]
                }
                VarySpec::Uniform(u) => u.low + (u.high - u.low) * rng.random::<f64>(),
                VarySpec::Normal(n) => {
                    // Box–Muller: 1 − u is in (0, 1], so its log is finite.
                    let (u1, u2) = (1.0 - rng.random::<f64>(), rng.random::<f64>());
                    let z = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
                    n.mean + n.sd * z
                }
            })
            .collect();
        Trial {
            index,
            seed,
            group,
            values,
        }
    }

    /// The label of a grid point: `path=value` of each `Grid`, `all` with none.
    pub fn group_label(&self, trial: &Trial) -> String {
        let parts: Vec<String> = (self.spec.vary.iter().zip(&trial.values))
            .filter(|(v, _)| matches!(v, VarySpec::Grid(_)))
            .map(|(v, x)| format!("{}={}", v.path(), format_number(*x)))
            .collect();
        if parts.is_empty() {
            "all".to_owned()
        } else {
            parts.join(" ")
        }
    }

    /// The base scenario's text with the trial's values written in.
    pub fn scenario_text(&self, trial: &Trial) -> SourceFile {
        let values: Vec<(NumberSpot, f64)> = self
            .spots
            .iter()
            .copied()
            .zip(trial.values.iter().copied())
            .collect();
        SourceFile::from_text(
            self.scenario.path.clone(),
            substitute(&self.scenario.text, &values),
        )
    }
}

/// A 64-bit mix of the draw seed and a trial's number (SplitMix64's finaliser).
fn mix(seed: u64, index: u64) -> u64 {
    let mut z = seed ^ index.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Loads a sweep file and its base scenario, and checks every field: the seeds, each
/// varied path (it must name a number the scenario writes), the ranges, and that the
/// scenario still loads with the values the sweep writes into it. Every error is
/// located in the sweep file (or, for a scenario that no longer loads, in the
/// scenario).
pub fn load_sweep(path: &Path) -> Result<SweepPlan, Diagnostics> {
    let parsed: Parsed<SweepSpec> = load(path)?;
    let mut c = parsed.checker();
    let spec = &parsed.spec;
    if spec.seeds.first > spec.seeds.last {
        c.field("seeds", |c| {
            c.field("last", |c| {
                c.error(
                    format!(
                        "the seeds {}..{} are none: `last` must be at least `first`",
                        spec.seeds.first, spec.seeds.last
                    ),
                    None,
                )
            })
        });
    }
    let scenario_path: PathBuf = path.parent().unwrap_or(Path::new(".")).join(&spec.scenario);
    let scenario = match SourceFile::load(&scenario_path, MAX_SOURCE_BYTES) {
        Ok(file) => Some(file),
        Err(_) => {
            c.field("scenario", |c| {
                c.error(
                    format!(
                        "scenario file `{}` not found (looked for {})",
                        spec.scenario,
                        scenario_path.display()
                    ),
                    Some("the path is relative to the sweep file".into()),
                )
            });
            None
        }
    };
    let spans = scenario.as_ref().map(|s| SpanTree::parse(&s.text));
    let mut spots = Vec::new();
    let mut groups: u64 = 1;
    for (i, vary) in spec.vary.iter().enumerate() {
        c.push(Seg::Field("vary"));
        c.push(Seg::Index(i));
        match vary {
            VarySpec::Grid(g) if g.values.is_empty() => {
                c.field("values", |c| {
                    c.error("a grid needs at least one value", None)
                });
            }
            VarySpec::Grid(g) => groups = groups.saturating_mul(g.values.len() as u64),
            VarySpec::Uniform(u) if u.low > u.high => c.field("high", |c| {
                c.error(
                    format!("`high` ({}) is below `low` ({})", u.high, u.low),
                    None,
                )
            }),
            _ => {}
        }
        if let (Some(file), Some(spans)) = (&scenario, &spans) {
            match find_number(file, spans, vary.path()) {
                Ok(spot) if spots.contains(&spot) => c.field("path", |c| {
                    c.error("another entry of `vary` already varies this number", None)
                }),
                Ok(spot) => spots.push(spot),
                Err(e) => c.field("path", |c| c.error(e.to_string(), None)),
            }
        }
        c.pop();
        c.pop();
    }
    let seeds = spec
        .seeds
        .last
        .saturating_sub(spec.seeds.first)
        .saturating_add(1);
    if c.errors.is_empty() && groups.saturating_mul(seeds) > MAX_TRIALS {
        c.error(
            format!(
                "{groups} grid points × {seeds} seeds is more than the {MAX_TRIALS} trials a sweep runs"
            ),
            None,
        );
    }
    let errors = std::mem::take(&mut c.errors);
    drop(c);
    let Some(scenario) = scenario.filter(|_| errors.is_empty()) else {
        return Err(Diagnostics(errors));
    };
    let plan = SweepPlan {
        spec: parsed.spec,
        scenario,
        spots,
        groups,
    };
    // The scenario must load as the sweep writes it: the first trial, and one with
    // each grid's last value (a value out of a field's range is found here, not in a
    // worker).
    let mut probes = vec![plan.trial(0)];
    if plan.trials() > 1 {
        probes.push(plan.trial(plan.trials() - 1));
    }
    for trial in probes {
        load_scenario_source(plan.scenario_text(&trial))?;
    }
    Ok(plan)
}
