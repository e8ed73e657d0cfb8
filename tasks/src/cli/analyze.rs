//! `deft analyze`: the chapter-5 analysis formulas of [`deft_primitives::analysis`],
//! evaluated for the numbers on the command line. Flags are SI unless their name says the
//! unit (`--error-deg`). Bad input (not a number, out of range, no geometry) is one line
//! on standard error and exit 2; an insertion that no stiffness can make is an answer,
//! printed, with exit 1.

use clap::Subcommand;
use deft_primitives::analysis::insertion::{self, InsertionFailure, TwoPointInsertion};
use deft_primitives::analysis::{
    AnalysisInputError, fingertip_gain, grasp_friction, stiffness_error,
};

use super::Exit;
use crate::format::number;

/// What `deft analyze` evaluates.
#[derive(Debug, Subcommand)]
pub enum Analysis {
    /// Largest stable object tilt between cylindrical fingertips (§5.4.1, eq 5.11–5.12,
    /// Fig 5.10).
    #[command(allow_negative_numbers = true)]
    OrientationUncertainty {
        /// Fingertip–object friction coefficient μ.
        #[arg(long)]
        friction: f64,
        /// Fingertip radius r_f, m.
        #[arg(long)]
        tip_radius: f64,
        /// Object width d between its parallel faces, m.
        #[arg(long)]
        width: f64,
    },
    /// Stiffness error matrix E and K_act = E·Eᵀ for an orientation error the controller
    /// does not know of (§5.4.3, eq 5.15–5.16).
    #[command(allow_negative_numbers = true)]
    StiffnessError {
        /// Fingertip radius r_f, m.
        #[arg(long)]
        tip_radius: f64,
        /// Object width d, m.
        #[arg(long)]
        width: f64,
        /// Actual object orientation while the controller assumes 0, degrees.
        #[arg(long)]
        error_deg: f64,
    },
    /// Whitney's two-point insertion force and its maximum over depth (§5.5.2, eq 5.21,
    /// Fig 5.15). Defaults are the Fig 5.15 condition.
    #[command(allow_negative_numbers = true)]
    InsertionForce {
        /// Lateral object stiffness k_x at the CC, N/m.
        #[arg(long)]
        lateral_stiffness: f64,
        /// Distance L_g from the CC to the peg tip, m.
        #[arg(long)]
        cc_to_tip: f64,
        /// Rotational stiffness k_θ, N·m/rad (100 N·cm/rad).
        #[arg(long, default_value_t = 1.0)]
        rotational_stiffness: f64,
        /// Initial angular error θ_o, degrees.
        #[arg(long, default_value_t = 1.0)]
        angle_error_deg: f64,
        /// Initial lateral error ε_o, m (0.01 cm).
        #[arg(long, default_value_t = 1e-4)]
        lateral_error: f64,
        /// Peg–hole friction coefficient μ.
        #[arg(long, default_value_t = 0.1)]
        friction: f64,
        /// Peg radius r, m.
        #[arg(long, default_value_t = 0.006325)]
        peg_radius: f64,
        /// Hole radius R, m.
        #[arg(long, default_value_t = 0.00635)]
        hole_radius: f64,
        /// Deepest insertion depth searched, m.
        #[arg(long, default_value_t = 0.05)]
        max_depth: f64,
    },
    /// Least object stiffness that gets the peg into the chamfer (§5.5.1, eq 5.17–5.20).
    #[command(allow_negative_numbers = true)]
    MinStiffness {
        /// Friction force at the object f_μ, N.
        #[arg(long)]
        friction_force: f64,
        /// Friction torque at the object τ_μ, N·m (for k_θ).
        #[arg(long, default_value_t = 0.0)]
        friction_torque: f64,
        /// Peg–hole clearance cR, m.
        #[arg(long)]
        clearance: f64,
        /// Chamfer width w, m.
        #[arg(long)]
        chamfer: f64,
        /// Distance L_g from the CC to the peg tip, m.
        #[arg(long)]
        cc_to_tip: f64,
        /// Angle error θ (θ_o for k_x, θ_a for k_θ), degrees.
        #[arg(long, default_value_t = 0.0)]
        angle_error_deg: f64,
        /// Position error ε (ε_a for k_x, ε_o for k_θ), m.
        #[arg(long, default_value_t = 0.0)]
        position_error: f64,
    },
    /// The fingertip gain of a CC away from the fingers (§5.3.3, eq 5.8), and the
    /// largest stiffness a fingertip-gain limit allows there (Fig 5.6).
    #[command(allow_negative_numbers = true)]
    TipGain {
        /// Object x stiffness k_xx at the CC, N/m.
        #[arg(long)]
        stiffness: f64,
        /// Height r_C1y of the CC above the fingertips, m.
        #[arg(long)]
        cc_height: f64,
        /// Distance r_12x between the fingertips, m.
        #[arg(long)]
        finger_spacing: f64,
        /// Largest usable fingertip gain, N/m: also print k_x,max at this CC.
        #[arg(long)]
        tip_gain_limit: Option<f64>,
        /// Largest stiffness with the CC between the fingers, N/m (800 N/cm).
        #[arg(long, default_value_t = 80_000.0)]
        between_fingers_max: f64,
    },
}

