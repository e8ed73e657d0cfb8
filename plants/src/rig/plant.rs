//! [`FingerRig`]: the rig behind the [`Plant`] trait.

use nalgebra::{Isometry3, Translation3, Vector2, Vector3};

use deft_framework::{
    Axis, AxisSet, Command, ContactPoint, GroundTruth, ModeSet, Nanos, Percepts, Plant, PlantSpec,
    SampledChannel, SensorKind, SensorSpec, ToolState, nanos_to_seconds,
};

use super::config::{FingerRigConfig, Fingertip};
use super::fixture::{
    Demand, FixtureState, Geometry, Placement, Surface, Traction, normal_at, rotate, tangent_at,
};
use super::stage::Stage;
use super::tip::{Tip, TrueContact};
use super::validate::FingerRigConfigError;
use crate::sensors::contact_patch::{ContactLoad, ContactPatch};
use crate::sensors::lumped_finger::LumpedFinger;
use crate::sensors::stress_rate::StressRateSensor;
use crate::sensors::tactile::TactileSensor;

/// One instrumented fingertip on a driven two-axis stage, against a fixture (see the
/// [module docs](super) for the model).
///
/// Velocity control of `vx vy` only; other axes of a command are ignored. Finger 0 of
/// the percepts is the rig's fingertip; finger 1 is always empty (a one-fingered rig:
/// the "other finger" holding a pin or box is part of the fixture).
#[derive(Clone, Debug)]
pub struct FingerRig {
    config: FingerRigConfig,
    spec: PlantSpec,
    time_ns: Nanos,
    stage: Stage,
    fixture: FixtureState,
    tip: Tip,
    patch: ContactPatch,
    geometry: Geometry,
    contact: TrueContact,
    base_acceleration_m_s2: Vector2<f64>,
    position: SampledChannel<ToolState>,
}

/// The rig's safety defaults. The stage cannot outrun its own speed and acceleration
/// limits, so a sensed speed 1.5 times the limit, or a sensed acceleration 10 times it,
/// means the position sensor or the world is wrong (differencing 1 kHz-class position
/// samples over a velocity corner reads several times the true acceleration, hence the
/// wide margin). The fixtures press the fingertip by design (the thesis's pins and boxes
/// load it with up to 4 N), so the fingertip force limit is 10 N: above every
/// characterisation load, below what damages a rubber fingertip. One finger: no grip.
fn safety_limits(config: &FingerRigConfig) -> deft_framework::SafetyLimits {
    deft_framework::SafetyLimits {
        contact_force_n: Some(10.0),
        grip_force_n: None,
        tool_speed_m_s: Some(1.5 * config.stage.max_speed_m_s),
        tool_acceleration_m_s2: Some(10.0 * config.stage.max_acceleration_m_s2),
        wrist_force_n: None,
        wrist_torque_nm: None,
    }
}

/// The rig's command limits: each stage axis no faster than the stage's speed limit
/// (which the stage then applies to the vector, keeping its direction).
fn max_command(config: &FingerRigConfig) -> deft_framework::AxisVector {
    let mut max = deft_framework::AxisVector::repeat(f64::INFINITY);
    for axis in [Axis::Vx, Axis::Vy] {
        max[axis.index()] = config.stage.max_speed_m_s;
    }
    max
}

impl FingerRig {
    /// A rig built from a validated `config`, reset with seed 0. Building a tactile
    /// fingertip calibrates its array (a few milliseconds).
    pub fn new(config: FingerRigConfig) -> Result<Self, FingerRigConfigError> {
        config.validate()?;
        let tip = match &config.fingertip {
            Fingertip::StressRateTip(t) => Tip::stress_rate(t, config.stage.drive)?,
            Fingertip::TactileTip(t) => Tip::tactile(t, config.stage.drive)?,
        };
        let patch = ContactPatch::new(Tip::patch_config(&config.fingertip)).map_err(|source| {
            FingerRigConfigError::ContactPatch {
                field: match config.fingertip {
                    Fingertip::StressRateTip(_) => "fingertip.patch",
                    Fingertip::TactileTip(_) => "fingertip.length_m",
                },
                source,
            }
        })?;
        let mut sensors = vec![SensorSpec {
            kind: SensorKind::ToolPose,
            rate: config.stage.position_rate,
        }];
        sensors.extend(tip.specs());
        let spec = PlantSpec {
            name: "FingerRig",
            actuated: AxisSet::of(&[Axis::Vx, Axis::Vy]),
            modes: ModeSet::VELOCITY,
            sensors,
            physics_step_ns: config.physics_step_ns,
            control_period_ns: config.control_period_ns,
            up_in_base: nalgebra::Vector3::z(),
            safety: safety_limits(&config),
            max_command: max_command(&config),
        };
        let mut rig = FingerRig {
            config,
            spec,
            time_ns: 0,
            stage: Stage::initial(&config.stage),
            fixture: FixtureState::initial(config.fixture, Placement::default()),
            tip,
            patch,
            geometry: Geometry::NONE,
            contact: no_contact(),
            base_acceleration_m_s2: Vector2::zeros(),
            position: SampledChannel::new(config.stage.position_rate),
        };
        rig.reset(0);
        Ok(rig)
    }

