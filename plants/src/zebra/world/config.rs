//! The parameters of the chapter-4 world, each with its default and the reason for it.
//! Every object is placed by the pose of its own frame in the base frame (z up); see
//! each object's config for where its frame sits.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

/// Radius of the Zebra-Zero's cylindrical fingertips, m: the thesis's "2.54 cm radius
/// cylinder" (§4.3.1).
pub const FINGERTIP_RADIUS_M: f64 = 0.0254;

/// Most waypoints a scripted human path holds (a fixed array: the step allocates nothing).
pub const MAX_WAYPOINTS: usize = 16;

/// The whole world: the fingertips' skin, the object (or none) and the integration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldConfig {
    /// The fingertips as the world touches them.
    pub fingertip: FingertipConfig,
    /// The object, or `None`: an empty world (the default).
    pub object: Option<ObjectConfig>,
    /// Gravitational acceleration along base −z, m/s² (≥ 0). Default 9.81.
    pub gravity_m_s2: f64,
    /// Longest sub-step the world integrates with, s (> 0). Default 1.25·10⁻⁴: the
    /// contacts are explicit, and the stiffest explicit mode (a pen's spin about its own
    /// axis on the two tips' shear springs, ≈ 1.2·10³ rad/s) then has ω·dt ≈ 0.15,
    /// far inside symplectic Euler's limit of 2, with its damping (c·dt/m ≈ 0.3) too.
    /// The plant's 0.5 ms physics step is split into 4.
    pub max_substep_s: f64,
}

impl Default for WorldConfig {
    fn default() -> Self {
        WorldConfig {
            fingertip: FingertipConfig::default(),
            object: None,
            gravity_m_s2: 9.81,
            max_substep_s: 1.25e-4,
        }
    }
}

/// A fingertip: a cylinder in the fingertip frame (z its axis, centred on its origin)
/// covered with the sensor's silicone skin, and the contact law of that skin.
///
/// **Law.** Normal force `N = k_n·s·δ + c_n·s·δ̇ ≥ 0`, δ the depth the object presses
/// into the undeformed cylinder and `s` the fraction of the fingertip's length a line
/// contact loads (1 for a point contact): the rubber carries load per unit length, so a
/// flat face along the whole tip has the stiffness `k_n` and one along half of it half.
/// Friction: a tangential spring `k_t` (damper `c_t`) stretched by the relative
/// tangential motion of the two material points at the contact while it sticks, capped
/// at `μ·N` (μ is the object's), the anchor moving when it slips.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FingertipConfig {
    /// Outer radius of the skin, m (> 0). Default [`FINGERTIP_RADIUS_M`].
    pub radius_m: f64,
    /// Length of the cylinder along its axis, m (> 0). Default 0.025: the 8×8 array
    /// spans 16 mm of it (2 mm pitch, §4.3.1), with a margin each side.
    pub length_m: f64,
    /// Normal stiffness of the skin, N/m (> 0). Default 3000: a soft silicone skin a few
    /// millimetres thick, which the jaw squeezes 0.7 mm at the 2.2 N target grasp
    /// (Fig 4.7) and 2 mm at the 6 N of a grasp without touch. The jaw's screw is far
    /// stiffer, so this is the grasp's compliance.
    pub normal_stiffness_n_m: f64,
    /// Normal damping, N·s/m (≥ 0). Default 5: about 0.35 of critical for a 10 g
    /// object between two tips, so a contact settles in a few milliseconds.
    pub normal_damping_n_s_m: f64,
    /// Tangential (shear) stiffness of the skin while it sticks, N/m (> 0). Default
    /// 3000: rubber of this thickness is about as stiff in shear as in compression over
    /// a contact patch this size.
    pub tangential_stiffness_n_m: f64,
    /// Tangential damping, N·s/m (≥ 0). Default 5 (`c_n·k_t/k_n`).
    pub tangential_damping_n_s_m: f64,
}

impl Default for FingertipConfig {
    fn default() -> Self {
        FingertipConfig {
            radius_m: FINGERTIP_RADIUS_M,
            length_m: 0.025,
            normal_stiffness_n_m: 3000.0,
            normal_damping_n_s_m: 5.0,
            tangential_stiffness_n_m: 3000.0,
            tangential_damping_n_s_m: 5.0,
        }
    }
}

/// The object of a chapter-4 experiment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ObjectConfig {
    /// The instrumented rod (§4.3.1).
    Rod(RodConfig),
    /// The machinist's right-angle plate (§4.3.2).
    Plate(PlateConfig),
    /// A pen in a human hand (Fig 4.9).
    Pen(PenConfig),
    /// A floppy disk in a human hand (Fig 4.10).
    Floppy(FloppyConfig),
}

