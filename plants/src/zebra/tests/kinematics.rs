//! Forward kinematics, the Jacobian against finite differences, damped least squares
//! near a singularity, joint limits and velocity limits.

use nalgebra::{Vector3, Vector6};

use crate::zebra::arm::{ArmConfig, ArmKinematics, JointVector, resolve_twist};

fn kinematics() -> (ArmConfig, ArmKinematics) {
    let config = ArmConfig::default();
    (config, ArmKinematics::new(&config))
}

#[test]
fn home_reaches_forward_with_the_tool_pointing_forward() {
    let (config, kin) = kinematics();
    let tool = kin.tool_in_base(&config.home_rad);
    let p = tool.translation.vector;
    // Shoulder 0.285 m up; upper arm 0.30 forward; forearm 0.1925 and wrist 0.045
    // down; flange 0.04 and tool 0.10 forward.
    assert!((p - Vector3::new(0.44, 0.0, 0.0475)).norm() < 1e-12, "{p}");
    let r = tool.rotation;
    assert!(
        (r * Vector3::z() - Vector3::x()).norm() < 1e-12,
        "approach forward"
    );
    assert!(
        (r * Vector3::y() - Vector3::y()).norm() < 1e-12,
        "jaws along base y"
    );
    assert!(
        (r * Vector3::x() + Vector3::z()).norm() < 1e-12,
        "cylinders vertical"
    );
}

/// The tool-frame twist per joint rate, by central differences of the forward
/// kinematics.
fn numeric_jacobian(kin: &ArmKinematics, q: &JointVector) -> nalgebra::Matrix6<f64> {
    let h = 1e-6;
    let tool = kin.tool_in_base(q);
    let to_tool = tool.rotation.inverse();
    let mut j = nalgebra::Matrix6::zeros();
    for i in 0..6 {
        let (mut plus, mut minus) = (*q, *q);
        plus[i] += h;
        minus[i] -= h;
        let (a, b) = (kin.tool_in_base(&plus), kin.tool_in_base(&minus));
        let linear = (a.translation.vector - b.translation.vector) / (2.0 * h);
        let angular = (a.rotation * b.rotation.inverse()).scaled_axis() / (2.0 * h);
        j.fixed_view_mut::<3, 1>(0, i)
            .copy_from(&(to_tool * linear));
        j.fixed_view_mut::<3, 1>(3, i)
            .copy_from(&(to_tool * angular));
    }
    j
}

#[test]
fn the_tool_jacobian_matches_finite_differences() {
    let (config, kin) = kinematics();
    let poses: [JointVector; 4] = [
        config.home_rad,
        [0.3, 1.2, -1.9, 0.4, -0.8, 0.7],
        [-1.0, 2.0, -0.5, -2.0, 1.1, -2.5],
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    ];
    for q in &poses {
        let analytic = kin.jacobian_in_tool(q);
        let numeric = numeric_jacobian(&kin, q);
        let error = (analytic - numeric).abs().max();
        assert!(error < 1e-7, "{q:?}: {error}\n{analytic}\n{numeric}");
    }
}

#[test]
fn away_from_singularities_the_resolution_is_exact() {
    let (config, kin) = kinematics();
    let q = config.home_rad;
    let j = kin.jacobian_in_tool(&q);
    let twist = Vector6::new(0.01, -0.02, 0.015, 0.1, -0.05, 0.08);
    let r = resolve_twist(&j, &q, &twist, &config);
    assert_eq!(r.damping, 0.0);
    assert_eq!(r.joints_at_limit, 0);
    assert!(r.smallest_singular_value > config.singular_threshold);
    let achieved = j * Vector6::from(r.rates_rad_s);
    assert!((achieved - twist).norm() < 1e-12, "{achieved}");
}

#[test]
fn damped_least_squares_stays_bounded_at_the_wrist_singularity() {
    let (config, kin) = kinematics();
    // Joint 5 at 0 lines up the axes of joints 4 and 6: the wrist is singular.
    let mut q = config.home_rad;
    q[4] = 1e-5;
    let j = kin.jacobian_in_tool(&q);
    // The lost direction: a turn about tool x (perpendicular to joint 5 and to the
    // aligned axes).
    let twist = Vector6::new(0.0, 0.0, 0.0, 0.1, 0.0, 0.0);
    let damped = resolve_twist(&j, &q, &twist, &config);
    assert!(damped.smallest_singular_value < 1e-3);
    assert!(damped.damping > 0.99 * config.max_damping);
    // The plain pseudo-inverse asks for enormous rates; the damped one for bounded
    // ones: at most |ẋ| / (2 λ_max) along the lost direction.
    let plain = j.pseudo_inverse(1e-12).unwrap() * twist;
    let rates = Vector6::from(damped.rates_rad_s);
    let bound = twist.norm() / (2.0 * config.max_damping) + 1.0;
    assert!(plain.amax() > 100.0, "pinv {plain}");
    assert!(rates.amax() <= bound, "{rates}");
    // With no damping allowed the rates blow up (then the velocity limit scales them).
    let undamped = ArmConfig {
        max_damping: 0.0,
        ..config
    };
    let r = resolve_twist(&j, &q, &twist, &undamped);
    assert!(r.speed_scale < 0.1, "{:?}", r);
}

#[test]
fn a_joint_at_its_limit_is_not_driven_further_and_is_reported() {
    let (config, kin) = kinematics();
    let mut q = config.home_rad;
    q[0] = config.joints[0].max_rad - 0.1f64.to_radians();
    let j = kin.jacobian_in_tool(&q);
    // Moving the tool along its jaw axis (base +y at home) turns joint 1 positively.
    let twist = Vector6::new(0.0, 0.02, 0.0, 0.0, 0.0, 0.0);
    let free = resolve_twist(&j, &config.home_rad, &twist, &config);
    assert!(free.rates_rad_s[0] > 0.0 && free.joints_at_limit == 0);
    let r = resolve_twist(&j, &q, &twist, &config);
    assert_eq!(r.joints_at_limit, 0b1);
    assert_eq!(r.rates_rad_s[0], 0.0);
    // The remaining joints still do what they can (joint 4 swings the hand sideways).
    assert!(
        r.rates_rad_s.iter().skip(1).any(|w| w.abs() > 1e-3),
        "{r:?}"
    );
    // Away from the limit, the opposite twist is not blocked.
    let back = resolve_twist(&j, &q, &(-twist), &config);
    assert_eq!(back.joints_at_limit, 0);
    assert!(back.rates_rad_s[0] < 0.0);
}

#[test]
fn velocity_limits_scale_the_whole_rate_vector() {
    let (config, kin) = kinematics();
    let q = config.home_rad;
    let j = kin.jacobian_in_tool(&q);
    let slow = Vector6::new(0.01, 0.004, -0.003, 0.02, 0.0, 0.01);
    let fast = slow * 1000.0;
    let a = resolve_twist(&j, &q, &slow, &config);
    let b = resolve_twist(&j, &q, &fast, &config);
    assert_eq!(a.speed_scale, 1.0);
    assert!(b.speed_scale < 1.0);
    let most = b
        .rates_rad_s
        .iter()
        .zip(&config.joints)
        .map(|(w, j)| w.abs() / j.max_speed_rad_s)
        .fold(0.0, f64::max);
    assert!((most - 1.0).abs() < 1e-12, "{most}");
    for i in 0..6 {
        let expected = a.rates_rad_s[i] * 1000.0 * b.speed_scale;
        assert!((b.rates_rad_s[i] - expected).abs() < 1e-9, "direction kept");
    }
}
