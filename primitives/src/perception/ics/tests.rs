//! ICS against eq 3.4, its error propagation against finite differences, and Fig 3.6.

use std::f64::consts::PI;

use deft_framework::PlanarWrench;

use super::*;

const R: f64 = FINGERTIP_RADIUS_M;

/// The wrench at the fingertip centre from a point contact at angle `theta` with a
/// force of magnitude `f` into the fingertip, inclined `beta` from the inward normal
/// towards +θ (eq 3.4: m = x·f_y − y·f_x).
fn contact_wrench(theta: f64, beta: f64, f: f64, r: f64) -> PlanarWrench {
    let (x, y) = (r * theta.cos(), r * theta.sin());
    let psi = theta + PI - beta; // direction of the force on the fingertip
    let (fx, fy) = (f * psi.cos(), f * psi.sin());
    PlanarWrench {
        fx_n: fx,
        fy_n: fy,
        m_nm: x * fy - y * fx,
    }
}

#[test]
fn exact_for_noise_free_wrenches() {
    let mut worst = 0.0f64;
    for ti in -60..=60 {
        let theta = (ti as f64).to_radians();
        for bi in -16..=16 {
            let beta = (bi as f64 * 5.0).to_radians(); // shear up to ±80°
            for f in [0.6, 3.0, 7.5] {
                let w = contact_wrench(theta, beta, f, R);
                // r·f < 0: the force points into the fingertip.
                assert!(theta.cos() * w.fx_n + theta.sin() * w.fy_n < 0.0);
                let c = ics_contact(&w, R, DEFAULT_MIN_FORCE_N).unwrap();
                worst = worst.max((c.theta_rad - theta).abs());
                assert!((c.arc_m - R * c.theta_rad).abs() < 1e-15);
                assert!((c.force_n - f).abs() < 1e-12);
                assert!((c.normal_force_n - f * beta.cos()).abs() < 1e-12);
                assert!((c.tangential_force_n - f * beta.sin()).abs() < 1e-12);
            }
        }
    }
    assert!(worst < 1e-12, "worst θ error {worst} rad");
}

#[test]
fn exact_all_round_the_fingertip() {
    // Not only the sensor's ±60°: the formula holds on the whole circle.
    for ti in -179..=180 {
        let theta = (ti as f64).to_radians();
        for beta in [-1.2, -0.3, 0.0, 0.7] {
            let c = ics_contact(&contact_wrench(theta, beta, 2.0, R), R, 0.0).unwrap();
            let err = (c.theta_rad - theta + PI).rem_euclid(2.0 * PI) - PI;
            assert!(err.abs() < 1e-12, "θ = {ti}°, β = {beta}: {}", c.theta_rad);
        }
    }
}

#[test]
fn eq_3_7_as_printed_holds_for_the_wrench_on_the_object() {
    let printed = |w: &PlanarWrench, r: f64| {
        let f = w.fx_n.hypot(w.fy_n);
        f64::atan2(w.fy_n, w.fx_n) - (w.m_nm / (f * r)).asin()
    };
    for ti in -6..=6 {
        let theta = (ti as f64 * 10.0).to_radians();
        let beta = 0.4;
        let w = contact_wrench(theta, beta, 3.0, R);
        // Literally, on the wrench on the fingertip: the far intersection, θ + π − 2β.
        let far = printed(&w, R) - (theta + PI - 2.0 * beta);
        assert!((far + PI).rem_euclid(2.0 * PI) - PI < 1e-12);
        // On the wrench on the object, (−f, −m): the contact.
        let on_object = PlanarWrench {
            fx_n: -w.fx_n,
            fy_n: -w.fy_n,
            m_nm: -w.m_nm,
        };
        assert!((printed(&on_object, R) - theta).abs() < 1e-12);
    }
}

#[test]
fn rejects_moments_the_fingertip_cannot_explain() {
    let f = 2.0;
    for ratio in [1.0, -1.0, 1.2, -5.0] {
        let w = PlanarWrench {
            fx_n: -f,
            fy_n: 0.0,
            m_nm: ratio * f * R,
        };
        match ics_contact(&w, R, 0.1) {
            Err(IcsError::MomentTooLarge { ratio: got }) => {
                assert!((got - ratio).abs() < 1e-12)
            }
            other => panic!("ratio {ratio}: {other:?}"),
        }
    }
    let nearly = PlanarWrench {
        fx_n: -f,
        fy_n: 0.0,
        m_nm: 0.999 * f * R,
    };
    assert!(ics_contact(&nearly, R, 0.1).is_ok());
    let nan = PlanarWrench {
        m_nm: f64::NAN,
        ..nearly
    };
    assert!(matches!(
        ics_contact(&nan, R, 0.1),
        Err(IcsError::MomentTooLarge { .. })
    ));
}

