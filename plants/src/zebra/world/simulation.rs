//! [`ZebraWorld`]: the object, its holder and the two fingertip contacts, stepped.

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3};

use deft_framework::{ContactPoint, GroundTruth, N_FINGERS, Wrench};

use super::body::{Anchor, AnchorWrench};
use super::check::WorldError;
use super::config::WorldConfig;
use super::contact::{ContactState, RelativeMotion};
use super::human::HandOffset;
use super::objects::{Holder, Object};
use super::shape::{TipGeometry, tip_contact};
use crate::zebra::interface::{
    FingertipPose, ObjectFeatures, Occluder, OccluderShape, Occluders, TipContact, TipLoad,
};

/// Most sub-steps one step is split into (a step of 1 s at the default sub-step).
const MAX_SUBSTEPS: usize = 10_000;

/// What the last step produced, for the truth.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Report {
    loads: [TipLoad; N_FINGERS],
    contact_force_n: [f64; N_FINGERS],
    contact_point: [Option<ContactPoint>; N_FINGERS],
    force_on_object_n: Vector3<f64>,
    torque_on_object_nm: Vector3<f64>,
    environment_force_n: Vector3<f64>,
    mount_wrench: Option<Wrench>,
}

/// The world of chapter 4: one object (or none) and what it touches. The plant calls
/// [`ZebraWorld::step`] once per physics step with the fingertips where the arm put
/// them and applies the loads it returns to the arm.
#[derive(Clone, Debug)]
pub struct ZebraWorld {
    config: WorldConfig,
    tip: TipGeometry,
    object: Option<Object>,
    contacts: [ContactState; N_FINGERS],
    report: Report,
    time_s: f64,
    /// The human hand's offset along its path at the end of the last step and that
    /// time, s: the next step's start, so the path is evaluated once per step.
    hand_at_end: Option<(f64, HandOffset)>,
}

impl ZebraWorld {
    /// The world of a config, checked; the human's path is drawn from seed 0 until
    /// [`reset`](Self::reset).
    pub fn new(config: &WorldConfig) -> Result<Self, WorldError> {
        config.validate()?;
        let mut world = ZebraWorld {
            config: *config,
            tip: TipGeometry {
                radius_m: config.fingertip.radius_m,
                half_length_m: 0.5 * config.fingertip.length_m,
            },
            object: config.object.as_ref().map(|o| Object::new(o, 0)),
            contacts: [ContactState::default(); N_FINGERS],
            report: Report::default(),
            time_s: 0.0,
            hand_at_end: None,
        };
        world.reset(0);
        Ok(world)
    }

    /// The config it was built from.
    pub fn config(&self) -> &WorldConfig {
        &self.config
    }

    /// Back to the initial state: the object at its start and at rest, the hand holding
    /// it, no contact; the human's random path drawn from `seed`.
    pub fn reset(&mut self, seed: u64) {
        if let Some(object) = &mut self.object {
            object.reset(seed);
        }
        self.contacts = [ContactState::default(); N_FINGERS];
        self.report = Report::default();
        self.report.mount_wrench = self.instrumented().then(Wrench::default);
        self.time_s = 0.0;
        self.hand_at_end = None;
    }

    fn instrumented(&self) -> bool {
        matches!(
            self.object.as_ref().map(|o| &o.holder),
            Some(Holder::Mount {
                instrumented: true,
                ..
            })
        )
    }

    /// How deep the object, where it is now, sits inside each fingertip's skin at
    /// `tips_in_base`, m (0 where they do not touch): the plant's start must be clear.
    pub fn overlap_m(&self, tips_in_base: &[Isometry3<f64>; N_FINGERS]) -> [f64; N_FINGERS] {
        let Some(object) = &self.object else {
            return [0.0; N_FINGERS];
        };
        tips_in_base.map(|tip| {
            tip_contact(&tip, &self.tip, &object.shape, &object.body.pose)
                .map_or(0.0, |c| c.depth_m)
        })
    }

    /// The object's pose, if there is one.
    pub fn object_pose(&self) -> Option<Isometry3<f64>> {
        self.object.as_ref().map(|o| o.body.pose)
    }

    /// Whether a human hand still holds the object (`None`: no hand in this world).
    pub fn human_holds(&self) -> Option<bool> {
        match self.object.as_ref().map(|o| &o.holder) {
            Some(Holder::Hand(h)) => Some(h.grip() > 0.0),
            _ => None,
        }
    }

