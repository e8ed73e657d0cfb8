//! The tactile localisers (§3.2.2) and ICS (§3.3) on one frame / one wrench.
//!
//! * `localize/centroid`, `localize/thresholded_centroid`, `localize/quadratic_peak`:
//!   each localiser alone on one realistic 8×8 frame — a pin pressed 0.5 N at
//!   (−2.7 mm, 0.8 mm), a bell of σ = 1.5 mm, with ±300 Pa taxel noise and a faint
//!   strip-crosstalk pattern.
//! * `localize/all_three`: the three called one after the other on the same frame.
//! * `localize/all_estimates`: the three through [`all_estimates`], which shares their
//!   sweep over the frame (same answers to the bit). The target for the three together
//!   is ≤ 100 ns.
//! * `ics/contact`: ICS on one wrench.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use deft_framework::{PlanarWrench, TACTILE_COLS, TACTILE_ROWS, TactileFrame};
use deft_primitives::perception::ics::{FINGERTIP_RADIUS_M, ics_contact};
use deft_primitives::perception::localize::{
    DEFAULT_MIN_TOTAL_FORCE_N, DEFAULT_THRESHOLD_FRACTION, PeakShape, all_estimates, centroid,
    quadratic_peak, thresholded_centroid,
};

fn realistic_frame() -> TactileFrame {
    let mut frame = TactileFrame::default();
    let (arc0, axial0, sigma, peak) = (-2.7e-3, 0.8e-3, 1.5e-3, 4.0e4);
    let mut state = 0x2545_f491_4f6c_dd1du64;
    for i in 0..TACTILE_ROWS {
        for j in 0..TACTILE_COLS {
            let (arc, axial) = frame.taxel_position_m(i, j);
            let d2 = (arc - arc0).powi(2) + (axial - axial0).powi(2);
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let noise = 300.0 * ((state >> 11) as f64 / (1u64 << 52) as f64 - 1.0);
            let strip = if j == 4 && i > 3 { 0.05 * peak } else { 0.0 };
            frame.pressure_pa[i][j] = peak * (-d2 / (2.0 * sigma * sigma)).exp() + noise + strip;
        }
    }
    frame
}

fn localize(c: &mut Criterion) {
    let frame = realistic_frame();
    let min = DEFAULT_MIN_TOTAL_FORCE_N;
    let mut g = c.benchmark_group("localize");
    g.bench_function("centroid", |b| {
        b.iter(|| centroid(black_box(&frame), black_box(min)))
    });
    g.bench_function("thresholded_centroid", |b| {
        b.iter(|| {
            thresholded_centroid(
                black_box(&frame),
                black_box(min),
                DEFAULT_THRESHOLD_FRACTION,
            )
        })
    });
    g.bench_function("quadratic_peak", |b| {
        b.iter(|| quadratic_peak(black_box(&frame), black_box(min), PeakShape::Auto))
    });
    g.bench_function("all_three", |b| {
        b.iter(|| {
            let f = black_box(&frame);
            (
                centroid(f, min),
                thresholded_centroid(f, min, DEFAULT_THRESHOLD_FRACTION),
                quadratic_peak(f, min, PeakShape::Auto),
            )
        })
    });
    g.bench_function("all_estimates", |b| {
        b.iter(|| {
            all_estimates(
                black_box(&frame),
                min,
                DEFAULT_THRESHOLD_FRACTION,
                PeakShape::Auto,
            )
        })
    });
    g.finish();

    let wrench = PlanarWrench {
        fx_n: -2.9,
        fy_n: 0.55,
        m_nm: 0.0157 * 0.19f64.cos() * 0.55 + 0.0157 * 0.19f64.sin() * 2.9,
    };
    c.bench_function("ics/contact", |b| {
        b.iter(|| ics_contact(black_box(&wrench), FINGERTIP_RADIUS_M, 0.5))
    });
}

criterion_group!(benches, localize);
criterion_main!(benches);