#[test]
fn below_the_force_threshold_gives_no_location() {
    let w = contact_wrench(0.1, 0.2, 0.3, R);
    assert!(matches!(
        ics_contact(&w, R, DEFAULT_MIN_FORCE_N),
        Err(IcsError::BelowThreshold { force_n, min_force_n })
            if (force_n - 0.3).abs() < 1e-12 && min_force_n == DEFAULT_MIN_FORCE_N
    ));
    assert!(Ics::default().locate(&w).is_err());
    assert!(ics_contact(&w, R, 0.29).is_ok());
    for zero in [
        PlanarWrench::default(),
        PlanarWrench {
            fx_n: f64::NAN,
            ..w
        },
    ] {
        assert!(matches!(
            ics_contact(&zero, R, 0.0),
            Err(IcsError::BelowThreshold { .. })
        ));
    }
    assert!(matches!(
        ics_contact(&w, 0.0, 0.0),
        Err(IcsError::InvalidRadius { .. })
    ));
    let text = ics_contact(&w, R, 0.5).unwrap_err().to_string();
    assert!(text.contains("threshold"), "{text}");
}

#[test]
fn inertial_force_of_the_fingertip_shifts_the_location_by_m_a_over_f() {
    // What the fingertip sensor reports when the tip accelerates: the contact wrench
    // plus −m_tip·a (the tip's centre of mass on the axis, so no moment). For a centred
    // contact pressed with f, a tangential acceleration a shifts the ICS location by
    // about r·m_tip·a/f: at a corner of Fig 3.10's square (130 cm/s²) with a 1 N grasp,
    // 0.7 mm.
    let (mass, f) = (0.035, 1.0);
    for a in [-1.3, -0.8, 0.8, 1.3] {
        let w = contact_wrench(0.0, 0.0, f, R);
        let sensed = PlanarWrench {
            fy_n: w.fy_n - mass * a,
            ..w
        };
        let c = ics_contact(&sensed, R, 0.5).unwrap();
        let exact = R * f64::atan2(mass * a, f);
        assert!((c.arc_m - exact).abs() < 1e-15, "{} vs {exact}", c.arc_m);
        let approx = R * mass * a / f;
        assert!((c.arc_m - approx).abs() < 0.01 * approx.abs());
    }
    let corner = ics_contact(
        &PlanarWrench {
            fy_n: -0.035 * 1.3,
            ..contact_wrench(0.0, 0.0, 1.0, R)
        },
        R,
        0.5,
    )
    .unwrap();
    assert!(
        (corner.arc_m - 0.714e-3).abs() < 0.005e-3,
        "{}",
        corner.arc_m
    );
}

/// ICS's θ as a plain function of its parameters, for finite differences.
fn theta_of(fx: f64, fy: f64, m: f64, r: f64) -> f64 {
    ics_contact(
        &PlanarWrench {
            fx_n: fx,
            fy_n: fy,
            m_nm: m,
        },
        r,
        0.0,
    )
    .unwrap()
    .theta_rad
}

#[test]
fn partials_match_finite_differences() {
    for (theta, beta, f) in [
        (0.0, 0.52, 2.0),
        (0.4, -0.3, 1.0),
        (-0.9, 0.8, 4.0),
        (1.0, 1.2, 0.7),
        (-0.2, -1.3, 3.0),
    ] {
        let w = contact_wrench(theta, beta, f, R);
        let p = [w.fx_n, w.fy_n, w.m_nm, R];
        let got = ics_partials(p[0], p[1], p[2], p[3]).unwrap();
        for k in 0..4 {
            let h = 1e-6 * p[k].abs().max(1e-3 * if k == 2 { R } else { 1.0 });
            let (mut hi, mut lo) = (p, p);
            hi[k] += h;
            lo[k] -= h;
            let fd = (theta_of(hi[0], hi[1], hi[2], hi[3]) - theta_of(lo[0], lo[1], lo[2], lo[3]))
                / (2.0 * h);
            assert!(
                (got[k] - fd).abs() <= 1e-6 * fd.abs().max(1.0),
                "θ {theta}, β {beta}, ∂θ/∂p{k}: {} vs {fd}",
                got[k]
            );
        }
        // The bound is the root sum of squares of those terms.
        let d = [0.01, 0.02, 1e-4, 1e-4];
        let rss = (0..4).map(|k| (got[k] * d[k]).powi(2)).sum::<f64>().sqrt();
        let bound = ics_error_bound(p[0], p[1], p[2], p[3], d[0], d[1], d[2], d[3]);
        assert!((bound - rss).abs() < 1e-15);
    }
    assert_eq!(ics_partials(-1.0, 0.0, 2.0 * R, R), None);
    assert_eq!(
        ics_error_bound(-1.0, 0.0, R, R, 0.1, 0.1, 0.1, 0.1),
        f64::INFINITY
    );
}

