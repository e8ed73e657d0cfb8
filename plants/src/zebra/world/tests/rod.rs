//! The rod on its force/torque sensor: what the fingertips apply is what the sensor
//! reads, and it reads nothing untouched.

use nalgebra::Vector3;

use super::{DT_S, run, tips_at, tips_away, tool, world};
use crate::zebra::world::{ObjectConfig, RodConfig};

fn rod_world() -> crate::zebra::world::ZebraWorld {
    world(ObjectConfig::Rod(RodConfig::default()))
}

/// The tool 10 mm in from the rod's free end, jaws across it (base y), fingertips
/// vertical; shifted by `offset_y_m` along the jaw axis.
fn rod_tool(offset_y_m: f64) -> nalgebra::Isometry3<f64> {
    let end = RodConfig::default().free_end_in_base_m;
    tool(end + Vector3::new(-0.01, offset_y_m, 0.0), Vector3::y())
}

#[test]
fn untouched_the_sensor_reads_zero_and_the_rod_stays_put() {
    let mut w = rod_world();
    let start = w.object_pose().unwrap();
    let mut t = 0;
    run(&mut w, &mut t, 2000, &tips_away());
    let mut truth = deft_framework::GroundTruth::default();
    w.truth(&mut truth);
    let m = truth.mount_wrench.unwrap();
    assert!(m.force_n.norm() < 1e-9, "{:?}", m.force_n);
    assert!(m.torque_nm.norm() < 1e-9, "{:?}", m.torque_nm);
    let moved = (w.object_pose().unwrap().translation.vector - start.translation.vector).norm();
    assert!(moved < 1e-9, "moved {moved} m");
    assert_eq!(truth.force_on_object_n, Vector3::zeros());
    // The mount holds the tube's weight (11.4 g), and only that.
    assert!((truth.environment_force_n.z - 0.01145 * 9.81).abs() < 2e-4);
}

#[test]
fn what_the_fingertips_apply_the_sensor_reads() {
    let mut w = rod_world();
    // Jaws 9.3 mm apart on a 10 mm tube, shifted 0.15 mm: 0.5 and 0.2 mm of squeeze.
    let tips = tips_at(&rod_tool(-0.00015), 0.0093);
    let mut t = 0;
    let loads = run(&mut w, &mut t, 2000, &tips);
    let mut truth = deft_framework::GroundTruth::default();
    w.truth(&mut truth);
    let m = truth.mount_wrench.unwrap();
    let f = truth.force_on_object_n;
    // 3000 N/m × 0.3 mm of difference, less what the tube gives: it is a cantilever of
    // 3EI/L at its root, k = 3EI/(L·ℓ²) at ℓ = 0.14 m from it, and both skins in series
    // with it as it moves towards the softer side.
    let r = RodConfig::default();
    let second_moment = std::f64::consts::FRAC_PI_4 * (0.005f64.powi(4) - 0.004f64.powi(4));
    let k_rod = 3.0 * r.youngs_modulus_pa * second_moment / r.length_m / 0.14f64.powi(2);
    let k_skin = 3000.0;
    let expected = k_skin * 0.0003 / (1.0 + 2.0 * k_skin / k_rod);
    assert!(
        (f.y.abs() - expected).abs() < 0.01 * expected,
        "{f:?} vs {expected}"
    );
    assert!(
        (m.force_n - f).norm() < 1e-3 * f.norm(),
        "{:?} vs {f:?}",
        m.force_n
    );
    // The torque about the sensor (the tube's origin) matches too: the force × 0.14 m.
    let tau = truth.torque_on_object_nm;
    assert!((tau.z.abs() - expected * 0.14).abs() < 1e-3, "{tau:?}");
    assert!(
        (m.torque_nm - tau).norm() < 1e-3 * tau.norm(),
        "{:?} vs {tau:?}",
        m.torque_nm
    );
    // Newton's third law at the fingertips, and the normal forces the squeeze gives.
    let on_tips = loads[0].force_on_tip_n + loads[1].force_on_tip_n;
    assert!((on_tips + f).norm() < 1e-9);
    let n = truth.contact_force_n;
    let x = expected / k_rod;
    assert!((n[0] - k_skin * (0.0005 - x)).abs() < 0.02, "{n:?}");
    assert!((n[1] - k_skin * (0.0002 + x)).abs() < 0.02, "{n:?}");
    // A stiff cantilever: under a newton the free end moves tens of micrometres.
    let end = w.features().grasp_point.unwrap();
    let moved = (end.coords - RodConfig::default().free_end_in_base_m).norm();
    assert!(moved > 1e-5 && moved < 1e-4, "moved {moved} m");
    assert!(
        (moved * 0.14 / 0.15 - x).abs() < 0.02 * x,
        "moved {moved} m, expected {x} at the grasp"
    );
    let _ = DT_S;
}

#[test]
fn a_crossing_rod_is_a_point_contact_with_its_radius_across() {
    let mut w = rod_world();
    let tips = tips_at(&rod_tool(0.0), 0.0095);
    let mut t = 0;
    let loads = run(&mut w, &mut t, 200, &tips);
    let c = loads[0].contact.unwrap();
    match c.shape {
        crate::sensors::tactile::ContactShape::Point {
            radius_arc_m,
            radius_axial_m,
        } => {
            assert!((radius_axial_m - 0.005).abs() < 1e-6);
            assert!(radius_arc_m >= 0.5);
        }
        other => panic!("{other:?}"),
    }
    assert!(c.angle_rad.abs() < 1e-6 && c.axial_m.abs() < 1e-6);
}