    /// The human hand's pose (its frame at the hold point) at the world's time, if it
    /// holds the object.
    pub fn human_hand_pose(&self) -> Option<Isometry3<f64>> {
        match self.object.as_ref().map(|o| &o.holder) {
            Some(Holder::Hand(h)) if h.grip() > 0.0 => Some(h.hand_pose(self.time_s).0),
            _ => None,
        }
    }

    /// Advances the world by `dt_s` from `time_ns` with the fingertips where the arm put
    /// them (their poses at `time_ns`, moving at their velocities over the step);
    /// returns each fingertip's load, averaged over the step's sub-steps (so that the
    /// arm receives the impulse the world applied), its contact as at the step's end.
    pub fn step(&mut self, time_ns: u64, dt_s: f64, tips: &[FingertipPose; 2]) -> [TipLoad; 2] {
        let t0_s = time_ns as f64 * 1e-9;
        let mut report = Report {
            mount_wrench: self.instrumented().then(Wrench::default),
            ..Report::default()
        };
        let valid = dt_s.is_finite() && dt_s > 0.0 && tips.iter().all(pose_is_finite);
        let Some(object) = self.object.as_mut().filter(|_| valid) else {
            self.time_s = t0_s + if dt_s.is_finite() { dt_s.max(0.0) } else { 0.0 };
            self.contacts = [ContactState::default(); N_FINGERS];
            self.report = report;
            return report.loads;
        };
        let n = ((dt_s / self.config.max_substep_s).ceil() as usize).clamp(1, MAX_SUBSTEPS);
        let h = dt_s / n as f64;
        let skin = self.config.fingertip;
        let gravity = self.config.gravity_m_s2;
        let weight = Vector3::new(0.0, 0.0, -object.body.mass.mass_kg * gravity);
        let mut sums = Report::default();
        let mut mount_force = Vector3::zeros();
        let mut mount_torque = Vector3::zeros();
        // The human hand's path (a smooth random path of a few tenths of a hertz, or
        // smoothstepped waypoints seconds apart) at the step's start and end; each
        // sub-step's grip target is interpolated linearly between them. Across a 0.5 ms
        // step the interpolation's error is about (ω·dt)²/8 of the path's amplitude:
        // 10⁻⁷ of a few millimetres, nanometres, far below the grip spring's stretch.
        // Evaluating the path at every sub-step's end was an eighth of a hand-off's run
        // time (18 sin/cos each).
        let hand_path = match &object.holder {
            Holder::Hand(human) if human.grip() > 0.0 => {
                let start = match self.hand_at_end {
                    // The same instant (up to the rounding of `time_ns` to seconds).
                    Some((time_s, offset)) if (time_s - t0_s).abs() < 1e-12 => offset,
                    _ => human.offset(t0_s),
                };
                let end_time_s = t0_s + dt_s;
                let end = human.offset(end_time_s);
                self.hand_at_end = Some((end_time_s, end));
                Some((start, end))
            }
            _ => None,
        };
        for k in 0..n {
            let tau = k as f64 * h;
            let com = object.body.com_in_base();
            let origin = object.body.pose.translation.vector;
            let mut force_on_object = Vector3::zeros();
            let mut torque_about_com = Vector3::zeros();
            let mut normal_forces = [0.0; N_FINGERS];
            for (i, tip) in tips.iter().enumerate() {
                let tip_in_base = extrapolate(tip, tau);
                let Some(geometry) =
                    tip_contact(&tip_in_base, &self.tip, &object.shape, &object.body.pose)
                else {
                    self.contacts[i].release();
                    if k + 1 == n {
                        report.loads[i].contact = None;
                    }
                    continue;
                };
                let point = (tip_in_base * Point3::from(geometry.point_in_tip_m)).coords;
                let motion = RelativeMotion::at(
                    &tip_in_base,
                    &tip.linear_velocity_m_s,
                    &tip.angular_velocity_rad_s,
                    &point,
                    &com,
                    &object.body.velocity_m_s,
                    &object.body.angular_velocity_rad_s,
                );
                let contact = self.contacts[i].force(
                    &skin,
                    &geometry,
                    &motion,
                    object.friction_coefficient,
                    h,
                );
                let on_tip = tip_in_base.rotation * contact.force_on_tip_in_tip_n;
                let r_tip = point - tip_in_base.translation.vector;
                sums.loads[i].force_on_tip_n += on_tip;
                sums.loads[i].torque_on_tip_nm += r_tip.cross(&on_tip);
                force_on_object -= on_tip;
                torque_about_com += (point - com).cross(&(-on_tip));
                sums.torque_on_object_nm += (point - origin).cross(&(-on_tip));
                normal_forces[i] = contact.normal_force_n;
                if k + 1 == n {
                    let p = geometry.point_in_tip_m;
                    let theta = p.y.atan2(p.x);
                    let f = contact.force_on_tip_in_tip_n;
                    let radial = Vector3::new(theta.cos(), theta.sin(), 0.0);
                    let arc = Vector3::new(-theta.sin(), theta.cos(), 0.0);
                    let tip_contact = TipContact {
                        angle_rad: theta,
                        axial_m: p.z,
                        normal_force_n: (-f.dot(&radial)).max(0.0),
                        shear_arc_n: f.dot(&arc),
                        shear_axial_n: f.z,
                        shape: geometry.shape,
                        slipping: contact.slipping,
                    };
                    report.loads[i].contact = Some(tip_contact);
                    report.contact_force_n[i] = contact.normal_force_n;
                    report.contact_point[i] = Some(ContactPoint {
                        angle_rad: theta,
                        surface_radius_m: skin.radius_m,
                        axial_m: p.z,
                        tangential_force_n: tip_contact.shear_arc_n,
                    });
                }
            }
            sums.force_on_object_n += force_on_object;
            match &mut object.holder {
                Holder::Fixed => {
                    sums.environment_force_n += -force_on_object - weight;
                }
                Holder::Mount { anchor, .. } => {
                    let held = object.body.step(
                        &force_on_object,
                        &torque_about_com,
                        Some(anchor),
                        gravity,
                        h,
                    );
                    if let Some(w) = held {
                        sums.environment_force_n += w.elastic_force_n + w.support_force_n;
                        let (f, t) = mount_reading(&w, &anchor.target_point_in_base_m);
                        mount_force += f;
                        mount_torque += t;
                    }
                }
                Holder::Hand(human) => {
                    let grip = human.grip();
                    let anchor = match hand_path {
                        Some((start, end)) if grip > 0.0 => {
                            let offset = start.lerp(&end, (k + 1) as f64 / n as f64);
                            Some(hand_anchor(human, &offset, grip))
                        }
                        _ => None,
                    };
                    object.body.step(
                        &force_on_object,
                        &torque_about_com,
                        anchor.as_ref(),
                        gravity,
                        h,
                    );
                    human.finish(normal_forces, h);
                }
            }
        }
        let scale = 1.0 / n as f64;
        for i in 0..N_FINGERS {
            report.loads[i].force_on_tip_n = sums.loads[i].force_on_tip_n * scale;
            report.loads[i].torque_on_tip_nm = sums.loads[i].torque_on_tip_nm * scale;
        }
        report.force_on_object_n = sums.force_on_object_n * scale;
        report.torque_on_object_nm = sums.torque_on_object_nm * scale;
        report.environment_force_n = sums.environment_force_n * scale;
        if report.mount_wrench.is_some() {
            report.mount_wrench = Some(Wrench {
                force_n: mount_force * scale,
                torque_nm: mount_torque * scale,
            });
        }
        if !object
            .body
            .pose
            .translation
            .vector
            .iter()
            .all(|c| c.is_finite())
        {
            // Never reached with a checked config; a world that blew up starts again
            // rather than feeding NaN to the arm.
            object.reset(0);
        }
        self.time_s = t0_s + dt_s;
        self.report = report;
        report.loads
    }

