//! The world's parameters: the object, the plane the hand works in, and what else is
//! there (table, slot, probe, human hand, tracker). Every value is a field; the defaults
//! are the thesis's where it gives one, and say so; the rest are documented choices.

use nalgebra::{Isometry2, Vector2};

/// Which plane the hand works in: it decides gravity.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum HandPlane {
    /// The vertical plane (§5.3–5.5): gravity along base −x.
    #[default]
    Vertical,
    /// The horizontal plane: gravity is normal to the plane and carried by the surface
    /// the object slides on, which is not modelled (no in-plane gravity, no friction
    /// from that surface).
    Horizontal,
}

/// The contact law between the object and one thing in the environment: a compliant
/// normal force `f_n = k_n·δ + c_n·δ̇` (never pulling) and Coulomb friction with true
/// stick: a tangential spring `k_t` (damping `c_t`) stretched by the contact's relative
/// tangential motion while it sticks, its force capped at `μ·f_n` (slip moves the
/// anchor). See [`super`] for why these numbers and what they need of the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactLaw {
    /// Normal stiffness `k_n`, N/m (> 0).
    pub normal_stiffness_n_m: f64,
    /// Normal damping `c_n`, N·s/m (≥ 0).
    pub normal_damping_n_s_m: f64,
    /// Tangential (stick) stiffness `k_t`, N/m (> 0).
    pub tangential_stiffness_n_m: f64,
    /// Tangential damping `c_t`, N·s/m (≥ 0).
    pub tangential_damping_n_s_m: f64,
    /// Coulomb friction coefficient μ (≥ 0), static and kinetic alike.
    pub friction_coefficient: f64,
}

impl ContactLaw {
    /// Steel on steel (the peg on the machinist's parallels): stiff enough that a
    /// newton presses 0.5 µm in (well inside the 5 µm a side of a 10 µm clearance),
    /// μ = 0.1 as eq 5.21's example.
    pub fn steel() -> Self {
        ContactLaw {
            normal_stiffness_n_m: 2.0e6,
            normal_damping_n_s_m: 200.0,
            tangential_stiffness_n_m: 2.0e6,
            tangential_damping_n_s_m: 200.0,
            friction_coefficient: 0.1,
        }
    }

    /// An object on a bench top: 10 µm under a newton, μ = 0.3.
    pub fn bench() -> Self {
        ContactLaw {
            normal_stiffness_n_m: 1.0e5,
            normal_damping_n_s_m: 30.0,
            tangential_stiffness_n_m: 1.0e5,
            tangential_damping_n_s_m: 30.0,
            friction_coefficient: 0.3,
        }
    }
}

/// The object between the fingers. Each has its frame's origin at a documented
/// reference point, x along its long axis (up when it stands upright), y across.
#[derive(Clone, Debug, PartialEq)]
pub enum ObjectConfig {
    /// The §5.3 stiffness object: a rectangular block carrying the tracker's LEDs.
    Block(BlockConfig),
    /// The §3.4 pin: a rod with rounded ends, seen side-on (a capsule).
    Pin(PinConfig),
    /// The §3.4 box, seen side-on (a rectangle).
    Box(BoxConfig),
    /// The §5.5 peg: a chamfered gauge pin in a handle with flat parallel sides.
    Peg(PegConfig),
}

impl Default for ObjectConfig {
    fn default() -> Self {
        ObjectConfig::Block(BlockConfig::default())
    }
}

/// A rectangular block: origin at its centre. The thesis gives no dimensions for the
/// §5.3 block; the defaults are a block the point tips hold comfortably.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlockConfig {
    /// Length along the object x axis, m (> 0). Default 0.06.
    pub length_m: f64,
    /// Width along the object y axis (between the fingers), m (> 0). Default 0.02.
    pub width_m: f64,
    /// Mass, kg (> 0). Default 0.03.
    pub mass_kg: f64,
    /// Moment of inertia about the centre of mass, kg·m² (> 0); `None`: a uniform
    /// solid rectangle (`m(l² + w²)/12`).
    pub moment_of_inertia_kg_m2: Option<f64>,
}

