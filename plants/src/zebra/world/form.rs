//! The chapter-4 objects as a scenario file writes them, the `object:` field of
//! `ZebraZero(...)`:
//!
//! ```ron
//! Rod(diameter: 0.010, yaw_deg: 10.0, mount: ForceSensor)
//! Plate(angle_deg: 10.0)
//! Pen(human: Human(path: Random(bandwidth: 0.5)))
//! Floppy(human: Human(path: Waypoints(points: [
//!     Waypoint(time: 2.0, offset: (0.0, 0.01, 0.0), rotation_deg: (15.0, 0.0, 0.0)),
//! ])))
//! ```
//!
//! Each value is checked as it is read (at its line and column); what needs two fields
//! at once is checked by [`ZebraObjectForm::config`], its error at the field to change.
//! Everything not written keeps the world's documented default ([`super::config`]).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use deft_framework::form::check::{non_negative, positive};
use deft_framework::form::{FormError, Seg};

use super::config::{
    FloppyConfig, HumanConfig, HumanPath, MAX_WAYPOINTS, ObjectConfig, PenConfig, PlateConfig,
    RandomPath, RodConfig, Waypoint,
};

/// Every component of a size must be greater than 0.
fn positive_size(name: &'static str, v: &(f64, f64, f64)) -> Result<(), FormError> {
    if v.0 > 0.0 && v.1 > 0.0 && v.2 > 0.0 {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must have every size greater than 0, got ({}, {}, {})",
            v.0, v.1, v.2
        )))
    }
}

/// A place on the bench: within 100 m of the base on each axis.
fn on_the_bench(name: &'static str, v: &(f64, f64, f64)) -> Result<(), FormError> {
    if [v.0, v.1, v.2].iter().all(|c| c.abs() <= 100.0) {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must lie within 100 m of the base on each axis"
        )))
    }
}

/// Amplitudes and angles of a human's path: each between 0 and `max`.
fn between_zero_and(max: f64) -> impl Fn(&'static str, &(f64, f64, f64)) -> Result<(), FormError> {
    move |name, v| {
        if [v.0, v.1, v.2].iter().all(|c| (0.0..=max).contains(c)) {
            Ok(())
        } else {
            Err(FormError::new(format!(
                "`{name}` must have every value between 0 and {max}, got ({}, {}, {})",
                v.0, v.1, v.2
            )))
        }
    }
}

/// A bandwidth a hand can move at: above 0, at most 10 Hz.
fn hand_bandwidth(name: &'static str, x: &f64) -> Result<(), FormError> {
    if *x > 0.0 && *x <= 10.0 {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must be above 0 and at most 10 Hz, got {x}"
        )))
    }
}

/// A time within an hour, s.
fn within_an_hour(name: &'static str, x: &f64) -> Result<(), FormError> {
    if (0.0..=3600.0).contains(x) {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must be between 0 and 3600 s, got {x}"
        )))
    }
}

/// A scripted path: 1 to [`MAX_WAYPOINTS`] waypoints, each after the one before.
fn waypoint_list(name: &'static str, v: &[WaypointForm]) -> Result<(), FormError> {
    if v.is_empty() || v.len() > MAX_WAYPOINTS {
        return Err(FormError::new(format!(
            "`{name}` must hold 1 to {MAX_WAYPOINTS} waypoints, got {}",
            v.len()
        )));
    }
    let mut last = 0.0;
    for (i, w) in v.iter().enumerate() {
        if w.time <= last {
            return Err(FormError::new(format!(
                "waypoint {i}'s `time` ({}) must be after {last} s (time 0 is the presented pose)",
                w.time
            ))
            .at(&[Seg::Index(i), Seg::Field("time")]));
        }
        last = w.time;
    }
    Ok(())
}

deft_framework::form_enum! {
    /// What the rod is mounted on.
    MountForm as "ForceSensor | Clamp" {
        /// The six-axis force/torque sensor of §4.3.1 (its wrench is in the truth).
        ForceSensor;
        /// A plain clamp, no sensor.
        Clamp;
    }
}

