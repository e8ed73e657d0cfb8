//! [`World`]: the object, what it touches, and the step the lead's plant calls.

use nalgebra::{Isometry2, Vector2, Vector3};

use super::body::{BodyState, LinearLoad};
use super::config::{ObjectStart, WorldConfig};
use super::contact::{ContactMode, ContactOwner, ContactRow, solve_step};
use super::environment::{Aabb, Environment};
use super::human::Human;
use super::object::ObjectModel;
use super::probe::{Probe, ProbeState};
use super::tips::{tip_contact, tip_law, usable};
use super::tracker::Tracker;
use crate::hand::tip::{TipLoad, TipState, TipSurface};

/// A contact's memory between steps.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct ContactMemory {
    stretch_m: f64,
    mode: ContactMode,
    last_step: u64,
}

/// The planar hand's world: the object as a rigid body and everything it touches.
/// Built once from a checked [`WorldConfig`]; [`World::step`] allocates nothing.
#[derive(Debug)]
pub struct World {
    config: WorldConfig,
    model: ObjectModel,
    env: Environment,
    body: BodyState,
    probe: Option<Probe>,
    human: Option<Human>,
    tracker: Tracker,
    time_ns: u64,
    step_index: u64,
    settled: bool,
    memory: Vec<ContactMemory>,
    rows: Vec<ContactRow>,
    surface_points_m: Vec<Vector2<f64>>,
    vertices_in_base_m: Vec<Vector2<f64>>,
    part_aabbs: Vec<Aabb>,
    slot_force_n: Vector2<f64>,
    /// An external force on the object's centre of mass (a disturbance fault), N.
    disturbance_n: Vector2<f64>,
}

impl Clone for World {
    /// A copy that keeps the per-step buffers' full capacity (a derived clone would not,
    /// and the copy's steps would then allocate).
    fn clone(&self) -> World {
        let capacity = self.memory.len();
        let mut rows = Vec::with_capacity(capacity);
        rows.extend_from_slice(&self.rows);
        let mut surface_points_m = Vec::with_capacity(capacity);
        surface_points_m.extend_from_slice(&self.surface_points_m);
        World {
            config: self.config.clone(),
            model: self.model.clone(),
            env: self.env.clone(),
            body: self.body,
            probe: self.probe.clone(),
            human: self.human.clone(),
            tracker: self.tracker.clone(),
            time_ns: self.time_ns,
            step_index: self.step_index,
            settled: self.settled,
            memory: self.memory.clone(),
            rows,
            surface_points_m,
            vertices_in_base_m: self.vertices_in_base_m.clone(),
            part_aabbs: self.part_aabbs.clone(),
            slot_force_n: self.slot_force_n,
            disturbance_n: self.disturbance_n,
        }
    }
}

impl World {
    /// The world of `config`, which should have passed [`WorldConfig::check`] (an
    /// unchecked one may give NaNs or a body that does not move, never a panic). The
    /// object is at its start pose, as after `reset(0)`.
    pub fn new(config: &WorldConfig) -> World {
        let model = ObjectModel::new(&config.object);
        let env = Environment::new(config.table.as_ref(), config.slot.as_ref());
        let n_parts = model.parts.len();
        let n_vertices = model.vertex_count();
        let n_memory = 2 * n_parts + n_vertices * env.shapes.len() + env.corners.len() * n_parts;
        let mut world = World {
            config: config.clone(),
            env,
            body: BodyState::default(),
            probe: config.probe.as_ref().map(Probe::new),
            human: config.human.as_ref().map(Human::new),
            tracker: Tracker::new(&config.tracker),
            time_ns: 0,
            step_index: 1,
            settled: true,
            memory: vec![ContactMemory::default(); n_memory],
            rows: Vec::with_capacity(n_memory),
            surface_points_m: Vec::with_capacity(n_memory),
            vertices_in_base_m: vec![Vector2::zeros(); n_vertices],
            part_aabbs: vec![Aabb::empty(); n_parts],
            slot_force_n: Vector2::zeros(),
            disturbance_n: Vector2::zeros(),
            model,
        };
        world.reset(0);
        world
    }

    /// The world of `config` if it passes [`WorldConfig::check`].
    pub fn try_new(config: &WorldConfig) -> Result<World, super::WorldConfigError> {
        config.check()?;
        Ok(World::new(config))
    }