impl Default for BlockConfig {
    fn default() -> Self {
        BlockConfig {
            length_m: 0.06,
            width_m: 0.02,
            mass_kg: 0.03,
            moment_of_inertia_kg_m2: None,
        }
    }
}

/// The pin of §3.4: a rod of radius equal to its tip radius with hemispherical ends
/// (a capsule), origin at its centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PinConfig {
    /// Overall length, tip to tip, m (> 2·tip radius). Default 0.1.
    pub length_m: f64,
    /// Tip (and rod) radius, m (> 0). Default 0.0016.
    pub tip_radius_m: f64,
    /// Mass, kg (> 0). Default 0.0042.
    pub mass_kg: f64,
    /// Moment of inertia about the centre, kg·m² (> 0); `None`: a uniform capsule.
    pub moment_of_inertia_kg_m2: Option<f64>,
}

impl Default for PinConfig {
    fn default() -> Self {
        PinConfig {
            length_m: 0.1,
            tip_radius_m: 0.0016,
            mass_kg: 0.0042,
            moment_of_inertia_kg_m2: None,
        }
    }
}

/// The box of §3.4 (10 cm, 77 g), seen side-on: origin at its centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxConfig {
    /// Height along the object x axis, m (> 0). Default 0.1.
    pub length_m: f64,
    /// Width along the object y axis, m (> 0). Default 0.1.
    pub width_m: f64,
    /// Mass, kg (> 0). Default 0.077.
    pub mass_kg: f64,
    /// Moment of inertia about the centre, kg·m² (> 0). Default `None`: a thin-walled
    /// (hollow) box, its mass spread evenly over the four walls: `m(l + w)²/12`
    /// (`m·a²/3` for a square, twice a solid block's).
    pub moment_of_inertia_kg_m2: Option<f64>,
}

impl Default for BoxConfig {
    fn default() -> Self {
        BoxConfig {
            length_m: 0.1,
            width_m: 0.1,
            mass_kg: 0.077,
            moment_of_inertia_kg_m2: None,
        }
    }
}

/// The §5.5 peg: a 12.7 mm gauge pin seen side-on (a rectangle, its lower end chamfered
/// 0.5 mm × 45°) below a handle with flat parallel sides. Origin at the handle's centre
/// between the flat sides (where the fingers hold it); the peg tip is `tip_depth_m`
/// below it along −x. A compound of two convex parts: the handle and the shaft.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PegConfig {
    /// Peg (shaft) diameter, m (> 0). Default 0.0127 (thesis).
    pub diameter_m: f64,
    /// Chamfer at the lower end, m along each leg of the 45° cut (≥ 0, < radius).
    /// Default 0.0005 (thesis).
    pub chamfer_m: f64,
    /// Distance from the origin down to the peg tip, m (> handle_length/2 + chamfer).
    /// Default 0.045 (thesis: the tip is 45 mm from the fingers).
    pub tip_depth_m: f64,
    /// Handle width between its flat sides, m (> 0). Default 0.02 (thesis).
    pub handle_width_m: f64,
    /// Handle length along x, m (> 0). Default 0.02 (not given by the thesis).
    pub handle_length_m: f64,
    /// Mass of the shaft below the handle, kg (> 0). Default 0.035: hardened steel,
    /// 12.7 mm × 35 mm.
    pub shaft_mass_kg: f64,
    /// Mass of the handle (with the pin inside it), kg (> 0). Default 0.02.
    pub handle_mass_kg: f64,
}

impl Default for PegConfig {
    fn default() -> Self {
        PegConfig {
            diameter_m: 0.0127,
            chamfer_m: 0.0005,
            tip_depth_m: 0.045,
            handle_width_m: 0.02,
            handle_length_m: 0.02,
            shaft_mass_kg: 0.035,
            handle_mass_kg: 0.02,
        }
    }
}