/// A 10 mm aluminium tube cantilevered from a force/torque sensor clamped to a rigid
/// frame (§4.3.1). Its frame: origin at the sensor (the root of the tube), x along the
/// tube towards its free end, z up; the tube lies horizontal at `yaw_rad` about base z.
///
/// It is a rigid tube on an elastic mount: a stiff translational spring at the sensor
/// (the sensor's own flexure) and rotational springs giving the tube's cantilever
/// stiffness at the free end, `3EI/L³` across it (bending, as `3EI/L` about the root)
/// and `GJ/L` about its axis, so that forces are well defined and the tube barely moves
/// (56 µm per newton at the defaults). The sensor reads the elastic wrench the tube
/// passes to it, zeroed with the tube mounted (as one tares a sensor): its weight is
/// not in the reading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RodConfig {
    /// Centre of the tube's free end, base frame, m. Default (0.40, 0, 0.20).
    pub free_end_in_base_m: Vector3<f64>,
    /// Direction of the tube (root to free end) about base z, rad. Default 0 (base +x).
    pub yaw_rad: f64,
    /// Outer diameter, m (> 0). Default 0.010 (§4.3.1).
    pub diameter_m: f64,
    /// Wall thickness, m (> 0, at most the radius). Default 0.001: a common tube.
    pub wall_m: f64,
    /// Free length from the sensor to the end, m (> 0). Default 0.15: long enough to
    /// reach into the cameras' view from a frame clamped beside the workspace.
    pub length_m: f64,
    /// Density of the tube, kg/m³ (> 0). Default 2700 (aluminium).
    pub density_kg_m3: f64,
    /// Young's modulus, Pa (> 0). Default 69·10⁹ (aluminium).
    pub youngs_modulus_pa: f64,
    /// Shear modulus, Pa (> 0). Default 26·10⁹ (aluminium).
    pub shear_modulus_pa: f64,
    /// Translational stiffness of the sensor, N/m (> 0). Default 5·10⁶: a small
    /// six-axis sensor's flexure.
    pub sensor_stiffness_n_m: f64,
    /// Damping of each mount mode as a fraction of critical (≥ 0). Default 0.05:
    /// aluminium and a bolted clamp ring for a while.
    pub damping_ratio: f64,
    /// Friction coefficient of the fingertip skin on the tube (≥ 0). Default 1.0:
    /// silicone rubber on aluminium.
    pub friction_coefficient: f64,
    /// Whether the mount is the force/torque sensor (its wrench goes to the truth's
    /// `mount_wrench`) or a plain clamp. Default true (§4.3.1).
    pub instrumented: bool,
}

impl Default for RodConfig {
    fn default() -> Self {
        RodConfig {
            free_end_in_base_m: Vector3::new(0.40, 0.0, 0.20),
            yaw_rad: 0.0,
            diameter_m: 0.010,
            wall_m: 0.001,
            length_m: 0.15,
            density_kg_m3: 2700.0,
            youngs_modulus_pa: 69e9,
            shear_modulus_pa: 26e9,
            sensor_stiffness_n_m: 5e6,
            damping_ratio: 0.05,
            friction_coefficient: 1.0,
            instrumented: true,
        }
    }
}

/// The heavy machinist's right-angle plate (§4.3.2), fixed: its back "handle", a block
/// with flat parallel sides, is what the fingers grasp. Its frame: origin at the
/// handle's centre, x along the handle (away from the plate's upright, towards the
/// gripper), y across its flat faces (the jaw axis when parallel), z up; turned by
/// `angle_rad` about base z (about the fingertips' axes when the tool's x is vertical).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlateConfig {
    /// Centre of the handle, base frame, m. Default (0.40, 0, 0.10).
    pub handle_centre_in_base_m: Vector3<f64>,
    /// Angle of the handle about base z, rad (the thesis: 0° and 10°). Default 0.
    pub angle_rad: f64,
    /// Handle's size along x (its length), y (between its flat faces) and z, m (each
    /// > 0). Default (0.10, 0.019, 0.05): a ¾-inch-thick web, taller than the 25 mm tip.
    pub handle_size_m: Vector3<f64>,
    /// Size of the plate's upright behind the handle (x, y, z), m, an occluder only
    /// (each > 0). Default (0.02, 0.15, 0.15).
    pub upright_size_m: Vector3<f64>,
    /// Mass, kg (> 0): only its weight on the surroundings. Default 2.
    pub mass_kg: f64,
    /// Friction coefficient of the skin on the ground steel (≥ 0). Default 1.0.
    pub friction_coefficient: f64,
}

