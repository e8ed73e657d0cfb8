//! `Occluded`: a tracked feature is hidden from the cameras.

use deft_framework::form::check::{duration, nanos_at, positive};
use deft_framework::form::{Builder, EventForm, FormError, Vocabulary};
use deft_framework::{
    AxisSet, Detector, EventKind, Feature, N_CAMERAS, Nanos, Needs, SensorKind, Status, TickContext,
};

/// The kind of event [`Occluded`] raises.
pub const OCCLUDED: EventKind = EventKind::new("Occluded");

deft_framework::form! {
    /// Fires while `feature` is hidden in either camera, or the tracker has delivered no
    /// frame for longer than `max_age` (a feature no frame shows is not seen either),
    /// once it has been so for at least `hold`.
    OccludedForm as "Occluded" {
        /// The feature watched.
        feature: Feature,
        /// How long it must stay hidden, s (0: at once).
        #[check(duration)]
        hold: f64 = 0.0,
        /// Oldest the newest frame may be before vision counts as lost, s.
        #[check(positive)]
        max_age: f64 = 0.15,
    }
}

impl<V: Vocabulary> EventForm<V> for OccludedForm {
    const KIND: EventKind = OCCLUDED;

    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        super::form::boxed(Occluded::new(self.clone()), b)
    }
}

/// The detector of [`OccludedForm`]. A frame that lacks the feature in either camera
/// hides it from that frame's sample time on; a tracker that has gone silent hides it
/// from when its newest frame became too old (or, with no frame at all, from when the
/// detector was reset, once `max_age` has passed). Any frame that shows it in both
/// cameras ends the occlusion, and `hold` counts again from the next.
#[derive(Clone, Debug)]
pub struct Occluded {
    form: OccludedForm,
    hold_ns: Nanos,
    max_age_ns: Nanos,
    reset_ns: Nanos,
    hidden_since_ns: Option<Nanos>,
}

impl Occluded {
    /// The detector of `form`.
    pub fn new(form: OccludedForm) -> Result<Self, FormError> {
        Ok(Occluded {
            hold_ns: nanos_at("hold", form.hold)?,
            max_age_ns: nanos_at("max_age", form.max_age)?,
            reset_ns: 0,
            hidden_since_ns: None,
            form,
        })
    }

    /// Since when the feature is hidden, judged now (`None`: seen).
    fn hidden_from(&self, ctx: &TickContext) -> Option<Nanos> {
        let Some(vision) = ctx.percepts.vision else {
            let lost_ns = self.reset_ns + self.max_age_ns;
            return (ctx.now_ns > lost_ns).then_some(lost_ns);
        };
        let lost_ns = vision.sampled_ns.saturating_add(self.max_age_ns);
        if ctx.now_ns > lost_ns {
            return Some(lost_ns);
        }
        let seen = (0..N_CAMERAS).all(|c| vision.value.pixel(c, self.form.feature).is_some());
        (!seen).then_some(vision.sampled_ns)
    }
}

impl Detector for Occluded {
    fn kind(&self) -> EventKind {
        OCCLUDED
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::EMPTY, &[SensorKind::StereoCamera])
    }

    fn reset(&mut self, ctx: &TickContext) {
        self.reset_ns = ctx.now_ns;
        self.hidden_since_ns = None;
    }

    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        match self.hidden_from(ctx) {
            Some(from) => {
                let since = *self.hidden_since_ns.get_or_insert(from);
                ctx.now_ns >= since.saturating_add(self.hold_ns)
            }
            None => {
                self.hidden_since_ns = None;
                false
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{build_detector, read};
    use crate::vision::testing::Scene;
    use deft_framework::{nanos_to_seconds, run_detector};
    use nalgebra::{Point3, Vector3};

    const PERIOD_NS: Nanos = 10_000_000;

    /// Firings over 1 s: the GraspPoint hidden from `camera` in [0.3, 0.6) s, vision
    /// silent from 0.8 s on.
    fn run(text: &str, camera: usize) -> Vec<bool> {
        let mut d = build_detector(&read::<OccludedForm>(text).unwrap());
        let mut scene = Scene::new(Vector3::new(0.02, 0.0, 0.0), 0.0);
        scene.place(Feature::GraspPoint, Point3::origin());
        run_detector(d.as_mut(), PERIOD_NS, 100, |now, p| {
            let t = nanos_to_seconds(now);
            if (0.3..0.6).contains(&t) {
                scene.hide(Feature::GraspPoint, camera);
            } else {
                scene.show(Feature::GraspPoint);
            }
            if t < 0.8 {
                *p = scene.percepts(now);
            }
            Status::Running
        })
    }

    fn spans(fired: &[bool]) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        let mut start = None;
        for (i, &f) in fired.iter().chain([false].iter()).enumerate() {
            match (f, start) {
                (true, None) => start = Some(i),
                (false, Some(s)) => {
                    out.push((s, i));
                    start = None;
                }
                _ => {}
            }
        }
        out
    }

    #[test]
    fn fires_while_hidden_in_either_camera_and_when_vision_stops() {
        for camera in [0, 1] {
            let fired = run("Occluded(feature: GraspPoint)", camera);
            // Hidden 0.3–0.6 s; the last frame (at 0.79 s) too old after 0.94 s.
            assert_eq!(spans(&fired), [(30, 60), (95, 100)], "camera {camera}");
        }
        let other = run("Occluded(feature: Setpoint)", 0);
        assert_eq!(spans(&other), [(95, 100)]);
    }

    #[test]
    fn hold_asks_for_an_occlusion_that_lasts() {
        let fired = run("Occluded(feature: GraspPoint, hold: 0.2)", 1);
        assert_eq!(spans(&fired), [(50, 60)]);
        assert!(
            run("Occluded(feature: GraspPoint, hold: 0.4)", 1)
                .iter()
                .all(|&f| !f)
        );
    }

    #[test]
    fn without_any_frame_it_fires_once_max_age_has_passed() {
        let mut d = build_detector(&read::<OccludedForm>("Occluded(feature: EdgeEnd)").unwrap());
        assert!(d.needs().sensors.contains(SensorKind::StereoCamera));
        assert_eq!(d.kind(), OCCLUDED);
        let fired = run_detector(d.as_mut(), PERIOD_NS, 30, |_, _| Status::Running);
        assert_eq!(fired.iter().position(|&f| f), Some(16));
        let (message, _) = crate::form_testing::read_error::<OccludedForm>("Occluded(hold: 0.1)");
        assert!(message.contains("feature"), "{message}");
    }
}
