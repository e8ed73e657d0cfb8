//! Physics tests of the fingers: kinematics, friction, amplifiers, the stiffness servo,
//! the object stiffness controller and the sampled-data stability limit.

use nalgebra::{Matrix4, Vector2, Vector3, Vector4};

use deft_framework::{Axis, AxisVector, Command, ControlMode, GraspModel, Nanos, ObjectStiffness};

use super::drive::{Drive, JointParameters};
use super::linkage::{Linkage, Unreachable};
use super::object_stiffness::{ObjectStiffnessServo, contact_direction, grasp_matrix};
use super::*;
use crate::hand::tip::{TipLoad, TipState};

const DT_S: f64 = 2e-4;
const DT_NS: Nanos = 200_000;

fn home_tips() -> [Vector2<f64>; 2] {
    let config = HandConfig::default();
    [0, 1].map(|i| {
        Linkage::new(&config.linkage, i).tip_centre_in_base_m(config.linkage.home_joint_angles_rad)
    })
}

fn velocity_command() -> Command {
    Command {
        velocity: AxisVector::zeros(),
        mode: ControlMode::Velocity,
    }
}

fn load(force_n: Vector2<f64>) -> TipLoad {
    TipLoad {
        force_on_tip_n: force_n,
        contact: None,
    }
}

/// Runs `hand` for `steps` physics steps from `t_ns`, with finger 0 loaded by
/// `force(t_s)`; returns the time after.
fn run(
    hand: &mut Hand,
    t_ns: Nanos,
    steps: u64,
    command: &Command,
    mut force: impl FnMut(f64) -> Vector2<f64>,
) -> Nanos {
    let mut t = t_ns;
    for _ in 0..steps {
        let f = force(t as f64 * 1e-9);
        hand.step(t, DT_S, command, &[load(f), load(Vector2::zeros())]);
        t += DT_NS;
    }
    t
}

#[test]
fn forward_and_inverse_kinematics_round_trip_and_mirror() {
    let config = HandConfig::default();
    let fingers = [
        Linkage::new(&config.linkage, 0),
        Linkage::new(&config.linkage, 1),
    ];
    let tips = home_tips();
    // Home: 113 mm above the motor axes, 50 mm apart, mirror images.
    assert!((tips[0].x - 0.08 * 2f64.sqrt()).abs() < 1e-12);
    assert!((tips[0].y - 0.025).abs() < 1e-12 && (tips[1].y + 0.025).abs() < 1e-12);
    for (i, f) in fingers.iter().enumerate() {
        for target in [
            Vector2::new(0.10, 0.01),
            Vector2::new(0.12, -0.02),
            Vector2::new(0.07, 0.03),
            Vector2::new(0.14, 0.0),
        ] {
            let target = Vector2::new(target.x, if i == 0 { target.y } else { -target.y });
            let q = f.inverse(target).expect("reachable");
            assert!(
                (f.tip_centre_in_base_m(q) - target).norm() < 1e-12,
                "finger {i}"
            );
            let elbow = q.x - q.y;
            assert!(elbow > 0.0 && elbow < std::f64::consts::PI);
        }
    }
    // The same joint angles put the fingers at mirror images.
    let q = Vector2::new(1.0, -0.3);
    let (p0, p1) = (
        fingers[0].tip_centre_in_base_m(q),
        fingers[1].tip_centre_in_base_m(q),
    );
    assert!((p0.x - p1.x).abs() < 1e-15 && (p0.y + p1.y).abs() < 1e-15);
    // Out of reach: beyond the stretched finger, at the motor axis, NaN.
    let axis = config.linkage.motor_axis_in_base_m;
    assert_eq!(
        fingers[0].inverse(axis + Vector2::new(0.159, 0.0)),
        Err(Unreachable::TooFar)
    );
    assert_eq!(
        fingers[0].inverse(axis + Vector2::new(0.01, 0.0)),
        Err(Unreachable::TooClose)
    );
    assert_eq!(
        fingers[0].inverse(Vector2::new(f64::NAN, 0.0)),
        Err(Unreachable::NotFinite)
    );
    let mut hand = Hand::new(&config, [0.002; 2]);
    let err = hand
        .reset([tips[0], Vector2::new(0.3, 0.0)], 1)
        .unwrap_err();
    assert_eq!(err.field, "tip_centres_m[1]");
}

