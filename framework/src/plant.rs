//! The `Plant` trait: what a simulated robot and world offer a task. A plant sees a task
//! only through [`Command`]; a task sees a plant only through [`Percepts`].

use nalgebra::{Isometry3, Vector3};

use crate::axes::AxisSet;
use crate::command::{AxisVector, Command, ModeSet};
use crate::needs::Needs;
use crate::percepts::{Column, N_FINGERS, Percepts, Wrench};
use crate::percepts::{SensorKind, SensorSet};
use crate::safety::SafetyLimits;
use crate::sample::SampleRate;
use crate::time::Nanos;

/// One sensor of a plant and its timing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorSpec {
    /// What it senses.
    pub kind: SensorKind,
    /// How often, and with what delay.
    pub rate: SampleRate,
}

/// What a plant is and offers.
#[derive(Clone, Debug, PartialEq)]
pub struct PlantSpec {
    /// The plant's name as written in scenario files.
    pub name: &'static str,
    /// Command axes the plant actuates; commands on other axes are dropped.
    pub actuated: AxisSet,
    /// Control modes it supports (velocity always).
    pub modes: ModeSet,
    /// Its sensors.
    pub sensors: Vec<SensorSpec>,
    /// Physics integration step, ns.
    pub physics_step_ns: Nanos,
    /// Control period: how often the task is ticked, ns.
    pub control_period_ns: Nanos,
    /// Up in the base frame: the unit vector against gravity (how far an object was
    /// lifted is measured along it).
    pub up_in_base: Vector3<f64>,
    /// The safety layer's default limits for this plant, from its hardware (a scenario's
    /// `limits:` overrides them field by field).
    pub safety: SafetyLimits,
    /// Largest command magnitude per axis of the command space (m/s, rad/s; the grip in
    /// the plant's grip unit per second): the control loop clamps every command to it.
    /// `f64::INFINITY` on an axis the plant rates no limit for.
    pub max_command: AxisVector,
}

impl PlantSpec {
    /// The kinds of sensor the plant carries.
    pub fn sensor_set(&self) -> SensorSet {
        SensorSet::of(&self.sensors.iter().map(|s| s.kind).collect::<Vec<_>>())
    }

    /// What of `needs` this plant cannot provide (empty needs if it provides everything).
    pub fn missing(&self, needs: Needs) -> Needs {
        Needs {
            axes: needs.axes.difference(self.actuated),
            sensors: needs.sensors.difference(self.sensor_set()),
            modes: needs.modes.difference(self.modes.union(ModeSet::VELOCITY)),
        }
    }
}

/// Where and how an object truly touches a fingertip.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactPoint {
    /// Angle θ of the contact centre about the fingertip axis from the θ = 0 line,
    /// positive towards +y (the frame of [`crate::TactileFrame`] and
    /// [`crate::PlanarWrench`]), rad. Angles, not arc lengths, because the taxels lie at
    /// a smaller radius than the contact surface.
    pub angle_rad: f64,
    /// Radius of the fingertip's contact surface, m: `angle_rad · surface_radius_m` is
    /// the contact's distance along the surface, the length the thesis reports errors in.
    pub surface_radius_m: f64,
    /// Position of the contact centre along the fingertip axis, m.
    pub axial_m: f64,
    /// Tangential (shear) force on the fingertip along increasing θ, N.
    pub tangential_force_n: f64,
}

/// The simulation's truth, for metrics and plots (never seen by the task).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroundTruth {
    /// True pose of the manipulated object in the base frame, if there is one.
    pub object_pose_in_base: Option<Isometry3<f64>>,
    /// True normal contact force at each fingertip, N.
    pub contact_force_n: [f64; N_FINGERS],
    /// Net force the hand applies to the object, base frame, N.
    pub force_on_object_n: Vector3<f64>,
    /// Net torque the hand applies to the object about its origin, base frame, N·m.
    pub torque_on_object_nm: Vector3<f64>,
    /// Per finger, where the object touches it (`None` out of contact, or when the plant
    /// does not model contact location).
    pub contact_point: [Option<ContactPoint>; N_FINGERS],
    /// Net force the fixed surroundings (table, slot, frame) apply to the object, base
    /// frame, N: e.g. the insertion force of a peg in a slot.
    pub environment_force_n: Vector3<f64>,
    /// What the force sensor of a probe pushing the object reads (the force the probe
    /// applies to the object), base frame, N; `None` without a probe.
    pub probe_force_n: Option<Vector3<f64>>,
    /// The object's pose as an external tracker measures it (an optical tracker's
    /// noisy view of the truth), base frame; `None` without a tracker.
    pub tracked_object_pose_in_base: Option<Isometry3<f64>>,
    /// What the force/torque sensor the object is mounted on reads: the wrench the
    /// object passes to its mount, base frame, about the sensor's origin, N and N·m
    /// (the instrumented rod of §4.3.1); `None` when the object has no such mount.
    pub mount_wrench: Option<Wrench>,
    /// Which joints of an arm stand at a position limit the command would drive them
    /// further into, one bit per joint (bit `i` for joint `i + 1`); 0 for a plant
    /// without such joints.
    pub joints_at_limit: u8,
    /// True pose of the tool frame in the base frame (through the links, so it includes
    /// what the joint encoders cannot see: backlash, gear compliance), for plants with a
    /// tool that can turn against an object (the arm of chapter 4); `None` otherwise.
    pub tool_pose_in_base: Option<Isometry3<f64>>,
}

