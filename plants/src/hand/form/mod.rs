//! The planar hand as a scenario file writes it: [`PlanarHandForm`] (`PlanarHand(...)`)
//! with its object, start and fixtures ([`parts`]), mapped onto a [`PlanarHandConfig`].

pub mod parts;

use nalgebra::Vector2;

use deft_framework::form::check::{non_negative, non_negative_pair, positive, positive_pair};
use deft_framework::form::{Documented, FormError, ItemDoc, PlantForm, Seg};
use deft_framework::{Plant, SampleRate};

use super::config::{Fingertips, PlanarHandConfig};
use super::finger::HandConfig;
use super::plant::PlanarHand;
use super::sensors::TipForceSensorConfig;
use super::world::{HandPlane, WorldConfig};
use crate::form_time::{period, physics_step};
use parts::{
    AtForm, BlockForm, BoxForm, HandObjectForm, HumanForm, HumanMotionForm, OnTableForm, PegForm,
    PinForm, PlaneChoice, ProbeForm, SlotForm, StartForm, TableForm, TipChoice,
};

deft_framework::form! {
    /// The planar two-fingered hand of chapter 5 (§5.3.1): two direct-drive five-bar
    /// fingers whose tips keep their orientation, in the base x–y plane (x up, y along
    /// the jaw from finger 1 to finger 0), with joint friction, a 3.5 N peak force,
    /// 12-bit commands and a 500 Hz servo; fingertip velocity control or Cartesian
    /// object stiffness (§5.2). Senses the tool frame from its joint angles, a normal
    /// force per fingertip and, on `Tactile` tips, an 8×8 array each.
    PlanarHandForm as "PlanarHand" {
        /// `Vertical` (gravity along −x) or `Horizontal`.
        plane: PlaneChoice = PlaneChoice::Vertical,
        /// `Point` (§5.3: 2 mm rubber edges) or `Tactile` (§5.4.4: 15.7 mm cylinders
        /// with arrays).
        fingertips: TipChoice = TipChoice::Point,
        /// Coulomb friction of each finger's joints, as the force it takes at the
        /// fingertip, N (the thesis: 0.1; 0.4–0.8 with "added friction").
        #[check(non_negative)]
        joint_friction: f64 = 0.1,
        /// Tool origin (midway between the tip centres) at time 0, base frame, m.
        tool_position: (f64, f64) = (0.0, 0.0),
        /// Gap between the two fingertip surfaces at time 0, m.
        #[check(non_negative)]
        opening: f64 = 0.03,
        /// The object.
        object: HandObjectForm = HandObjectForm::Block(BlockForm::default()),
        /// Where the object starts.
        start: StartForm = StartForm::OnTable(OnTableForm::default()),
        /// The table, or `None`.
        table: Option<TableForm> = Some(TableForm::default()),
        /// The slot, or `None`.
        slot: Option<SlotForm> = None,
        /// A probe on a force sensor pushing the object, or `None`.
        probe: Option<ProbeForm> = None,
        /// An experimenter's hand presenting the object, or `None`.
        human: Option<HumanForm> = None,
        /// Control rate: how often the task is ticked, Hz.
        #[check(positive)]
        control_rate_hz: f64 = 100.0,
        /// Physics step, s.
        #[check(positive)]
        physics_step: f64 = 0.0005,
        /// Standard deviation of the fingertip force sensors' noise, N.
        #[check(non_negative)]
        finger_force_noise: f64 = 0.005,
        /// Lengths of each finger's proximal and distal links, m.
        #[check(positive_pair)]
        link_lengths: (f64, f64) = (0.08, 0.08),
        /// Inertia about each motor axis of the rotor and what it turns, kg·m².
        #[check(positive)]
        joint_inertia: f64 = 2.5e-4,
        /// Mass of each fingertip, kg.
        #[check(non_negative)]
        tip_mass: f64 = 0.03,
        /// Peak fingertip force at home, N (the thesis: 3.5).
        #[check(positive)]
        peak_force: f64 = 3.5,
        /// Servo rate, Hz (the thesis: 500).
        #[check(positive)]
        servo_rate_hz: f64 = 500.0,
        /// The fingertip servo's stiffness (N/m) and damping (N·s/m) in velocity mode.
        #[check(non_negative_pair)]
        tip_servo: (f64, f64) = (300.0, 5.0),
        /// The fingertip rubber's normal and shear stiffness, N/m, or `None` for the
        /// tips' own estimate (point: 4e4 and 1e4; tactile: 8e3 and 2.5e3).
        tip_rubber: Option<(f64, f64)> = None,
    }
}

