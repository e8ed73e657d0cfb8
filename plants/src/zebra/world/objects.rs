//! Each object's body, surface, features and holder, built from its config.

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3};

use super::body::{Anchor, Body, MassProperties};
use super::config::{FloppyConfig, ObjectConfig, PenConfig, PlateConfig, RodConfig};
use super::human::Human;
use super::shape::ObjectShape;

/// What holds the object.
// One holder per world, built once: the size difference costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum Holder {
    /// The rod's mount: a fixed anchor at the sensor; whether it is the sensor.
    Mount {
        /// The mount's springs (their target never moves).
        anchor: Anchor,
        /// Whether the mount is the force/torque sensor.
        instrumented: bool,
    },
    /// Fixed in place (the plate): it does not move; the surroundings take every load.
    Fixed,
    /// A human hand.
    Hand(Human),
}

/// The object in the world.
#[derive(Clone, Debug)]
pub struct Object {
    /// Its body (at rest for a fixed object).
    pub body: Body,
    /// Its pose at time 0.
    pub initial_pose: Isometry3<f64>,
    /// Its surface.
    pub shape: ObjectShape,
    /// Friction coefficient of the skin on it.
    pub friction_coefficient: f64,
    /// What holds it.
    pub holder: Holder,
    /// The grasp point, object frame.
    pub grasp_point_in_object_m: Point3<f64>,
    /// The tracked edge's ends, object frame.
    pub edge_in_object_m: [Point3<f64>; 2],
    /// A part of it that can hide things from a camera (the plate's upright): its half
    /// extents and its pose in the object's frame.
    pub occluder: Option<(Vector3<f64>, Isometry3<f64>)>,
}

fn cylinder_inertia(mass_kg: f64, radius2_sum_m2: f64, length_m: f64) -> Matrix3<f64> {
    // A tube of outer and inner radii r_o, r_i has r_o² + r_i² here (a solid bar r²).
    let axial = 0.5 * mass_kg * radius2_sum_m2;
    let transverse = mass_kg * (3.0 * radius2_sum_m2 + length_m * length_m) / 12.0;
    Matrix3::from_diagonal(&Vector3::new(axial, transverse, transverse))
}

fn box_inertia(mass_kg: f64, size_m: &Vector3<f64>) -> Matrix3<f64> {
    let s2 = size_m.component_mul(size_m);
    Matrix3::from_diagonal(
        &(Vector3::new(s2.y + s2.z, s2.x + s2.z, s2.x + s2.y) * (mass_kg / 12.0)),
    )
}

impl Object {
    /// The object of a checked config, its hand's path drawn from `seed`.
    pub fn new(config: &ObjectConfig, seed: u64) -> Object {
        match config {
            ObjectConfig::Rod(r) => rod(r),
            ObjectConfig::Plate(p) => plate(p),
            ObjectConfig::Pen(p) => pen(p, seed),
            ObjectConfig::Floppy(f) => floppy(f, seed),
        }
    }

    /// Back at its start, its hand's path redrawn from `seed`.
    pub fn reset(&mut self, seed: u64) {
        self.body = Body::at_rest(self.initial_pose, self.body.mass);
        if let Holder::Hand(human) = &mut self.holder {
            human.reset(seed);
        }
    }
}