#[test]
fn jacobian_matches_finite_differences() {
    let config = HandConfig::default();
    for i in 0..2 {
        let f = Linkage::new(&config.linkage, i);
        for q in [
            Vector2::new(0.785, -0.785),
            Vector2::new(1.3, 0.2),
            Vector2::new(2.0, -1.0),
        ] {
            let j = f.jacobian_in_base(q);
            let h = 1e-6;
            for k in 0..2 {
                let mut dq = Vector2::zeros();
                dq[k] = h;
                let fd =
                    (f.tip_centre_in_base_m(q + dq) - f.tip_centre_in_base_m(q - dq)) / (2.0 * h);
                assert!((fd - j.column(k)).norm() < 1e-9, "finger {i} column {k}");
            }
            // J̇q̇ by differentiating J·q̇ along the motion.
            let qd = Vector2::new(0.7, -1.9);
            let fd = (f.jacobian_in_finger(q + qd * h) - f.jacobian_in_finger(q - qd * h)) * qd
                / (2.0 * h);
            assert!((fd - f.centripetal_in_finger_m_s2(q, qd)).norm() < 1e-8);
        }
    }
}

fn unpowered_finger(friction_n: f64) -> (Linkage, JointParameters, Drive) {
    let mut config = HandConfig::default();
    config.drive.coulomb_friction_at_tip_n = friction_n;
    let linkage = Linkage::new(&config.linkage, 0);
    let home = config.linkage.home_joint_angles_rad;
    (
        linkage,
        JointParameters::new(&config.drive, &linkage, home),
        Drive::at_rest(home),
    )
}

#[test]
fn friction_dead_band_holds_below_the_coulomb_level_and_yields_above() {
    for friction_n in [0.1, 0.8] {
        for direction in [Vector2::x(), -Vector2::x(), Vector2::y(), -Vector2::y()] {
            let (linkage, joints, mut drive) = unpowered_finger(friction_n);
            let start = linkage.tip_centre_in_base_m(drive.q_rad);
            // One second at 0.98 × the Coulomb level: not a nanometre of creep.
            for _ in 0..5000 {
                drive.step(&linkage, &joints, direction * 0.98 * friction_n, DT_S);
            }
            assert_eq!(linkage.tip_centre_in_base_m(drive.q_rad), start);
            assert_eq!(drive.qd_rad_s, Vector2::zeros());
            // At 1.05 × it the tip accelerates along the force (net 5 % of friction).
            for _ in 0..5000 {
                drive.step(&linkage, &joints, direction * 1.05 * friction_n, DT_S);
            }
            let moved = linkage.tip_centre_in_base_m(drive.q_rad) - start;
            assert!(
                moved.dot(&direction) > 1e-3,
                "{friction_n} N {direction:?}: {moved:?}"
            );
            // Released, it comes to rest and stays exactly there (no chatter).
            for _ in 0..5000 {
                drive.step(&linkage, &joints, Vector2::zeros(), DT_S);
            }
            let rest = drive.q_rad;
            for _ in 0..1000 {
                drive.step(&linkage, &joints, Vector2::zeros(), DT_S);
            }
            assert_eq!(drive.q_rad, rest);
        }
    }
}

#[test]
fn amplifiers_saturate_at_the_peak_force_and_quantise_at_0_0017_n() {
    let config = HandConfig::default();
    let mut hand = Hand::new(&config, [0.002; 2]);
    hand.reset(home_tips(), 1).unwrap();
    let finger = hand.finger(0);
    let resolution_n: f64 = 3.5 / 2048.0;
    assert!((resolution_n - 0.0017).abs() < 1e-5);
    let reading = super::sensing::JointReading {
        q_rad: finger.drive.q_rad,
        qd_rad_s: Vector2::zeros(),
    };
    let mut finger = finger.clone();
    let mut delivered = |f: Vector2<f64>| {
        finger.command_tip_force(&reading, f);
        finger.motor_tip_force_n()
    };
    // Along base x and y the peak is 3.5 N (one count short of full scale on one joint).
    for dir in [Vector2::x(), -Vector2::x(), Vector2::y(), -Vector2::y()] {
        let f = delivered(dir * 10.0);
        assert!(
            (f.dot(&dir) - 3.5).abs() < 1.01 * resolution_n,
            "{dir:?}: {f:?}"
        );
        assert!((f - dir * f.dot(&dir)).norm() < resolution_n);
    }
    // Small forces along x come out in steps of 3.5 N / 2048.
    for request in [0.0004, 0.0009, 0.0100, 0.2503, -0.777] {
        let f = delivered(Vector2::new(request, 0.0));
        let steps = f.x / resolution_n;
        assert!((steps - steps.round()).abs() < 1e-9, "{request}: {f:?}");
        assert!((f.x - request).abs() <= 0.5 * resolution_n + 1e-12);
    }
    assert_eq!(delivered(Vector2::new(0.0008, 0.0)).x, 0.0);
    assert!(
        delivered(Vector2::new(f64::NAN, 1.0))
            .iter()
            .all(|v| v.is_finite())
    );
}

