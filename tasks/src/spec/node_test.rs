//! The node-test file format (`*.test.ron`): one node or event under test, scripted
//! percepts over time, and what it must do — a unit test of a primitive written as a
//! file, run by `deft test` beside the scenarios.

use deft_framework::form::check::{index_below, non_empty, non_negative, positive};
use deft_framework::form::{FormError, FormValue};
use deft_framework::{
    Axis, Feature, ModeKind, N_CAMERAS, N_FINGERS, N_STRESS_STRIPS, Status, TACTILE_COLS,
    TACTILE_ROWS,
};
use serde::Deserialize;

use super::{EventSpec, NodeSpec};

/// `#[check(finger_index)]`: a finger index.
fn finger_index(name: &'static str, i: &u8) -> Result<(), FormError> {
    index_below(N_FINGERS, "finger", "fingers are 0 and 1")(name, i)
}

deft_framework::form! {
    /// A node test: `node` (or `event`) written as in a task file, ticked every `period`
    /// for `duration` on the scripted `percepts`, checked against `expect`.
    NodeTestSpec as "NodeTest" {
        /// What the test shows.
        #[check(non_empty)]
        name: String,
        /// The node under test: a primitive or any subtree, as in a task file. Give this
        /// or `event`.
        node: Option<NodeSpec> = None,
        /// The event under test (its detector), as a transition writes it.
        event: Option<EventSpec> = None,
        /// Control period, s.
        #[check(positive)]
        period: f64 = 0.01,
        /// How long to tick, s.
        #[check(positive)]
        duration: f64,
        /// Seed of the channels' noise.
        seed: u64 = 1,
        /// The percept channels and their scripts; a channel not listed is absent.
        percepts: Vec<ChannelSpec> = Vec::new(),
        /// For an event test: what the phase's node reports over time, as
        /// `(from time, status)` changes (`Running` before the first); `Done` and
        /// `Failed` read it.
        node_status: Vec<(f64, Status)> = Vec::new(),
        /// What the node or event must do.
        expect: Vec<NodeExpectation>,
    }
}

/// `#[check(non_negative_if_set)]`: an optional time, if given, ≥ 0.
pub(super) fn non_negative_if_set(name: &'static str, x: &Option<f64>) -> Result<(), FormError> {
    x.as_ref().map_or(Ok(()), |x| non_negative(name, x))
}

/// A value over time, s → the channel's unit.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename = "signal")]
pub enum SignalSpec {
    /// The same value throughout: `Constant(0.1)`.
    Constant(f64),
    /// See [`StepSpec`].
    Step(StepSpec),
    /// See [`RampSpec`].
    Ramp(RampSpec),
    /// Piecewise linear through `(time, value)` points, held before the first and after
    /// the last: `Points([(0.0, 0.0), (0.5, 1.0)])`.
    Points(Vec<(f64, f64)>),
}

impl Default for SignalSpec {
    fn default() -> Self {
        SignalSpec::Constant(0.0)
    }
}

impl FormValue for SignalSpec {
    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        match self {
            SignalSpec::Constant(x) => deft_framework::form::check::finite(name, x),
            SignalSpec::Points(points) => {
                if points.is_empty() {
                    return Err(FormError::new(format!(
                        "`{name}`: `Points` needs at least one point"
                    )));
                }
                points.check_value(name)?;
                if points.windows(2).any(|w| w[1].0 < w[0].0) {
                    return Err(FormError::new(format!(
                        "`{name}`: the points' times must not decrease"
                    )));
                }
                Ok(())
            }
            SignalSpec::Step(_) | SignalSpec::Ramp(_) => Ok(()),
        }
    }

    fn syntax() -> String {
        "Constant(x) | Step(...) | Ramp(...) | Points([(t, x), ...])".into()
    }
}

impl SignalSpec {
    /// The value at `t_s`.
    pub fn at(&self, t_s: f64) -> f64 {
        match self {
            SignalSpec::Constant(x) => *x,
            SignalSpec::Step(s) => {
                if t_s >= s.at {
                    s.to
                } else {
                    s.from
                }
            }
            SignalSpec::Ramp(r) => {
                let span = (r.end - r.start).max(f64::MIN_POSITIVE);
                let u = ((t_s - r.start) / span).clamp(0.0, 1.0);
                r.from + u * (r.to - r.from)
            }
            SignalSpec::Points(p) => {
                let after = p.partition_point(|&(t, _)| t <= t_s);
                match (after.checked_sub(1).map(|i| p[i]), p.get(after)) {
                    (None, Some(&(_, x))) | (Some((_, x)), None) => x,
                    (Some((t0, x0)), Some(&(t1, x1))) if t1 > t0 => {
                        x0 + (t_s - t0) / (t1 - t0) * (x1 - x0)
                    }
                    (Some((_, x)), Some(_)) => x,
                    (None, None) => 0.0,
                }
            }
        }
    }
}