deft_framework::form! {
    /// The instrumented rod of §4.3.1: an aluminium tube cantilevered horizontally from
    /// a force/torque sensor clamped to a rigid frame, grasped near its free end.
    RodForm as "Rod" {
        /// Centre of the tube's free end, base frame, m.
        #[check(on_the_bench)]
        end: (f64, f64, f64) = (0.40, 0.0, 0.20),
        /// Direction of the tube, sensor to free end, about base z, degrees (0: base +x).
        yaw_deg: f64 = 0.0,
        /// Outer diameter, m.
        #[check(positive)]
        diameter: f64 = 0.010,
        /// Wall thickness, m (at most the radius).
        #[check(positive)]
        wall: f64 = 0.001,
        /// Free length from the sensor to the end, m.
        #[check(positive)]
        length: f64 = 0.15,
        /// Friction coefficient of the fingertip skin on the tube.
        #[check(non_negative)]
        friction: f64 = 1.0,
        /// What it is mounted on.
        mount: MountForm = MountForm::ForceSensor,
    }
}

deft_framework::form! {
    /// The heavy machinist's right-angle plate of §4.3.2, fixed; the fingers grasp its
    /// back handle, a block with flat parallel faces, turned about the vertical.
    PlateForm as "Plate" {
        /// Centre of the handle, base frame, m.
        #[check(on_the_bench)]
        centre: (f64, f64, f64) = (0.40, 0.0, 0.10),
        /// Angle of the handle about base z, degrees (the thesis: 0 and 10).
        angle_deg: f64 = 0.0,
        /// Handle's length (along its faces), width (between them) and height, m.
        #[check(positive_size)]
        size: (f64, f64, f64) = (0.10, 0.019, 0.05),
        /// Friction coefficient of the skin on the ground steel.
        #[check(non_negative)]
        friction: f64 = 1.0,
    }
}

deft_framework::form! {
    /// A waypoint of the human hand's path.
    WaypointForm as "Waypoint" {
        /// When the hand is there, s after the start (time 0 is the presented pose).
        #[check(within_an_hour)]
        time: f64,
        /// The hand's displacement from where it presented the object, base frame, m.
        #[check(on_the_bench)]
        offset: (f64, f64, f64) = (0.0, 0.0, 0.0),
        /// The hand's rotation about the hold point, a rotation vector in the base frame,
        /// degrees (about a horizontal axis: out of a vertical camera plane).
        rotation_deg: (f64, f64, f64) = (0.0, 0.0, 0.0),
    }
}

deft_framework::form! {
    /// The hand moves through waypoints, each leg eased in and out, then holds still.
    WaypointsForm as "Waypoints" {
        /// The waypoints, in time order (1 to 16).
        #[check(waypoint_list)]
        points: Vec<WaypointForm>,
    }
}

deft_framework::form! {
    /// The hand moves along a smooth random path drawn from the scenario's seed: on
    /// each axis a sum of three sinusoids below `bandwidth`, faded in after `start`.
    RandomForm as "Random" {
        /// Largest displacement along base x, y, z, m.
        #[check(between_zero_and(1.0))]
        translation: (f64, f64, f64) = (0.01, 0.01, 0.01),
        /// Largest rotation about base x, y, z (the hold point), degrees.
        #[check(between_zero_and(57.0))]
        rotation_deg: (f64, f64, f64) = (9.0, 9.0, 9.0),
        /// Highest frequency of the motion, Hz.
        #[check(hand_bandwidth)]
        bandwidth: f64 = 0.5,
        /// When it starts moving, s.
        #[check(within_an_hour)]
        start: f64 = 0.0,
    }
}

deft_framework::form_enum! {
    /// How the human hand moves.
    PathForm {
        /// It holds still.
        Still;
        Waypoints(WaypointsForm),
        Random(RandomForm),
    }
}

