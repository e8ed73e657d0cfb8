//! [`IntegratorPlant`]: the integrator model behind the [`Plant`] trait.

use nalgebra::{Isometry3, Vector3};

use deft_framework::{
    AxisSet, AxisVector, Command, ContactPoint, GroundTruth, ModeSet, N_FINGERS, Nanos, Percepts,
    Plant, PlantSpec, ToolState,
};

use super::config::IntegratorConfig;
use super::contact::{PadContact, Pads};
use super::grasp::BoxState;
use super::kinematics::ToolKinematics;
use super::sensors::{Measurand, Sensors};
use super::validate::IntegratorConfigError;

/// The tool frame as a velocity integrator with a parallel-jaw grip and an optional rigid
/// box between the jaws (see the [module docs](super) for the model).
///
/// It supports velocity control only; a command in another mode still has its velocity
/// applied as a velocity set-point (the framework's runner refuses such commands before
/// they reach a plant that does not list the mode).
#[derive(Clone, Debug)]
pub struct IntegratorPlant {
    config: IntegratorConfig,
    spec: PlantSpec,
    pads: Pads,
    time_ns: Nanos,
    tool: ToolKinematics,
    object: Option<BoxState>,
    contacts: [Option<PadContact>; N_FINGERS],
    contact_force_n: [f64; N_FINGERS],
    /// Overlap at the end of the previous step, m, for the contact damping.
    previous_penetration_m: [f64; N_FINGERS],
    sensors: Sensors,
}

/// The integrator's safety defaults. Its jaws are kinematic with a penalty contact and a
/// drive that stalls at `max_grip_force` (15 N by default); the force limits are set at
/// 20 N, about nine times the 2.2 N grasp of §4.3 and far below what crushes the shipped
/// objects, so that only a drive rated above them (or a world pushing back) reaches one. The tool cannot outrun its
/// own speed limit, so a sensed speed 1.5 times that means the pose sensor or the world
/// is wrong. No acceleration limit: a pure integrator (§4.2.1) steps its velocity with
/// every command, so its acceleration is unbounded by design. No wrist sensor.
fn safety_limits(config: &IntegratorConfig) -> deft_framework::SafetyLimits {
    deft_framework::SafetyLimits {
        contact_force_n: Some(20.0),
        grip_force_n: Some(20.0),
        tool_speed_m_s: Some(1.5 * config.max_linear_speed_m_s),
        tool_acceleration_m_s2: None,
        wrist_force_n: None,
        wrist_torque_nm: None,
    }
}

/// The integrator's command limits per axis: a backstop against a runaway gain at four
/// times its Cartesian speed limits. The plant applies those limits itself, scaling the
/// linear and the angular part each as a vector to keep its direction; clamping an axis
/// at the limit itself would bend the path the plant would only have slowed (the vision
/// servo of `reach_and_grasp` asks 0.65 m/s of one axis).
fn max_command(config: &IntegratorConfig) -> AxisVector {
    let (v, w, g) = (
        4.0 * config.max_linear_speed_m_s,
        4.0 * config.max_angular_speed_rad_s,
        4.0 * config.max_grip_speed_m_s,
    );
    AxisVector::from_column_slice(&[v, v, v, w, w, w, g])
}

impl IntegratorPlant {
    /// A plant built from a validated `config`, reset with seed 0.
    pub fn new(config: IntegratorConfig) -> Result<Self, IntegratorConfigError> {
        config.validate()?;
        let sensors = Sensors::new(
            &config.tool_pose_sensor,
            &config.finger_force_sensor,
            config.tactile_tips.as_ref(),
            0,
        )
        .map_err(|e| IntegratorConfigError {
            field: "tactile_tips",
            value: e.to_string(),
            requirement: "must describe a buildable tactile array",
        })?;
        let spec = PlantSpec {
            name: "Integrator",
            actuated: AxisSet::ALL,
            modes: ModeSet::VELOCITY,
            sensors: sensors.specs(),
            physics_step_ns: config.physics_step_ns,
            control_period_ns: config.control_period_ns,
            up_in_base: nalgebra::Vector3::z(),
            safety: safety_limits(&config),
            max_command: max_command(&config),
        };
        let mut plant = IntegratorPlant {
            config,
            spec,
            pads: Pads::of(&config),
            time_ns: 0,
            tool: ToolKinematics::initial(&config),
            object: config.object.as_ref().map(BoxState::initial),
            contacts: [None; N_FINGERS],
            contact_force_n: [0.0; N_FINGERS],
            previous_penetration_m: [0.0; N_FINGERS],
            sensors,
        };
        plant.reset(0);
        Ok(plant)
    }