    /// The configuration the rig was built from.
    pub fn config(&self) -> &FingerRigConfig {
        &self.config
    }

    /// True stage position (the fingertip's reference surface point), base frame, m.
    pub fn stage_position_m(&self) -> Vector2<f64> {
        self.stage.position_m
    }

    /// True stage velocity, base frame, m/s.
    pub fn stage_velocity_m_s(&self) -> Vector2<f64> {
        self.stage.velocity_m_s
    }

    /// The stage's commanded-motion acceleration over the last step (without the
    /// drive's vibration), base frame, m/s².
    pub fn stage_acceleration_m_s2(&self) -> Vector2<f64> {
        self.stage.acceleration_m_s2
    }

    /// Total acceleration of the fingertip's base after the last step: the stage's
    /// plus the drive's vibration (see the module docs for its axis), base frame, m/s².
    pub fn base_acceleration_m_s2(&self) -> Vector2<f64> {
        self.base_acceleration_m_s2
    }

    /// True normal force on the fingertip, N (0 out of contact).
    pub fn normal_force_n(&self) -> f64 {
        self.contact.normal_n.max(0.0)
    }

    /// True shear on the fingertip along +θ, N.
    pub fn shear_force_n(&self) -> f64 {
        self.contact.shear_n
    }

    /// Angle θ of the contact centre on the fingertip, rad (where the fixture touches,
    /// or would touch).
    pub fn contact_angle_rad(&self) -> f64 {
        self.geometry.contact_angle_rad
    }

    /// The contact patch: width, stick zone, partial and gross slip (truth).
    pub fn contact_patch(&self) -> &ContactPatch {
        &self.patch
    }

    /// Whether the slide fixture is sliding under the fingertip.
    pub fn slide_is_sliding(&self) -> bool {
        self.fixture.slide_is_sliding()
    }

    /// The stress-rate fingertip's lumped finger (force sensor and accelerometer).
    pub fn lumped_finger(&self) -> Option<&LumpedFinger> {
        match &self.tip {
            Tip::StressRate(t) => Some(&t.finger),
            Tip::Tactile(_) => None,
        }
    }

    /// The stress-rate fingertip's strips.
    pub fn stress_rate_sensor(&self) -> Option<&StressRateSensor> {
        match &self.tip {
            Tip::StressRate(t) => Some(&t.stress_rate),
            Tip::Tactile(_) => None,
        }
    }

    /// The tactile fingertip's array.
    pub fn tactile_sensor(&self) -> Option<&TactileSensor> {
        match &self.tip {
            Tip::StressRate(_) => None,
            Tip::Tactile(t) => Some(&t.tactile),
        }
    }

    /// One physics step of `dt_ns` under the stage velocity command.
    fn step(&mut self, command_m_s: Vector2<f64>, dt_ns: Nanos) {
        let dt_s = nanos_to_seconds(dt_ns);
        let y_before = self.stage.position_m.y;
        self.stage.step(command_m_s, dt_s, &self.config.stage);
        self.time_ns += dt_ns;
        let t_s = nanos_to_seconds(self.time_ns);
        let stage = self.stage;
        let command_a = stage.acceleration_m_s2;

        let vibration_before = self
            .tip
            .vibration_before_m_s2(dt_s, stage.velocity_m_s.norm());
        let geometry = self.fixture.geometry(t_s);
        let theta = geometry.contact_angle_rad;
        // The contact normal in the base frame: the lumped model's axis.
        let normal_in_base = rotate(normal_at(theta), -geometry.mount_rad);
        let vibration_axis = self.tip.vibration_axis(normal_in_base);
        let demand = self.fixture.demand(
            t_s,
            stage.position_m.x,
            command_a + vibration_before * vibration_axis,
        );
        let (imposed_normal_n, imposed_shear_n) = match demand {
            Demand::Push { force_n } => {
                let on_tip = rotate(force_n, geometry.mount_rad);
                (
                    -on_tip.dot(&normal_at(theta)),
                    on_tip.dot(&tangent_at(theta)),
                )
            }
            _ => (0.0, 0.0),
        };
        let normal_n = self.tip.normal_force_n(
            dt_s,
            &demand,
            imposed_normal_n,
            command_a.dot(&normal_in_base),
        );
        let base_a = command_a + self.tip.vibration_after_m_s2() * vibration_axis;

        let traction = match demand {
            Demand::Free => Traction::default(),
            Demand::Push { .. } => Traction {
                shear_n: imposed_shear_n,
                friction_coefficient: self.fixture.held_friction(),
                sliding_speed_m_s: 0.0,
            },
            Demand::Press { .. } => self
                .fixture
                .slide_step(
                    t_s,
                    dt_s,
                    normal_n,
                    stage.velocity_m_s.y,
                    command_a.y,
                    stage.position_m.y - y_before,
                )
                // A plate is frictionless.
                .unwrap_or_default(),
        };
        let touching = normal_n > 0.0;
        let shear_n = if touching { traction.shear_n } else { 0.0 };
        self.patch.update(
            &ContactLoad {
                normal_n: normal_n.max(0.0),
                tangential_n: shear_n,
                friction_coefficient: traction.friction_coefficient,
                centre_m: self.patch.config().radius_m * theta,
                sliding_speed_m_s: traction.sliding_speed_m_s,
            },
            dt_s,
        );
        self.fixture.after_patch(self.patch.gross_slip());

        let a_tip = rotate(base_a, geometry.mount_rad);
        self.geometry = geometry;
        self.base_acceleration_m_s2 = base_a;
        self.contact = TrueContact {
            normal_n: normal_n.max(0.0),
            shear_n,
            angle_rad: theta,
            axial_m: geometry.axial_m,
            surface: geometry.surface,
            acceleration_tip_m_s2: (a_tip.x, a_tip.y),
        };
        self.sample(dt_s);
    }

