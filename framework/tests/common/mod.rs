//! Test-local helpers shared by the framework's integration tests: seeded random
//! numbers, a scriptable probe node that records its life cycle, and a tiny noisy
//! plant. Each test crate uses a different subset.
#![allow(dead_code)]

pub mod reference;

use std::sync::{Arc, Mutex};

use deft_framework::{
    Axis, AxisSet, AxisVector, Command, ControlMode, Effort, FingerPercepts, GroundTruth, ModeSet,
    N_FINGERS, Nanos, Needs, Node, Percepts, Plant, PlantSpec, SampleRate, SampledChannel,
    SensorKind, SensorSpec, Stamped, Status, TickContext, ToolState, Wrench, nanos_to_seconds,
};
use nalgebra::{Isometry3, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// One millisecond in nanoseconds.
pub const MS: Nanos = 1_000_000;

/// Seeded random numbers for randomised tests: the workspace's generator (ChaCha8,
/// as the plants' sensor noise uses), so a failure reproduces from its seed.
pub struct TestRng(ChaCha8Rng);

impl TestRng {
    pub fn new(seed: u64) -> Self {
        TestRng(ChaCha8Rng::seed_from_u64(seed))
    }

    /// Uniform in [-1, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0.random_range(-1.0..1.0)
    }

    /// Uniform integer in `lo..=hi`.
    pub fn range(&mut self, lo: usize, hi: usize) -> usize {
        self.0.random_range(lo..=hi)
    }

    /// A dense row over the command space with entries uniform in [-1, 1).
    pub fn row(&mut self) -> AxisVector {
        AxisVector::from_fn(|_, _| self.uniform())
    }

    pub fn rows(&mut self, k: usize) -> Vec<AxisVector> {
        (0..k).map(|_| self.row()).collect()
    }

    pub fn values(&mut self, k: usize) -> Vec<f64> {
        (0..k).map(|_| self.uniform()).collect()
    }
}

/// Life-cycle records shared between probes and the test.
pub type Log = Arc<Mutex<Vec<String>>>;

pub fn new_log() -> Log {
    Arc::new(Mutex::new(Vec::new()))
}

pub fn entries(log: &Log) -> Vec<String> {
    log.lock().unwrap().clone()
}

pub fn clear(log: &Log) {
    log.lock().unwrap().clear();
}

type Script = Box<dyn FnMut(usize, &TickContext) -> Status + Send>;

/// A scriptable leaf node: pushes fixed rows every tick, optionally requests a mode,
/// reports the status its script gives (from the number of ticks since its last
/// `start`), and records `start`/`tick`/`halt` as `"<what> <label> @<ms>"`.
pub struct Probe {
    label: String,
    axes: AxisSet,
    rows: Vec<(AxisVector, f64)>,
    mode: Option<ControlMode>,
    script: Script,
    log: Option<Log>,
    ticks: usize,
}

impl Probe {
    /// Always running, pushes nothing.
    pub fn new(label: &str) -> Self {
        Probe {
            label: label.to_owned(),
            axes: AxisSet::EMPTY,
            rows: Vec::new(),
            mode: None,
            script: Box::new(|_, _| Status::Running),
            log: None,
            ticks: 0,
        }
    }

    /// Adds a selection row on `axis`.
    pub fn axis(mut self, axis: Axis, velocity: f64) -> Self {
        let mut j = AxisVector::zeros();
        j[axis.index()] = 1.0;
        self.rows.push((j, velocity));
        self.axes = self.axes.with(axis);
        self
    }

    /// Adds a general row (declares every axis on which it is non-zero).
    pub fn row(mut self, j: AxisVector, desired: f64) -> Self {
        for a in Axis::ALL {
            if j[a.index()] != 0.0 {
                self.axes = self.axes.with(a);
            }
        }
        self.rows.push((j, desired));
        self
    }

    /// Adds every row of a task Jacobian with its desired velocities.
    pub fn rows(mut self, j: &[AxisVector], x: &[f64]) -> Self {
        assert_eq!(j.len(), x.len());
        for (r, &v) in j.iter().zip(x) {
            self = self.row(*r, v);
        }
        self
    }