    /// The configuration the plant was built from.
    pub fn config(&self) -> &IntegratorConfig {
        &self.config
    }

    /// True pose of the tool frame in the base frame.
    pub fn tool_pose_in_base(&self) -> Isometry3<f64> {
        self.tool.tool_pose_in_base
    }

    /// True jaw opening (distance between the pads' inner faces), m.
    pub fn opening_m(&self) -> f64 {
        self.tool.opening_m
    }

    /// Actual velocity over the command space (after lag and limits), tool frame.
    pub fn tool_velocity(&self) -> AxisVector {
        self.tool.velocity
    }

    /// True normal force on each pad, N (index 0 is the finger on the tool's +y side).
    pub fn contact_force_n(&self) -> [f64; N_FINGERS] {
        self.contact_force_n
    }

    /// True pose of the box centre in the base frame, if there is a box.
    pub fn box_pose_in_base(&self) -> Option<Isometry3<f64>> {
        self.object.as_ref().map(BoxState::pose_in_base)
    }

    /// Whether the jaws hold the box (it moves with the tool).
    pub fn is_holding(&self) -> bool {
        self.object.as_ref().is_some_and(BoxState::is_held)
    }

    /// Whether the box is held clear of the table.
    pub fn is_lifting(&self) -> bool {
        self.object.as_ref().is_some_and(BoxState::is_lifted)
    }

    /// One physics step of `dt_ns` under `velocity`.
    fn step(&mut self, velocity: &AxisVector, dt_ns: Nanos) {
        let dt_s = dt_ns as f64 * 1e-9;
        let mut velocity = *velocity;
        let grip = deft_framework::Axis::Grip.index();
        let stalled = (self.contact_force_n.iter()).any(|&f| f >= self.config.max_grip_force_n);
        if stalled && velocity[grip] < 0.0 {
            velocity[grip] = 0.0;
        }
        self.tool.step(&velocity, dt_s, &self.config);
        self.time_ns += dt_ns;
        if let Some(object) = self.object.as_mut() {
            object.follow_tool(&self.tool.tool_pose_in_base);
        }
        self.update_contacts(dt_s);
        let (tool, g) = (self.tool.tool_pose_in_base, self.config.gravity_m_s2);
        let released = self
            .object
            .as_mut()
            .is_some_and(|o| o.update_grip(self.contact_force_n, &tool, g));
        if released {
            self.update_contacts(dt_s);
        }
        self.end_step();
    }

    /// Contacts and normal forces at the current poses; `dt_s` is the time since the
    /// previous step's overlap was taken (0 for none: no damping term).
    fn update_contacts(&mut self, dt_s: f64) {
        let Some(object) = self.object.as_ref() else {
            return;
        };
        self.contacts = self.pads.contacts(
            &self.tool.tool_pose_in_base,
            self.tool.opening_m,
            object.shape(),
            &object.pose_in_base(),
        );
        let (k, c) = (
            self.config.contact_stiffness_n_per_m,
            self.config.contact_damping_n_s_per_m,
        );
        for finger in 0..N_FINGERS {
            self.contact_force_n[finger] = self.contacts[finger].map_or(0.0, |contact| {
                let depth = contact.penetration_m;
                let rate = if dt_s > 0.0 {
                    (depth - self.previous_penetration_m[finger]) / dt_s
                } else {
                    0.0
                };
                // A penalty contact can push but never pull.
                (k * depth + c * rate).max(0.0)
            });
        }
    }