/// (force, displacement) samples, N and m.
type Branch = Vec<(f64, f64)>;

/// Quasi-static probe of finger 0 along base x under the default tip stiffness hold:
/// a force ramp 0 → +1 → −1 → 0 N at 0.25 N/s, sampling (force, displacement) after
/// each 10 ms. Returns the up branch (0.3 → 1 N) and the down branch (1 → −1 N).
fn probe_stiffness(friction_n: f64) -> (Branch, Branch) {
    let mut config = HandConfig::default();
    config.drive.coulomb_friction_at_tip_n = friction_n;
    let mut hand = Hand::new(&config, [0.002; 2]);
    hand.reset(home_tips(), 3).unwrap();
    let command = velocity_command();
    let t = run(&mut hand, 0, 2500, &command, |_| Vector2::zeros());
    let x0 = hand.tips()[0].centre_m.x;
    let rate = 0.25;
    let force_at = |s: f64| {
        // Triangle 0 → 1 (4 s) → −1 (8 s) → 0 (4 s).
        if s < 4.0 {
            rate * s
        } else if s < 12.0 {
            1.0 - rate * (s - 4.0)
        } else {
            -1.0 + rate * (s - 12.0)
        }
    };
    let (mut up, mut down) = (Vec::new(), Vec::new());
    let t0 = t as f64 * 1e-9;
    let mut t = t;
    for k in 0..1600 {
        t = run(&mut hand, t, 50, &command, |s| {
            Vector2::new(force_at(s - t0), 0.0)
        });
        let s = (k + 1) as f64 * 0.01;
        let sample = (force_at(s), hand.tips()[0].centre_m.x - x0);
        if (0.3..4.0).contains(&s) && sample.0 >= 0.3 {
            up.push(sample);
        } else if (4.0..12.0).contains(&s) {
            down.push(sample);
        }
    }
    (up, down)
}

fn slope(points: &[(f64, f64)]) -> f64 {
    // Least squares force = k·x + c.
    let n = points.len() as f64;
    let (mx, mf) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (f, x)| (a + x / n, b + f / n));
    let (sxf, sxx) = points.iter().fold((0.0, 0.0), |(a, b), (f, x)| {
        (a + (x - mx) * (f - mf), b + (x - mx) * (x - mx))
    });
    sxf / sxx
}

#[test]
fn tip_stiffness_hold_gives_the_commanded_static_stiffness_with_hysteresis_of_twice_friction() {
    for friction_n in [0.1, 0.4] {
        let (up, down) = probe_stiffness(friction_n);
        // Past the dead band the loading branch is the servo's spring alone.
        let sliding: Vec<_> = up
            .iter()
            .filter(|p| p.0 > friction_n + 0.15)
            .copied()
            .collect();
        let k = slope(&sliding);
        assert!(
            (k / 300.0 - 1.0).abs() < 0.03,
            "{friction_n} N: static stiffness {k} N/m"
        );
        // Hysteresis: at the same position the loading branch needs 2·friction more force
        // than the unloading one (k·x = F ∓ friction while sliding). Half way out along
        // the loading branch, both branches slide.
        let unloading: Vec<_> = down
            .iter()
            .filter(|p| p.0 < 1.0 - 2.0 * friction_n - 0.05)
            .copied()
            .collect();
        let force_at = |branch: &[(f64, f64)], x: f64| {
            branch
                .iter()
                .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()))
                .map(|p| p.0)
                .unwrap()
        };
        let x_mid = 0.5 * sliding.last().unwrap().1;
        let width = force_at(&sliding, x_mid) - force_at(&unloading, x_mid);
        assert!(
            (width / (2.0 * friction_n) - 1.0).abs() < 0.1,
            "{friction_n} N: hysteresis width {width} N"
        );
        // Dead band: on reversal at 1 N the tip stays put until the force has fallen by
        // 2·friction.
        let x_top = down[0].1;
        let stuck_until = down
            .iter()
            .take_while(|p| (p.1 - x_top).abs() < 20e-6)
            .last()
            .unwrap()
            .0;
        let dead_band = 1.0 - stuck_until;
        assert!(
            (dead_band / (2.0 * friction_n) - 1.0).abs() < 0.15,
            "{friction_n} N: dead band {dead_band} N"
        );
        println!(
            "friction {friction_n} N: static stiffness {k:.1} N/m, hysteresis {width:.3} N, dead band {dead_band:.3} N"
        );
    }
}

