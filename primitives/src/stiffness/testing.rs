//! Scripted percepts and effort readers for the object-stiffness primitives' tests.

use deft_framework::{
    ControlMode, Effort, FingerPercepts, ObjectStiffness, Percepts, Stamped, TACTILE_COLS,
    TACTILE_ROWS, TactileFrame,
};

/// The object-stiffness parameters `effort` asks for (panics if it asks for none: a
/// test's failure).
pub fn mode_of(effort: &Effort) -> ObjectStiffness {
    match effort.mode() {
        Some(ControlMode::ObjectStiffness(m)) => m,
        other => panic!("expected object stiffness, got {other:?}"),
    }
}

/// Both fingers pressed by a contact centred `arc_m` along the circumference (a
/// Gaussian pressure blob 1.5 mm wide, 0.5 N in all).
pub fn tactile_percepts(arc_m: [f64; 2]) -> Percepts {
    let finger = |arc: f64| {
        let mut frame = TactileFrame::default();
        let mut sum = 0.0;
        for i in 0..TACTILE_ROWS {
            for j in 0..TACTILE_COLS {
                let (s, z) = frame.taxel_position_m(i, j);
                let r2 = (s - arc).powi(2) + z.powi(2);
                frame.pressure_pa[i][j] = (-r2 / (2.0 * 0.0015f64.powi(2))).exp();
                sum += frame.pressure_pa[i][j];
            }
        }
        let scale = 0.5 / (sum * frame.taxel_area_m2);
        frame
            .pressure_pa
            .iter_mut()
            .flatten()
            .for_each(|p| *p *= scale);
        FingerPercepts {
            tactile: Some(Stamped {
                value: frame,
                sampled_ns: 0,
                fresh: true,
            }),
            ..FingerPercepts::default()
        }
    };
    Percepts {
        fingers: [finger(arc_m[0]), finger(arc_m[1])],
        ..Percepts::default()
    }
}