impl Default for PlateConfig {
    fn default() -> Self {
        PlateConfig {
            handle_centre_in_base_m: Vector3::new(0.40, 0.0, 0.10),
            angle_rad: 0.0,
            handle_size_m: Vector3::new(0.10, 0.019, 0.05),
            upright_size_m: Vector3::new(0.02, 0.15, 0.15),
            mass_kg: 2.0,
            friction_coefficient: 1.0,
        }
    }
}

/// A pen, a free rigid body held by a human hand (Fig 4.9). Its frame: origin at its
/// middle (the grasp point), x along its axis; a cylinder with rounded ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PenConfig {
    /// Length tip to tip, m (> diameter). Default 0.14.
    pub length_m: f64,
    /// Diameter, m (> 0). Default 0.008.
    pub diameter_m: f64,
    /// Mass, kg (> 0). Default 0.008: a plastic ballpoint.
    pub mass_kg: f64,
    /// Friction coefficient of the skin on the pen's plastic (≥ 0). Default 0.8.
    pub friction_coefficient: f64,
    /// The hand that holds it. Default: at one end (55 mm from the middle), presented
    /// horizontal along base y at (0.4, 0, 0.2).
    pub human: HumanConfig,
}

impl Default for PenConfig {
    fn default() -> Self {
        PenConfig {
            length_m: 0.14,
            diameter_m: 0.008,
            mass_kg: 0.008,
            friction_coefficient: 0.8,
            human: HumanConfig {
                hold_point_in_object_m: Vector3::new(0.055, 0.0, 0.0),
                presented_pose_in_base: Isometry3::from_parts(
                    Translation3::new(0.4, 0.0, 0.2),
                    UnitQuaternion::from_axis_angle(
                        &Vector3::z_axis(),
                        std::f64::consts::FRAC_PI_2,
                    ),
                ),
                ..HumanConfig::default()
            },
        }
    }
}

/// A 3.5-inch floppy disk, a free rigid plate held by a human hand (Fig 4.10) and
/// grasped at one edge. Its frame: origin at the middle of the grasped edge, x along
/// that edge, y into the disk (the disk lies at y ∈ [−depth, 0]), z normal to its faces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FloppyConfig {
    /// Length of the grasped edge, depth across the disk and thickness, m (each > 0).
    /// Default (0.090, 0.094, 0.0033): a 3.5-inch disk.
    pub size_m: Vector3<f64>,
    /// Mass, kg (> 0). Default 0.020.
    pub mass_kg: f64,
    /// Friction coefficient of the skin on the disk's plastic shell (≥ 0). Default 0.8.
    pub friction_coefficient: f64,
    /// The hand that holds it. Default: at the middle of the far edge, 15 mm in,
    /// presented upright with its faces normal to base y at (0.4, 0, 0.2).
    pub human: HumanConfig,
}

impl Default for FloppyConfig {
    fn default() -> Self {
        FloppyConfig {
            size_m: Vector3::new(0.090, 0.094, 0.0033),
            mass_kg: 0.020,
            friction_coefficient: 0.8,
            human: HumanConfig {
                hold_point_in_object_m: Vector3::new(0.0, -0.079, 0.0),
                // Faces normal to base y, the grasped edge on top (disk below it).
                presented_pose_in_base: Isometry3::from_parts(
                    Translation3::new(0.4, 0.0, 0.2),
                    UnitQuaternion::from_axis_angle(
                        &Vector3::x_axis(),
                        std::f64::consts::FRAC_PI_2,
                    ),
                ),
                ..HumanConfig::default()
            },
        }
    }
}