impl GroundTruth {
    /// Every trace column of the truth, in the trace's order: the object's pose (x, y, z
    /// and yaw, base frame, m and rad), the net force and torque on it (N, N·m), and per
    /// finger the true normal force, the contact centre's distance along the surface
    /// from θ = 0 (m) and the shear force (N); the surroundings' force on the object, the
    /// probe's force, the tracked pose (x, y, yaw), the mount sensor's wrench and the
    /// bitmask of joints at a limit; NaN where there is nothing.
    pub fn columns(&self, out: &mut dyn FnMut(Column, f64)) {
        let (position, yaw) = self
            .object_pose_in_base
            .map_or((Vector3::repeat(f64::NAN), f64::NAN), |pose| {
                (pose.translation.vector, pose.rotation.euler_angles().2)
            });
        for (name, x) in ["object_x", "object_y", "object_z"]
            .into_iter()
            .zip(position.iter())
        {
            out(Column::named(name), *x);
        }
        out(Column::named("object_yaw"), yaw);
        for (name, x) in ["object_fx", "object_fy", "object_fz"]
            .into_iter()
            .zip(self.force_on_object_n.iter())
        {
            out(Column::named(name), *x);
        }
        for (name, x) in ["object_tx", "object_ty", "object_tz"]
            .into_iter()
            .zip(self.torque_on_object_nm.iter())
        {
            out(Column::named(name), *x);
        }
        for i in 0..N_FINGERS {
            let contact = self.contact_point[i];
            out(Column::finger("true_", i, "force"), self.contact_force_n[i]);
            let arc = contact.map_or(f64::NAN, |c| c.angle_rad * c.surface_radius_m);
            out(Column::finger("true_", i, "arc"), arc);
            let shear = contact.map_or(f64::NAN, |c| c.tangential_force_n);
            out(Column::finger("true_", i, "shear"), shear);
        }
        for (name, x) in ["env_fx", "env_fy", "env_fz"]
            .into_iter()
            .zip(self.environment_force_n.iter())
        {
            out(Column::named(name), *x);
        }
        let probe = self.probe_force_n.unwrap_or(Vector3::repeat(f64::NAN));
        for (name, x) in ["probe_fx", "probe_fy", "probe_fz"]
            .into_iter()
            .zip(probe.iter())
        {
            out(Column::named(name), *x);
        }
        let (tracked, tracked_yaw) = self
            .tracked_object_pose_in_base
            .map_or((Vector3::repeat(f64::NAN), f64::NAN), |pose| {
                (pose.translation.vector, pose.rotation.euler_angles().2)
            });
        out(Column::named("tracked_x"), tracked.x);
        out(Column::named("tracked_y"), tracked.y);
        out(Column::named("tracked_yaw"), tracked_yaw);
        let mount = self.mount_wrench.map_or([f64::NAN; 6], |w| {
            let (f, t) = (w.force_n, w.torque_nm);
            [f.x, f.y, f.z, t.x, t.y, t.z]
        });
        let names = [
            "mount_fx", "mount_fy", "mount_fz", "mount_tx", "mount_ty", "mount_tz",
        ];
        for (name, x) in names.into_iter().zip(mount) {
            out(Column::named(name), x);
        }
        out(
            Column::named("joints_at_limit"),
            f64::from(self.joints_at_limit),
        );
    }
}

impl Default for GroundTruth {
    fn default() -> Self {
        GroundTruth {
            object_pose_in_base: None,
            contact_force_n: [0.0; N_FINGERS],
            force_on_object_n: Vector3::zeros(),
            torque_on_object_nm: Vector3::zeros(),
            contact_point: [None; N_FINGERS],
            environment_force_n: Vector3::zeros(),
            probe_force_n: None,
            tracked_object_pose_in_base: None,
            mount_wrench: None,
            joints_at_limit: 0,
            tool_pose_in_base: None,
        }
    }
}

/// A simulated robot in its world.
///
/// The control loop calls, once per control period: `sense`, then (after the task has
/// ticked) `advance` to the next control time. `reset` starts a run. A plant is
/// deterministic: the same seed and commands give bit-identical percepts and truth.
/// Nothing in `sense` or `advance` may allocate.
pub trait Plant: Send {
    /// What the plant is and offers.
    fn spec(&self) -> &PlantSpec;

    /// Puts the world in its initial state at time 0 and seeds every noise source.
    fn reset(&mut self, seed: u64);

    /// Simulates, at the physics step, from the current time up to `until_ns` while
    /// applying `command`, sampling sensors as they fall due.
    fn advance(&mut self, command: &Command, until_ns: Nanos);

    /// Fills `percepts` with the latest delivered sample of every sensor.
    fn sense(&mut self, percepts: &mut Percepts);

    /// The simulation's truth now.
    fn ground_truth(&self) -> GroundTruth;

    /// Current simulated time.
    fn time_ns(&self) -> Nanos;

    /// Whether the plant simulates the manipulated object's dynamics, so that a force
    /// set by [`Plant::set_disturbance`] moves it (a `Disturbance` fault needs one).
    fn accepts_disturbance(&self) -> bool {
        false
    }

    /// Sets a constant external force on the object's centre of mass, base frame, N,
    /// applied from now on until it is set again (zero removes it). Plants that do not
    /// [accept one](Plant::accepts_disturbance) ignore it.
    fn set_disturbance(&mut self, force_in_base_n: Vector3<f64>) {
        let _ = force_in_base_n;
    }
}