    /// Lets every sensor sample what it is due to at the current time.
    fn sample(&mut self, dt_s: f64) {
        self.tip
            .step_sensors(self.time_ns, dt_s, &self.patch, &self.contact);
        let p = self.stage.position_m;
        self.position.step(self.time_ns, || ToolState {
            pose_in_base: Isometry3::from_parts(
                Translation3::new(p.x, p.y, 0.0),
                nalgebra::UnitQuaternion::identity(),
            ),
            opening_m: 0.0,
        });
    }

    /// The true contact point on the fingertip, base frame, m.
    fn contact_point_in_base_m(&self) -> Vector2<f64> {
        let r = self.patch.config().radius_m;
        let centre = self.stage.position_m - Vector2::new(r, 0.0);
        let g = &self.geometry;
        let mut point = centre + rotate(r * normal_at(g.contact_angle_rad), -g.mount_rad);
        if let Some(surface_x) = self.fixture.surface_x_m() {
            // Pressed into the skin: the contact lies on the fixture's surface.
            point.x = surface_x;
        }
        point
    }
}

fn no_contact() -> TrueContact {
    TrueContact {
        normal_n: 0.0,
        shear_n: 0.0,
        angle_rad: 0.0,
        axial_m: 0.0,
        surface: Surface::Flat,
        acceleration_tip_m_s2: (0.0, 0.0),
    }
}

impl Plant for FingerRig {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }

    fn reset(&mut self, seed: u64) {
        self.time_ns = 0;
        self.stage = Stage::initial(&self.config.stage);
        // A held object lands somewhere new on the fingertip in every run.
        let layer_radius_m = self.tip.placement_radius_m(self.patch.config().radius_m);
        let placement = Placement::draw(&self.config.fixture, seed, layer_radius_m);
        self.fixture = FixtureState::initial(self.config.fixture, placement);
        self.geometry = self.fixture.geometry(0.0);
        self.tip.reset(seed);
        self.patch.reset();
        self.contact = no_contact();
        self.base_acceleration_m_s2 = Vector2::zeros();
        self.position.reset();
        // Sample at time 0, so the first control tick already sees the stage.
        self.sample(0.0);
    }

    fn advance(&mut self, command: &Command, until_ns: Nanos) {
        let v = &command.velocity;
        let command_m_s = Vector2::new(v[Axis::Vx.index()], v[Axis::Vy.index()]);
        while self.time_ns < until_ns {
            // The last step is cut short so that time lands exactly on `until_ns`.
            let dt_ns = self.config.physics_step_ns.min(until_ns - self.time_ns);
            self.step(command_m_s, dt_ns);
        }
    }

    fn sense(&mut self, percepts: &mut Percepts) {
        percepts.time_ns = self.time_ns;
        percepts.tool = self.position.read();
        percepts.wrist = None;
        self.tip.sense(&mut percepts.fingers[0]);
        for finger in &mut percepts.fingers[1..] {
            *finger = Default::default();
        }
    }

    fn ground_truth(&self) -> GroundTruth {
        let t_s = nanos_to_seconds(self.time_ns);
        let point = self.contact_point_in_base_m();
        let object_pose = self.fixture.object_pose_in_base(t_s, point);
        let mut truth = GroundTruth {
            object_pose_in_base: object_pose,
            ..GroundTruth::default()
        };
        let c = &self.contact;
        if c.normal_n <= 0.0 {
            return truth;
        }
        let theta = c.angle_rad;
        let on_tip = rotate(
            -c.normal_n * normal_at(theta) + c.shear_n * tangent_at(theta),
            -self.geometry.mount_rad,
        );
        let on_object = Vector3::new(-on_tip.x, -on_tip.y, 0.0);
        truth.contact_force_n[0] = c.normal_n;
        truth.contact_point[0] = Some(ContactPoint {
            angle_rad: theta,
            surface_radius_m: self.patch.config().radius_m,
            axial_m: c.axial_m,
            tangential_force_n: c.shear_n,
        });
        truth.force_on_object_n = on_object;
        if let Some(pose) = object_pose {
            let arm = Vector3::new(point.x, point.y, 0.0) - pose.translation.vector;
            truth.torque_on_object_nm = arm.cross(&on_object);
        }
        truth
    }

    fn time_ns(&self) -> Nanos {
        self.time_ns
    }
}
