//! `ForceAbove`: a sensed force above a limit (a guard against crushing).

use serde::Deserialize;

use crate::axes::AxisSet;
use crate::detector::Detector;
use crate::event_kind::EventKind;
use crate::form::check::positive;
use crate::form::{Builder, EventForm, FormError, FormValue, Seg, Vocabulary};
use crate::needs::Needs;
use crate::node::{Status, TickContext};
use crate::percepts::N_FINGERS;
use crate::percepts::SensorKind;
use crate::store::{Quantity, StoreWriter, StoredValue, ValueType};

// The bare variant name, so that the default reads in `deft list` as files write it.
use self::ForceSourceForm::Any;

/// Which force channel [`ForceAbove`] watches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForceSource {
    /// The largest of every force channel the plant has.
    Any,
    /// The magnitude of the wrist force.
    Wrist,
    /// The larger of the fingers' normal forces.
    AnyFinger,
    /// One finger's normal force.
    Finger(usize),
}

/// Fires while a sensed force is above a limit.
#[derive(Clone, Debug)]
pub struct ForceAbove {
    /// The limit, N.
    pub limit_n: f64,
    /// The channel watched.
    pub source: ForceSource,
    /// Where the force that crossed the limit is stored when it fires, if anywhere.
    pub into: Option<StoreWriter>,
}

impl ForceAbove {
    fn force_n(&self, ctx: &TickContext) -> Option<f64> {
        let p = ctx.percepts;
        let finger = |i: usize| p.fingers[i].contact_force_n.map(|s| s.value.abs());
        match self.source {
            ForceSource::Any => p.largest_force_n(),
            ForceSource::Wrist => p.wrist.map(|w| w.value.force_n.norm()),
            ForceSource::AnyFinger => (0..N_FINGERS).filter_map(finger).reduce(f64::max),
            ForceSource::Finger(i) if i < N_FINGERS => finger(i),
            ForceSource::Finger(_) => None,
        }
    }
}

impl Detector for ForceAbove {
    fn kind(&self) -> EventKind {
        EventKind::FORCE_ABOVE
    }
    fn needs(&self) -> Needs {
        let sensors: &[SensorKind] = match self.source {
            ForceSource::Any => &[],
            ForceSource::Wrist => &[SensorKind::WristForce],
            ForceSource::AnyFinger | ForceSource::Finger(_) => &[SensorKind::FingerForce],
        };
        Needs::new(AxisSet::EMPTY, sensors)
    }
    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        let Some(force_n) = self.force_n(ctx).filter(|&f| f > self.limit_n) else {
            return false;
        };
        if let Some(into) = &self.into {
            into.write(ctx, StoredValue::Scalar(force_n));
        }
        true
    }
}

/// Which force channel `ForceAbove` watches, as files write it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename = "force source")]
pub enum ForceSourceForm {
    /// The largest of every force channel the plant has.
    Any,
    /// The wrist force's magnitude.
    Wrist,
    /// The larger finger normal force.
    AnyFinger,
    /// One finger's normal force (0: the +y finger, 1: the −y finger).
    Finger(#[serde(deserialize_with = "finger_index")] u8),
}

impl FormValue for ForceSourceForm {
    fn syntax() -> String {
        "Any | Wrist | AnyFinger | Finger(i)".into()
    }
}

/// A finger's index, checked as it is read so the error is at the number.
fn finger_index<'de, D: serde::Deserializer<'de>>(d: D) -> Result<u8, D::Error> {
    let i = u8::deserialize(d)?;
    if usize::from(i) < N_FINGERS {
        Ok(i)
    } else {
        Err(FormError::new(format!("there is no finger {i}: fingers are 0 and 1")).into_de())
    }
}

impl From<ForceSourceForm> for ForceSource {
    fn from(s: ForceSourceForm) -> Self {
        match s {
            ForceSourceForm::Any => ForceSource::Any,
            ForceSourceForm::Wrist => ForceSource::Wrist,
            ForceSourceForm::AnyFinger => ForceSource::AnyFinger,
            ForceSourceForm::Finger(i) => ForceSource::Finger(usize::from(i)),
        }
    }
}

crate::form! {
    /// Fires while a sensed force is above `limit` (e.g. a guard against crushing).
    ForceAboveForm as "ForceAbove" {
        /// The limit, N.
        #[check(positive)]
        limit: f64,
        /// Which force: `Any` (largest of every force channel), `Wrist`, `AnyFinger`,
        /// or `Finger(0)` / `Finger(1)`.
        source: ForceSourceForm = Any,
        /// A name to store the force that crossed the limit under (N) when it fires, for
        /// `Stored("name")` in the phase it leads to.
        into: Option<String> = None,
    }
}

impl<V: Vocabulary> EventForm<V> for ForceAboveForm {
    const KIND: EventKind = EventKind::FORCE_ABOVE;
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        let source = ForceSource::from(self.source);
        // `Any` declares no sensor of its own (it takes whatever force channels the
        // plant has), so the builder's needs check cannot see a plant with none.
        if source == ForceSource::Any
            && let Some(plant) = b.plant()
        {
            let sensors = plant.sensor_set();
            if !sensors.contains(SensorKind::WristForce)
                && !sensors.contains(SensorKind::FingerForce)
            {
                b.error(FormError::new(format!(
                    "`ForceAbove` watches force sensors, and plant `{}` has none",
                    plant.name
                )));
                return None;
            }
        }
        let into = match &self.into {
            Some(name) => Some(b.store_write(
                &[Seg::Field("into")],
                name,
                ValueType::Scalar(Quantity::Force),
            )?),
            None => None,
        };
        Some(Box::new(ForceAbove {
            limit_n: self.limit,
            source,
            into,
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sample::Stamped;
    use crate::store::{SlotId, Store};

    #[test]
    fn into_stores_the_force_that_crossed_the_limit() {
        let store = Store::new();
        let mut d = ForceAbove {
            limit_n: 1.0,
            source: ForceSource::AnyFinger,
            into: Some(StoreWriter::new(store.clone(), SlotId(0))),
        };
        let forces = [0.5, 0.9, 1.3, 1.6];
        let fired = crate::harness::run_detector(&mut d, 1_000_000, forces.len(), |t, p| {
            let f = forces[(t / 1_000_000) as usize];
            p.fingers[0].contact_force_n = Some(Stamped {
                value: f,
                sampled_ns: t,
                fresh: true,
            });
            Status::Running
        });
        assert_eq!(fired, [false, false, true, true]);
        // Stored on every tick it fires: the latest crossing force.
        assert_eq!(store.get(SlotId(0)), Some(StoredValue::Scalar(1.6)));
    }
}