fn object_params(model: GraspModel) -> ObjectStiffness {
    ObjectStiffness {
        stiffness: Vector3::new(200.0, 400.0, 0.5),
        damping: Vector3::new(2.0, 3.0, 0.005),
        centre_of_compliance_m: Vector2::new(0.01, 0.003),
        grasp_force_n: 1.5,
        object_weight_n: 0.3,
        grasp_model: model,
    }
}

/// Tips of radius `r` on a 20 mm block at yaw `yaw`, both tip centres level, in the
/// middle of the workspace.
fn tips_on_block(r: f64, yaw: f64) -> [TipState; 2] {
    // Tip centres level and (d + 2r)/cos ξ apart touch a block of width d at θ = ξ.
    let d = 0.02;
    let half = 0.5 * (d + 2.0 * r) / yaw.cos();
    [half, -half].map(|y| TipState {
        centre_m: Vector2::new(0.11, y),
        velocity_m_s: Vector2::zeros(),
    })
}

fn cross(a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

#[test]
fn object_stiffness_tip_forces_realise_the_wrench_and_grasp_force() {
    let r = 0.0157;
    let tips = tips_on_block(r, 0.1);
    let model = GraspModel {
        contact_angle_rad: [0.1, 0.1],
    };
    let params = object_params(model);
    let mut servo = ObjectStiffnessServo::default();
    servo.enter(&params, &tips, &[r, r]);
    // Ask for a displacement: 2 mm up, 1 mm along the jaw, 0.05 rad.
    servo.desired += Vector3::new(0.002, -0.001, 0.05);
    let mut command = velocity_command();
    command.mode = ControlMode::ObjectStiffness(params);
    let f = servo.tick(&params, &command, &tips, &[r, r], 0.002);
    let e = servo.estimate.unwrap();
    // The estimate: contacts on the block's faces, yaw 0.1, CC at its offset.
    for (i, tip) in tips.iter().enumerate() {
        let p = tip.centre_m + contact_direction(i, 0.1) * r;
        assert!((e.contact_m[i] - p).norm() < 1e-15);
    }
    assert!((e.pose.z - 0.1).abs() < 1e-12);
    let cc = Vector2::new(e.pose.x, e.pose.y);
    let k = params.stiffness;
    let expected = Vector3::new(k.x * 0.002 + 0.3, -k.y * 0.001, k.z * 0.05);
    let net = f[0] + f[1];
    assert!((net.x - expected.x).abs() < 1e-9 && (net.y - expected.y).abs() < 1e-9);
    let moment = cross(e.contact_m[0] - cc, f[0]) + cross(e.contact_m[1] - cc, f[1]);
    assert!((moment - expected.z).abs() < 1e-9);
    let line = (e.contact_m[0] - e.contact_m[1]).normalize();
    let squeeze = 0.5 * (f[1] - f[0]).dot(&line);
    assert!((squeeze - params.grasp_force_n).abs() < 1e-9);

    // Through the hand (ideal converter, no sensor noise): the tips deliver those forces.
    let mut config = HandConfig::default();
    config.drive.dac_bits = 0;
    config.sensing.tip_noise_peak_to_peak_m = 0.0;
    config.sensing.angle_resolution_rad = 0.0;
    config.sensing.tip_velocity_noise_sigma_m_s = 0.0;
    config.sensing.velocity_resolution_rad_s = 0.0;
    let mut hand = Hand::new(&config, [r, r]);
    hand.reset([tips[0].centre_m, tips[1].centre_m], 1).unwrap();
    let params = ObjectStiffness { ..params };
    command.mode = ControlMode::ObjectStiffness(params);
    // A zero-length step runs the servo without moving the joints, so the delivered
    // forces are read at the configuration the servo saw.
    hand.step(0, 0.0, &command, &[TipLoad::default(); 2]);
    let delivered = hand.commanded_tip_forces_n();
    let net = delivered[0] + delivered[1];
    // Entering the mode holds the current pose: only the weight and the squeeze remain.
    assert!((net - Vector2::new(0.3, 0.0)).norm() < 1e-9, "{net:?}");
    let e = hand.servo().object.estimate.unwrap();
    let cc = Vector2::new(e.pose.x, e.pose.y);
    let moment =
        cross(e.contact_m[0] - cc, delivered[0]) + cross(e.contact_m[1] - cc, delivered[1]);
    assert!(moment.abs() < 1e-9);
    let line = (e.contact_m[0] - e.contact_m[1]).normalize();
    assert!((0.5 * (delivered[1] - delivered[0]).dot(&line) - 1.5).abs() < 1e-9);
}

/// The stiffness error matrix of eq 5.15 in deft's form: the wrench the tips' forces
/// actually exert (about the true CC, base frame) per unit of the commanded one.
fn error_matrix(r: f64, yaw: f64) -> (Matrix4<f64>, Matrix4<f64>) {
    let tips = tips_on_block(r, yaw);
    let contacts = |angle: f64| {
        [
            tips[0].centre_m + contact_direction(0, angle) * r,
            tips[1].centre_m + contact_direction(1, angle) * r,
        ]
    };
    let (calc, actual) = (contacts(0.0), contacts(yaw));
    let mid = |p: [Vector2<f64>; 2]| 0.5 * (p[0] + p[1]);
    let g_cal = grasp_matrix(&calc, mid(calc));
    let g_act = grasp_matrix(&actual, mid(actual));
    (g_act * g_cal.try_inverse().unwrap(), g_cal)
}

#[test]
fn a_five_degree_grasp_model_error_couples_as_the_stiffness_error_matrix_predicts() {
    // The thesis's example: r_f = 1.5 cm, d = 2 cm, object at 5°, model ξ = φ = 0.
    let (r, yaw) = (0.015, 5f64.to_radians());
    let (e, _) = error_matrix(r, yaw);
    println!("E (deft order fx(up) fy(jaw) τ f_g, SI):\n{e}");
    // Forces survive; the squeeze, applied along the level line between the model's
    // contacts while the true contacts sit r·sin ξ above (finger 0) and below (finger 1)
    // their model places, becomes a moment of 2·r·sin ξ per newton: r_f·sin 5° = 0.131
    // N·cm per N at each contact, the thesis's E[2][0] magnitude. (The thesis puts it in
    // the jaw-force column, which needs a G that carries the jaw force through one finger;
    // the symmetric G used here splits it equally, so it lands in the squeeze column.)
    assert!(
        (e[(2, 3)] + 2.0 * r * yaw.sin()).abs() < 1e-6,
        "{}",
        e[(2, 3)]
    );
    assert!((r * yaw.sin() * 100.0 - 0.131).abs() < 0.001);
    assert!((e[(0, 0)] - 1.0).abs() < 1e-12 && (e[(1, 1)] - 1.0).abs() < 1e-12);

    // Closed loop on a fixed (rigid, clamped) object: the controller with the wrong model
    // exerts on the true object the wrench E predicts.
    let tips = tips_on_block(r, yaw);
    let params = object_params(GraspModel::default());
    let mut servo = ObjectStiffnessServo::default();
    servo.enter(&params, &tips, &[r, r]);
    servo.desired += Vector3::new(0.001, 0.002, 0.0);
    let mut command = velocity_command();
    command.mode = ControlMode::ObjectStiffness(params);
    let f = servo.tick(&params, &command, &tips, &[r, r], 0.002);
    let e_est = servo.estimate.unwrap();
    let asked = grasp_matrix(&e_est.contact_m, Vector2::new(e_est.pose.x, e_est.pose.y))
        * Vector4::new(f[0].x, f[0].y, f[1].x, f[1].y);
    // The truth: contacts at 5° on each tip, the CC at the same offset in the true frame.
    let actual = [
        tips[0].centre_m + contact_direction(0, yaw) * r,
        tips[1].centre_m + contact_direction(1, yaw) * r,
    ];
    let (s, c) = yaw.sin_cos();
    let cc_obj = params.centre_of_compliance_m;
    let cc_true = 0.5 * (actual[0] + actual[1])
        + Vector2::new(c * cc_obj.x - s * cc_obj.y, s * cc_obj.x + c * cc_obj.y);
    let exerted = grasp_matrix(&actual, cc_true) * Vector4::new(f[0].x, f[0].y, f[1].x, f[1].y);
    let (_, g_cal) = error_matrix(r, yaw);
    let g_act_cc = grasp_matrix(&actual, cc_true);
    let g_cal_cc = grasp_matrix(&e_est.contact_m, Vector2::new(e_est.pose.x, e_est.pose.y));
    let predicted = g_act_cc * g_cal_cc.try_inverse().unwrap() * asked;
    assert!((exerted - predicted).norm() < 1e-9);
    // The coupling is there: the true moment differs from the asked one by −2·r·sin ξ·f_g
    // (plus the CC offset's lever on the net force).
    let moment_error = exerted[2] - asked[2];
    assert!(
        moment_error.abs() > 0.5 * 2.0 * r * yaw.sin() * params.grasp_force_n,
        "{moment_error}"
    );
    let _ = g_cal;
}

/// Finger 0's largest distance from its set-point over the first 10 ms and over the
/// last quarter of `steps`, after its set-point jumps by a step that asks for 1 N
/// (at most 2 mm) under fingertip stiffness `k` (damping the default).
fn kicked_excursion(k: f64, steps: u64) -> (f64, f64) {
    kicked_excursion_with(HandConfig::default(), k, steps)
}

fn kicked_excursion_with(mut config: HandConfig, k: f64, steps: u64) -> (f64, f64) {
    config.servo.tip_stiffness.stiffness_n_m = Vector2::new(k, k);
    config.servo.tip_stiffness.max_set_point_lead_m = 1.0;
    let mut hand = Hand::new(&config, [0.002; 2]);
    hand.reset(home_tips(), 5).unwrap();
    let command = velocity_command();
    let mut t = run(&mut hand, 0, 10, &command, |_| Vector2::zeros());
    let kick_m = (1.0 / k).min(0.002);
    hand.servo_mut().velocity.set_point_m[0].x += kick_m;
    let set_point = hand.servo().velocity.set_point_m[0];
    let (mut peak_early, mut peak_late) = (0.0f64, 0.0f64);
    for n in 0..steps {
        t = run(&mut hand, t, 1, &command, |_| Vector2::zeros());
        let dx = (hand.tips()[0].centre_m - set_point).norm();
        if n < 50 {
            peak_early = peak_early.max(dx);
        }
        if n > steps * 3 / 4 {
            peak_late = peak_late.max(dx);
        }
    }
    (peak_early, peak_late)
}

#[test]
fn high_gain_at_500_hz_oscillates_and_grows_while_a_moderate_gain_settles() {
    // Moderate: ω·T = 0.13. The kick decays to the friction dead band (0.1 N / 300 N/m).
    let (early, late) = kicked_excursion(300.0, 5000);
    assert!(early > 1.5e-3 && late < 0.4e-3, "k = 300: {early} → {late}");
    // High: ω·T ≈ 1.5 (k = 30 000 N/m on 0.069 kg at 2 ms), where the sampled loop has
    // no stable damping: the oscillation grows until the amplifiers saturate.
    let (early, late) = kicked_excursion(30_000.0, 5000);
    assert!(late > 2.0 * early, "k = 30000: {early} → {late}");
    // Without joint friction the limit is where the sampled-data analysis puts it: the
    // ZOH-sampled mass under PD (m = 0.069 kg, B = 5 N·s/m, T = 2 ms) loses stability at
    // k ≈ 5250 N/m with an ideal velocity, somewhat lower with the 150 Hz amplifier's lag.
    let mut frictionless = HandConfig::default();
    frictionless.drive.coulomb_friction_at_tip_n = 0.0;
    frictionless.drive.viscous_friction_at_tip_n_s_m = 0.0;
    let (early, late) = kicked_excursion_with(frictionless, 4000.0, 10_000);
    assert!(
        late < 0.3 * early,
        "frictionless k = 4000: {early} → {late}"
    );
    let (early, late) = kicked_excursion_with(frictionless, 5500.0, 10_000);
    assert!(
        late > 10.0 * early,
        "frictionless k = 5500: {early} → {late}"
    );
}

#[test]
#[ignore = "prints the 500 Hz stability limit; run with --ignored --nocapture"]
fn print_stability_limit() {
    let mut frictionless = HandConfig::default();
    frictionless.drive.coulomb_friction_at_tip_n = 0.0;
    frictionless.drive.viscous_friction_at_tip_n_s_m = 0.0;
    for k in (3000..=9000).step_by(500) {
        let k = k as f64;
        let (early, late) = kicked_excursion(k, 10_000);
        let (_, late_free) = kicked_excursion_with(frictionless, k, 10_000);
        println!(
            "k = {k:>6} N/m (ω·T = {:.2}): kick {:.3} mm, late {:.4} mm; frictionless late {:.4} mm",
            (k / 0.0690625f64).sqrt() * 0.002,
            early * 1e3,
            late * 1e3,
            late_free * 1e3
        );
    }
}

#[test]
fn non_finite_inputs_do_not_panic_or_poison_the_state() {
    let mut hand = Hand::new(&HandConfig::default(), [0.002; 2]);
    hand.reset(home_tips(), 1).unwrap();
    let mut command = velocity_command();
    command.velocity[Axis::Vx.index()] = f64::NAN;
    let nan_load = load(Vector2::new(f64::NAN, f64::INFINITY));
    for k in 0..100 {
        hand.step(k * DT_NS, DT_S, &command, &[nan_load, nan_load]);
    }
    let mut params = object_params(GraspModel {
        contact_angle_rad: [f64::NAN, 0.0],
    });
    params.stiffness.x = f64::NAN;
    command.mode = ControlMode::ObjectStiffness(params);
    for k in 100..200 {
        hand.step(k * DT_NS, f64::NAN, &command, &[nan_load, nan_load]);
        hand.step(k * DT_NS, DT_S, &command, &[nan_load, nan_load]);
    }
    for tip in hand.tips() {
        assert!(
            tip.centre_m
                .iter()
                .chain(tip.velocity_m_s.iter())
                .all(|v| v.is_finite())
        );
    }
    assert!(
        hand.commanded_tip_forces_n()
            .iter()
            .all(|f| f.iter().all(|v| v.is_finite()))
    );
    let mut config = HandConfig::default();
    config.drive.tip_mass_kg = f64::NAN;
    assert_eq!(config.check().unwrap_err().field, "drive.tip_mass_kg");
    assert_eq!(HandConfig::default().check(), Ok(()));
    let _ = Hand::new(&config, [f64::NAN; 2]);
}

#[test]
fn the_velocity_servo_moves_the_tips_as_the_tool_frame_asks() {
    let mut hand = Hand::new(&HandConfig::default(), [0.002; 2]);
    let tips = home_tips();
    hand.reset(tips, 2).unwrap();
    let mut command = velocity_command();
    command.velocity[Axis::Vx.index()] = 0.01; // up
    command.velocity[Axis::Grip.index()] = -0.01; // close
    let _ = run(&mut hand, 0, 5000, &command, |_| Vector2::zeros());
    let now = hand.tips();
    // One second: up 10 mm, each tip 5 mm closer to the centre line (within the lag).
    for (i, sign) in [(0, 1.0), (1, -1.0)] {
        let moved = now[i].centre_m - tips[i];
        assert!((moved.x - 0.010).abs() < 5e-4, "{moved:?}");
        assert!((moved.y + sign * 0.005).abs() < 5e-4, "{moved:?}");
    }
    // A blocked tip pushes with a bounded force (anti-windup): 1.5 N at the defaults.
    let mut t = 5000 * DT_NS;
    let mut blocked = hand.clone();
    command.velocity = AxisVector::zeros();
    command.velocity[Axis::Grip.index()] = 0.02;
    let walls = [now[0].centre_m.y, now[1].centre_m.y];
    for _ in 0..10_000 {
        // Stiff walls just outside both tips: opening is blocked.
        let tips = blocked.tips();
        let f0 = Vector2::new(0.0, -2e4 * (tips[0].centre_m.y - walls[0]).max(0.0));
        let f1 = Vector2::new(0.0, 2e4 * (walls[1] - tips[1].centre_m.y).max(0.0));
        blocked.step(t, DT_S, &command, &[load(f0), load(f1)]);
        t += DT_NS;
    }
    let push = blocked.commanded_tip_forces_n();
    // K·lead = 1.5 N, less what friction holds back, and no more.
    // (The damping adds B·v_set = 5 N·s/m × 10 mm/s while the set-point is asked on.)
    assert!(push[0].y > 1.3 && push[0].y < 1.56, "push {push:?}");
    assert!(push[1].y < -1.3 && push[1].y > -1.56, "push {push:?}");
}

#[test]
fn object_stiffness_set_point_starts_at_the_estimate_and_moves_with_the_command() {
    let r = 0.0157;
    let tips = tips_on_block(r, 0.0);
    let mut hand = Hand::new(&HandConfig::default(), [r, r]);
    hand.reset([tips[0].centre_m, tips[1].centre_m], 4).unwrap();
    let mut command = velocity_command();
    command.mode = ControlMode::ObjectStiffness(object_params(GraspModel::default()));
    command.velocity[Axis::Vx.index()] = 0.01;
    command.velocity[Axis::Wz.index()] = 0.2;
    // Entering: the desired pose is the estimate at the first tick (then moved one tick).
    hand.step(0, 0.0, &command, &[TipLoad::default(); 2]);
    let servo = hand.servo().object;
    let first = servo.estimate.unwrap().pose;
    let moved = servo.desired - first;
    assert!(
        (moved - Vector3::new(0.01, 0.0, 0.2) * 0.002).norm() < 1e-12,
        "{moved:?}"
    );
    // Five more ticks (ten physics steps of 0.2 ms each per tick), base frame.
    let mut t = DT_NS;
    for _ in 0..50 {
        hand.step(t, 0.0, &command, &[TipLoad::default(); 2]);
        t += DT_NS;
    }
    let moved = hand.servo().object.desired - first;
    assert!(
        (moved - Vector3::new(0.01, 0.0, 0.2) * 0.012).norm() < 1e-12,
        "{moved:?}"
    );
}

#[test]
fn runs_repeat_bit_for_bit_for_a_seed_and_differ_between_seeds() {
    let trace = |seed: u64| {
        let mut hand = Hand::new(&HandConfig::default(), [0.002; 2]);
        hand.reset(home_tips(), seed).unwrap();
        let mut command = velocity_command();
        command.velocity[Axis::Vy.index()] = 0.01;
        run(&mut hand, 0, 2000, &command, |s| Vector2::new(0.2 * s, 0.0));
        (hand.tips(), hand.measured_tips())
    };
    assert_eq!(trace(7), trace(7));
    assert_ne!(trace(7).1, trace(8).1);
    // At rest, the measured tips scatter about the truth by the sensors' noise: 0.03 mm
    // peak to peak per axis (±3σ), plus the converter's 1.9 µm steps.
    let mut hand = Hand::new(&HandConfig::default(), [0.002; 2]);
    hand.reset(home_tips(), 9).unwrap();
    let (mut lo, mut hi, mut sum_sq, mut n) = (f64::MAX, f64::MIN, 0.0, 0.0);
    let command = velocity_command();
    let mut t = 0;
    for _ in 0..2000 {
        // One servo tick per call.
        t = run(&mut hand, t, 10, &command, |_| Vector2::zeros());
        let error = hand.measured_tips()[0].centre_m.y - hand.tips()[0].centre_m.y;
        (lo, hi, sum_sq, n) = (
            lo.min(error),
            hi.max(error),
            sum_sq + error * error,
            n + 1.0,
        );
    }
    let sigma = (sum_sq / n).sqrt();
    assert!((sigma / 5e-6 - 1.0).abs() < 0.15, "σ {sigma}");
    assert!(
        hi - lo > 0.025e-3 && hi - lo < 0.04e-3,
        "peak to peak {}",
        hi - lo
    );
}