/// The flag a function's parameter came from, for error messages.
fn flag(input: &str) -> String {
    let known = [
        ("friction_coefficient", "--friction"),
        ("tip_radius_m", "--tip-radius"),
        ("width_m", "--width"),
        ("orientation_error_rad", "--error-deg"),
        ("lateral_stiffness_n_per_m", "--lateral-stiffness"),
        ("rotational_stiffness_n_m_per_rad", "--rotational-stiffness"),
        ("cc_to_tip_m", "--cc-to-tip"),
        ("angle_error_rad", "--angle-error-deg"),
        ("lateral_error_m", "--lateral-error"),
        ("peg_radius_m", "--peg-radius"),
        ("hole_radius_m", "--hole-radius"),
        ("max_depth_m", "--max-depth"),
        ("friction_force_n", "--friction-force"),
        ("friction_torque_n_m", "--friction-torque"),
        ("clearance_m", "--clearance"),
        ("chamfer_m", "--chamfer"),
        ("position_error_m", "--position-error"),
        ("kxx_n_per_m", "--stiffness"),
        ("cc_height_m", "--cc-height"),
        ("finger_spacing_m", "--finger-spacing"),
        ("tip_gain_limit_n_per_m", "--tip-gain-limit"),
        ("cc_distance_m", "--cc-height"),
        ("between_fingers_max_n_per_m", "--between-fingers-max"),
    ];
    known
        .iter()
        .find(|(name, _)| *name == input)
        .map_or_else(|| input.to_owned(), |(_, f)| (*f).to_owned())
}

/// One line for bad input, exit 2.
fn bad(e: &AnalysisInputError) -> Exit {
    // Angles are read in degrees at the command line; say the reason without radians.
    errln!("error: {}: {}", flag(e.input), e.reason);
    Exit::BadInput
}

/// Degrees to radians, refusing what is not a finite number first (so the message
/// quotes what was typed).
fn radians(flag_name: &'static str, deg: f64) -> Result<f64, AnalysisInputError> {
    if deg.is_finite() {
        Ok(deg.to_radians())
    } else {
        Err(AnalysisInputError::new(
            flag_name,
            format!("must be a finite number, got {deg}"),
        ))
    }
}

/// Runs one analysis and prints its result.
pub fn analyze(analysis: Analysis) -> Exit {
    let result = match analysis {
        Analysis::OrientationUncertainty {
            friction,
            tip_radius,
            width,
        } => orientation_uncertainty(friction, tip_radius, width),
        Analysis::StiffnessError {
            tip_radius,
            width,
            error_deg,
        } => stiffness_error_matrix(tip_radius, width, error_deg),
        Analysis::InsertionForce {
            lateral_stiffness,
            cc_to_tip,
            rotational_stiffness,
            angle_error_deg,
            lateral_error,
            friction,
            peg_radius,
            hole_radius,
            max_depth,
        } => radians("angle_error_rad", angle_error_deg).and_then(|angle_error_rad| {
            insertion_force(
                TwoPointInsertion {
                    lateral_stiffness_n_per_m: lateral_stiffness,
                    rotational_stiffness_n_m_per_rad: rotational_stiffness,
                    cc_to_tip_m: cc_to_tip,
                    angle_error_rad,
                    lateral_error_m: lateral_error,
                    friction_coefficient: friction,
                    peg_radius_m: peg_radius,
                    hole_radius_m: hole_radius,
                },
                max_depth,
            )
        }),
        Analysis::MinStiffness {
            friction_force,
            friction_torque,
            clearance,
            chamfer,
            cc_to_tip,
            angle_error_deg,
            position_error,
        } => {
            return match radians("angle_error_rad", angle_error_deg) {
                Ok(angle) => min_stiffness(
                    friction_force,
                    friction_torque,
                    clearance,
                    chamfer,
                    cc_to_tip,
                    angle,
                    position_error,
                ),
                Err(e) => bad(&e),
            };
        }
        Analysis::TipGain {
            stiffness,
            cc_height,
            finger_spacing,
            tip_gain_limit,
            between_fingers_max,
        } => tip_gain(
            stiffness,
            cc_height,
            finger_spacing,
            tip_gain_limit,
            between_fingers_max,
        ),
    };
    match result {
        Ok(()) => Exit::Ok,
        Err(e) => bad(&e),
    }
}

