//! `LineYaw`: the direction, about base z, of the line through two stored points.

use deft_framework::form::check::non_empty;
use deft_framework::form::{Builder, NodeForm, Seg, Vocabulary};
use deft_framework::store::{StoreReader, StoreWriter, StoredValue, ValueType};
use deft_framework::{Effort, Needs, Node, Status, TickContext};

deft_framework::form! {
    /// Store the yaw about base z of the line from one stored point to another,
    /// `atan2(Δy, Δx)`: two touches along an object's face give the face's direction,
    /// the object orientation a reorientation (§4.2.2) turns by. Done at once; fails if
    /// the points are not stored or coincide in x and y.
    LineYawForm as "LineYaw" {
        /// The stored point the line starts at.
        #[check(non_empty)]
        from: String,
        /// The stored point it runs to.
        #[check(non_empty)]
        to: String,
        /// The name to store the yaw under (an angle, rad, in (−π, π]).
        #[check(non_empty)]
        into: String,
    }
}

/// Reads two stored points when it starts, stores the yaw of the line between them.
#[derive(Debug)]
pub struct LineYaw {
    from: StoreReader,
    to: StoreReader,
    into: StoreWriter,
    status: Status,
}

/// Points closer than this in the horizontal plane give no direction, m.
const MIN_SPAN_M: f64 = 1e-6;

impl<V: Vocabulary> NodeForm<V> for LineYawForm {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let from = b.store_read(&[Seg::Field("from")], &self.from, ValueType::Point);
        let to = b.store_read(&[Seg::Field("to")], &self.to, ValueType::Point);
        let into = b.store_write(&[Seg::Field("into")], &self.into, ValueType::Angle);
        Some(Box::new(LineYaw {
            from: from?,
            to: to?,
            into: into?,
            status: Status::Running,
        }))
    }
}

impl Node for LineYaw {
    fn name(&self) -> &'static str {
        "LineYaw"
    }

    fn needs(&self) -> Needs {
        Needs::NONE
    }

    fn start(&mut self, _: &TickContext) {
        self.status = Status::Running;
    }

    fn tick(&mut self, ctx: &TickContext, _: &mut Effort) -> Status {
        if self.status == Status::Running {
            let points = (self.from.read().and_then(StoredValue::point))
                .zip(self.to.read().and_then(StoredValue::point));
            self.status = match points {
                Some((a, b)) if (b - a).xy().norm() >= MIN_SPAN_M => {
                    let d = b - a;
                    self.into.write(ctx, StoredValue::Angle(d.y.atan2(d.x)));
                    Status::Done
                }
                _ => Status::Failed,
            };
        }
        self.status
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{TestBuilder, read};
    use deft_framework::store::SlotId;
    use deft_framework::{Harness, Percepts};
    use nalgebra::Vector3;

    fn built() -> (Box<dyn Node>, TestBuilder) {
        let form: LineYawForm = read("LineYaw(from: \"a\", to: \"b\", into: \"yaw\")").unwrap();
        let mut b = TestBuilder::default();
        let node = NodeForm::build(&form, &mut b).expect("a node");
        (node, b)
    }

    #[test]
    fn the_yaw_of_the_line_through_two_touches() {
        let (node, b) = built();
        let store = b.flow.store().clone();
        // Slots in the order the form declared them: from, to, into.
        store.set(
            SlotId(0),
            StoredValue::Point(Vector3::new(-0.012, -0.0219, 0.02)),
        );
        store.set(
            SlotId(1),
            StoredValue::Point(Vector3::new(0.012, -0.0185, 0.02)),
        );
        let mut h = Harness::new(node, 10_000_000);
        assert_eq!(h.tick(&Percepts::default()).status, Status::Done);
        let Some(StoredValue::Angle(yaw)) = store.get(SlotId(2)) else {
            panic!("an angle is stored")
        };
        approx::assert_abs_diff_eq!(yaw, (0.0034f64).atan2(0.024), epsilon = 1e-12);
    }

    #[test]
    fn fails_without_a_direction() {
        let (node, b) = built();
        let store = b.flow.store().clone();
        let p = StoredValue::Point(Vector3::new(0.01, 0.02, 0.0));
        store.set(SlotId(0), p);
        store.set(
            SlotId(1),
            StoredValue::Point(Vector3::new(0.01, 0.02, 0.05)),
        );
        let mut h = Harness::new(node, 10_000_000);
        assert_eq!(h.tick(&Percepts::default()).status, Status::Failed);
        store.clear();
        let (node, _) = built();
        let mut h = Harness::new(node, 10_000_000);
        assert_eq!(h.tick(&Percepts::default()).status, Status::Failed);
    }
}
