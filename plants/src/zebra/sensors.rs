//! The Zebra-Zero's sensors other than the wrist: the tool frame from the joint
//! encoders, and the fingertips' tactile arrays with the contact force each implies.
//!
//! - **Tool pose** ([`deft_framework::SensorKind::ToolPose`]): the encoders sit on the
//!   motor shafts, so the pose is forward kinematics of the *motor* angles: the
//!   backlash between motor and link (and the gear's deflection under load) is
//!   invisible to it, and the task sees where the arm believes the tool is. The
//!   opening comes from the gripper motor's encoder through the screw (rigid, so it is
//!   the true opening). Each encoder is quantised; sampled at the control rate.
//! - **Tactile arrays** ([`deft_framework::SensorKind::TactileArray`]): one
//!   [`TactileSensor`] per fingertip, fed every physics step with the world's contact
//!   on that tip ([`TipContact`] → [`TactileContact`], arc at the array's sensor
//!   radius).
//! - **Finger force** ([`deft_framework::SensorKind::FingerForce`]): the sum of the
//!   array's calibrated frame (§4.2.2: "the array sensors' readings are summed to find
//!   F_i"), at the array's rate and with its stamp.
//! - **Tare**: at the start of a run the tactile interface averages `tare_scans`
//!   unloaded scans and subtracts that zero from every frame, as one zeroes an
//!   instrument before a trial (Fig 4.6 reads flat until contact). Without it, the
//!   arrays' drift since their calibration (a few mV per taxel, doubled in pascals by
//!   the long cables' halved gain) sums over 64 taxels to a few tenths of a newton of
//!   force at rest — more than the 0.05 N a contact is detected at. What the tare
//!   cannot remove is the noise of each scan and any drift after it.

use nalgebra::Isometry3;

use deft_framework::{
    N_FINGERS, Nanos, Percepts, SampleRate, SampledChannel, SensorKind, SensorSpec, Stamped,
    ToolState,
};

use super::interface::TipContact;
use crate::noise::quantise;
use crate::sensors::tactile::{TactileContact, TactileSensor, TaxelMap};

/// Noise stream of the tactile arrays; finger 1 XORs in 1.
const TACTILE_STREAM: u64 = 0x5A45_4210;

/// The tool-pose and tactile channels.
#[derive(Clone, Debug)]
pub struct ZebraSensors {
    tool: SampledChannel<ToolState>,
    tactile: Box<[TactileSensor; N_FINGERS]>,
    encoder_resolution_rad: f64,
    tare_scans: usize,
    /// Each array's zero, taken at reset, Pa.
    tare_pa: [TaxelMap; N_FINGERS],
}

impl ZebraSensors {
    /// The channels: the tool at `tool_rate`, encoders quantised to
    /// `encoder_resolution_rad`, and the two arrays, zeroed on `tare_scans` unloaded
    /// scans at each reset (0: never zeroed).
    pub fn new(
        tool_rate: SampleRate,
        encoder_resolution_rad: f64,
        tactile: [TactileSensor; N_FINGERS],
        tare_scans: usize,
    ) -> Self {
        ZebraSensors {
            tool: SampledChannel::new(tool_rate),
            tactile: Box::new(tactile),
            encoder_resolution_rad,
            tare_scans,
            tare_pa: [[[0.0; deft_framework::TACTILE_COLS]; deft_framework::TACTILE_ROWS];
                N_FINGERS],
        }
    }

    /// The sensors as the plant's spec lists them (the wrist's added by the plant).
    pub fn specs(&self) -> Vec<SensorSpec> {
        let array = self.tactile[0].rate();
        vec![
            SensorSpec {
                kind: SensorKind::ToolPose,
                rate: self.tool.rate(),
            },
            SensorSpec {
                kind: SensorKind::TactileArray,
                rate: array,
            },
            SensorSpec {
                kind: SensorKind::FingerForce,
                rate: array,
            },
        ]
    }

    /// The arrays.
    pub fn tactile(&self) -> &[TactileSensor; N_FINGERS] {
        &self.tactile
    }

    /// Quantises one encoder reading.
    pub fn encoder(&self, angle_rad: f64) -> f64 {
        quantise(angle_rad, self.encoder_resolution_rad)
    }

    /// Forgets every sample and reseeds the arrays' noise for a run with `seed`.
    pub fn reset(&mut self, seed: u64) {
        self.tool.reset();
        for (i, array) in self.tactile.iter_mut().enumerate() {
            array.reset(seed ^ (TACTILE_STREAM | i as u64));
            let mut zero = [[0.0; deft_framework::TACTILE_COLS]; deft_framework::TACTILE_ROWS];
            for _ in 0..self.tare_scans {
                let scan = array.scan(&[]);
                for (z, p) in zero
                    .iter_mut()
                    .flatten()
                    .zip(scan.pressure_pa.iter().flatten())
                {
                    *z += p / self.tare_scans as f64;
                }
            }
            self.tare_pa[i] = zero;
        }
    }

    /// Lets each channel sample if due: `measured_tool` is the pose the (quantised)
    /// encoders imply, `opening_m` the jaw opening, `contacts` the world's contacts.
    pub fn step(
        &mut self,
        now_ns: Nanos,
        measured_tool: impl FnOnce() -> Isometry3<f64>,
        opening_m: f64,
        contacts: &[Option<TipContact>; N_FINGERS],
    ) {
        self.tool.step(now_ns, || ToolState {
            pose_in_base: measured_tool(),
            opening_m,
        });
        for (array, contact) in self.tactile.iter_mut().zip(contacts) {
            let config = *array.config();
            let contact = contact.map(|c| {
                TactileContact::normal(
                    config.arc_at_angle_m(c.angle_rad),
                    c.axial_m,
                    c.normal_force_n,
                    c.shape,
                )
                .with_shear(c.shear_arc_n, c.shear_axial_n)
            });
            array.step(now_ns, contact.as_slice());
        }
    }

    /// Writes the held samples into `percepts` (the wrist's is the plant's).
    pub fn sense(&mut self, percepts: &mut Percepts) {
        percepts.tool = self.tool.read();
        let arrays = self.tactile.iter_mut().zip(&self.tare_pa);
        for (finger, (array, tare)) in percepts.fingers.iter_mut().zip(arrays) {
            let frame = array.read().map(|mut s| {
                let pressures = s.value.pressure_pa.iter_mut().flatten();
                for (p, zero) in pressures.zip(tare.iter().flatten()) {
                    *p -= zero;
                }
                s
            });
            finger.tactile = frame;
            finger.contact_force_n = frame.map(|s| Stamped {
                value: s.value.total_force_n(),
                sampled_ns: s.sampled_ns,
                fresh: s.fresh,
            });
        }
    }
}