    /// Declares axes without pushing rows for them.
    pub fn declares(mut self, axes: AxisSet) -> Self {
        self.axes = self.axes.union(axes);
        self
    }

    pub fn mode(mut self, mode: ControlMode) -> Self {
        self.mode = Some(mode);
        self
    }

    pub fn logged(mut self, log: &Log) -> Self {
        self.log = Some(log.clone());
        self
    }

    pub fn script(
        mut self,
        script: impl FnMut(usize, &TickContext) -> Status + Send + 'static,
    ) -> Self {
        self.script = Box::new(script);
        self
    }

    /// Always reports `status`.
    pub fn always(self, status: Status) -> Self {
        self.script(move |_, _| status)
    }

    /// Running on ticks `0..n` since start, then done (n = 0: done at once).
    pub fn done_after(self, n: usize) -> Self {
        self.script(move |i, _| {
            if i >= n {
                Status::Done
            } else {
                Status::Running
            }
        })
    }

    /// Running on ticks `0..n` since start, then failed.
    pub fn fail_after(self, n: usize) -> Self {
        self.script(move |i, _| {
            if i >= n {
                Status::Failed
            } else {
                Status::Running
            }
        })
    }

    fn note(&self, what: &str, ctx: &TickContext) {
        if let Some(log) = &self.log {
            log.lock()
                .unwrap()
                .push(format!("{what} {} @{}", self.label, ctx.now_ns / MS));
        }
    }
}

impl Node for Probe {
    fn name(&self) -> &'static str {
        "Probe"
    }

    fn needs(&self) -> Needs {
        let n = Needs::new(self.axes, &[]);
        match self.mode {
            Some(m) => n.with_mode(m.kind()),
            None => n,
        }
    }

    fn start(&mut self, ctx: &TickContext) {
        self.ticks = 0;
        self.note("start", ctx);
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        self.note("tick", ctx);
        for &(j, v) in &self.rows {
            effort.push_row(j, v);
        }
        if let Some(m) = self.mode {
            effort.request_mode(m);
        }
        let status = (self.script)(self.ticks, ctx);
        self.ticks += 1;
        status
    }

    fn halt(&mut self, ctx: &TickContext) {
        self.note("halt", ctx);
    }
}

/// A one-axis plant: the true tool x integrates the commanded `vx` at a 1 ms physics
/// step; the sensed tool x carries uniform noise of ±`noise_m` drawn from a [`TestRng`]
/// seeded by `reset`, sampled once per control period with no latency. It also senses a
/// (zero) wrist wrench and a scripted normal force on both fingers, so every trace
/// column is finite.
pub struct NoisyIntegrator {
    spec: PlantSpec,
    noise_m: f64,
    finger_force: fn(Nanos) -> f64,
    x: f64,
    t: Nanos,
    rng: TestRng,
    tool: SampledChannel<ToolState>,
}

impl NoisyIntegrator {
    pub const CONTROL_PERIOD_NS: Nanos = 10 * MS;
    pub const PHYSICS_STEP_NS: Nanos = MS;

    pub fn new(noise_m: f64) -> Self {
        let rate = SampleRate {
            period_ns: Self::CONTROL_PERIOD_NS,
            latency_ns: 0,
        };
        let spec = PlantSpec {
            name: "noisy-integrator",
            actuated: AxisSet::of(&[Axis::Vx]),
            modes: ModeSet::VELOCITY,
            sensors: [
                SensorKind::ToolPose,
                SensorKind::WristForce,
                SensorKind::FingerForce,
            ]
            .map(|kind| SensorSpec { kind, rate })
            .to_vec(),
            physics_step_ns: Self::PHYSICS_STEP_NS,
            control_period_ns: Self::CONTROL_PERIOD_NS,
            up_in_base: nalgebra::Vector3::z(),
            safety: deft_framework::SafetyLimits::default(),
            max_command: deft_framework::AxisVector::repeat(f64::INFINITY),
        };
        NoisyIntegrator {
            spec,
            noise_m,
            finger_force: |_| 0.0,
            x: 0.0,
            t: 0,
            rng: TestRng::new(0),
            tool: SampledChannel::new(rate),
        }
    }