deft_framework::form! {
    /// `from` until `at`, then `to`.
    StepSpec as "Step" {
        /// When it steps, s.
        #[check(non_negative)]
        at: f64,
        /// Before.
        from: f64 = 0.0,
        /// From `at` on.
        to: f64,
    }
}

deft_framework::form! {
    /// `from` until `start`, linearly to `to` at `end`, then `to`.
    RampSpec as "Ramp" {
        /// When it starts, s.
        #[check(non_negative)]
        start: f64,
        /// When it ends, s.
        #[check(non_negative)]
        end: f64,
        /// Before the ramp.
        from: f64 = 0.0,
        /// After it.
        to: f64,
    }
}

deft_framework::form! {
    /// How a channel is sampled: every tick unless `every` is given, from `from` on (no
    /// sample before: the channel is absent), and no fresh sample after `until` (the last
    /// one is held, stale). `noise` adds white Gaussian noise of that σ to each sample.
    SamplingSpec as "Sampling" {
        /// Time between samples, s (`None`: every tick).
        #[check(deft_framework::form::check::positive_if_set)]
        every: Option<f64> = None,
        /// First sample, s.
        #[check(non_negative)]
        from: f64 = 0.0,
        /// Last sample, s (`None`: to the end).
        until: Option<f64> = None,
        /// Noise σ added to every value of a sample, in the channel's unit.
        #[check(non_negative)]
        noise: f64 = 0.0,
    }
}

deft_framework::form! {
    /// A finger's normal contact force, N.
    FingerForceChannel as "FingerForce" {
        /// Which finger (0: +y side, 1: −y side).
        #[check(finger_index)]
        finger: u8,
        /// The force, N.
        force: SignalSpec,
        /// How it is sampled.
        sampling: SamplingSpec = SamplingSpec::default(),
    }
}

deft_framework::form! {
    /// The tool frame's pose (pointing down, as the integrator plant's) and jaw opening.
    ToolChannel as "Tool" {
        /// Tool origin x, base frame, m.
        x: SignalSpec = SignalSpec::Constant(0.0),
        /// Tool origin y, base frame, m.
        y: SignalSpec = SignalSpec::Constant(0.0),
        /// Tool origin z, base frame, m.
        z: SignalSpec = SignalSpec::Constant(0.0),
        /// Yaw about base z, degrees.
        yaw_deg: SignalSpec = SignalSpec::Constant(0.0),
        /// Jaw opening, m.
        opening: SignalSpec = SignalSpec::Constant(0.05),
        /// How it is sampled.
        sampling: SamplingSpec = SamplingSpec::default(),
    }
}

deft_framework::form! {
    /// The wrist force, tool frame, N (torque zero).
    WristChannel as "Wrist" {
        /// Force along tool x, N.
        fx: SignalSpec = SignalSpec::Constant(0.0),
        /// Force along tool y, N.
        fy: SignalSpec = SignalSpec::Constant(0.0),
        /// Force along tool z, N.
        fz: SignalSpec = SignalSpec::Constant(0.0),
        /// How it is sampled.
        sampling: SamplingSpec = SamplingSpec::default(),
    }
}

deft_framework::form! {
    /// A fingertip force/torque sensor's planar wrench (§3.3).
    TipWrenchChannel as "TipWrench" {
        /// Which finger.
        #[check(finger_index)]
        finger: u8,
        /// Force along the fingertip's x (outward normal at θ = 0), N.
        fx: SignalSpec = SignalSpec::Constant(0.0),
        /// Force along y, N.
        fy: SignalSpec = SignalSpec::Constant(0.0),
        /// Moment about the cylinder axis, N·m.
        m: SignalSpec = SignalSpec::Constant(0.0),
        /// How it is sampled.
        sampling: SamplingSpec = SamplingSpec::default(),
    }
}

deft_framework::form! {
    /// A finger's four stress-rate strips, V (strip 0 at the most negative arc).
    StripsChannel as "Strips" {
        /// Which finger.
        #[check(finger_index)]
        finger: u8,
        /// One signal per strip, V.
        #[check(four)]
        volts: Vec<SignalSpec>,
        /// How it is sampled.
        sampling: SamplingSpec = SamplingSpec::default(),
    }
}

