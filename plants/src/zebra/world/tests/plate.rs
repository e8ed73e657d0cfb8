//! The fixed plate: the contact angle on a turned handle (what `Reorient` reads,
//! φ = α/ρ) and the friction cone of the skin on its flat face.

use nalgebra::{Isometry3, Translation3, Vector3};

use super::{DT_S, fingertip, still, tips_away, tool, world};
use crate::sensors::tactile::ContactShape;
use crate::zebra::interface::FingertipPose;
use crate::zebra::world::config::FINGERTIP_RADIUS_M;
use crate::zebra::world::{ObjectConfig, PlateConfig};

fn plate(angle_rad: f64, mu: f64) -> crate::zebra::world::ZebraWorld {
    world(ObjectConfig::Plate(PlateConfig {
        angle_rad,
        friction_coefficient: mu,
        ..PlateConfig::default()
    }))
}

/// Finger 0 of a tool with its jaw along base y, pressing `depth_m` into the handle's
/// +y face (turned by `angle_rad`) at its middle; finger 1 away.
fn pressing(angle_rad: f64, depth_m: f64) -> [FingertipPose; 2] {
    let c = PlateConfig::default();
    let normal = Vector3::new(-angle_rad.sin(), angle_rad.cos(), 0.0);
    let centre = c.handle_centre_in_base_m
        + normal * (0.5 * c.handle_size_m.y + FINGERTIP_RADIUS_M - depth_m);
    let frame = fingertip(&tool(Vector3::zeros(), Vector3::y()), 0, 0.0);
    let tip = Isometry3::from_parts(Translation3::from(centre), frame.rotation);
    [still(tip), tips_away()[1]]
}

#[test]
fn a_face_turned_by_phi_is_touched_at_theta_phi_so_the_centroid_moves_rho_phi() {
    // 0° and 10° (Fig 4.4), and an angle off any grid.
    for angle_deg in [0.0f64, 10.0, 7.31, -3.7] {
        let phi = angle_deg.to_radians();
        let mut w = plate(phi, 1.0);
        let loads = w.step(0, DT_S, &pressing(phi, 0.0005));
        let c = loads[0].contact.expect("in contact");
        assert!(
            (c.angle_rad - phi).abs() < 1e-9,
            "{angle_deg}°: θ = {}",
            c.angle_rad
        );
        let mut truth = deft_framework::GroundTruth::default();
        w.truth(&mut truth);
        let p = truth.contact_point[0].unwrap();
        let arc_m = p.angle_rad * p.surface_radius_m;
        assert!((arc_m - FINGERTIP_RADIUS_M * phi).abs() < 1e-9);
        // φ = α/ρ recovers the plate's angle.
        assert!((arc_m / FINGERTIP_RADIUS_M - phi).abs() < 1e-9);
        // A flat face along the whole fingertip: a line contact 25 mm long, 1.5 N.
        assert_eq!(c.shape, ContactShape::flat(0.025));
        assert!(
            (c.normal_force_n - 1.5).abs() < 1e-6,
            "{}",
            c.normal_force_n
        );
        assert!(c.axial_m.abs() < 1e-9);
        // The plate's support takes the load (and its weight).
        let env = truth.environment_force_n;
        assert!((env + truth.force_on_object_n - Vector3::z() * 2.0 * 9.81).norm() < 1e-9);
    }
}

#[test]
fn a_fingertip_tilted_out_of_the_plane_loads_one_end_of_the_line() {
    let mut w = plate(0.0, 1.0);
    let mut tips = pressing(0.0, 0.0003);
    // Tilt the fingertip 0.04 rad about base x (its arc direction): its top leans
    // into the face.
    let tilt = nalgebra::UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.04);
    tips[0].tip_in_base.rotation = tilt * tips[0].tip_in_base.rotation;
    let c = w.step(0, DT_S, &tips)[0].contact.unwrap();
    // Depth along the axis z: 0.3 mm − R(1 − cos 0.04) + z·sin 0.04, zero at z = −7.0 mm:
    // loaded from there to the top (12.5 mm), a triangle whose centroid is 2/3 along.
    let zero_m = -(0.0003 - FINGERTIP_RADIUS_M * (1.0 - 0.04f64.cos())) / 0.04f64.sin();
    let ContactShape::Line { length_m, .. } = c.shape else {
        panic!("{:?}", c.shape)
    };
    assert!((length_m - (0.0125 - zero_m)).abs() < 1e-9, "{length_m}");
    let centroid_m = zero_m + 2.0 / 3.0 * (0.0125 - zero_m);
    assert!(
        (c.axial_m - centroid_m).abs() < 1e-9,
        "centroid at {} m",
        c.axial_m
    );
    assert!(c.angle_rad.abs() < 1e-9);
}

#[test]
fn friction_sticks_below_mu_n_and_slips_at_it() {
    for mu in [1.0, 0.5, 0.0] {
        let mut w = plate(0.0, mu);
        let start = pressing(0.0, 0.0005);
        // Drag along the handle (the fingertip's arc direction, base +x) at 1 mm/s.
        let v = Vector3::new(0.001, 0.0, 0.0);
        let mut stuck_at_02 = None;
        let mut slip_at_1 = None;
        for k in 0..2400 {
            let t = k as f64 * DT_S;
            let mut tips = start;
            tips[0].tip_in_base.translation.vector += v * t;
            tips[0].linear_velocity_m_s = v;
            let c = w.step((t * 1e9) as u64, DT_S, &tips)[0].contact.unwrap();
            let shear = c.shear_arc_n.hypot(c.shear_axial_n);
            assert!(
                shear <= mu * c.normal_force_n * (1.0 + 1e-9) + 1e-12,
                "outside the cone"
            );
            if k == 400 {
                stuck_at_02 = Some(c);
            }
            if k == 2000 {
                slip_at_1 = Some(c);
            }
        }
        let (stuck, slip) = (stuck_at_02.unwrap(), slip_at_1.unwrap());
        if mu > 0.0 {
            // 0.2 mm dragged: the shear spring (3000 N/m) holds 0.6 N against the motion.
            assert!(!stuck.slipping);
            assert!(
                (stuck.shear_arc_n + 0.6).abs() < 0.02,
                "{}",
                stuck.shear_arc_n
            );
            // 1 mm dragged, past μN/k_t: sliding at the cap.
            assert!(slip.slipping);
            assert!((slip.shear_arc_n + mu * slip.normal_force_n).abs() < 1e-9);
        } else {
            assert!(stuck.shear_arc_n.abs() < 1e-12 && slip.shear_arc_n.abs() < 1e-12);
        }
    }
}
