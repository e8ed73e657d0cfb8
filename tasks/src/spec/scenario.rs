//! The scenario file format.

use deft_framework::LimitsForm;
use deft_framework::fault::FaultSpec;
use deft_framework::form::check::{non_empty, positive};
use deft_framework::form::{FormError, FormValue};
use serde::Deserialize;

use super::expect::{Expectation, ThesisRowSpec};
use super::plot::PlotSpec;
use super::task::TaskSpec;
use super::{FaultClass, PlantChoice};

deft_framework::form! {
    /// A scenario: a task bound to a plant and its world, a seed, a duration, and what
    /// the run must show.
    ScenarioSpec as "Scenario" {
        /// The scenario's name.
        #[check(non_empty)]
        name: String,
        /// The plant and its world.
        plant: PlantChoice,
        /// The task: a task file's path in quotes (relative to this file), or an inline
        /// `Task(...)`.
        task: TaskSource,
        /// Seed of every noise source; one seed gives a bit-identical run.
        seed: u64 = 1,
        /// Simulated time after which the run stops as timed out, s.
        #[check(positive)]
        duration: f64,
        /// The safety layer's limits (`Limits(contact_force: 2.0, ...)`); a limit left
        /// out is the plant's default. Crossing one stops the run as failed.
        limits: LimitsForm = LimitsForm::default(),
        /// Faults injected into the run (`[Dropout(sensor: FingerForce, from: 1.0,
        /// duration: 0.5), Disturbance(force: (0.0, 0.5, 0.0), from: 2.0)]`), in order,
        /// deterministic from the seed; see Faults.
        faults: Vec<FaultSpec> = Vec::new(),
        /// The fault classes this scenario's task is known not to survive at every
        /// strength (`[Dropout, GripperStall]`): under them `deft faults` accepts a run
        /// that fails safely, and it reports a failure under a class not listed as
        /// unexpected.
        fails_under: Vec<FaultClass> = Vec::new(),
        /// What the run must show, checked by `deft test`.
        expect: Vec<Expectation> = Vec::new(),
        /// Thesis results this run reproduces, reported by `deft reproduce`.
        reproduces: Vec<ThesisRowSpec> = Vec::new(),
        /// The figures `deft report` draws for those rows, from the run's trace.
        plots: Vec<PlotSpec> = Vec::new(),
    }
}

/// Where a scenario's task comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum TaskSource {
    /// A task file, relative to the scenario file.
    File(String),
    /// A task written in the scenario.
    Inline(Box<TaskSpec>),
}

impl<'de> Deserialize<'de> for TaskSource {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = TaskSource;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a task file's path in quotes, or Task(...)")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<TaskSource, E> {
                Ok(TaskSource::File(s.to_owned()))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                map: A,
            ) -> Result<TaskSource, A::Error> {
                let task =
                    TaskSpec::deserialize(serde::de::value::MapAccessDeserializer::new(map))?;
                Ok(TaskSource::Inline(Box::new(task)))
            }
        }
        d.deserialize_any(V)
    }
}

impl FormValue for TaskSource {
    fn syntax() -> String {
        "\"task file\" or Task(...)".into()
    }

    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        match self {
            TaskSource::File(path) => non_empty(name, path),
            TaskSource::Inline(_) => Ok(()),
        }
    }
}