/// Where the object is at [`World::reset`](super::World::reset), at rest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ObjectStart {
    /// Standing upright (object x up) on the table, its reference point at base
    /// y = `y_m`, settled into the table by its weight (so it starts at rest).
    OnTable {
        /// Base y of the object's reference point, m.
        y_m: f64,
    },
    /// In the human hand, at its presented pose.
    InHumanHand,
    /// At this pose (object frame in base), at rest.
    At(Isometry2<f64>),
}

impl Default for ObjectStart {
    fn default() -> Self {
        ObjectStart::OnTable { y_m: 0.0 }
    }
}

/// The table: solid below the horizontal line base x = `height_m` (a half-plane).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TableConfig {
    /// Height of the surface, base x, m. Default −0.03 (the default block's centre at
    /// the base origin).
    pub height_m: f64,
    /// Contact law object–table. Default [`ContactLaw::bench`].
    pub contact: ContactLaw,
}

impl Default for TableConfig {
    fn default() -> Self {
        TableConfig {
            height_m: -0.03,
            contact: ContactLaw::bench(),
        }
    }
}

/// A slot made of machinist's parallels: two rigid walls with a gap between them and,
/// optionally, a lower parallel closing it at the bottom. The slot's frame has its origin
/// at the centre of the mouth, its axis along −x (into the slot) when untilted; `tilt_rad`
/// turns the whole slot about the mouth centre (counter-clockwise about base z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlotConfig {
    /// Centre of the mouth (between the walls' top inner corners), base, m.
    /// Default (−0.045, 0): under the default peg's tip when it is held at the origin.
    pub mouth_centre_in_base_m: Vector2<f64>,
    /// Gap between the walls, m (> 0). Default 0.0127 + 0.00001: the peg's diameter plus
    /// the thesis's clearance ("less than 0.01 mm"; we take the bound).
    pub gap_m: f64,
    /// Depth from the mouth to the floor (and the walls' height), m (> 0). Default 0.025.
    pub depth_m: f64,
    /// Thickness of each wall across the slot, m (> 0). Default 0.01.
    pub wall_thickness_m: f64,
    /// Tilt of the slot about the mouth centre, rad (|tilt| < π/4). Default 0; the
    /// thesis tilts it 4.6° (0.0803 rad).
    pub tilt_rad: f64,
    /// Whether a lower parallel closes the slot at `depth_m`. Default true.
    pub floor: bool,
    /// Contact law object–slot. Default [`ContactLaw::steel`] (μ = 0.1).
    pub contact: ContactLaw,
}

impl Default for SlotConfig {
    fn default() -> Self {
        SlotConfig {
            mouth_centre_in_base_m: Vector2::new(-0.045, 0.0),
            gap_m: 0.0127 + 0.00001,
            depth_m: 0.025,
            wall_thickness_m: 0.01,
            tilt_rad: 0.0,
            floor: true,
            contact: ContactLaw::steel(),
        }
    }
}

