//! `MoveObject`: move and rotate the grasped object's set-point along a straight path.

use deft_framework::form::check::positive;
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{Effort, Needs, Node, Status, TickContext};

use super::gains::StiffnessForm;
use super::hold::{push_stiffness, stiffness_needs};
use super::touch::TouchedAngles;

deft_framework::form! {
    /// Move the grasped object under object stiffness (§5.2): the desired pose travels
    /// by `by` from where it starts, in a straight line at constant speed, translation
    /// and rotation ending together. Lifting is `by: (0.02, 0.0, 0.0)`; inserting a peg
    /// is a move down with the CC at its tip and the gains the slot needs. Done when the
    /// set-point has arrived (the object lags it by what the stiffness lets it).
    MoveObjectForm as "MoveObject" {
        /// Displacement of the set-point: along x (up) and y (along the jaw), m, and its
        /// rotation, degrees.
        by: (f64, f64, f64),
        /// Speed of the translation, m/s.
        #[check(positive)]
        speed: f64 = 0.01,
        /// Speed of the rotation, degrees/s.
        #[check(positive)]
        angular_speed_deg: f64 = 10.0,
        /// Gains, centre of compliance, grasp force and grasp model.
        stiffness: StiffnessForm = StiffnessForm::default(),
    }
}

/// Moves the object-stiffness set-point by the form's `by`: one constant velocity on
/// `vx vy wz` for as long as the slower of the translation and the rotation needs, the
/// last tick shortened so that the set-point lands on the goal.
#[derive(Clone, Debug)]
pub struct MoveObject {
    form: MoveObjectForm,
    touched: TouchedAngles,
    /// Set-point velocity (x, y m/s; θ rad/s).
    velocity: [f64; 3],
    /// Time the move takes, s.
    duration_s: f64,
    elapsed_s: f64,
}

impl MoveObject {
    /// The node that runs `form`.
    pub fn new(form: MoveObjectForm) -> Self {
        let (dx, dy, dtheta_deg) = form.by;
        let dtheta = dtheta_deg.to_radians();
        let duration_s =
            (dx.hypot(dy) / form.speed).max(dtheta.abs() / form.angular_speed_deg.to_radians());
        let velocity = if duration_s > 0.0 {
            [dx / duration_s, dy / duration_s, dtheta / duration_s]
        } else {
            [0.0; 3]
        };
        MoveObject {
            form,
            touched: TouchedAngles::default(),
            velocity,
            duration_s,
            elapsed_s: 0.0,
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for MoveObjectForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(MoveObject::new(self.clone())))
    }
}

impl Node for MoveObject {
    fn name(&self) -> &'static str {
        "MoveObject"
    }

    fn needs(&self) -> Needs {
        stiffness_needs(&self.form.stiffness)
    }

    fn start(&mut self, _: &TickContext) {
        self.touched.reset();
        self.elapsed_s = 0.0;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        self.touched.update(ctx.percepts);
        let period_s = ctx.period_s();
        let left_s = (self.duration_s - self.elapsed_s).max(0.0);
        // The command holds for one period: scale the last one so the set-point stops
        // on the goal instead of overshooting by up to a period's travel.
        let fraction = if period_s > 0.0 {
            (left_s / period_s).min(1.0)
        } else {
            0.0
        };
        let v = self.velocity.map(|c| c * fraction);
        push_stiffness(effort, &self.form.stiffness, &self.touched, v);
        self.elapsed_s += period_s;
        // A nanosecond short has arrived: summing the periods rounds.
        Status::done_if(left_s <= 1e-9)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{col, read, read_error};
    use crate::stiffness::testing::mode_of;
    use deft_framework::{Axis, Harness, Percepts};

    #[test]
    fn the_set_point_travels_exactly_by_the_displacement_then_is_done() {
        let form: MoveObjectForm =
            read("MoveObject(by: (0.02, -0.005, 30.0), speed: 0.01, angular_speed_deg: 10.0)")
                .unwrap();
        let period_s = 0.007;
        let mut h = Harness::new(MoveObject::new(form), 7_000_000);
        let mut travelled = [0.0; 3];
        let mut ticks = 0;
        loop {
            let step = h.tick(&Percepts::default());
            let v = step.effort.solve();
            for (k, axis) in [Axis::Vx, Axis::Vy, Axis::Wz].into_iter().enumerate() {
                travelled[k] += v[axis.index()] * period_s;
            }
            assert!(mode_of(&step.effort).stiffness.x > 0.0);
            ticks += 1;
            if step.status == Status::Done || ticks > 10_000 {
                break;
            }
        }
        // The rotation (30° at 10°/s) is the slower: 3 s.
        assert_eq!(ticks, (3.0f64 / period_s).ceil() as usize + 1);
        assert!((travelled[0] - 0.02).abs() < 1e-12, "{travelled:?}");
        assert!((travelled[1] + 0.005).abs() < 1e-12, "{travelled:?}");
        assert!(
            (travelled[2] - 30f64.to_radians()).abs() < 1e-12,
            "{travelled:?}"
        );
    }

    #[test]
    fn a_zero_move_is_done_at_once_holding_still() {
        let mut h = Harness::new(
            MoveObject::new(read("MoveObject(by: (0.0, 0.0, 0.0))").unwrap()),
            2_000_000,
        );
        let step = h.tick(&Percepts::default());
        assert_eq!(step.status, Status::Done);
        assert_eq!(step.effort.solve(), deft_framework::AxisVector::zeros());
    }

    #[test]
    fn a_zero_speed_is_refused_at_the_field() {
        let text = "MoveObject(by: (0.01, 0.0, 0.0), speed: 0.0)";
        let (message, at) = read_error::<MoveObjectForm>(text);
        assert_eq!(message, "`speed` must be greater than 0, got 0");
        assert_eq!(at, col(text, "speed"));
    }
}
