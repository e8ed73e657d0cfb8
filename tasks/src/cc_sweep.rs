//! Fig 5.6 as a study: the largest lateral object stiffness the planar hand holds stably
//! as the centre of compliance moves away from the fingers (§5.3.3).
//!
//! Each trial is a run of the simulated hand, set up as Fig 5.5: the §5.3 block, handed
//! over by the experimenter, grasped by the point tips (close, centre, squeeze to
//! 1.5 N), then held under object stiffness with the CC `r` below the fingers and the
//! lateral stiffness (the thesis's `kx`, deft's y) under test; the rest of the gains
//! fixed. The thesis's criterion decides a trial: held steady, the object moves slower
//! than 1 mm/s (here: its true speed over the hold's last second), and it is still
//! held. The largest stable stiffness is found by bisection on a log scale between two
//! bounds; what limits it comes out of the plant — the 500 Hz servo, the fingers'
//! reflected mass, the lever from the CC to the fingertips (eq 5.8) — not out of this
//! module.

use deft_framework::form::PlantForm;
use deft_framework::store::NumberForm;
use deft_framework::{Node, Outcome, Plant, RunConfig, Runner, Serial, nanos_to_seconds};
use deft_plants::hand::PlanarHandForm;
use deft_plants::hand::parts::{BlockForm, HandObjectForm, HumanForm, StartForm};
use deft_primitives::stiffness::{HoldObject, HoldObjectForm, StiffnessForm};
use deft_primitives::{
    IncreaseGraspForce, IncreaseGraspForceForm, MakeContact, MakeContactForm, MakeTwoFingerContact,
    MakeTwoFingerContactForm,
};

/// Fastest the held object may move and still count as steady, m/s (§5.3.3).
const STEADY_SPEED_M_S: f64 = 0.001;
/// How long the hand holds the object under test, s.
const HOLD_S: f64 = 3.0;
/// Least fingertip force at the end for the object to count as still held, N.
const HELD_FORCE_N: f64 = 0.5;
/// Bisection steps on the log of the stiffness (bounds 200× apart: 8 steps to 2 %).
const STEPS: u32 = 8;

/// One trial's gains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trial {
    /// Distance of the CC below the fingers, m (the thesis's r_C1).
    pub cc_distance_m: f64,
    /// Lateral stiffness at the CC, N/m.
    pub lateral_stiffness_n_m: f64,
    /// Lateral damping at the CC, N·s/m.
    pub lateral_damping_n_s_m: f64,
}

/// Whether the hand holds the block steadily with `trial`'s gains (seeded `seed`).
pub fn is_stable(trial: &Trial, seed: u64) -> bool {
    let form = PlanarHandForm {
        opening: 0.03,
        object: HandObjectForm::Block(BlockForm::default()),
        start: StartForm::InHumanHand,
        human: Some(HumanForm::default()),
        table: None,
        ..PlanarHandForm::default()
    };
    let Ok(mut plant) = form.build() else {
        return false;
    };
    let stiffness = StiffnessForm {
        stiffness: (1000.0, trial.lateral_stiffness_n_m, 0.5),
        damping: (20.0, trial.lateral_damping_n_s_m, 0.005),
        centre_of_compliance: (-trial.cc_distance_m, 0.0),
        grasp_force: 1.5,
        object_weight: BlockForm::default().mass * 9.81,
        ..StiffnessForm::default()
    };
    let grasp = IncreaseGraspForceForm {
        force: NumberForm::Literal(1.5),
        gain: 0.01,
        tolerance: 0.3,
    };
    let children: Vec<Box<dyn Node>> = vec![
        Box::new(MakeContact::new(MakeContactForm {
            speed: 0.01,
            threshold: 0.05,
        })),
        Box::new(MakeTwoFingerContact::new(MakeTwoFingerContactForm {
            force: 0.3,
            gain: 0.02,
            tolerance: 0.05,
        })),
        Box::new(IncreaseGraspForce::new(
            grasp,
            deft_framework::store::Number::Literal(1.5),
        )),
        Box::new(HoldObject::new(HoldObjectForm {
            stiffness,
            duration: HOLD_S,
        })),
    ];
    let mut root = Serial::new(children);
    let config = RunConfig {
        duration_ns: 12_000_000_000,
        seed,
    };
    let (outcome, trace) = Runner::new(plant.as_mut() as &mut dyn Plant, &mut root, config).run();
    if outcome != Outcome::Succeeded {
        return false;
    }
    let rows = trace.rows();
    let Some(end) = rows.last() else {
        return false;
    };
    let end_s = nanos_to_seconds(end.time_ns);
    let last: Vec<_> = rows
        .iter()
        .filter(|r| nanos_to_seconds(r.time_ns) >= end_s - 1.0)
        .collect();
    let steady = last.windows(2).all(|w| {
        match (
            w[0].truth.object_pose_in_base,
            w[1].truth.object_pose_in_base,
        ) {
            (Some(a), Some(b)) => {
                let dt = nanos_to_seconds(w[1].time_ns - w[0].time_ns);
                dt > 0.0
                    && (b.translation.vector - a.translation.vector).norm() / dt < STEADY_SPEED_M_S
            }
            _ => false,
        }
    });
    let held = end.truth.contact_force_n.iter().all(|&f| f > HELD_FORCE_N);
    steady && held
}

/// The largest lateral stiffness in `[low, high]` N/m the hand holds steadily with the
/// CC `cc_distance_m` below the fingers and lateral damping `damping_n_s_m`: `low` if
/// even that is unstable, `high` if that is still stable.
pub fn max_stable_stiffness_n_m(
    cc_distance_m: f64,
    damping_n_s_m: f64,
    (low, high): (f64, f64),
    seed: u64,
) -> f64 {
    let stable = |k: f64| {
        is_stable(
            &Trial {
                cc_distance_m,
                lateral_stiffness_n_m: k,
                lateral_damping_n_s_m: damping_n_s_m,
            },
            seed,
        )
    };
    if stable(high) {
        return high;
    }
    let (mut lo, mut hi) = (low, high);
    for _ in 0..STEPS {
        let mid = (lo * hi).sqrt();
        if stable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// Fig 5.6's test: over the CC distances, the largest relative deviation of
/// `k_max · r_C1` from its mean (0 when the product is the same at every distance).
pub fn product_spread(
    cc_distances_m: &[f64],
    damping_n_s_m: f64,
    bounds: (f64, f64),
    seed: u64,
) -> f64 {
    let products: Vec<f64> = cc_distances_m
        .iter()
        .map(|&r| r * max_stable_stiffness_n_m(r, damping_n_s_m, bounds, seed))
        .collect();
    if products.is_empty() {
        return f64::NAN;
    }
    let mean = products.iter().sum::<f64>() / products.len() as f64;
    products
        .iter()
        .map(|p| (p / mean - 1.0).abs())
        .fold(0.0, f64::max)
}