    /// Where the object's tracked features truly are, base frame.
    pub fn features(&self) -> ObjectFeatures {
        let Some(object) = &self.object else {
            return ObjectFeatures::default();
        };
        let pose = &object.body.pose;
        ObjectFeatures {
            grasp_point: Some(pose * object.grasp_point_in_object_m),
            edge: Some(object.edge_in_object_m.map(|p| pose * p)),
        }
    }

    /// Adds the world's occluders: the human hand while it holds the object, and the
    /// plate's upright. The object's own grasped part is not one: its features lie on
    /// its surface, where a self-occlusion test would need a tolerance the cameras do
    /// not share.
    pub fn occluders(&self, out: &mut Occluders) {
        let Some(object) = &self.object else {
            return;
        };
        if let Some((half_extents_m, in_object)) = &object.occluder {
            out.push(Occluder {
                shape: OccluderShape::Cuboid {
                    half_extents_m: *half_extents_m,
                },
                pose_in_base: object.body.pose * in_object,
            });
        }
        if let Holder::Hand(human) = &object.holder
            && human.grip() > 0.0
        {
            out.push(Occluder {
                shape: OccluderShape::Cuboid {
                    half_extents_m: human.config().hand_half_extents_m,
                },
                pose_in_base: human.hand_pose(self.time_s).0,
            });
        }
    }

