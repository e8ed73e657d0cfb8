//! [`FaultyPlant`]: a plant wrapped so that its faults act between it and the task.

use nalgebra::Vector3;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{Fault, FaultAction};
use crate::command::Command;
use crate::percepts::Percepts;
use crate::percepts::channel::{self, Op};
use crate::plant::{GroundTruth, Plant, PlantSpec};
use crate::time::Nanos;

/// Most control periods a `Latency` fault may delay a sample by: its delay line holds a
/// snapshot of the percepts per period (about 1.3 kB each), so 4096 is some 5 MB. At
/// 100 Hz that is 41 s; at the finger rig's 3 kHz, 1.4 s. A longer fault is refused when
/// the scenario is loaded ([`super::Fault::check`]).
pub const MAX_DELAY_TICKS: usize = 4096;

/// Stream tag of the faults' random numbers, so they never share a sequence with the
/// plant's noise seeded from the same run seed.
const FAULT_STREAM: u64 = 0xFA17_0000_0000_0000;

/// A plant with faults injected: sensor faults on what [`Plant::sense`] delivers,
/// actuator faults on the command [`Plant::advance`] receives, a disturbance through
/// [`Plant::set_disturbance`]. The spec and the ground truth are the inner plant's.
///
/// Everything it keeps (the snapshots a dropout or a stuck sensor repeats, the delay
/// line of a latency fault) is sized in [`FaultyPlant::new`]: sensing and advancing
/// allocate nothing.
pub struct FaultyPlant {
    inner: Box<dyn Plant>,
    faults: Vec<Fault>,
    /// Per fault: the snapshot a dropout or stuck sensor repeats, taken as its window
    /// opens.
    held: Vec<Option<Percepts>>,
    /// The plant's own percepts of the last ticks, newest at `head - 1`.
    history: Vec<Percepts>,
    head: usize,
    filled: usize,
    /// What the task got last tick.
    delivered: Percepts,
    rng: ChaCha8Rng,
}

impl FaultyPlant {
    /// `inner` with `faults` (in the order given: a later fault acts on what an
    /// earlier one left).
    pub fn new(inner: Box<dyn Plant>, faults: Vec<Fault>) -> FaultyPlant {
        let period_ns = inner.spec().control_period_ns.max(1);
        let longest_ns = faults
            .iter()
            .filter_map(|f| match f.action {
                FaultAction::Latency { extra_ns, .. } => Some(extra_ns),
                _ => None,
            })
            .max();
        // Capped for an unchecked fault (a loaded scenario's are checked against it).
        let history = longest_ns.map_or(0, |ns| {
            (ns.div_ceil(period_ns) as usize).min(MAX_DELAY_TICKS) + 1
        });
        FaultyPlant {
            inner,
            held: vec![None; faults.len()],
            faults,
            history: vec![Percepts::default(); history],
            head: 0,
            filled: 0,
            delivered: Percepts::default(),
            rng: ChaCha8Rng::seed_from_u64(FAULT_STREAM),
        }
    }

    /// The faults it injects.
    pub fn faults(&self) -> &[Fault] {
        &self.faults
    }

    /// The plant's own percepts `ticks` control ticks ago, if it has been sensed that
    /// long.
    fn ticks_ago(&self, ticks: usize) -> Option<&Percepts> {
        let n = self.history.len();
        (ticks < self.filled).then(|| &self.history[(self.head + n - 1 - ticks) % n])
    }

    /// A sample of zero-mean, unit Gaussian noise (Box–Muller).
    fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
        let u1 = 1.0 - rng.random_range(0.0..1.0);
        let u2: f64 = rng.random_range(0.0..1.0);
        (-2.0 * f64::ln(u1)).sqrt() * f64::cos(std::f64::consts::TAU * u2)
    }
}

impl Plant for FaultyPlant {
    fn spec(&self) -> &PlantSpec {
        self.inner.spec()
    }

    fn reset(&mut self, seed: u64) {
        self.inner.reset(seed);
        self.inner.set_disturbance(Vector3::zeros());
        self.held.iter_mut().for_each(|h| *h = None);
        self.head = 0;
        self.filled = 0;
        self.delivered = Percepts::default();
        self.rng = ChaCha8Rng::seed_from_u64(seed ^ FAULT_STREAM);
    }