/// A probe on the two-axis force sensor (§5.3.2), attached to the object at a point so
/// that it pushes and pulls through the sensor's compliance. From `start_s` the
/// experimenter's cycle runs: move along `direction_in_base` at `speed_m_s` until the
/// sensor reads `+max_force_n` along it, back until `−max_force_n`, forward until 0,
/// stop (and stay attached). Before `start_s` the probe follows the object unattached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbeConfig {
    /// Attachment point (the CC), object frame, m. Default the origin.
    pub point_in_object_m: Vector2<f64>,
    /// Direction of the probe's motion and of the force it measures, base (non-zero;
    /// normalised). Default base x: the thesis's "Y direction" (vertical).
    pub direction_in_base: Vector2<f64>,
    /// Sensor stiffness along the probe, N/m (> 0). Default 720,000: the two-axis
    /// sensor's flexure (`k_1` of eq 2.2).
    pub axial_stiffness_n_m: f64,
    /// Stiffness of the attachment across the probe, N/m (≥ 0). Default 0: the probe
    /// only constrains the object along its axis (a pushrod on a pivot), so it does
    /// not add stiffness to the axis it does not measure.
    pub lateral_stiffness_n_m: f64,
    /// Damping of the attachment along (and, in proportion, across) the probe, N·s/m
    /// (≥ 0). Default 20.
    pub damping_n_s_m: f64,
    /// Probe speed, m/s (> 0). Default 0.0005: quasi-static (a 1 N leg against a
    /// 240 N/m object takes 8 s).
    pub speed_m_s: f64,
    /// Force that turns the probe round, N (> 0). Default 1 (thesis).
    pub max_force_n: f64,
    /// When the cycle starts, s after reset (≥ 0). Default 1.
    pub start_s: f64,
}

impl Default for ProbeConfig {
    fn default() -> Self {
        ProbeConfig {
            point_in_object_m: Vector2::zeros(),
            direction_in_base: Vector2::x(),
            axial_stiffness_n_m: 720_000.0,
            lateral_stiffness_n_m: 0.0,
            damping_n_s_m: 20.0,
            speed_m_s: 0.0005,
            max_force_n: 1.0,
            start_s: 1.0,
        }
    }
}

/// A scripted motion of the human hand: the presented pose moves by `displacement_m`
/// and turns by `rotation_rad` at constant rate over `duration_s`, from `start_s`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HumanMotion {
    /// Start, s after reset (≥ 0).
    pub start_s: f64,
    /// Duration, s (> 0).
    pub duration_s: f64,
    /// Translation of the held pose over the motion, base, m.
    pub displacement_m: Vector2<f64>,
    /// Rotation of the held pose over the motion, rad.
    pub rotation_rad: f64,
}

/// The experimenter's hand (§5.5.3, §5.4.4): it holds the object's reference point
/// compliantly (translational and rotational spring–dampers to the presented pose) and
/// lets go once the robot holds it. **Release rule**: both fingertips touch the object
/// with a normal force of at least `release_normal_force_n`, continuously for
/// `release_dwell_s`; then the hand opens, its gains falling linearly to zero over
/// `release_duration_s`. A broken condition during the dwell restarts it; a release
/// once begun is not taken back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HumanConfig {
    /// Pose the object is presented at (object frame in base). Default the origin,
    /// upright.
    pub presented_pose: Isometry2<f64>,
    /// Optional scripted motion of the presented pose. Default none.
    pub motion: Option<HumanMotion>,
    /// Translational stiffness, N/m (> 0). Default 500: a relaxed grip that lets the
    /// robot's fingers move the object 2 mm with a newton (and lets a 55 g peg sag
    /// 1 mm).
    pub translational_stiffness_n_m: f64,
    /// Translational damping, N·s/m (≥ 0). Default 4.
    pub translational_damping_n_s_m: f64,
    /// Rotational stiffness, N·m/rad (> 0). Default 0.05.
    pub rotational_stiffness_n_m_rad: f64,
    /// Rotational damping, N·m·s/rad (≥ 0). Default 0.001.
    pub rotational_damping_n_m_s_rad: f64,
    /// Normal force each fingertip must exceed for the hand to let go, N (> 0).
    /// Default 1.
    pub release_normal_force_n: f64,
    /// How long both must, s (≥ 0). Default 0.3.
    pub release_dwell_s: f64,
    /// How long the hand takes to open, s (≥ 0; 0: at once). Default 0.1.
    pub release_duration_s: f64,
}

