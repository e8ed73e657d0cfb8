//! One sensor channel of a [`Percepts`] snapshot, by its [`SensorKind`]: the fields it
//! fills (one per finger for finger sensors) and the scalar *components* a fault
//! perturbs, each in the channel's own unit:
//!
//! | sensor | components |
//! |---|---|
//! | `ToolPose` | x, y, z of the tool origin and the opening, m |
//! | `WristForce` | the force's x, y, z, N |
//! | `FingerForce` | each finger's normal force, N |
//! | `TactileArray` | each taxel's pressure, Pa |
//! | `FingertipForceTorque` | each fingertip's fx and fy, N |
//! | `StressRate` | each strip's output, V |
//! | `Accelerometer` | each finger's skin acceleration, m/s² |
//! | `StereoCamera` | each tracked feature's u and v in each camera, px |
//!
//! Orientation and torque are left alone by perturbations (a second unit would need a
//! second size), but count for [`ChannelState::finite`].

use crate::percepts::{N_FINGERS, PlanarWrench};
use crate::percepts::{Percepts, SensorKind, TactileFrame, ToolState, VisionFrame, Wrench};
use crate::sample::Stamped;
use crate::time::Nanos;

/// What one operation does to each field of a channel.
pub enum Op<'a> {
    /// Takes the field (value and stamp) from the other snapshot.
    Copy(&'a Percepts),
    /// Takes the value from the other snapshot, keeps this one's stamp.
    CopyValue(&'a Percepts),
    /// Marks the sample as held (not fresh).
    Hold,
    /// Removes the sample.
    Clear,
    /// Applies the function to each component of a fresh sample; a held sample (the
    /// one `delivered` carried last tick, same stamp) keeps the value it was delivered
    /// with, so a sample is perturbed once, not once per tick it is held.
    Perturb {
        /// What was delivered on the previous tick.
        delivered: &'a Percepts,
        /// Called with each component's index (0.. within a field) and value.
        f: &'a mut dyn FnMut(usize, f64) -> f64,
    },
}

/// The state of a channel: whether the plant delivered it, its oldest sample, and
/// whether every number in it is finite.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ChannelState {
    /// Whether any field of the channel holds a sample.
    pub present: bool,
    /// When the oldest of its samples was taken (`None` when absent).
    pub oldest_sampled_ns: Option<Nanos>,
    /// Whether every number of every sample is finite.
    pub finite: bool,
}

/// A sensed value whose components a fault can perturb.
trait Components: Copy {
    /// Applies `f` to each component.
    fn map(&mut self, f: &mut dyn FnMut(usize, f64) -> f64);
    /// Whether every number of the value (components or not) is finite.
    fn finite(&self) -> bool;
}

impl Components for f64 {
    fn map(&mut self, f: &mut dyn FnMut(usize, f64) -> f64) {
        *self = f(0, *self);
    }
    fn finite(&self) -> bool {
        self.is_finite()
    }
}

impl<const N: usize> Components for [f64; N] {
    fn map(&mut self, f: &mut dyn FnMut(usize, f64) -> f64) {
        for (i, x) in self.iter_mut().enumerate() {
            *x = f(i, *x);
        }
    }
    fn finite(&self) -> bool {
        self.iter().all(|x| x.is_finite())
    }
}

impl Components for ToolState {
    fn map(&mut self, f: &mut dyn FnMut(usize, f64) -> f64) {
        for (i, x) in self.pose_in_base.translation.vector.iter_mut().enumerate() {
            *x = f(i, *x);
        }
        self.opening_m = f(3, self.opening_m);
    }
    fn finite(&self) -> bool {
        self.pose_in_base
            .translation
            .vector
            .iter()
            .all(|x| x.is_finite())
            && self
                .pose_in_base
                .rotation
                .coords
                .iter()
                .all(|x| x.is_finite())
            && self.opening_m.is_finite()
    }
}

impl Components for Wrench {
    fn map(&mut self, f: &mut dyn FnMut(usize, f64) -> f64) {
        for (i, x) in self.force_n.iter_mut().enumerate() {
            *x = f(i, *x);
        }
    }
    fn finite(&self) -> bool {
        self.force_n
            .iter()
            .chain(self.torque_nm.iter())
            .all(|x| x.is_finite())
    }
}

impl Components for TactileFrame {
    fn map(&mut self, f: &mut dyn FnMut(usize, f64) -> f64) {
        for (i, x) in self.pressure_pa.iter_mut().flatten().enumerate() {
            *x = f(i, *x);
        }
    }
    fn finite(&self) -> bool {
        self.pressure_pa.iter().flatten().all(|x| x.is_finite())
            && self.pitch_m.is_finite()
            && self.radius_m.is_finite()
            && self.taxel_area_m2.is_finite()
    }
}

