//! The world's physics tests: force balance on the rod's sensor, the friction cone,
//! the contact angle on a turned plate, the human hand's path and let-go, and the form.

use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};

use super::config::FINGERTIP_RADIUS_M;
use super::{ObjectConfig, WorldConfig, ZebraWorld};
use crate::zebra::interface::{FingertipPose, TipLoad};

mod form;
mod human;
mod plate;
mod rod;

/// The plant's physics step, s.
const DT_S: f64 = 0.0005;

/// A tool frame at `origin` with its x (the fingertips' axes) along base z and its jaw
/// axis (y) along `jaw` (horizontal, unit).
fn tool(origin: Vector3<f64>, jaw: Vector3<f64>) -> Isometry3<f64> {
    let x = Vector3::z();
    let z = x.cross(&jaw);
    let r = Rotation3::from_basis_unchecked(&[x, jaw, z]);
    Isometry3::from_parts(
        Translation3::from(origin),
        UnitQuaternion::from_rotation_matrix(&r),
    )
}

/// Fingertip `finger`'s frame for a tool whose contact surfaces are `opening_m` apart
/// (frames of `zebra/mod.rs`: finger 0 on tool +y, x towards the other finger, z = tool x).
fn fingertip(tool_in_base: &Isometry3<f64>, finger: usize, opening_m: f64) -> Isometry3<f64> {
    let side = if finger == 0 { 1.0 } else { -1.0 };
    let r = tool_in_base.rotation.to_rotation_matrix();
    let (tx, ty) = (r * Vector3::x(), r * Vector3::y());
    let x = -ty * side;
    let z = tx;
    let y = z.cross(&x);
    let rotation = Rotation3::from_basis_unchecked(&[x, y, z]);
    let origin =
        tool_in_base.translation.vector + ty * side * (0.5 * opening_m + FINGERTIP_RADIUS_M);
    Isometry3::from_parts(
        Translation3::from(origin),
        UnitQuaternion::from_rotation_matrix(&rotation),
    )
}

/// Both fingertips at rest for a tool and opening.
fn tips_at(tool_in_base: &Isometry3<f64>, opening_m: f64) -> [FingertipPose; 2] {
    [0, 1].map(|i| still(fingertip(tool_in_base, i, opening_m)))
}

fn still(pose: Isometry3<f64>) -> FingertipPose {
    FingertipPose {
        tip_in_base: pose,
        linear_velocity_m_s: Vector3::zeros(),
        angular_velocity_rad_s: Vector3::zeros(),
    }
}

/// Fingertips far from everything.
fn tips_away() -> [FingertipPose; 2] {
    let far = tool(Vector3::new(-1.0, -1.0, 1.0), Vector3::y());
    tips_at(&far, 0.08)
}

fn world(object: ObjectConfig) -> ZebraWorld {
    ZebraWorld::new(&WorldConfig {
        object: Some(object),
        ..WorldConfig::default()
    })
    .unwrap()
}

/// Steps `n` times from `*t_ns` with the given fingertips; returns the last loads.
fn run(
    world: &mut ZebraWorld,
    t_ns: &mut u64,
    n: usize,
    tips: &[FingertipPose; 2],
) -> [TipLoad; 2] {
    let mut loads = [TipLoad::default(); 2];
    for _ in 0..n {
        loads = world.step(*t_ns, DT_S, tips);
        *t_ns += (DT_S * 1e9) as u64;
    }
    loads
}

#[test]
fn an_empty_world_has_no_object_and_puts_no_load() {
    let mut w = ZebraWorld::new(&WorldConfig::default()).unwrap();
    let tips = tips_at(&tool(Vector3::zeros(), Vector3::y()), 0.0);
    let loads = w.step(0, DT_S, &tips);
    assert_eq!(loads, [TipLoad::default(); 2]);
    let mut truth = deft_framework::GroundTruth::default();
    w.truth(&mut truth);
    assert_eq!(truth.object_pose_in_base, None);
    assert_eq!(truth.mount_wrench, None);
    assert_eq!(w.features(), Default::default());
}

#[test]
fn bad_configs_are_rejected_at_their_field() {
    let mut c = WorldConfig::default();
    c.fingertip.normal_stiffness_n_m = -1.0;
    assert_eq!(
        ZebraWorld::new(&c).unwrap_err().field,
        "fingertip.normal_stiffness_n_m"
    );
    let rod = super::RodConfig {
        wall_m: 0.006,
        ..Default::default()
    };
    let c = WorldConfig {
        object: Some(ObjectConfig::Rod(rod)),
        ..WorldConfig::default()
    };
    assert_eq!(c.validate().unwrap_err().field, "object.wall_m");
    let mut pen = super::PenConfig::default();
    pen.human.presented_pose_in_base.translation.vector.x = f64::NAN;
    let c = WorldConfig {
        object: Some(ObjectConfig::Pen(pen)),
        ..WorldConfig::default()
    };
    assert_eq!(
        c.validate().unwrap_err().field,
        "object.human.presented_pose_in_base"
    );
}

#[test]
fn a_step_with_nonsense_input_puts_no_load_and_keeps_the_world() {
    let mut w = world(ObjectConfig::Rod(Default::default()));
    let before = w.object_pose();
    let mut tips = tips_away();
    tips[0].tip_in_base.translation.vector.x = f64::NAN;
    assert_eq!(w.step(0, DT_S, &tips), [TipLoad::default(); 2]);
    assert_eq!(w.step(0, f64::NAN, &tips_away()), [TipLoad::default(); 2]);
    assert_eq!(w.object_pose(), before);
}
