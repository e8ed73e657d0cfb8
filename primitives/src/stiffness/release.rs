//! `Release`: open the jaws to let go of the object.

use deft_framework::form::check::positive;
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{Axis, AxisSet, Effort, Needs, Node, Status, TickContext};

deft_framework::form! {
    /// Let go: leave object stiffness and open the jaws by `opening` at `speed` in
    /// velocity mode (the tool holds still). Done when opened.
    ReleaseForm as "Release" {
        /// How far to open, m.
        #[check(positive)]
        opening: f64 = 0.01,
        /// Opening speed, m/s.
        #[check(positive)]
        speed: f64 = 0.01,
    }
}

/// Opens the jaws by the form's `opening`, the last tick shortened to land on it.
#[derive(Clone, Debug)]
pub struct Release {
    form: ReleaseForm,
    opened_m: f64,
}

impl Release {
    /// The node that runs `form`.
    pub fn new(form: ReleaseForm) -> Self {
        Release {
            form,
            opened_m: 0.0,
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for ReleaseForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(Release::new(self.clone())))
    }
}

impl Node for Release {
    fn name(&self) -> &'static str {
        "Release"
    }

    fn needs(&self) -> Needs {
        Needs::new(
            AxisSet::of(&[Axis::Vx, Axis::Vy, Axis::Wz, Axis::Grip]),
            &[],
        )
    }

    fn start(&mut self, _: &TickContext) {
        self.opened_m = 0.0;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let left_m = (self.form.opening - self.opened_m).max(0.0);
        let period_s = ctx.period_s();
        let speed = if period_s > 0.0 {
            self.form.speed.min(left_m / period_s)
        } else {
            0.0
        };
        for axis in [Axis::Vx, Axis::Vy, Axis::Wz] {
            effort.push_axis(axis, 0.0);
        }
        effort.push_axis(Axis::Grip, speed);
        self.opened_m += speed * period_s;
        // A nanometre short counts as open: summing the periods' steps rounds.
        Status::done_if(left_m <= 1e-9)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::read;
    use deft_framework::Harness;

    #[test]
    fn opens_by_the_opening_in_velocity_mode_then_is_done() {
        let mut h = Harness::new(
            Release::new(read("Release(opening: 0.005, speed: 0.002)").unwrap()),
            10_000_000,
        );
        let steps = h.run(400, |_, _| {});
        let opened: f64 = steps
            .iter()
            .map(|s| s.effort.solve()[Axis::Grip.index()] * 0.01)
            .sum();
        assert!((opened - 0.005).abs() < 1e-12, "{opened}");
        assert!(steps.iter().all(|s| s.effort.mode().is_none()));
        let done_at = steps.iter().position(|s| s.status == Status::Done).unwrap();
        assert_eq!(
            done_at, 250,
            "2.5 s of opening, then the tick that finds it done"
        );
    }
}