    /// Puts the object at its start pose (at rest; on the table or in the human's
    /// hand), restarts the probe's script and the human's hold, seeds the tracker's
    /// noise with `seed`, and takes the tracker's first sample.
    pub fn reset(&mut self, seed: u64) {
        self.time_ns = 0;
        self.step_index = 1;
        self.settled = true;
        self.slot_force_n = Vector2::zeros();
        self.disturbance_n = Vector2::zeros();
        for m in &mut self.memory {
            *m = ContactMemory::default();
        }
        if let Some(p) = &mut self.probe {
            p.reset();
        }
        if let Some(h) = &mut self.human {
            h.reset();
        }
        let start = self.start_pose();
        let r = start.rotation * self.model.com_in_object_m;
        self.body = BodyState {
            com_m: start.translation.vector + r,
            angle_rad: start.rotation.angle(),
            velocity_m_s: Vector2::zeros(),
            angular_velocity_rad_s: 0.0,
        };
        self.tracker.reset(seed);
        let pose = self.object_pose();
        self.tracker.step(0, &pose);
    }

    fn start_pose(&self) -> Isometry2<f64> {
        let weight_n = self.config.gravity_in_base_m_s2() * self.model.mass_kg;
        match self.config.start {
            ObjectStart::OnTable { y_m } => {
                let table = self.config.table.as_ref();
                let (height, k) =
                    table.map_or((0.0, 1.0), |t| (t.height_m, t.contact.normal_stiffness_n_m));
                let lowest = self.model.lowest_x_m();
                let supports = self
                    .model
                    .parts
                    .iter()
                    .flat_map(|p| p.vertices_m().iter().map(move |v| v.x - p.radius_m()))
                    .filter(|x| *x <= lowest + 1e-12)
                    .count()
                    .max(1);
                // Settled into the table by its weight, so it starts at rest.
                let sag = -weight_n.x / (supports as f64 * k);
                Isometry2::new(Vector2::new(height - lowest - sag, y_m), 0.0)
            }
            ObjectStart::InHumanHand => match (&self.human, &self.config.human) {
                (Some(h), Some(c)) => {
                    let (pose, _, _) = h.target(0.0);
                    // Hanging in the hand's springs under its weight, so it starts at rest.
                    let sag = weight_n / c.translational_stiffness_n_m;
                    let com = pose.rotation * self.model.com_in_object_m;
                    let tilt = com.perp(&weight_n) / c.rotational_stiffness_n_m_rad;
                    Isometry2::new(pose.translation.vector + sag, pose.rotation.angle() + tilt)
                }
                _ => Isometry2::identity(),
            },
            ObjectStart::At(pose) => pose,
        }
    }

    /// One physics step: contacts with the tips at their true states, the object and
    /// probe/human advanced by `dt_s`. Returns the load on each tip. A non-finite or
    /// non-positive `dt_s` does nothing; a tip with a non-finite state or surface is
    /// left out (no contact).
    pub fn step(
        &mut self,
        dt_s: f64,
        tips: &[TipState; 2],
        surfaces: &[TipSurface; 2],
    ) -> [TipLoad; 2] {
        let mut loads = [TipLoad::default(); 2];
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return loads;
        }
        self.step_index = self.step_index.wrapping_add(1);
        let time_s = self.time_ns as f64 * 1e-9;
        let pose = self.object_pose();
        let com = self.body.com_m;

        self.place_vertices(&pose);
        self.rows.clear();
        self.surface_points_m.clear();
        self.find_tip_contacts(&pose, tips, surfaces);
        self.find_environment_contacts(&pose);

        let mut load = LinearLoad::default();
        load.add_force(&(self.config.gravity_in_base_m_s2() * self.model.mass_kg));
        load.add_force(&self.disturbance_n);
        let origin_r = pose.translation.vector - com;
        if let Some(h) = &self.human {
            h.add_load(time_s, &pose, &origin_r, dt_s, &mut load);
        }
        if let Some(p) = &mut self.probe {
            let point = pose * nalgebra::Point2::from(p.point_in_object_m());
            p.add_load(
                time_s,
                &point.coords,
                &(point.coords - com),
                dt_s,
                &mut load,
            );
        }

        let mass = Vector3::new(
            self.model.mass_kg,
            self.model.mass_kg,
            self.model.inertia_kg_m2,
        );
        let twist_now = self.body.twist();
        let (twist, settled) = solve_step(&mass, &twist_now, &com, &load, &mut self.rows, dt_s);
        self.settled = settled;
        self.body.velocity_m_s = Vector2::new(twist.x, twist.y);
        self.body.angular_velocity_rad_s = twist.z;
        self.body.com_m += self.body.velocity_m_s * dt_s;
        self.body.angle_rad += twist.z * dt_s;