/// `#[check(four)]`: one signal per strip.
fn four(name: &'static str, v: &[SignalSpec]) -> Result<(), FormError> {
    if v.len() == N_STRESS_STRIPS {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` needs {N_STRESS_STRIPS} signals, one per strip, got {}",
            v.len()
        )))
    }
}

deft_framework::form! {
    /// A finger's tactile frame: an 8×8 grid of pressures, Pa (row `i` around the
    /// circumference, column `j` along the axis), scaled over time by `scale`.
    TactileChannel as "Tactile" {
        /// Which finger.
        #[check(finger_index)]
        finger: u8,
        /// Pressure per taxel, Pa: 8 rows of 8.
        #[check(grid)]
        pressure_pa: Vec<Vec<f64>>,
        /// Multiplies the grid.
        scale: SignalSpec = SignalSpec::Constant(1.0),
        /// How it is sampled.
        sampling: SamplingSpec = SamplingSpec::default(),
    }
}

/// `#[check(grid)]`: 8 rows of 8.
fn grid(name: &'static str, g: &[Vec<f64>]) -> Result<(), FormError> {
    if g.len() == TACTILE_ROWS && g.iter().all(|r| r.len() == TACTILE_COLS) {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must be {TACTILE_ROWS} rows of {TACTILE_COLS} pressures"
        )))
    }
}

deft_framework::form! {
    /// A contact to synthesise on a finger's tactile array: a Gaussian pressure spot of
    /// `force` newtons centred at (`arc`, `axial`), its spread `spread`. An idealised
    /// pressure distribution, not the rubber model of the finger rig (run a scenario for
    /// the sensor's physics): enough to drive a localiser or a detector.
    TactileContactChannel as "TactileContact" {
        /// Which finger.
        #[check(finger_index)]
        finger: u8,
        /// Contact position along the circumference from the θ = 0 line, m.
        arc: SignalSpec = SignalSpec::Constant(0.0),
        /// Contact position along the cylinder axis, m.
        axial: SignalSpec = SignalSpec::Constant(0.0),
        /// Total contact force, N.
        force: SignalSpec,
        /// Standard deviation of the pressure spot on the taxel layer, m.
        #[check(positive)]
        spread: f64 = 0.0015,
        /// How it is sampled (a tactile array scans at 25-30 Hz: `every: 0.033`).
        sampling: SamplingSpec = SamplingSpec::default(),
    }
}

deft_framework::form! {
    /// A stereo rig for a `Vision` channel: two cameras `distance` from `aim` along base
    /// −x, `baseline` apart along base y, `height` above `aim`, both aimed at it (image
    /// y towards base −z), 768×494 px with the principal point at the centre. The
    /// calibration the frame carries is the true one.
    RigSpec as "Rig" {
        /// Distance of the cameras from `aim` along base −x, m.
        #[check(positive)]
        distance: f64 = 1.0,
        /// Distance between the cameras, m.
        #[check(positive)]
        baseline: f64 = 0.3,
        /// Height of the cameras above `aim`, m.
        height: f64 = 0.1,
        /// Focal length, px (an XC-77 with a 12.5 mm lens: 1136).
        #[check(positive)]
        focal_px: f64 = 1136.0,
        /// The point both cameras look at, base frame, m.
        aim: (f64, f64, f64) = (0.0, 0.0, 0.0),
    }
}

/// `#[check(camera_index)]`: a camera index, if given.
fn camera_index(name: &'static str, i: &Option<u8>) -> Result<(), FormError> {
    i.as_ref().map_or(Ok(()), |i| {
        index_below(N_CAMERAS, "camera", "cameras are 0 (left) and 1 (right)")(name, i)
    })
}

deft_framework::form! {
    /// One tracked feature of a `Vision` channel: its 3-D position over time, in the
    /// base frame or (`on_tool`) the scripted `Tool`'s frame, projected through both
    /// cameras; hidden during the `hidden` spans (in `camera`, or both).
    TrackSpec as "Track" {
        /// The feature.
        feature: Feature,
        /// x, m (base frame, or tool frame with `on_tool`).
        x: SignalSpec = SignalSpec::Constant(0.0),
        /// y, m.
        y: SignalSpec = SignalSpec::Constant(0.0),
        /// z, m.
        z: SignalSpec = SignalSpec::Constant(0.0),
        /// Whether the position is in the tool frame (it moves with the `Tool` channel,
        /// which must come before this channel; without a tool sample it is not seen).
        on_tool: bool = false,
        /// `(from, until)` spans, s, in which it is hidden.
        hidden: Vec<(f64, f64)> = Vec::new(),
        /// The camera it is hidden from (0 or 1), or `None`: both.
        #[check(camera_index)]
        camera: Option<u8> = None,
    }
}