/// Eq 3.8 exactly as printed, in the thesis's convention (wrench on the object).
#[allow(clippy::too_many_arguments)]
fn eq_3_8_as_printed(
    fx: f64,
    fy: f64,
    m: f64,
    r: f64,
    dfx: f64,
    dfy: f64,
    dm: f64,
    dr: f64,
) -> f64 {
    let f = fx.hypot(fy);
    let s = m / (f * r);
    let q = (1.0 - s * s).sqrt();
    let t1 = m * fx * dfx / (r * f.powi(3) * q) - fy * dfy / (f * f);
    let t2 = m * fy * dfy / (r * f.powi(3) * q) + fx * dfy / (f * f);
    let t3 = dm * dm / (f * r * (f * r - m));
    let t4 = m * m * dr * dr / (f * f * r.powi(4) * (1.0 - s));
    (t1 * t1 + t2 * t2 + t3 + t4).sqrt()
}

#[test]
fn fig_3_6_twenty_percent_errors_are_a_few_millimetres() {
    // Contact at θ = 0 with the force at ψ = 30° (Fig 3.5b), 2 N, r = 15.7 mm; each
    // parameter off by 20 %.
    let (f, psi) = (2.0, 30f64.to_radians());
    // ψ is the angle of the force on the object (the thesis's sign): the force on the
    // fingertip is inclined −30° from the inward normal.
    let w = contact_wrench(0.0, -psi, f, R);
    let p = [w.fx_n, w.fy_n, w.m_nm, R];
    let d = p.map(|v| 0.2 * v.abs());
    let [a, b, c, e] = ics_partials(p[0], p[1], p[2], p[3]).unwrap();
    let per_parameter_mm = [a * d[0], b * d[1], c * d[2], e * d[3]].map(|t| (R * t).abs() * 1e3);
    // f_x alone moves nothing to first order at this point (scaling the force and the
    // moment together leaves the line of action); f_y, m and r each 1.81 mm.
    assert!(per_parameter_mm[0] < 1e-9, "{per_parameter_mm:?}");
    for mm in &per_parameter_mm[1..] {
        assert!((mm - 1.813).abs() < 0.001, "{per_parameter_mm:?}");
    }
    let total_rad = ics_error_bound(p[0], p[1], p[2], p[3], d[0], d[1], d[2], d[3]);
    assert!((total_rad - 0.2).abs() < 1e-9, "{total_rad}");
    assert!((R * total_rad * 1e3 - 15.7 * 0.2).abs() < 0.005); // 3.14 mm

    // The ±20 % changes themselves, through the exact formula: almost linear (Fig 3.6),
    // each within 1.5–2.5 mm.
    for k in 0..4 {
        for sign in [-1.0, 1.0] {
            let mut q = p;
            q[k] += sign * d[k];
            let mm = R * (theta_of(q[0], q[1], q[2], q[3]) - 0.0) * 1e3;
            if k == 0 {
                assert!(mm.abs() < 0.02, "f_x {sign}: {mm} mm");
            } else {
                assert!(mm.abs() > 1.4 && mm.abs() < 2.5, "p{k} {sign}: {mm} mm");
            }
        }
    }

    // The printed eq 3.8 (thesis sign: wrench on the object) says 3.67 mm here.
    let printed = eq_3_8_as_printed(-p[0], -p[1], -p[2], R, d[0], d[1], d[2], d[3]);
    assert!(
        (R * printed * 1e3 - 3.67).abs() < 0.01,
        "{}",
        R * printed * 1e3
    );
}

#[test]
fn printed_eq_3_8_disagrees_with_the_derivatives() {
    // Only Δf_x: the printed first term keeps the atan part on Δf_y, so with Δf_y = 0
    // it drops it.
    let w = contact_wrench(0.3, 0.4, 2.0, R);
    let (fx, fy, m) = (-w.fx_n, -w.fy_n, -w.m_nm);
    let ours = ics_error_bound(w.fx_n, w.fy_n, w.m_nm, R, 0.1, 0.0, 0.0, 0.0);
    let printed = eq_3_8_as_printed(fx, fy, m, R, 0.1, 0.0, 0.0, 0.0);
    let fd = (theta_of(w.fx_n + 1e-6, w.fy_n, w.m_nm, R)
        - theta_of(w.fx_n - 1e-6, w.fy_n, w.m_nm, R))
        / 2e-6
        * 0.1;
    assert!((ours - fd.abs()).abs() < 1e-7);
    assert!((printed - ours).abs() > 0.2 * ours, "{printed} vs {ours}");
    // Only Δm: printed (1 − s) where (1 − s²) belongs.
    let ours = ics_error_bound(w.fx_n, w.fy_n, w.m_nm, R, 0.0, 0.0, 1e-3, 0.0);
    let printed = eq_3_8_as_printed(fx, fy, m, R, 0.0, 0.0, 1e-3, 0.0);
    let s = m / (2.0 * R);
    assert!((printed / ours - (1.0 + s).sqrt()).abs() < 1e-12);
}