        // Loads, memories, environment force.
        let mut tip_normal = [0.0; 2];
        let mut tip_best = [None::<usize>; 2];
        self.slot_force_n = Vector2::zeros();
        for (i, row) in self.rows.iter().enumerate() {
            let memory = &mut self.memory[row.state_index];
            memory.stretch_m = row.stretch_after_m;
            memory.mode = row.mode;
            memory.last_step = if row.mode == ContactMode::Off {
                0
            } else {
                self.step_index
            };
            let force = row.force_on_object_n();
            match row.owner {
                ContactOwner::Tip(t) => {
                    loads[t].force_on_tip_n -= force;
                    if row.normal_force_n > tip_normal[t] {
                        tip_normal[t] = row.normal_force_n;
                        tip_best[t] = Some(i);
                    }
                }
                ContactOwner::Environment => self.slot_force_n += force,
            }
        }
        for t in 0..2 {
            if let Some(i) = tip_best[t] {
                loads[t].contact = Some(tip_contact(t, &self.rows[i], &self.surface_points_m[i]));
            }
        }

        if let Some(h) = &mut self.human {
            h.finish(tip_normal, dt_s);
        }
        if let Some(p) = &mut self.probe {
            p.finish(&twist, dt_s);
        }
        // Saturating: an absurd dt_s must not overflow (and panic) the clock.
        self.time_ns = self.time_ns.saturating_add((dt_s * 1e9).round() as u64);
        let pose = self.object_pose();
        self.tracker.step(self.time_ns, &pose);
        loads
    }

    fn place_vertices(&mut self, pose: &Isometry2<f64>) {
        let mut k = 0;
        for (j, part) in self.model.parts.iter().enumerate() {
            let mut aabb = Aabb::empty();
            for v in part.vertices_m() {
                let p = pose * nalgebra::Point2::from(*v);
                self.vertices_in_base_m[k] = p.coords;
                aabb.grow(&p.coords, part.radius_m());
                k += 1;
            }
            self.part_aabbs[j] = aabb;
        }
    }

    fn memory_of(&self, index: usize) -> (f64, ContactMode) {
        let m = &self.memory[index];
        if m.last_step.wrapping_add(1) == self.step_index {
            (m.stretch_m, m.mode)
        } else {
            (0.0, ContactMode::Stick)
        }
    }

    fn find_tip_contacts(
        &mut self,
        pose: &Isometry2<f64>,
        tips: &[TipState; 2],
        surfaces: &[TipSurface; 2],
    ) {
        let n_parts = self.model.parts.len();
        for t in 0..2 {
            let (tip, surface) = (&tips[t], &surfaces[t]);
            if !usable(surface, &tip.centre_m, &tip.velocity_m_s) {
                continue;
            }
            let mut circle = Aabb::empty();
            circle.grow(&tip.centre_m, surface.radius_m);
            let centre_in_object = pose.inverse_transform_point(&tip.centre_m.into()).coords;
            let law = tip_law(surface);
            for j in 0..n_parts {
                if !circle.overlaps(&self.part_aabbs[j]) {
                    continue;
                }
                let Some(sp) = self.model.parts[j].overlap(&centre_in_object, surface.radius_m)
                else {
                    continue;
                };
                let depth = surface.radius_m - sp.distance_m;
                if depth.is_nan() || depth <= 0.0 {
                    continue;
                }
                let index = t * n_parts + j;
                let (stretch, mode) = self.memory_of(index);
                let surface_point = (pose * nalgebra::Point2::from(sp.point_m)).coords;
                self.rows.push(ContactRow::new(
                    ContactOwner::Tip(t),
                    index,
                    surface_point,
                    -(pose.rotation * sp.normal),
                    depth,
                    tip.velocity_m_s,
                    law,
                    stretch,
                    mode,
                ));
                self.surface_points_m.push(surface_point);
            }
        }
    }

    fn find_environment_contacts(&mut self, pose: &Isometry2<f64>) {
        let n_parts = self.model.parts.len();
        let n_shapes = self.env.shapes.len();
        let vertex_base = 2 * n_parts;
        let corner_base = vertex_base + self.vertices_in_base_m.len() * n_shapes;
        // The object's vertices into the environment's shapes.
        let mut k0 = 0;
        for j in 0..n_parts {
            let part = &self.model.parts[j];
            let (count, radius) = (part.vertices_m().len(), part.radius_m());
            for e in 0..n_shapes {
                if !self.part_aabbs[j].overlaps(&self.env.aabbs[e]) {
                    continue;
                }
                for k in k0..k0 + count {
                    let v = self.vertices_in_base_m[k];
                    let Some(sp) = self.env.shapes[e].overlap(&v, radius) else {
                        continue;
                    };
                    let depth = radius - sp.distance_m;
                    if depth.is_nan() || depth <= 0.0 {
                        continue;
                    }
                    let index = vertex_base + k * n_shapes + e;
                    let (stretch, mode) = self.memory_of(index);
                    let on_object = v - sp.normal * radius;
                    let point = 0.5 * (sp.point_m + on_object);
                    self.rows.push(ContactRow::new(
                        ContactOwner::Environment,
                        index,
                        point,
                        sp.normal,
                        depth,
                        Vector2::zeros(),
                        self.env.laws[e],
                        stretch,
                        mode,
                    ));
                    self.surface_points_m.push(on_object);
                }
            }
            k0 += count;
        }
        // The environment's corners into the object's parts.
        for (c, &(corner, e)) in self.env.corners.iter().enumerate() {
            for j in 0..n_parts {
                if !self.part_aabbs[j].contains(&corner) {
                    continue;
                }
                let local = pose.inverse_transform_point(&corner.into()).coords;
                let Some(sp) = self.model.parts[j].overlap(&local, 0.0) else {
                    continue;
                };
                let depth = -sp.distance_m;
                if depth.is_nan() || depth <= 0.0 {
                    continue;
                }
                let index = corner_base + c * n_parts + j;
                let memory = &self.memory[index];
                let (stretch, mode) = if memory.last_step.wrapping_add(1) == self.step_index {
                    (memory.stretch_m, memory.mode)
                } else {
                    (0.0, ContactMode::Stick)
                };
                let on_object = (pose * nalgebra::Point2::from(sp.point_m)).coords;
                self.rows.push(ContactRow::new(
                    ContactOwner::Environment,
                    index,
                    0.5 * (corner + on_object),
                    -(pose.rotation * sp.normal),
                    depth,
                    Vector2::zeros(),
                    self.env.laws[e],
                    stretch,
                    mode,
                ));
                self.surface_points_m.push(on_object);
            }
        }
    }

    /// Sets a constant external force on the object's centre of mass, base plane, N,
    /// from the next step on (zero removes it; `reset` does too).
    pub fn set_disturbance(&mut self, force_n: Vector2<f64>) {
        self.disturbance_n = force_n;
    }

    /// The object frame in base (truth).
    pub fn object_pose(&self) -> Isometry2<f64> {
        let rotation = nalgebra::UnitComplex::new(self.body.angle_rad);
        Isometry2::from_parts(
            (self.body.com_m - rotation * self.model.com_in_object_m).into(),
            rotation,
        )
    }

    /// The velocity of the object frame's origin in base, m/s, and the object's angular
    /// velocity, rad/s (truth).
    pub fn object_velocity(&self) -> (Vector2<f64>, f64) {
        let w = self.body.angular_velocity_rad_s;
        let r = self.object_pose().translation.vector - self.body.com_m;
        (self.body.velocity_m_s + Vector2::new(-r.y, r.x) * w, w)
    }

    /// The probe's force sensor: the force the probe puts on the object, base, N
    /// (zero before it attaches); `None` without a probe.
    pub fn probe_force_n(&self) -> Option<Vector2<f64>> {
        self.probe.as_ref().map(|p| p.state().force_n)
    }

    /// The probe's state (phase, travel, reading); `None` without a probe.
    pub fn probe_state(&self) -> Option<ProbeState> {
        self.probe.as_ref().map(|p| *p.state())
    }

    /// The tracker's latest sample of the object pose (object frame in base).
    pub fn tracked_pose(&self) -> Option<Isometry2<f64>> {
        self.tracker.latest()
    }

    /// Whether the human hand still holds the object (false without one).
    pub fn human_holds(&self) -> bool {
        self.human.as_ref().is_some_and(Human::holds)
    }

    /// The net force of the slot and table on the object over the last step, base, N
    /// (its −x component is the insertion force's reaction).
    pub fn slot_force_n(&self) -> Vector2<f64> {
        self.slot_force_n
    }

    /// Simulated time since reset, s.
    pub fn time_s(&self) -> f64 {
        self.time_ns as f64 * 1e-9
    }

    /// The object's model (parts, mass, inertia, centre of mass).
    pub fn object(&self) -> &ObjectModel {
        &self.model
    }

    /// The config the world was built from.
    pub fn config(&self) -> &WorldConfig {
        &self.config
    }

    /// The contacts of the last step (tips and environment), with their forces on the
    /// object: ground truth for traces.
    pub fn contacts(&self) -> &[ContactRow] {
        &self.rows
    }

    /// Whether the last step's active set settled (every contact's stick, slip or off
    /// state consistent with the solve) within its iteration limit.
    pub fn last_step_settled(&self) -> bool {
        self.settled
    }
}