impl PlanarHandForm {
    /// The plant's configuration; every parameter the file does not set keeps its
    /// documented default.
    pub fn config(&self) -> Result<PlanarHandConfig, FormError> {
        let control_period_ns = period(self.control_rate_hz, "control_rate_hz")?;
        let mut fingertips = match self.fingertips {
            TipChoice::Point => Fingertips::point(),
            TipChoice::Tactile => Fingertips::tactile(),
        };
        if let Some((normal, shear)) = self.tip_rubber {
            let surface = match &mut fingertips {
                Fingertips::Point(s) | Fingertips::Tactile { surface: s, .. } => s,
            };
            surface.normal_stiffness_n_m = normal;
            surface.tangential_stiffness_n_m = shear;
        }
        let mut hand = HandConfig::default();
        hand.linkage.proximal_link_m = self.link_lengths.0;
        hand.linkage.distal_link_m = self.link_lengths.1;
        hand.drive.joint_inertia_kg_m2 = Vector2::repeat(self.joint_inertia);
        hand.drive.tip_mass_kg = self.tip_mass;
        hand.drive.peak_tip_force_n = self.peak_force;
        hand.servo.period_ns = period(self.servo_rate_hz, "servo_rate_hz")?;
        hand.servo.tip_stiffness.stiffness_n_m = Vector2::repeat(self.tip_servo.0);
        hand.servo.tip_stiffness.damping_n_s_m = Vector2::repeat(self.tip_servo.1);
        reach_down(&mut hand);
        hand.drive.coulomb_friction_at_tip_n = self.joint_friction;
        let object = self.object.config();
        let slot = match (&self.slot, &self.object) {
            (None, _) => None,
            (Some(s), HandObjectForm::Peg(p)) => Some(s.config(p.diameter)),
            (Some(s), _) => Some(s.config(self.object.held_width_m())),
        };
        let probe = match &self.probe {
            Some(p) => Some(p.config().map_err(|e| e.under(Seg::Field("probe")))?),
            None => None,
        };
        if matches!(self.start, StartForm::InHumanHand) && self.human.is_none() {
            return Err(FormError::new(
                "`start: InHumanHand` needs a `human: Human(...)` to hold the object".to_owned(),
            )
            .at(&[Seg::Field("start")]));
        }
        let world = WorldConfig {
            object,
            plane: match self.plane {
                PlaneChoice::Vertical => HandPlane::Vertical,
                PlaneChoice::Horizontal => HandPlane::Horizontal,
            },
            start: self.start.config(),
            table: self.table.as_ref().map(TableForm::config),
            slot,
            probe,
            human: self.human.as_ref().map(HumanForm::config),
            ..WorldConfig::default()
        };
        let radius = fingertips.surface().radius_m;
        let half = 0.5 * self.opening + radius;
        let (x, y) = self.tool_position;
        Ok(PlanarHandConfig {
            hand,
            world,
            fingertips,
            tip_start_m: [Vector2::new(x, y + half), Vector2::new(x, y - half)],
            physics_step_ns: physics_step(self.physics_step, "physics_step")?,
            control_period_ns,
            tool_rate: SampleRate {
                period_ns: control_period_ns,
                latency_ns: 0,
            },
            force_sensor: TipForceSensorConfig {
                rate: SampleRate {
                    period_ns: control_period_ns,
                    latency_ns: 0,
                },
                noise_sigma_n: self.finger_force_noise,
                resolution_n: 0.001,
            },
            contact_length_m: 0.01,
        })
    }
}

/// The fingers hang from motors above the work: each finger's motor axis one home reach
/// (113 mm for the default links: the links at right angles) above the base origin, 25 mm to its side, so that at
/// home, links at ±45° to the vertical, the tip centres are at the origin's height 50 mm
/// apart, and a table, slot or object below the origin is below the hand, as in
/// Fig 5.11.
fn reach_down(hand: &mut HandConfig) {
    let l = &mut hand.linkage;
    let reach = l.proximal_link_m.hypot(l.distal_link_m);
    l.motor_axis_in_base_m = Vector2::new(reach, l.motor_axis_in_base_m.y);
    let quarter = std::f64::consts::FRAC_PI_4;
    l.home_joint_angles_rad = Vector2::new(5.0 * quarter, 3.0 * quarter);
}

fn impossible(e: impl std::fmt::Display) -> FormError {
    // The form's own checks reject every value of a file that the config would; what
    // the plant still finds (a tip that cannot reach its start) is reported at the plant.
    FormError::new(format!("impossible PlanarHand: {e}"))
}

impl PlantForm for PlanarHandForm {
    const PARTS: &'static [ItemDoc] = &[
        BlockForm::DOC,
        PinForm::DOC,
        BoxForm::DOC,
        PegForm::DOC,
        OnTableForm::DOC,
        AtForm::DOC,
        TableForm::DOC,
        SlotForm::DOC,
        ProbeForm::DOC,
        HumanForm::DOC,
        HumanMotionForm::DOC,
    ];

    fn build(&self) -> Result<Box<dyn Plant>, FormError> {
        Ok(Box::new(
            PlanarHand::new(self.config()?).map_err(impossible)?,
        ))
    }

    fn default_plant() -> Result<Box<dyn Plant>, FormError> {
        let config = PlanarHandForm::default().config()?;
        Ok(Box::new(PlanarHand::new(config).map_err(impossible)?))
    }
}
