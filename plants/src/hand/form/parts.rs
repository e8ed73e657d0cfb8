//! The planar hand's objects and fixtures as a scenario file writes them.

use nalgebra::{Isometry2, Vector2};
use serde::Deserialize;

use deft_framework::form::FormError;
use deft_framework::form::check::{non_negative, positive};

use crate::hand::world::{
    BlockConfig, BoxConfig, ContactLaw, HumanConfig, HumanMotion, ObjectConfig, ObjectStart,
    PegConfig, PinConfig, ProbeConfig, SlotConfig, TableConfig,
};

deft_framework::form! {
    /// A rectangular block with tracker LEDs (the §5.3 stiffness object), origin at its
    /// centre, x along its length (up when upright).
    BlockForm as "Block" {
        /// Length along the block's x, m.
        #[check(positive)]
        length: f64 = 0.06,
        /// Width between the fingers, m.
        #[check(positive)]
        width: f64 = 0.02,
        /// Mass, kg.
        #[check(positive)]
        mass: f64 = 0.03,
    }
}

deft_framework::form! {
    /// The §3.4 pin held side-on: a rod with rounded ends, origin at its centre.
    PinForm as "Pin" {
        /// Length tip to tip, m.
        #[check(positive)]
        length: f64 = 0.1,
        /// Tip (and rod) radius, m.
        #[check(positive)]
        tip_radius: f64 = 0.0016,
        /// Mass, kg.
        #[check(positive)]
        mass: f64 = 0.0042,
    }
}

deft_framework::form! {
    /// The §3.4 box held side-on, origin at its centre.
    BoxForm as "Box" {
        /// Height along the box's x, m.
        #[check(positive)]
        length: f64 = 0.1,
        /// Width between the fingers, m.
        #[check(positive)]
        width: f64 = 0.1,
        /// Mass, kg.
        #[check(positive)]
        mass: f64 = 0.077,
    }
}

deft_framework::form! {
    /// The §5.5 peg: a chamfered 12.7 mm gauge pin below a handle with flat parallel
    /// sides; origin at the handle's centre, the tip `tip_depth` below it.
    PegForm as "Peg" {
        /// Peg diameter, m.
        #[check(positive)]
        diameter: f64 = 0.0127,
        /// Chamfer at the tip, m along each leg of the 45° cut.
        #[check(non_negative)]
        chamfer: f64 = 0.0005,
        /// From the handle's centre down to the tip, m.
        #[check(positive)]
        tip_depth: f64 = 0.045,
        /// Handle width between its flat sides, m.
        #[check(positive)]
        handle_width: f64 = 0.02,
        /// Handle length, m.
        #[check(positive)]
        handle_length: f64 = 0.02,
        /// Mass of the shaft below the handle, kg.
        #[check(positive)]
        shaft_mass: f64 = 0.035,
        /// Mass of the handle, kg.
        #[check(positive)]
        handle_mass: f64 = 0.02,
    }
}

deft_framework::form_enum! {
    /// The object the hand works on.
    HandObjectForm as "Block(...) | Pin(...) | Box(...) | Peg(...)" {
        Block(BlockForm),
        Pin(PinForm),
        Box(BoxForm),
        Peg(PegForm),
    }
}

deft_framework::form! {
    /// Standing upright on the table, settled by its weight.
    OnTableForm as "OnTable" {
        /// Base y of the object's origin, m.
        y: f64 = 0.0,
    }
}

deft_framework::form! {
    /// At rest at a pose.
    AtForm as "At" {
        /// Position of the object's origin, base frame, m.
        position: (f64, f64) = (0.0, 0.0),
        /// Yaw, degrees.
        yaw_deg: f64 = 0.0,
    }
}

deft_framework::form_enum! {
    /// Where the object is at time 0.
    StartForm as "OnTable(...) | InHumanHand | At(...)" {
        /// In the human hand, at its presented pose.
        InHumanHand;
        OnTable(OnTableForm),
        At(AtForm),
    }
}

