//! `Measure`: store one quantity sensed now under a name.

use deft_framework::form::check::non_empty;
use deft_framework::form::{Builder, NodeForm, Seg, Vocabulary};
use deft_framework::store::{Quantity, StoreWriter, StoredValue, ValueType};
use deft_framework::{
    AxisSet, Effort, N_FINGERS, Needs, Node, Percepts, SensorKind, Status, TickContext,
};

/// A quantity [`Measure`] can take from the percepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
pub enum Measurand {
    /// The tool frame's yaw about base z (an angle, rad).
    ToolYaw,
    /// The tool origin's position in the base frame (a point, m).
    ToolPosition,
    /// The tool frame's pose in the base frame.
    ToolPose,
    /// The jaw opening (a length, m).
    Opening,
    /// The average of the fingers' normal forces (a force, N).
    GraspForce,
}

deft_framework::form_value!(Measurand => "ToolYaw | ToolPosition | ToolPose | Opening | GraspForce");

impl Measurand {
    /// The type of the value stored.
    pub const fn value_type(self) -> ValueType {
        match self {
            Measurand::ToolYaw => ValueType::Angle,
            Measurand::ToolPosition => ValueType::Point,
            Measurand::ToolPose => ValueType::Pose,
            Measurand::Opening => ValueType::Scalar(Quantity::Length),
            Measurand::GraspForce => ValueType::Scalar(Quantity::Force),
        }
    }

    /// The sensor it is read from.
    const fn sensor(self) -> SensorKind {
        match self {
            Measurand::GraspForce => SensorKind::FingerForce,
            _ => SensorKind::ToolPose,
        }
    }

    /// The value now, if the sensor has delivered it.
    fn read(self, p: &Percepts) -> Option<StoredValue> {
        let tool = p.tool.map(|t| t.value);
        Some(match self {
            Measurand::ToolYaw => StoredValue::Angle(tool?.yaw_rad()),
            Measurand::ToolPosition => StoredValue::Point(tool?.position_m()),
            Measurand::ToolPose => StoredValue::Pose(tool?.pose_in_base),
            Measurand::Opening => StoredValue::Scalar(tool?.opening_m),
            Measurand::GraspForce => {
                let mut sum = 0.0;
                for finger in &p.fingers[..N_FINGERS] {
                    sum += finger.contact_force_n?.value;
                }
                StoredValue::Scalar(sum / N_FINGERS as f64)
            }
        })
    }
}

deft_framework::form! {
    /// Measure one quantity on the first tick its sensor has a sample, store it under
    /// `into`, and be done (it commands nothing). Started again, it measures again.
    MeasureForm as "Measure" {
        /// What to measure: `ToolYaw` (an angle, rad), `ToolPosition` (a point, m, base
        /// frame), `ToolPose` (a pose), `Opening` (the jaw opening, m) or `GraspForce`
        /// (the average finger force, N).
        what: Measurand,
        /// The name to store it under, for `Stored("name")` in later nodes.
        #[check(non_empty)]
        into: String,
    }
}

/// Stores one reading of a [`Measurand`], then reports `Done` (and commands nothing).
#[derive(Debug)]
pub struct Measure {
    what: Measurand,
    into: StoreWriter,
    done: bool,
}

impl Measure {
    /// A node storing `what` through `into`.
    pub fn new(what: Measurand, into: StoreWriter) -> Self {
        Measure {
            what,
            into,
            done: false,
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for MeasureForm {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let into = b.store_write(&[Seg::Field("into")], &self.into, self.what.value_type())?;
        Some(Box::new(Measure::new(self.what, into)))
    }
}

impl Node for Measure {
    fn name(&self) -> &'static str {
        "Measure"
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::EMPTY, &[self.what.sensor()])
    }

    fn start(&mut self, _: &TickContext) {
        self.done = false;
    }

    fn tick(&mut self, ctx: &TickContext, _: &mut Effort) -> Status {
        if !self.done
            && let Some(value) = self.what.read(ctx.percepts).filter(|v| v.is_finite())
        {
            self.into.write(ctx, value);
            self.done = true;
        }
        Status::done_if(self.done)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{TestBuilder, read};
    use deft_framework::{Harness, Stamped, ToolState};
    use nalgebra::{Isometry3, Vector3};

    fn built(text: &str) -> (Box<dyn Node>, TestBuilder) {
        let form: MeasureForm = read(text).unwrap();
        let mut b = TestBuilder::default();
        let node = NodeForm::build(&form, &mut b).expect("a node");
        (node, b)
    }

    fn at_yaw(yaw: f64) -> Percepts {
        let mut p = Percepts::default();
        let pose = Isometry3::new(Vector3::new(0.1, 0.2, 0.3), Vector3::z() * yaw);
        let tool = ToolState {
            pose_in_base: pose,
            opening_m: 0.05,
        };
        p.tool = Some(Stamped {
            value: tool,
            sampled_ns: 0,
            fresh: true,
        });
        p
    }

    #[test]
    fn stores_the_first_reading_then_is_done() {
        let (node, b) = built("Measure(what: ToolYaw, into: \"yaw\")");
        let store = b.flow.store().clone();
        let mut h = Harness::new(node, 10_000_000);
        assert_eq!(h.tick(&Percepts::default()).status, Status::Running);
        let step = h.tick(&at_yaw(0.3));
        assert_eq!(step.status, Status::Done);
        assert!(step.effort.is_empty());
        let slot = deft_framework::store::SlotId(0);
        let Some(StoredValue::Angle(yaw)) = store.get(slot) else {
            panic!("an angle is stored")
        };
        approx::assert_abs_diff_eq!(yaw, 0.3, epsilon = 1e-12);
        // Done keeps the first reading: a later tick does not overwrite it.
        assert_eq!(h.tick(&at_yaw(0.5)).status, Status::Done);
        assert_eq!(store.get(slot), Some(StoredValue::Angle(yaw)));
    }

    #[test]
    fn the_type_stored_follows_the_quantity() {
        assert_eq!(Measurand::ToolPosition.value_type(), ValueType::Point);
        assert_eq!(
            Measurand::GraspForce.value_type(),
            ValueType::Scalar(Quantity::Force)
        );
        let (node, _) = built("Measure(what: GraspForce, into: \"f\")");
        assert!(node.needs().sensors.contains(SensorKind::FingerForce));
    }
}