deft_framework::form! {
    /// The experimenter's hand: holds the object compliantly where it presents it, moves
    /// it along `path`, and lets go once both fingertips have pressed it with
    /// `release_force` for `dwell`.
    HumanForm as "Human" {
        /// Where the object's frame is presented, base frame, m.
        #[check(on_the_bench)]
        position: (f64, f64, f64) = (0.4, 0.0, 0.2),
        /// The object frame's orientation as rotations about base x, y, z (applied in
        /// that order), degrees; `None`: the object's own (the pen along base y, the
        /// disk upright with its faces normal to base y, the grasped edge on top).
        rotation_deg: Option<(f64, f64, f64)> = None,
        /// Where the hand holds the object, object frame, m; `None`: the object's own
        /// (the pen 15 mm from one end, the disk 15 mm in from the far edge).
        hold: Option<(f64, f64, f64)> = None,
        /// Stiffness of the grip, N/m.
        #[check(positive)]
        stiffness: f64 = 200.0,
        /// Rotational stiffness of the grip, N·m/rad.
        #[check(positive)]
        rotational_stiffness: f64 = 0.5,
        /// Fingertip force at which it lets go, N.
        #[check(positive)]
        release_force: f64 = 1.0,
        /// How long both fingertips must press, s.
        #[check(within_an_hour)]
        dwell: f64 = 0.3,
        /// How it moves.
        path: PathForm = PathForm::Still,
    }
}

deft_framework::form! {
    /// A pen held and moved by a human hand (Fig 4.9).
    PenForm as "Pen" {
        /// Length tip to tip, m.
        #[check(positive)]
        length: f64 = 0.14,
        /// Diameter, m.
        #[check(positive)]
        diameter: f64 = 0.008,
        /// Mass, kg.
        #[check(positive)]
        mass: f64 = 0.008,
        /// Friction coefficient of the skin on the pen.
        #[check(non_negative)]
        friction: f64 = 0.8,
        /// The hand that holds it.
        human: HumanForm = HumanForm::default(),
    }
}

deft_framework::form! {
    /// A 3.5-inch floppy disk held and moved by a human hand, grasped at one edge
    /// (Fig 4.10).
    FloppyForm as "Floppy" {
        /// Length of the grasped edge, depth across the disk, thickness, m.
        #[check(positive_size)]
        size: (f64, f64, f64) = (0.090, 0.094, 0.0033),
        /// Mass, kg.
        #[check(positive)]
        mass: f64 = 0.020,
        /// Friction coefficient of the skin on the disk's shell.
        #[check(non_negative)]
        friction: f64 = 0.8,
        /// The hand that holds it.
        human: HumanForm = HumanForm::default(),
    }
}

deft_framework::form_enum! {
    /// The object of a chapter-4 experiment.
    ZebraObjectForm as "Rod(...) | Plate(...) | Pen(...) | Floppy(...)" {
        Rod(RodForm),
        Plate(PlateForm),
        Pen(PenForm),
        Floppy(FloppyForm),
    }
}

fn vector(v: &(f64, f64, f64)) -> Vector3<f64> {
    Vector3::new(v.0, v.1, v.2)
}

fn degrees(v: &(f64, f64, f64)) -> Vector3<f64> {
    vector(v).map(f64::to_radians)
}

impl HumanForm {
    /// The world's hand, over the object's own `default` for what is not written.
    pub fn config(&self, default: &HumanConfig) -> HumanConfig {
        let rotation =
            self.rotation_deg
                .as_ref()
                .map_or(default.presented_pose_in_base.rotation, |r| {
                    let r = degrees(r);
                    UnitQuaternion::from_euler_angles(r.x, r.y, r.z)
                });
        let path = match &self.path {
            PathForm::Still => HumanPath::Still,
            PathForm::Waypoints(w) => {
                let mut points = [Waypoint::default(); MAX_WAYPOINTS];
                for (p, f) in points.iter_mut().zip(&w.points) {
                    *p = Waypoint {
                        time_s: f.time,
                        offset_m: vector(&f.offset),
                        rotation_rad: degrees(&f.rotation_deg),
                    };
                }
                HumanPath::Waypoints {
                    points,
                    len: w.points.len().min(MAX_WAYPOINTS),
                }
            }
            PathForm::Random(r) => HumanPath::Random(RandomPath {
                translation_amplitude_m: vector(&r.translation),
                rotation_amplitude_rad: degrees(&r.rotation_deg),
                bandwidth_hz: r.bandwidth,
                start_s: r.start,
            }),
        };
        HumanConfig {
            hold_point_in_object_m: self
                .hold
                .as_ref()
                .map_or(default.hold_point_in_object_m, vector),
            presented_pose_in_base: Isometry3::from_parts(
                Translation3::from(vector(&self.position)),
                rotation,
            ),
            translational_stiffness_n_m: self.stiffness,
            rotational_stiffness_n_m_rad: self.rotational_stiffness,
            release_normal_force_n: self.release_force,
            release_dwell_s: self.dwell,
            path,
            ..*default
        }
    }

