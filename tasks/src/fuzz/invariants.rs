//! What must hold for every fuzz case, and the harness that checks it.
//!
//! * loading, as `deft check` does it (the analysis, node-test, task or scenario loader,
//!   a task also against every plant with its defaults), never panics, takes under
//!   [`Limits::load`], and allocates at most [`MemoryProbe::limit`] bytes at its peak
//!   when the test binary supplies a probe (a counting global allocator);
//! * every accepted scenario runs for at most [`Limits::ticks`] control ticks (and at
//!   most [`MAX_PHYSICS_STEPS`] physics steps, for a plant ticked once a minute) on its
//!   plant, judged as `deft test` judges it, without a panic and without the runner
//!   stopping it for a non-finite command (`FailReason::NonFiniteCommand`), within
//!   [`Limits::run`]; every accepted node test runs without a panic.

use std::cell::{Cell, RefCell};
use std::collections::HashSet;
use std::hash::{DefaultHasher, Hash, Hasher};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::Once;
use std::time::Duration;

use deft_framework::{FailReason, Outcome, Plant};

use super::cpu_time::thread_cpu_time;
use super::{Case, Kind};
use crate::registry::PlantChoice;

/// A broken invariant.
#[derive(Clone, Debug, PartialEq)]
pub enum Finding {
    /// A panic, with its message and location.
    Panic {
        /// `load` or `run`.
        stage: &'static str,
        /// The panic's message and where it was raised.
        message: String,
    },
    /// A stage took too long.
    Slow {
        /// `load` or `run`.
        stage: &'static str,
        /// How long it took, s.
        seconds: f64,
    },
    /// A stage allocated too much at its peak.
    Memory {
        /// `load` or `run`.
        stage: &'static str,
        /// The peak, bytes.
        bytes: usize,
    },
    /// The runner stopped an accepted scenario because a non-finite command would have
    /// reached the plant.
    NonFiniteCommand,
}

/// How an accepted case fared, or what it broke.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Verdict {
    /// Whether the loader accepted it.
    pub accepted: bool,
    /// Whether it was run (accepted scenarios and node tests not run before).
    pub ran: bool,
    /// What it broke (empty: nothing).
    pub findings: Vec<Finding>,
}

/// Bounds a case must stay within.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// Longest a load may take, in the thread's processor time.
    pub load: Duration,
    /// Longest a run may take, in the thread's processor time.
    pub run: Duration,
    /// Most control ticks an accepted scenario is run for.
    pub ticks: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            load: Duration::from_secs(1),
            run: Duration::from_secs(10),
            ticks: 300,
        }
    }
}

/// A peak-memory meter the test binary supplies (a library cannot install a global
/// allocator for its users).
#[derive(Clone, Copy, Debug)]
pub struct MemoryProbe {
    /// Starts measuring this thread's peak afresh.
    pub reset: fn(),
    /// This thread's peak of bytes allocated and not yet freed since the last reset.
    pub peak: fn() -> usize,
    /// The most a stage may hold at its peak, bytes.
    pub limit: usize,
}

thread_local! {
    static IN_CASE: Cell<bool> = const { Cell::new(false) };
    static LAST_PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Installs (once) a panic hook that records a panic inside a case instead of printing
/// it; panics elsewhere go to the hook that was there before.
fn install_panic_hook() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_CASE.with(Cell::get) {
                let message = match info.payload().downcast_ref::<&str>() {
                    Some(s) => (*s).to_owned(),
                    None => info
                        .payload()
                        .downcast_ref::<String>()
                        .cloned()
                        .unwrap_or_else(|| "(no message)".into()),
                };
                let at = info
                    .location()
                    .map_or(String::new(), |l| format!(" at {l}"));
                LAST_PANIC.with(|p| *p.borrow_mut() = Some(format!("{message}{at}")));
            } else {
                previous(info);
            }
        }));
    });
}

/// Runs `f`, catching a panic (its message and location as the error).
pub fn guarded<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    install_panic_hook();
    IN_CASE.with(|c| c.set(true));
    let result = catch_unwind(AssertUnwindSafe(f));
    IN_CASE.with(|c| c.set(false));
    result.map_err(|_| {
        LAST_PANIC
            .with(|p| p.borrow_mut().take())
            .unwrap_or_else(|| "(no message)".into())
    })
}

/// Checks cases in a scratch copy of the library, so a case's relative task path finds
/// the library's task files.
pub struct Harness {
    root: PathBuf,
    limits: Limits,
    memory: Option<MemoryProbe>,
    plants: Vec<Box<dyn Plant>>,
    ran: HashSet<u64>,
}

/// Copies the directory `from` to `to`, recursively.
fn copy_dir(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from)? {
        let entry = entry?;
        let target = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_dir(&entry.path(), &target)?;
        } else {
            std::fs::copy(entry.path(), target)?;
        }
    }
    Ok(())
}

impl Harness {
    /// A harness working in `scratch` (created, with a copy of `library` inside).
    pub fn new(
        library: &Path,
        scratch: &Path,
        limits: Limits,
        memory: Option<MemoryProbe>,
    ) -> std::io::Result<Harness> {
        let root = scratch.join("library");
        copy_dir(library, &root)?;
        let plants = PlantChoice::NAMES
            .iter()
            .filter_map(|name| PlantChoice::default_plant(name)?.ok())
            .collect();
        Ok(Harness {
            root,
            limits,
            memory,
            plants,
            ran: HashSet::new(),
        })
    }

