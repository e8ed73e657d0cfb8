//! The §5.3.2 probe cycle against an object held by a linear spring (the human hand,
//! in the horizontal plane): the force–displacement loop's slope is the spring's, and
//! the script pushes to +F_max, pulls to −F_max and returns to zero.

use nalgebra::Vector2;

use super::support::{point_tip, tips_away};
use crate::hand::world::{
    HandPlane, HumanConfig, ObjectStart, ProbeConfig, ProbePhase, World, WorldConfig,
};

#[test]
fn the_probe_loop_against_a_spring_has_the_springs_slope() {
    let k = 500.0;
    let config = WorldConfig {
        plane: HandPlane::Horizontal,
        start: ObjectStart::InHumanHand,
        table: None,
        human: Some(HumanConfig {
            translational_stiffness_n_m: k,
            ..HumanConfig::default()
        }),
        probe: Some(ProbeConfig {
            speed_m_s: 0.002,
            start_s: 0.05,
            ..ProbeConfig::default()
        }),
        ..WorldConfig::default()
    };
    config.check().unwrap();
    let mut world = World::new(&config);
    let (tips, surfaces) = (tips_away(), [point_tip(1.0); 2]);
    let dt = 5e-4;
    let (mut sx, mut sf, mut sxx, mut sxf, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let (mut peak, mut trough) = (0.0f64, 0.0f64);
    let mut phases = Vec::new();
    for _ in 0..(6.0 / dt) as usize {
        world.step(dt, &tips, &surfaces);
        let state = world.probe_state().unwrap();
        if phases.last() != Some(&state.phase) {
            phases.push(state.phase);
        }
        let force = world.probe_force_n().unwrap().x;
        peak = peak.max(force);
        trough = trough.min(force);
        if matches!(
            state.phase,
            ProbePhase::Pushing | ProbePhase::Pulling | ProbePhase::Returning
        ) {
            let x = world.object_pose().translation.x;
            sx += x;
            sf += force;
            sxx += x * x;
            sxf += x * force;
            n += 1.0;
        }
    }
    assert_eq!(
        phases,
        [
            ProbePhase::Waiting,
            ProbePhase::Pushing,
            ProbePhase::Pulling,
            ProbePhase::Returning,
            ProbePhase::Done
        ]
    );
    let slope = (n * sxf - sx * sf) / (n * sxx - sx * sx);
    assert!((slope - k).abs() < 0.01 * k, "slope {slope} N/m");
    // It turned at ±1 N (a step at 2 mm/s moves the force 0.5 mN) and stopped at 0.
    assert!(
        (peak - 1.0).abs() < 0.01 && (trough + 1.0).abs() < 0.01,
        "{peak} {trough}"
    );
    let last = world.probe_force_n().unwrap();
    assert!(last.norm() < 0.01, "{last}");
    assert!(world.human_holds());
    let _ = Vector2::<f64>::zeros();
}