    /// A waypoint's rotation must be below half a turn.
    fn check(&self) -> Result<(), FormError> {
        if let PathForm::Waypoints(w) = &self.path {
            for (i, p) in w.points.iter().enumerate() {
                if degrees(&p.rotation_deg).norm() >= std::f64::consts::PI {
                    return Err(FormError::new(format!(
                        "waypoint {i}'s `rotation_deg` must turn less than 180°"
                    ))
                    .at(&[
                        Seg::Field("path"),
                        Seg::Index(0),
                        Seg::Field("points"),
                        Seg::Index(i),
                        Seg::Field("rotation_deg"),
                    ]));
                }
            }
        }
        Ok(())
    }
}

impl ZebraObjectForm {
    /// The world's object, or what is wrong with a combination of its fields (at the
    /// field to change, relative to this value).
    pub fn config(&self) -> Result<ObjectConfig, FormError> {
        match self {
            ZebraObjectForm::Rod(r) => {
                if r.wall > 0.5 * r.diameter {
                    return Err(FormError::new(format!(
                        "`wall` ({}) must be at most the tube's radius ({})",
                        r.wall,
                        0.5 * r.diameter
                    ))
                    .at(&[Seg::Index(0), Seg::Field("wall")])
                    .also_at(
                        &[Seg::Index(0), Seg::Field("diameter")],
                        "the tube's diameter",
                    ));
                }
                if r.length <= r.diameter {
                    return Err(FormError::new("`length` must exceed the `diameter`")
                        .at(&[Seg::Index(0), Seg::Field("length")]));
                }
                Ok(ObjectConfig::Rod(RodConfig {
                    free_end_in_base_m: vector(&r.end),
                    yaw_rad: r.yaw_deg.to_radians(),
                    diameter_m: r.diameter,
                    wall_m: r.wall,
                    length_m: r.length,
                    friction_coefficient: r.friction,
                    instrumented: r.mount == MountForm::ForceSensor,
                    ..RodConfig::default()
                }))
            }
            ZebraObjectForm::Plate(p) => Ok(ObjectConfig::Plate(PlateConfig {
                handle_centre_in_base_m: vector(&p.centre),
                angle_rad: p.angle_deg.to_radians(),
                handle_size_m: vector(&p.size),
                friction_coefficient: p.friction,
                ..PlateConfig::default()
            })),
            ZebraObjectForm::Pen(p) => {
                if p.length <= p.diameter {
                    return Err(FormError::new("`length` must exceed the `diameter`")
                        .at(&[Seg::Index(0), Seg::Field("length")]));
                }
                p.human
                    .check()
                    .map_err(|e| e.under(Seg::Field("human")).under(Seg::Index(0)))?;
                let d = PenConfig::default();
                Ok(ObjectConfig::Pen(PenConfig {
                    length_m: p.length,
                    diameter_m: p.diameter,
                    mass_kg: p.mass,
                    friction_coefficient: p.friction,
                    human: p.human.config(&d.human),
                }))
            }
            ZebraObjectForm::Floppy(f) => {
                f.human
                    .check()
                    .map_err(|e| e.under(Seg::Field("human")).under(Seg::Index(0)))?;
                let d = FloppyConfig::default();
                Ok(ObjectConfig::Floppy(FloppyConfig {
                    size_m: vector(&f.size),
                    mass_kg: f.mass,
                    friction_coefficient: f.friction,
                    human: f.human.config(&d.human),
                }))
            }
        }
    }
}