    /// Writes `case` into the scratch library and checks every invariant on it.
    pub fn check(&mut self, case: &Case) -> std::io::Result<Verdict> {
        let path = self
            .root
            .join(&case.dir)
            .join(format!("fuzz-case{}", case.kind.suffix()));
        std::fs::write(&path, &case.bytes)?;
        Ok(self.check_path(&path, case.kind))
    }

    /// Checks the file at `path` of kind `kind`.
    pub fn check_path(&mut self, path: &Path, kind: Kind) -> Verdict {
        let mut verdict = Verdict::default();
        let limits = self.limits;
        let plants = &self.plants;
        let loaded = self.stage("load", limits.load, &mut verdict, || {
            load(path, kind, plants)
        });
        let Some(Some(loaded)) = loaded else {
            return verdict;
        };
        verdict.accepted = true;
        let key = {
            let mut h = DefaultHasher::new();
            loaded.key.hash(&mut h);
            h.finish()
        };
        if !self.ran.insert(key) {
            return verdict;
        }
        verdict.ran = true;
        let ticks = limits.ticks;
        let outcome = self.stage("run", limits.run, &mut verdict, move || loaded.run(ticks));
        if outcome.flatten() == Some(Outcome::Failed(FailReason::NonFiniteCommand)) {
            verdict.findings.push(Finding::NonFiniteCommand);
        }
        verdict
    }

    /// Runs one stage of a case under the panic catcher, the thread's processor clock
    /// and the memory probe.
    fn stage<R>(
        &self,
        stage: &'static str,
        limit: Duration,
        verdict: &mut Verdict,
        f: impl FnOnce() -> R,
    ) -> Option<R> {
        if let Some(m) = &self.memory {
            (m.reset)();
        }
        let started = thread_cpu_time();
        let result = guarded(f);
        let elapsed = thread_cpu_time().saturating_sub(started);
        if elapsed > limit {
            verdict.findings.push(Finding::Slow {
                stage,
                seconds: elapsed.as_secs_f64(),
            });
        }
        if let Some(m) = &self.memory {
            let bytes = (m.peak)();
            if bytes > m.limit {
                verdict.findings.push(Finding::Memory { stage, bytes });
            }
        }
        match result {
            Ok(r) => Some(r),
            Err(message) => {
                verdict.findings.push(Finding::Panic { stage, message });
                None
            }
        }
    }
}

/// Most physics steps an accepted scenario is run for: a few hundred ticks of a plant
/// whose control period is many seconds (`control_rate_hz: 0.05`, found by the fuzzer)
/// would be millions of steps, a test of patience rather than of the code.
pub const MAX_PHYSICS_STEPS: u64 = 200_000;

/// What a load accepted, ready to run.
enum Loaded {
    Scenario(Box<crate::scenario::LoadedScenario>),
    NodeTest(Box<crate::node_test::LoadedNodeTest>),
    /// An analysis file: its rows are computed (as `deft check` does) in the run stage,
    /// once per distinct file, as some run a plant.
    Analysis(Box<crate::analysis::AnalysisSpec>),
    Checked,
}

/// An accepted file and what identifies its run (equal keys: identical runs).
struct Accepted {
    key: String,
    loaded: Loaded,
}

impl Accepted {
    /// Runs it (a scenario for at most `ticks` control ticks and [`MAX_PHYSICS_STEPS`]
    /// physics steps); `None` for a file that
    /// does not run.
    fn run(self, ticks: u64) -> Option<Outcome> {
        match self.loaded {
            Loaded::Scenario(mut s) => {
                let period_s = s.plant.spec().control_period_ns as f64 * 1e-9;
                let step_s = s.plant.spec().physics_step_ns as f64 * 1e-9;
                s.spec.duration = (s.spec.duration)
                    .min(ticks as f64 * period_s)
                    .min(MAX_PHYSICS_STEPS as f64 * step_s);
                Some(crate::evaluate::run(&mut s, None).outcome)
            }
            Loaded::NodeTest(mut t) => {
                crate::node_test::run(&mut t);
                None
            }
            Loaded::Analysis(spec) => {
                crate::analysis::rows(&spec);
                None
            }
            Loaded::Checked => None,
        }
    }
}

/// Loads `path` as `deft check` does; `None` if it was rejected.
fn load(path: &Path, kind: Kind, plants: &[Box<dyn Plant>]) -> Option<Accepted> {
    match kind {
        Kind::Analysis => {
            let spec = crate::analysis::load_analysis(path).ok()?;
            Some(Accepted {
                key: format!("{spec:?}"),
                loaded: Loaded::Analysis(Box::new(spec)),
            })
        }
        Kind::Task => {
            let accepted = crate::scenario::check_task(path, None).is_ok();
            for plant in plants {
                let _ = crate::scenario::check_task(path, Some(plant.as_ref()));
            }
            accepted.then(|| Accepted {
                key: std::fs::read_to_string(path).unwrap_or_default(),
                loaded: Loaded::Checked,
            })
        }
        Kind::NodeTest => {
            let t = crate::node_test::load_node_test(path).ok()?;
            Some(Accepted {
                key: format!("{:?}", t.spec),
                loaded: Loaded::NodeTest(Box::new(t)),
            })
        }
        Kind::Scenario => {
            let s = crate::scenario::load_scenario(path).ok()?;
            Some(Accepted {
                key: format!("{:?}", s.spec),
                loaded: Loaded::Scenario(Box::new(s)),
            })
        }
    }
}