fn orientation_uncertainty(mu: f64, tip_radius: f64, width: f64) -> Result<(), AnalysisInputError> {
    let xi = grasp_friction::max_stable_orientation_rad(mu, tip_radius, width)?;
    let cone = grasp_friction::friction_cone_angle_rad(mu);
    outln!(
        "orientation uncertainty (eq 5.11–5.12): ξ_max = ±{} deg ({} rad)",
        number(xi.to_degrees()),
        number(xi)
    );
    outln!(
        "friction cone atan μ = {} deg (point tips); d/r_f = {}",
        number(cone.to_degrees()),
        if tip_radius > 0.0 {
            number(width / tip_radius)
        } else {
            "∞".to_owned()
        }
    );
    Ok(())
}

fn stiffness_error_matrix(
    tip_radius: f64,
    width: f64,
    error_deg: f64,
) -> Result<(), AnalysisInputError> {
    let error = radians("orientation_error_rad", error_deg)?;
    let (actual, calculated) = stiffness_error::printed_example_grasps(tip_radius, width, error)?;
    let e_si = stiffness_error::stiffness_error_matrix(&actual, &calculated)?;
    let e = stiffness_error::in_thesis_units(&e_si);
    let k = stiffness_error::actual_stiffness(&e, &nalgebra::Matrix4::identity());
    let show = |title: &str, m: &nalgebra::Matrix4<f64>| {
        outln!("{title}");
        for i in 0..4 {
            let row: Vec<String> = (0..4).map(|j| format!("{:>7.3}", m[(i, j)])).collect();
            outln!("  [{}]", row.join(" "));
        }
    };
    outln!(
        "f_obj = [fx, fy, τ, f_g], δx = [x, y, θ, 1]; torque in N·cm, lengths in cm (as printed)"
    );
    show("stiffness error matrix E (eq 5.15):", &e);
    show("K_act = E K Eᵀ for K = I (eq 5.16):", &k);
    outln!(
        "SI (N·m, m): E[τ][fx] = {} m, E[f_g][τ] = {} 1/m",
        number(e_si[(2, 0)]),
        number(e_si[(3, 2)])
    );
    Ok(())
}

fn insertion_force(p: TwoPointInsertion, max_depth: f64) -> Result<(), AnalysisInputError> {
    match insertion::max_insertion_force(&p, max_depth)? {
        None => outln!(
            "no two-point contact before {} m: the peg does not tilt into the far wall",
            number(max_depth)
        ),
        Some((depth, force)) => {
            let start = p.two_point_start_m().unwrap_or(f64::NAN);
            outln!("two-point contact from depth l₂ = {} m", number(start));
            outln!(
                "maximum insertion force (eq 5.21) = {} N at depth {} m",
                number(force),
                number(depth)
            );
        }
    }
    Ok(())
}

fn min_stiffness(
    friction_force: f64,
    friction_torque: f64,
    clearance: f64,
    chamfer: f64,
    cc_to_tip: f64,
    angle: f64,
    position_error: f64,
) -> Exit {
    let kx = insertion::min_lateral_stiffness_n_per_m(
        friction_force,
        clearance,
        chamfer,
        cc_to_tip,
        angle,
        position_error,
    );
    let kt = insertion::min_rotational_stiffness_n_m_per_rad(
        friction_torque,
        clearance,
        chamfer,
        cc_to_tip,
        angle,
        position_error,
    );
    match (kx, kt) {
        (Ok(kx), Ok(kt)) => {
            outln!(
                "minimum lateral stiffness k_x (eq 5.19) = {} N/m",
                number(kx)
            );
            outln!(
                "minimum rotational stiffness k_θ (eq 5.20) = {} N·m/rad",
                number(kt)
            );
            Exit::Ok
        }
        (Err(InsertionFailure::BadInput(e)), _) | (_, Err(InsertionFailure::BadInput(e))) => {
            bad(&e)
        }
        (Err(failure), _) | (_, Err(failure)) => {
            outln!("{failure}");
            Exit::Failed
        }
    }
}

fn tip_gain(
    stiffness: f64,
    cc_height: f64,
    finger_spacing: f64,
    limit: Option<f64>,
    cap: f64,
) -> Result<(), AnalysisInputError> {
    let k_tip = fingertip_gain::fingertip_gain_n_per_m(stiffness, cc_height, finger_spacing)?;
    outln!("fingertip gain k_tip (eq 5.8) = {} N/m", number(k_tip));
    if let Some(limit) = limit {
        let k_max =
            fingertip_gain::max_cc_stiffness_n_per_m(limit, cc_height, finger_spacing, cap)?;
        outln!(
            "largest k_x at this CC (Fig 5.6) = {} N/m (k_x,max · r_C1 = {} N)",
            number(k_max),
            number(k_max * cc_height.abs())
        );
    }
    Ok(())
}