impl Default for HumanConfig {
    fn default() -> Self {
        HumanConfig {
            presented_pose: Isometry2::identity(),
            motion: None,
            translational_stiffness_n_m: 500.0,
            translational_damping_n_s_m: 4.0,
            rotational_stiffness_n_m_rad: 0.05,
            rotational_damping_n_m_s_rad: 0.001,
            release_normal_force_n: 1.0,
            release_dwell_s: 0.3,
            release_duration_s: 0.1,
        }
    }
}

/// The optical tracker (§5.3.1): two LEDs on the object's x axis, `led_spacing_m`
/// apart and centred on its reference point, each measured with seeded Gaussian noise
/// of standard deviation `noise_peak_to_peak_m / 6` per axis (so ±3σ spans the
/// thesis's peak-to-peak), sampled every `period_s`. The pose is the LEDs' midpoint
/// and the direction from the lower LED to the upper one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackerConfig {
    /// Sample period, s (> 0). Default 0.01 (the thesis records at 100 Hz).
    pub period_s: f64,
    /// Peak-to-peak position noise per LED, m (≥ 0). Default 0.0001 (thesis).
    pub noise_peak_to_peak_m: f64,
    /// Distance between the two LEDs, m (> 0). Default 0.02.
    pub led_spacing_m: f64,
}

impl Default for TrackerConfig {
    fn default() -> Self {
        TrackerConfig {
            period_s: 0.01,
            noise_peak_to_peak_m: 0.0001,
            led_spacing_m: 0.02,
        }
    }
}

/// Everything in the world of the planar hand. Checked by
/// [`WorldConfig::check`](WorldConfig::check) before a [`World`](super::World) is made.
#[derive(Clone, Debug, PartialEq)]
pub struct WorldConfig {
    /// The object. Default the block.
    pub object: ObjectConfig,
    /// The plane the hand works in. Default vertical.
    pub plane: HandPlane,
    /// Gravity in the vertical plane, m/s² (≥ 0). Default 9.81.
    pub gravity_m_s2: f64,
    /// Where the object starts. Default standing on the table at y = 0.
    pub start: ObjectStart,
    /// The table, if any. Default present.
    pub table: Option<TableConfig>,
    /// The slot, if any. Default none.
    pub slot: Option<SlotConfig>,
    /// The probe on its force sensor, if any. Default none.
    pub probe: Option<ProbeConfig>,
    /// The human hand, if any. Default none.
    pub human: Option<HumanConfig>,
    /// The optical tracker.
    pub tracker: TrackerConfig,
}

impl Default for WorldConfig {
    fn default() -> Self {
        WorldConfig {
            object: ObjectConfig::default(),
            plane: HandPlane::Vertical,
            gravity_m_s2: 9.81,
            start: ObjectStart::default(),
            table: Some(TableConfig::default()),
            slot: None,
            probe: None,
            human: None,
            tracker: TrackerConfig::default(),
        }
    }
}

impl WorldConfig {
    /// The §5.5.3 world: the peg presented upright by the human hand with its handle
    /// centre at the base origin, the slot (untilted, 10 µm clearance) with its mouth
    /// 50 mm below, so the peg tip (45 mm down, sagging 1 mm in the hand) starts 4 mm
    /// above it; no table.
    pub fn peg_insertion() -> Self {
        WorldConfig {
            object: ObjectConfig::Peg(PegConfig::default()),
            start: ObjectStart::InHumanHand,
            table: None,
            slot: Some(SlotConfig {
                mouth_centre_in_base_m: Vector2::new(-0.05, 0.0),
                ..SlotConfig::default()
            }),
            human: Some(HumanConfig::default()),
            ..WorldConfig::default()
        }
    }

    /// Gravity in base, m/s²: `−g·x` in the vertical plane, zero in the horizontal.
    pub fn gravity_in_base_m_s2(&self) -> Vector2<f64> {
        match self.plane {
            HandPlane::Vertical => Vector2::new(-self.gravity_m_s2, 0.0),
            HandPlane::Horizontal => Vector2::zeros(),
        }
    }
}