fn rod(r: &RodConfig) -> Object {
    let rotation = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), r.yaw_rad);
    let axis = rotation * Vector3::x();
    let root = r.free_end_in_base_m - axis * r.length_m;
    let pose = Isometry3::from_parts(Translation3::from(root), rotation);
    let r_o = 0.5 * r.diameter_m;
    let r_i = r_o - r.wall_m;
    let mass_kg = r.density_kg_m3 * std::f64::consts::PI * (r_o * r_o - r_i * r_i) * r.length_m;
    let mass = MassProperties {
        mass_kg,
        com_in_object_m: Vector3::new(0.5 * r.length_m, 0.0, 0.0),
        inertia_kg_m2: cylinder_inertia(mass_kg, r_o * r_o + r_i * r_i, r.length_m),
    };
    // Cantilever stiffness at the free end 3EI/L³ from a root rotational spring 3EI/L;
    // torsion GJ/L; the sensor's flexure in translation.
    let second_moment = std::f64::consts::FRAC_PI_4 * (r_o.powi(4) - r_i.powi(4));
    let bending = 3.0 * r.youngs_modulus_pa * second_moment / r.length_m;
    let torsion = r.shear_modulus_pa * 2.0 * second_moment / r.length_m;
    let i_root = mass_kg * r.length_m * r.length_m / 3.0;
    let i_axial = mass.inertia_kg_m2[(0, 0)];
    let zeta = r.damping_ratio;
    let critical = |k: f64, m: f64| 2.0 * (k * m).sqrt();
    let frame = rotation.to_rotation_matrix();
    let in_base =
        |d: Vector3<f64>| frame.matrix() * Matrix3::from_diagonal(&d) * frame.matrix().transpose();
    let anchor = Anchor {
        point_in_object_m: Vector3::zeros(),
        target_point_in_base_m: root,
        target_velocity_m_s: Vector3::zeros(),
        target_rotation: rotation,
        target_angular_velocity_rad_s: Vector3::zeros(),
        stiffness_n_m: Matrix3::identity() * r.sensor_stiffness_n_m,
        damping_n_s_m: Matrix3::identity() * (zeta * critical(r.sensor_stiffness_n_m, mass_kg)),
        rotational_stiffness_n_m_rad: in_base(Vector3::new(torsion, bending, bending)),
        rotational_damping_n_m_s_rad: in_base(Vector3::new(
            zeta * critical(torsion, i_axial),
            zeta * critical(bending, i_root),
            zeta * critical(bending, i_root),
        )),
        weight_support: 1.0,
    };
    Object {
        body: Body::at_rest(pose, mass),
        initial_pose: pose,
        // The tube's end is flat; its core stops a radius short so that the rounded
        // end reaches exactly the free end.
        shape: ObjectShape::round(0.0, r.length_m - r_o, r_o),
        friction_coefficient: r.friction_coefficient,
        holder: Holder::Mount {
            anchor,
            instrumented: r.instrumented,
        },
        grasp_point_in_object_m: Point3::new(r.length_m, 0.0, 0.0),
        edge_in_object_m: [Point3::origin(), Point3::new(r.length_m, 0.0, 0.0)],
        occluder: None,
    }
}

fn plate(p: &PlateConfig) -> Object {
    let rotation = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), p.angle_rad);
    let pose = Isometry3::from_parts(Translation3::from(p.handle_centre_in_base_m), rotation);
    let s = p.handle_size_m;
    let mass = MassProperties {
        mass_kg: p.mass_kg,
        com_in_object_m: Vector3::zeros(),
        inertia_kg_m2: box_inertia(p.mass_kg, &s),
    };
    let upright_centre = Vector3::new(-0.5 * (s.x + p.upright_size_m.x), 0.0, 0.0);
    Object {
        body: Body::at_rest(pose, mass),
        initial_pose: pose,
        shape: ObjectShape::block(&s, &Vector3::zeros()),
        friction_coefficient: p.friction_coefficient,
        holder: Holder::Fixed,
        grasp_point_in_object_m: Point3::origin(),
        edge_in_object_m: [
            Point3::new(-0.5 * s.x, 0.0, 0.5 * s.z),
            Point3::new(0.5 * s.x, 0.0, 0.5 * s.z),
        ],
        occluder: Some((
            p.upright_size_m * 0.5,
            Isometry3::from_parts(
                Translation3::from(upright_centre),
                UnitQuaternion::identity(),
            ),
        )),
    }
}

fn pen(p: &PenConfig, seed: u64) -> Object {
    let r = 0.5 * p.diameter_m;
    let half = 0.5 * p.length_m;
    let pose = p.human.presented_pose_in_base;
    let mass = MassProperties {
        mass_kg: p.mass_kg,
        com_in_object_m: Vector3::zeros(),
        inertia_kg_m2: cylinder_inertia(p.mass_kg, r * r, p.length_m),
    };
    Object {
        body: Body::at_rest(pose, mass),
        initial_pose: pose,
        shape: ObjectShape::round(-(half - r), half - r, r),
        friction_coefficient: p.friction_coefficient,
        holder: Holder::Hand(Human::new(&p.human, seed)),
        grasp_point_in_object_m: Point3::origin(),
        edge_in_object_m: [Point3::new(-half, 0.0, 0.0), Point3::new(half, 0.0, 0.0)],
        occluder: None,
    }
}

fn floppy(f: &FloppyConfig, seed: u64) -> Object {
    let s = f.size_m;
    let pose = f.human.presented_pose_in_base;
    let centre = Vector3::new(0.0, -0.5 * s.y, 0.0);
    let mass = MassProperties {
        mass_kg: f.mass_kg,
        com_in_object_m: centre,
        inertia_kg_m2: box_inertia(f.mass_kg, &s),
    };
    Object {
        body: Body::at_rest(pose, mass),
        initial_pose: pose,
        shape: ObjectShape::block(&s, &centre),
        friction_coefficient: f.friction_coefficient,
        holder: Holder::Hand(Human::new(&f.human, seed)),
        grasp_point_in_object_m: Point3::origin(),
        edge_in_object_m: [
            Point3::new(-0.5 * s.x, 0.0, 0.0),
            Point3::new(0.5 * s.x, 0.0, 0.0),
        ],
        occluder: None,
    }
}