deft_framework::form! {
    /// The stereo tracker's frames: each `Track`'s position projected through the
    /// `rig`'s cameras; a feature not tracked, behind a camera or off its image is
    /// hidden. `sampling`'s noise is in px (on every pixel coordinate); a 30 Hz
    /// tracker is `every: 0.033`.
    VisionChannel as "Vision" {
        /// The cameras.
        rig: RigSpec = RigSpec::default(),
        /// The tracked features.
        features: Vec<TrackSpec>,
        /// How it is sampled.
        sampling: SamplingSpec = SamplingSpec::default(),
    }
}

deft_framework::form_enum! {
    /// A scripted percept channel.
    ChannelSpec as "channel" {
        TactileContact(TactileContactChannel),
        FingerForce(FingerForceChannel),
        Tool(ToolChannel),
        Wrist(WristChannel),
        TipWrench(TipWrenchChannel),
        Strips(StripsChannel),
        Tactile(TactileChannel),
        Vision(VisionChannel),
    }
}

deft_framework::form! {
    /// When an expectation is checked: at the first tick at or after `at`, or at every
    /// tick from `from` to `until` (either end open); with neither, every tick.
    WindowSpec as "Window" {
        /// One instant, s.
        #[check(non_negative_if_set)]
        at: Option<f64> = None,
        /// Window start, s.
        from: Option<f64> = None,
        /// Window end, s (inclusive).
        until: Option<f64> = None,
    }
}

deft_framework::form! {
    /// The node reports this status.
    StatusExpectation as "Status" {
        /// The status.
        is: Status,
        /// When.
        when: WindowSpec = WindowSpec::default(),
    }
}

deft_framework::form! {
    /// The command the node's effort solves to, on one axis, is `value` ± `tolerance`.
    CommandExpectation as "Command" {
        /// The axis.
        axis: Axis,
        /// Expected value, the axis's unit.
        value: f64,
        /// Allowed deviation either way.
        #[check(non_negative)]
        tolerance: f64 = 1e-9,
        /// When.
        when: WindowSpec = WindowSpec::default(),
    }
}

deft_framework::form! {
    /// The command on one axis stays within `[min, max]` (a "never" check: the grip
    /// never opens is `CommandWithin(axis: grip, max: 0.0)`).
    CommandWithinExpectation as "CommandWithin" {
        /// The axis.
        axis: Axis,
        /// Lowest allowed.
        min: f64 = f64::NEG_INFINITY,
        /// Highest allowed.
        max: f64 = f64::INFINITY,
        /// When (every tick by default).
        when: WindowSpec = WindowSpec::default(),
    }
}

deft_framework::form! {
    /// The commanded linear speed (`|(vx, vy, vz)|`) never exceeds `limit`, m/s.
    SpeedBelowExpectation as "SpeedBelow" {
        /// The limit, m/s.
        #[check(non_negative)]
        limit: f64,
        /// When (every tick by default).
        when: WindowSpec = WindowSpec::default(),
    }
}

deft_framework::form! {
    /// The node requests this control mode (`Velocity`: requests none).
    ModeExpectation as "Mode" {
        /// The mode.
        is: ModeKind,
        /// When.
        when: WindowSpec = WindowSpec::default(),
    }
}

deft_framework::form! {
    /// The event under test (or, for a node, the named event its phase machines raise)
    /// fires at least once in the window.
    FiresExpectation as "Fires" {
        /// For a node under test: the kind of event (`Contact`, `Done`, ...) a phase
        /// machine inside it raises. Left out for an event under test.
        event: Option<String> = None,
        /// When.
        when: WindowSpec = WindowSpec::default(),
    }
}

deft_framework::form! {
    /// The event under test (or the named event a node raises) never fires in the
    /// window.
    QuietExpectation as "Quiet" {
        /// For a node under test: the kind of event, as for `Fires`.
        event: Option<String> = None,
        /// When.
        when: WindowSpec = WindowSpec::default(),
    }
}

deft_framework::form! {
    /// At the end of the test, the node has stored `value` ± `tolerance` under `name`
    /// (SI units; an angle in rad, a point or pose by its position, each coordinate).
    StoredExpectation as "Stored" {
        /// The name it stores under.
        #[check(non_empty)]
        name: String,
        /// Expected value: one number, or three for a point.
        value: Vec<f64>,
        /// Allowed deviation of each number.
        #[check(non_negative)]
        tolerance: f64 = 1e-9,
    }
}

deft_framework::form_enum! {
    /// What a node or event under test must do.
    NodeExpectation as "node expectation" {
        Status(StatusExpectation),
        Command(CommandExpectation),
        CommandWithin(CommandWithinExpectation),
        SpeedBelow(SpeedBelowExpectation),
        Mode(ModeExpectation),
        Fires(FiresExpectation),
        Quiet(QuietExpectation),
        Stored(StoredExpectation),
    }
}