/// The experimenter's hand: it holds the object by a spring-damper grip (6-DOF) at a
/// point of the object, carries its weight, moves along its path, and lets go once the
/// robot holds the object (both fingertips pressing at least `release_normal_force_n`
/// for `release_dwell_s`), opening over `release_duration_s`; it is then withdrawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HumanConfig {
    /// Where the hand holds the object, object frame, m (finite).
    pub hold_point_in_object_m: Vector3<f64>,
    /// The object's pose at time 0 (its frame in base, finite).
    pub presented_pose_in_base: Isometry3<f64>,
    /// Translational stiffness of the grip, N/m (> 0). Default 200: a relaxed
    /// fingers-and-wrist grasp gives 100–300 N/m; the robot moves the object 5 mm with
    /// a newton.
    pub translational_stiffness_n_m: f64,
    /// Translational damping, N·s/m (≥ 0). Default 2: soft tissue is well damped
    /// (0.5–0.8 of critical for a 10–20 g object).
    pub translational_damping_n_s_m: f64,
    /// Rotational stiffness, N·m/rad (> 0). Default 0.5: a relaxed pinch turns about
    /// 2° per 0.01 N·m.
    pub rotational_stiffness_n_m_rad: f64,
    /// Rotational damping, N·m·s/rad (≥ 0). Default 0.005 (about 0.6 of critical for
    /// the pen about the hand).
    pub rotational_damping_n_m_s_rad: f64,
    /// Normal force each fingertip must exceed for the hand to let go, N (> 0).
    /// Default 1.0: about half the 2.2 N grasp target, a grasp a person trusts.
    pub release_normal_force_n: f64,
    /// How long both fingertips must press, s (≥ 0). Default 0.3: a person's
    /// reaction to feeling the pull.
    pub release_dwell_s: f64,
    /// How long the hand takes to open, s (≥ 0; 0: at once). Default 0.1.
    pub release_duration_s: f64,
    /// Half extents of the hand as an occluder (a box centred on the hold point, in the
    /// object's axes), m (each > 0). Default (0.02, 0.02, 0.04): a fist around it.
    pub hand_half_extents_m: Vector3<f64>,
    /// How the hand moves.
    pub path: HumanPath,
}

impl Default for HumanConfig {
    fn default() -> Self {
        HumanConfig {
            hold_point_in_object_m: Vector3::zeros(),
            presented_pose_in_base: Isometry3::identity(),
            translational_stiffness_n_m: 200.0,
            translational_damping_n_s_m: 2.0,
            rotational_stiffness_n_m_rad: 0.5,
            rotational_damping_n_m_s_rad: 0.005,
            release_normal_force_n: 1.0,
            release_dwell_s: 0.3,
            release_duration_s: 0.1,
            hand_half_extents_m: Vector3::new(0.02, 0.02, 0.04),
            path: HumanPath::Still,
        }
    }
}

/// How the human hand moves: the hand (at the hold point) is displaced and turned
/// about the hold point relative to where it presented the object.
// The waypoints are a fixed array so that the config stays `Copy` and the step never
// allocates; the size difference is the point.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HumanPath {
    /// It holds still at the presented pose.
    Still,
    /// Through scripted waypoints, from the presented pose at time 0 (an implicit first
    /// waypoint), each leg eased in and out (smoothstep), holding the last.
    Waypoints {
        /// The waypoints; only the first `len` are used.
        points: [Waypoint; MAX_WAYPOINTS],
        /// How many are used (1..=MAX_WAYPOINTS).
        len: usize,
    },
    /// A seeded random smooth path.
    Random(RandomPath),
}

/// One waypoint of a scripted human path.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Waypoint {
    /// When the hand is there, s (> 0 and increasing).
    pub time_s: f64,
    /// The hand's displacement from where it presented the object, base frame, m.
    pub offset_m: Vector3<f64>,
    /// The hand's rotation from its presented orientation, a rotation vector in the
    /// base frame about the hold point, rad (an axis in the horizontal plane turns the
    /// object out of a vertical camera plane). Magnitude below π.
    pub rotation_rad: Vector3<f64>,
}

/// A random smooth path: on each of the six axes (base x, y, z displacement and
/// rotation about base x, y, z) a sum of [`RANDOM_PATH_TERMS`] sinusoids of seeded
/// frequency (uniform in 0.3–1 × `bandwidth_hz`) and phase, each of amplitude
/// `amplitude / RANDOM_PATH_TERMS` (so the axis never exceeds its amplitude), faded in
/// over the first `1 / bandwidth_hz` s after `start_s` so that the object starts at rest
/// at the presented pose. Deterministic per seed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomPath {
    /// Largest displacement along base x, y, z, m (each ≥ 0). Default 0.01 each.
    pub translation_amplitude_m: Vector3<f64>,
    /// Largest rotation about base x, y, z, rad (each ≥ 0, at most 1). Default 9° each:
    /// people turn what they hand over by several degrees, out of the
    /// camera plane as much as in it.
    pub rotation_amplitude_rad: Vector3<f64>,
    /// Highest frequency, Hz (> 0, at most 10). Default 0.5: a slow, deliberate hand.
    pub bandwidth_hz: f64,
    /// When the motion starts, s (≥ 0). Default 0.
    pub start_s: f64,
}

/// Sinusoids per axis of a [`RandomPath`].
pub const RANDOM_PATH_TERMS: usize = 3;

impl Default for RandomPath {
    fn default() -> Self {
        RandomPath {
            translation_amplitude_m: Vector3::repeat(0.01),
            rotation_amplitude_rad: Vector3::repeat(9f64.to_radians()),
            bandwidth_hz: 0.5,
            start_s: 0.0,
        }
    }
}