    /// Writes the world's part of the truth: the object's pose, the fingertips' true
    /// normal forces and contact points, the force and torque (about the object's
    /// origin) the hand applies to the object, the surroundings' force on it (the mount
    /// or the plate's support; none for a hand-held object), and the mount sensor's
    /// wrench (tared, base frame, about the sensor's origin). Forces are the last step's
    /// averages over its sub-steps; contact points are at its end.
    pub fn truth(&self, truth: &mut GroundTruth) {
        let r = &self.report;
        truth.object_pose_in_base = self.object_pose();
        truth.contact_force_n = r.contact_force_n;
        truth.contact_point = r.contact_point;
        truth.force_on_object_n = r.force_on_object_n;
        truth.torque_on_object_nm = r.torque_on_object_nm;
        truth.environment_force_n = r.environment_force_n;
        truth.mount_wrench = r.mount_wrench;
    }
}

/// What the mount's sensor reads over a sub-step: the elastic wrench the rod passes to
/// it (the negative of the mount's on the rod), about the sensor's origin; the weight
/// support is tared out.
fn mount_reading(
    w: &AnchorWrench,
    sensor_in_base_m: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let force = -w.elastic_force_n;
    let torque = -w.elastic_torque_nm + (w.point_in_base_m - sensor_in_base_m).cross(&force);
    (force, torque)
}

/// The human's grip with the hand at `offset` along its path, scaled by how firmly it
/// still holds.
fn hand_anchor(human: &super::human::Human, offset: &HandOffset, grip: f64) -> Anchor {
    let c = human.config();
    let hand = human.pose_at(offset);
    let target = hand * Translation3::from(-c.hold_point_in_object_m);
    Anchor {
        point_in_object_m: c.hold_point_in_object_m,
        target_point_in_base_m: hand.translation.vector,
        target_velocity_m_s: offset.velocity_m_s,
        target_rotation: target.rotation,
        target_angular_velocity_rad_s: offset.angular_velocity_rad_s,
        stiffness_n_m: Matrix3::identity() * (grip * c.translational_stiffness_n_m),
        damping_n_s_m: Matrix3::identity() * (grip * c.translational_damping_n_s_m),
        rotational_stiffness_n_m_rad: Matrix3::identity() * (grip * c.rotational_stiffness_n_m_rad),
        rotational_damping_n_m_s_rad: Matrix3::identity() * (grip * c.rotational_damping_n_m_s_rad),
        weight_support: grip,
    }
}

/// The fingertip's pose `tau_s` into the step, moving at its velocities.
fn extrapolate(tip: &FingertipPose, tau_s: f64) -> Isometry3<f64> {
    let p = tip.tip_in_base.translation.vector + tip.linear_velocity_m_s * tau_s;
    let r = UnitQuaternion::from_scaled_axis(tip.angular_velocity_rad_s * tau_s)
        * tip.tip_in_base.rotation;
    Isometry3::from_parts(Translation3::from(p), r)
}

fn pose_is_finite(tip: &FingertipPose) -> bool {
    tip.tip_in_base
        .translation
        .vector
        .iter()
        .all(|c| c.is_finite() && c.abs() < 1e3)
        && tip
            .tip_in_base
            .rotation
            .coords
            .iter()
            .all(|c| c.is_finite())
        && tip.linear_velocity_m_s.iter().all(|c| c.is_finite())
        && tip.angular_velocity_rad_s.iter().all(|c| c.is_finite())
}