deft_framework::form! {
    /// The table: solid below base x = `height`.
    TableForm as "Table" {
        /// Height of the surface, base x, m.
        height: f64 = -0.03,
        /// Friction coefficient object–table.
        #[check(non_negative)]
        friction: f64 = 0.3,
    }
}

deft_framework::form! {
    /// A slot of two machinist's parallels (§5.5.2), steel on the steel peg.
    SlotForm as "Slot" {
        /// Centre of the mouth, base frame, m.
        mouth: (f64, f64) = (-0.046, 0.0),
        /// Peg-to-slot clearance, m (the thesis: under 0.01 mm).
        #[check(positive)]
        clearance: f64 = 0.00001,
        /// Depth to the floor, m.
        #[check(positive)]
        depth: f64 = 0.025,
        /// Tilt of the slot about its mouth, degrees (the thesis: 4.6).
        tilt_deg: f64 = 0.0,
        /// Friction coefficient peg–slot (eq 5.21's example: 0.1).
        #[check(non_negative)]
        friction: f64 = 0.1,
    }
}

deft_framework::form! {
    /// A probe on a two-axis force sensor attached to the object (§5.3.2): from `start`
    /// it moves along `direction` at `speed` until it reads +`max_force`, back until
    /// −`max_force`, forward to 0, and stops.
    ProbeForm as "Probe" {
        /// Where it holds the object (the CC), object frame, m.
        at: (f64, f64) = (0.0, 0.0),
        /// Direction it moves and measures along, base frame.
        direction: (f64, f64) = (1.0, 0.0),
        /// Force that turns it round, N.
        #[check(positive)]
        max_force: f64 = 1.0,
        /// Its speed, m/s (quasi-static).
        #[check(positive)]
        speed: f64 = 0.0005,
        /// When the cycle starts, s.
        #[check(non_negative)]
        start: f64 = 1.0,
    }
}

deft_framework::form! {
    /// The human hand moving the presented pose by `by` over `duration` from `start`.
    HumanMotionForm as "Move" {
        /// When the motion starts, s.
        #[check(non_negative)]
        start: f64,
        /// How long it takes, s.
        #[check(positive)]
        duration: f64,
        /// Displacement (x, y, m) and rotation (degrees).
        by: (f64, f64, f64),
    }
}

deft_framework::form! {
    /// An experimenter's hand that presents the object at `pose`, holds it compliantly,
    /// and lets go once both fingertips press it with `release_force` for `dwell`.
    HumanForm as "Human" {
        /// Presented pose: position (x, y, m) and yaw (degrees).
        pose: (f64, f64, f64) = (0.0, 0.0, 0.0),
        /// A scripted motion of the presented pose, or `None`.
        motion: Option<HumanMotionForm> = None,
        /// How stiffly it holds, N/m.
        #[check(positive)]
        stiffness: f64 = 200.0,
        /// Fingertip force at which it lets go, N.
        #[check(positive)]
        release_force: f64 = 1.0,
        /// How long both fingertips must press, s.
        #[check(non_negative)]
        dwell: f64 = 0.3,
    }
}

fn pose(x: f64, y: f64, yaw_deg: f64) -> Isometry2<f64> {
    Isometry2::new(Vector2::new(x, y), yaw_deg.to_radians())
}

impl HandObjectForm {
    /// The world's object.
    pub fn config(&self) -> ObjectConfig {
        match self {
            HandObjectForm::Block(b) => ObjectConfig::Block(BlockConfig {
                length_m: b.length,
                width_m: b.width,
                mass_kg: b.mass,
                moment_of_inertia_kg_m2: None,
            }),
            HandObjectForm::Pin(p) => ObjectConfig::Pin(PinConfig {
                length_m: p.length,
                tip_radius_m: p.tip_radius,
                mass_kg: p.mass,
                moment_of_inertia_kg_m2: None,
            }),
            HandObjectForm::Box(b) => ObjectConfig::Box(BoxConfig {
                length_m: b.length,
                width_m: b.width,
                mass_kg: b.mass,
                moment_of_inertia_kg_m2: None,
            }),
            HandObjectForm::Peg(p) => ObjectConfig::Peg(PegConfig {
                diameter_m: p.diameter,
                chamfer_m: p.chamfer,
                tip_depth_m: p.tip_depth,
                handle_width_m: p.handle_width,
                handle_length_m: p.handle_length,
                shaft_mass_kg: p.shaft_mass,
                handle_mass_kg: p.handle_mass,
            }),
        }
    }