    /// Remembers the overlaps for the damping and lets the sensors sample.
    fn end_step(&mut self) {
        self.previous_penetration_m = self.contacts.map(|c| c.map_or(0.0, |c| c.penetration_m));
        let truth = Measurand {
            tool: ToolState {
                pose_in_base: self.tool.tool_pose_in_base,
                opening_m: self.tool.opening_m,
            },
            contact_force_n: self.contact_force_n,
            location: self.contacts.map(|c| c.and_then(|c| c.location)),
        };
        self.sensors.step(self.time_ns, &truth);
    }
}

impl IntegratorPlant {
    /// The true contact on each tactile fingertip (none on flat pads).
    fn contact_points(&self) -> [Option<ContactPoint>; N_FINGERS] {
        let radius_m = self.pads.tips().map(|t| t.radius_m);
        self.contacts.map(|c| {
            let at = c?.location?;
            Some(ContactPoint {
                angle_rad: at.angle_rad,
                surface_radius_m: radius_m?,
                axial_m: at.axial_m,
                tangential_force_n: 0.0,
            })
        })
    }
}

impl Plant for IntegratorPlant {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }

    fn reset(&mut self, seed: u64) {
        self.time_ns = 0;
        self.tool = ToolKinematics::initial(&self.config);
        self.object = self.config.object.as_ref().map(BoxState::initial);
        self.contacts = [None; N_FINGERS];
        self.contact_force_n = [0.0; N_FINGERS];
        self.previous_penetration_m = [0.0; N_FINGERS];
        self.update_contacts(0.0);
        // A configuration that starts squeezing the box starts holding it.
        let (tool, g) = (self.tool.tool_pose_in_base, self.config.gravity_m_s2);
        if let Some(object) = self.object.as_mut() {
            object.update_grip(self.contact_force_n, &tool, g);
        }
        self.sensors.reset(seed);
        // Sample at time 0, so the first control tick already sees a zero-latency sensor.
        self.end_step();
    }

    fn advance(&mut self, command: &Command, until_ns: Nanos) {
        while self.time_ns < until_ns {
            // The last step is cut short so that time lands exactly on `until_ns`.
            let dt_ns = self.config.physics_step_ns.min(until_ns - self.time_ns);
            self.step(&command.velocity, dt_ns);
        }
    }

    fn sense(&mut self, percepts: &mut Percepts) {
        percepts.time_ns = self.time_ns;
        self.sensors.sense(percepts);
    }

    fn ground_truth(&self) -> GroundTruth {
        let Some(object) = self.object.as_ref() else {
            return GroundTruth::default();
        };
        let centre = object.pose_in_base().translation.vector;
        let total_normal_n: f64 = self.contact_force_n.iter().sum();
        // While the box is off the table, friction at the pads carries its weight;
        // it is shared between the pads in proportion to their normal forces.
        let weight_n = if object.is_lifted() {
            object.weight_n(self.config.gravity_m_s2)
        } else {
            0.0
        };
        let mut force_n = Vector3::zeros();
        let mut torque_nm = Vector3::zeros();
        for (contact, &normal_n) in self.contacts.iter().zip(&self.contact_force_n) {
            let Some(contact) = contact else { continue };
            if normal_n <= 0.0 {
                continue;
            }
            let friction_n = weight_n * normal_n / total_normal_n;
            let f = contact.normal_in_base * normal_n + Vector3::z() * friction_n;
            force_n += f;
            torque_nm += (contact.point_in_base.coords - centre).cross(&f);
        }
        GroundTruth {
            object_pose_in_base: Some(object.pose_in_base()),
            contact_force_n: self.contact_force_n,
            force_on_object_n: force_n,
            torque_on_object_nm: torque_nm,
            // Flat pads have no fingertip surface to locate a contact on; tactile
            // fingertips do.
            contact_point: self.contact_points(),
            ..GroundTruth::default()
        }
    }

    fn time_ns(&self) -> Nanos {
        self.time_ns
    }
}