    fn advance(&mut self, command: &Command, until_ns: Nanos) {
        let now_ns = self.inner.time_ns();
        let mut command = *command;
        let mut disturbance = Vector3::zeros();
        for fault in self.faults.iter().filter(|f| f.window.contains(now_ns)) {
            match fault.action {
                FaultAction::DeadAxis(axis) => command.velocity[axis.index()] = 0.0,
                FaultAction::SaturatedAxis { axis, limit } => {
                    let v = &mut command.velocity[axis.index()];
                    *v = v.clamp(-limit, limit);
                }
                FaultAction::Disturbance(force_n) => disturbance += force_n,
                _ => {}
            }
        }
        if self.inner.accepts_disturbance() {
            self.inner.set_disturbance(disturbance);
        }
        self.inner.advance(&command, until_ns);
    }

    fn sense(&mut self, percepts: &mut Percepts) {
        self.inner.sense(percepts);
        // The plant's clock: the loop stamps `percepts.time_ns` only after sensing.
        let now_ns = self.inner.time_ns();
        if !self.history.is_empty() {
            self.history[self.head] = *percepts;
            self.head = (self.head + 1) % self.history.len();
            self.filled = (self.filled + 1).min(self.history.len());
        }
        let period_ns = self.inner.spec().control_period_ns.max(1);
        for i in 0..self.faults.len() {
            let fault = self.faults[i];
            if !fault.window.contains(now_ns) {
                self.held[i] = None;
                continue;
            }
            let delivered = self.delivered;
            let rng = &mut self.rng;
            match fault.action {
                FaultAction::Dropout(sensor) => {
                    let held = self.held[i].get_or_insert(delivered);
                    channel::apply(sensor, percepts, Op::Copy(held));
                    channel::apply(sensor, percepts, Op::Hold);
                }
                FaultAction::Stuck(sensor) => {
                    let held = self.held[i].get_or_insert(delivered);
                    channel::apply(sensor, percepts, Op::CopyValue(held));
                }
                FaultAction::Latency { sensor, extra_ns } => {
                    let ticks = extra_ns.div_ceil(period_ns) as usize;
                    match self.ticks_ago(ticks) {
                        Some(old) => {
                            let old = *old;
                            channel::apply(sensor, percepts, Op::Copy(&old));
                        }
                        None => channel::apply(sensor, percepts, Op::Clear),
                    }
                }
                FaultAction::Spikes {
                    sensor,
                    size,
                    probability,
                } => {
                    let f = &mut |_, x: f64| {
                        if rng.random_bool(probability) {
                            if rng.random_bool(0.5) {
                                x + size
                            } else {
                                x - size
                            }
                        } else {
                            x
                        }
                    };
                    channel::apply(
                        sensor,
                        percepts,
                        Op::Perturb {
                            delivered: &delivered,
                            f,
                        },
                    );
                }
                FaultAction::Noise { sensor, sd } => {
                    let f = &mut |_, x: f64| x + sd * Self::gaussian(rng);
                    channel::apply(
                        sensor,
                        percepts,
                        Op::Perturb {
                            delivered: &delivered,
                            f,
                        },
                    );
                }
                FaultAction::NanSamples {
                    sensor,
                    probability,
                } => {
                    // Decided once per sample (at its first component): a NaN sample is
                    // NaN throughout.
                    let mut nan = false;
                    let f = &mut |component, x: f64| {
                        if component == 0 {
                            nan = rng.random_bool(probability);
                        }
                        if nan { f64::NAN } else { x }
                    };
                    channel::apply(
                        sensor,
                        percepts,
                        Op::Perturb {
                            delivered: &delivered,
                            f,
                        },
                    );
                }
                FaultAction::DeadAxis(_)
                | FaultAction::SaturatedAxis { .. }
                | FaultAction::Disturbance(_) => {}
            }
        }
        self.delivered = *percepts;
    }

    fn ground_truth(&self) -> GroundTruth {
        self.inner.ground_truth()
    }

    fn time_ns(&self) -> Nanos {
        self.inner.time_ns()
    }

    fn accepts_disturbance(&self) -> bool {
        self.inner.accepts_disturbance()
    }

    fn set_disturbance(&mut self, force_in_base_n: Vector3<f64>) {
        self.inner.set_disturbance(force_in_base_n);
    }
}