    /// Width of the faces the fingers hold, m (for the start opening check).
    pub fn held_width_m(&self) -> f64 {
        match self {
            HandObjectForm::Block(b) => b.width,
            HandObjectForm::Pin(p) => 2.0 * p.tip_radius,
            HandObjectForm::Box(b) => b.width,
            HandObjectForm::Peg(p) => p.handle_width,
        }
    }
}

impl StartForm {
    /// The world's start.
    pub fn config(&self) -> ObjectStart {
        match self {
            StartForm::InHumanHand => ObjectStart::InHumanHand,
            StartForm::OnTable(t) => ObjectStart::OnTable { y_m: t.y },
            StartForm::At(a) => ObjectStart::At(pose(a.position.0, a.position.1, a.yaw_deg)),
        }
    }
}

impl TableForm {
    /// The world's table.
    pub fn config(&self) -> TableConfig {
        TableConfig {
            height_m: self.height,
            contact: ContactLaw {
                friction_coefficient: self.friction,
                ..ContactLaw::bench()
            },
        }
    }
}

impl SlotForm {
    /// The world's slot for a peg of `diameter_m`.
    pub fn config(&self, diameter_m: f64) -> SlotConfig {
        SlotConfig {
            mouth_centre_in_base_m: Vector2::new(self.mouth.0, self.mouth.1),
            gap_m: diameter_m + self.clearance,
            depth_m: self.depth,
            tilt_rad: self.tilt_deg.to_radians(),
            contact: ContactLaw {
                friction_coefficient: self.friction,
                ..ContactLaw::steel()
            },
            ..SlotConfig::default()
        }
    }
}

impl ProbeForm {
    /// The world's probe, or what is wrong with its direction.
    pub fn config(&self) -> Result<ProbeConfig, FormError> {
        let direction = Vector2::new(self.direction.0, self.direction.1);
        if direction.norm() == 0.0 {
            return Err(FormError::new("`direction` must not be (0, 0)".to_owned()));
        }
        Ok(ProbeConfig {
            point_in_object_m: Vector2::new(self.at.0, self.at.1),
            direction_in_base: direction.normalize(),
            speed_m_s: self.speed,
            max_force_n: self.max_force,
            start_s: self.start,
            ..ProbeConfig::default()
        })
    }
}

impl HumanForm {
    /// The world's human hand.
    pub fn config(&self) -> HumanConfig {
        HumanConfig {
            presented_pose: pose(self.pose.0, self.pose.1, self.pose.2),
            motion: self.motion.as_ref().map(|m| HumanMotion {
                start_s: m.start,
                duration_s: m.duration,
                displacement_m: Vector2::new(m.by.0, m.by.1),
                rotation_rad: m.by.2.to_radians(),
            }),
            translational_stiffness_n_m: self.stiffness,
            release_normal_force_n: self.release_force,
            release_dwell_s: self.dwell,
            ..HumanConfig::default()
        }
    }
}

/// Which plane the hand works in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename = "plane")]
pub enum PlaneChoice {
    /// The vertical plane: gravity along base −x.
    Vertical,
    /// The horizontal plane: no gravity in the plane.
    Horizontal,
}

/// Which fingertips the hand wears.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename = "fingertips")]
pub enum TipChoice {
    /// §5.3's "point contact" tips (2 mm rubber edge), a force sensor each.
    Point,
    /// §5.4.4's cylindrical tips with an 8×8 tactile array (15.7 mm) and a force sensor.
    Tactile,
}

deft_framework::form_value!(
    PlaneChoice => "Vertical | Horizontal",
    TipChoice => "Point | Tactile",
);