impl Components for PlanarWrench {
    fn map(&mut self, f: &mut dyn FnMut(usize, f64) -> f64) {
        self.fx_n = f(0, self.fx_n);
        self.fy_n = f(1, self.fy_n);
    }
    fn finite(&self) -> bool {
        self.fx_n.is_finite() && self.fy_n.is_finite() && self.m_nm.is_finite()
    }
}

impl Components for VisionFrame {
    fn map(&mut self, f: &mut dyn FnMut(usize, f64) -> f64) {
        self.for_each_coordinate(f);
    }
    fn finite(&self) -> bool {
        VisionFrame::finite(self)
    }
}

/// Applies `op` to one field; `other` picks the same field of another snapshot.
fn edit<T: Components>(
    field: &mut Option<Stamped<T>>,
    op: &mut Op,
    other: impl Fn(&Percepts) -> Option<Stamped<T>>,
) {
    match op {
        Op::Copy(from) => *field = other(from),
        Op::CopyValue(from) => {
            if let (Some(sample), Some(held)) = (field.as_mut(), other(from)) {
                sample.value = held.value;
            }
        }
        Op::Hold => {
            if let Some(sample) = field.as_mut() {
                sample.fresh = false;
            }
        }
        Op::Clear => *field = None,
        Op::Perturb { delivered, f } => {
            let Some(sample) = field.as_mut() else { return };
            match other(delivered) {
                Some(last) if !sample.fresh && last.sampled_ns == sample.sampled_ns => {
                    sample.value = last.value;
                }
                _ => sample.value.map(*f),
            }
        }
    }
}

/// Applies `op` to every field of sensor `kind` in `percepts`.
pub fn apply(kind: SensorKind, percepts: &mut Percepts, mut op: Op) {
    let op = &mut op;
    match kind {
        SensorKind::ToolPose => edit(&mut percepts.tool, op, |p| p.tool),
        SensorKind::WristForce => edit(&mut percepts.wrist, op, |p| p.wrist),
        SensorKind::StereoCamera => edit(&mut percepts.vision, op, |p| p.vision),
        _ => {
            for i in 0..N_FINGERS {
                let finger = &mut percepts.fingers[i];
                match kind {
                    SensorKind::FingerForce => {
                        edit(&mut finger.contact_force_n, op, |p| {
                            p.fingers[i].contact_force_n
                        });
                    }
                    SensorKind::TactileArray => {
                        edit(&mut finger.tactile, op, |p| p.fingers[i].tactile);
                    }
                    SensorKind::FingertipForceTorque => {
                        edit(&mut finger.tip_wrench, op, |p| p.fingers[i].tip_wrench);
                    }
                    SensorKind::StressRate => {
                        edit(&mut finger.stress_rate_v, op, |p| {
                            p.fingers[i].stress_rate_v
                        });
                    }
                    SensorKind::Accelerometer => {
                        edit(&mut finger.skin_acceleration_m_s2, op, |p| {
                            p.fingers[i].skin_acceleration_m_s2
                        })
                    }
                    _ => {}
                }
            }
        }
    }
}

/// The state of sensor `kind`'s channel in `percepts`.
pub fn state(kind: SensorKind, percepts: &Percepts) -> ChannelState {
    let mut s = ChannelState {
        present: false,
        oldest_sampled_ns: None,
        finite: true,
    };
    let mut see = |stamp: Option<(Nanos, bool)>| {
        if let Some((sampled_ns, finite)) = stamp {
            s.present = true;
            s.oldest_sampled_ns = Some(
                s.oldest_sampled_ns
                    .map_or(sampled_ns, |o| o.min(sampled_ns)),
            );
            s.finite &= finite;
        }
    };
    fn stamp<T: Components>(f: &Option<Stamped<T>>) -> Option<(Nanos, bool)> {
        f.map(|s| (s.sampled_ns, s.value.finite()))
    }
    match kind {
        SensorKind::ToolPose => see(stamp(&percepts.tool)),
        SensorKind::WristForce => see(stamp(&percepts.wrist)),
        SensorKind::StereoCamera => see(stamp(&percepts.vision)),
        _ => {
            for finger in &percepts.fingers {
                see(match kind {
                    SensorKind::FingerForce => stamp(&finger.contact_force_n),
                    SensorKind::TactileArray => stamp(&finger.tactile),
                    SensorKind::FingertipForceTorque => stamp(&finger.tip_wrench),
                    SensorKind::StressRate => stamp(&finger.stress_rate_v),
                    SensorKind::Accelerometer => stamp(&finger.skin_acceleration_m_s2),
                    _ => None,
                });
            }
        }
    }
    s
}