    /// The plant declares `max_m_s` as its command limit on `vx`.
    pub fn with_max_vx(mut self, max_m_s: f64) -> Self {
        self.spec.max_command[Axis::Vx.index()] = max_m_s;
        self
    }

    /// The plant declares `limits` as its safety defaults.
    pub fn with_safety(mut self, limits: deft_framework::SafetyLimits) -> Self {
        self.spec.safety = limits;
        self
    }

    /// Both fingers sense `force(t)` newtons.
    pub fn with_finger_force(mut self, force: fn(Nanos) -> f64) -> Self {
        self.finger_force = force;
        self
    }

    /// True tool x, m.
    pub fn x(&self) -> f64 {
        self.x
    }

    fn sample(&mut self) {
        let (x, noise_m, rng) = (self.x, self.noise_m, &mut self.rng);
        self.tool.step(self.t, || ToolState {
            pose_in_base: Isometry3::translation(x + noise_m * rng.uniform(), 0.0, 0.0),
            opening_m: 0.02,
        });
    }
}

impl Plant for NoisyIntegrator {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }

    fn reset(&mut self, seed: u64) {
        self.x = 0.0;
        self.t = 0;
        self.rng = TestRng::new(seed);
        self.tool.reset();
        self.sample();
    }

    fn advance(&mut self, command: &Command, until_ns: Nanos) {
        let vx = command.velocity[Axis::Vx.index()];
        while self.t < until_ns {
            let dt = Self::PHYSICS_STEP_NS.min(until_ns - self.t);
            self.x += vx * nanos_to_seconds(dt);
            self.t += dt;
            self.sample();
        }
    }

    fn sense(&mut self, percepts: &mut Percepts) {
        let stamp = |value| Stamped {
            value,
            sampled_ns: self.t,
            fresh: true,
        };
        percepts.tool = self.tool.read();
        percepts.wrist = Some(Stamped {
            value: Wrench::default(),
            sampled_ns: self.t,
            fresh: true,
        });
        let f = (self.finger_force)(self.t);
        percepts.fingers = [FingerPercepts {
            contact_force_n: Some(stamp(f)),
            ..FingerPercepts::default()
        }; N_FINGERS];
    }

    fn ground_truth(&self) -> GroundTruth {
        let f = (self.finger_force)(self.t);
        GroundTruth {
            object_pose_in_base: Some(Isometry3::translation(self.x, 0.0, 0.0)),
            contact_force_n: [f; N_FINGERS],
            force_on_object_n: Vector3::zeros(),
            torque_on_object_nm: Vector3::zeros(),
            contact_point: [None; N_FINGERS],
            ..GroundTruth::default()
        }
    }

    fn time_ns(&self) -> Nanos {
        self.t
    }
}

/// Drives the sensed tool x to `target_m` with a proportional gain on `vx`; done while
/// within `tolerance_m`.
pub struct MoveTo {
    pub target_m: f64,
    pub gain: f64,
    pub tolerance_m: f64,
}

impl Node for MoveTo {
    fn name(&self) -> &'static str {
        "MoveTo"
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::of(&[Axis::Vx]), &[SensorKind::ToolPose])
    }

    fn start(&mut self, _: &TickContext) {}

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let Some(tool) = ctx.percepts.tool else {
            return Status::Failed;
        };
        let error = self.target_m - tool.value.pose_in_base.translation.x;
        effort.push_axis(Axis::Vx, self.gain * error);
        if error.abs() < self.tolerance_m {
            Status::Done
        } else {
            Status::Running
        }
    }

    fn halt(&mut self, _: &TickContext) {}
}

/// A percepts snapshot with `force` newtons on finger 0.
pub fn finger0_force(p: &mut Percepts, force: f64, now_ns: Nanos) {
    p.fingers[0].contact_force_n = Some(Stamped {
        value: force,
        sampled_ns: now_ns,
        fresh: true,
    });
}
