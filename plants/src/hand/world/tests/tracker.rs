//! The optical tracker: seeded, deterministic, sampled at its rate, with the thesis's
//! 0.1 mm peak-to-peak noise per LED.

use super::support::{point_tip, tips_away};
use crate::hand::world::{World, WorldConfig};

fn samples(seed: u64, n: usize) -> Vec<nalgebra::Isometry2<f64>> {
    let mut world = World::new(&WorldConfig::default());
    world.reset(seed);
    let (tips, surfaces) = (tips_away(), [point_tip(1.0); 2]);
    let mut out = vec![world.tracked_pose().unwrap()];
    // 1 ms steps: a 100 Hz sample every tenth.
    for k in 1..=n * 10 {
        world.step(1e-3, &tips, &surfaces);
        let pose = world.tracked_pose().unwrap();
        if k % 10 == 0 {
            out.push(pose);
        } else {
            assert_eq!(
                pose,
                *out.last().unwrap(),
                "a held sample changed at step {k}"
            );
        }
    }
    out
}

#[test]
fn tracker_noise_is_the_thesis_peak_to_peak_and_seeded() {
    let truth = World::new(&WorldConfig::default()).object_pose();
    let a = samples(3, 2000);
    assert_eq!(a, samples(3, 2000));
    assert_ne!(a, samples(4, 2000));
    let n = a.len() as f64;
    let (mut sy, mut syy, mut st, mut stt) = (0.0, 0.0, 0.0, 0.0);
    for p in &a {
        let e = p.translation.y - truth.translation.y;
        let et = p.rotation.angle() - truth.rotation.angle();
        sy += e;
        syy += e * e;
        st += et;
        stt += et * et;
    }
    let std_y = (syy / n - (sy / n).powi(2)).sqrt();
    let std_t = (stt / n - (st / n).powi(2)).sqrt();
    // Per LED σ = 0.1 mm / 6; the midpoint of two has σ/√2, the angle σ·√2/spacing.
    let sigma = 1e-4 / 6.0;
    let (want_y, want_t) = (sigma / 2f64.sqrt(), sigma * 2f64.sqrt() / 0.02);
    assert!((std_y / want_y - 1.0).abs() < 0.08, "{std_y} vs {want_y}");
    assert!((std_t / want_t - 1.0).abs() < 0.08, "{std_t} vs {want_t}");
}
