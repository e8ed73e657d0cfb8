//! Synthetic frames with known answers.

use deft_framework::{
    Detector, EventKind, FingerPercepts, Stamped, Status, TACTILE_COLS, TACTILE_ROWS, TactileFrame,
    TickContext, run_detector,
};

use super::*;

const PITCH: f64 = 0.002;
const MM: f64 = 1e-3;
/// A point load under 2.4 mm of rubber spreads over a few taxels (Fig 3.4).
const SPREAD_M: f64 = 1.5e-3;
/// Peak pressure of the synthetic loads: with 2 mm taxels a bell of this peak and
/// spread carries about 0.5 N.
const PEAK_PA: f64 = 4.0e4;

fn frame_from(f: impl Fn(f64, f64) -> f64) -> TactileFrame {
    let mut frame = TactileFrame::default();
    for i in 0..TACTILE_ROWS {
        for j in 0..TACTILE_COLS {
            let (arc, axial) = frame.taxel_position_m(i, j);
            frame.pressure_pa[i][j] = f(arc, axial);
        }
    }
    frame
}

fn bell(arc0: f64, axial0: f64, peak: f64) -> impl Fn(f64, f64) -> f64 {
    move |arc, axial| {
        let d2 = (arc - arc0).powi(2) + (axial - axial0).powi(2);
        peak * (-d2 / (2.0 * SPREAD_M * SPREAD_M)).exp()
    }
}

fn point_load(arc0: f64, axial0: f64) -> TactileFrame {
    frame_from(bell(arc0, axial0, PEAK_PA))
}

type Named = (&'static str, Option<ContactEstimate>);

fn all_three(frame: &TactileFrame) -> [Named; 3] {
    let min = DEFAULT_MIN_TOTAL_FORCE_N;
    [
        ("centroid", centroid(frame, min)),
        (
            "thresholded",
            thresholded_centroid(frame, min, DEFAULT_THRESHOLD_FRACTION),
        ),
        ("peak", quadratic_peak(frame, min, PeakShape::Auto)),
    ]
}

fn assert_near(frame: &TactileFrame, arc: f64, axial: f64, tol: f64) {
    for (name, e) in all_three(frame) {
        let e = e.unwrap_or_else(|| panic!("{name}: no estimate"));
        assert!(
            (e.arc_m - arc).abs() <= tol && (e.axial_m - axial).abs() <= tol,
            "{name}: ({:.4}, {:.4}) mm, truth ({:.4}, {:.4}) mm",
            e.arc_m / MM,
            e.axial_m / MM,
            arc / MM,
            axial / MM
        );
        assert!((e.total_force_n - frame.total_force_n()).abs() < 1e-12);
        assert!((e.object_angle_rad - e.arc_m / frame.radius_m).abs() < 1e-15);
    }
}

/// Deterministic uniform noise in [−1, 1) (xorshift; primitives has no rand).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

#[test]
fn offsets_match_the_frame_layout() {
    let frame = TactileFrame::default();
    for i in 0..TACTILE_ROWS {
        for j in 0..TACTILE_COLS {
            let (arc, axial) = frame.taxel_position_m(i, j);
            assert!((offset_pitches(i, TACTILE_ROWS) * PITCH - arc).abs() < 1e-15);
            assert!((offset_pitches(j, TACTILE_COLS) * PITCH - axial).abs() < 1e-15);
        }
    }
}

#[test]
fn point_load_on_a_taxel() {
    let frame = TactileFrame::default();
    let (arc, axial) = frame.taxel_position_m(4, 2);
    let load = point_load(arc, axial);
    // The centroid sees the array's edge cut 2.7σ off the bell: 1 µm.
    assert_near(&load, arc, axial, 0.002 * MM);
    // The peak fit is exact there: the largest taxel with symmetric neighbours.
    let e = quadratic_peak(&load, 0.0, PeakShape::Point).unwrap();
    assert!((e.arc_m - arc).abs() < 1e-12 && (e.axial_m - axial).abs() < 1e-12);
}

#[test]
fn point_load_between_two_taxels() {
    // Midway between rows 4 and 5 around the circumference, and between columns 3 and 4
    // along the axis.
    let (arc, axial) = (2.0 * MM, 0.0);
    assert_near(&point_load(arc, axial), arc, axial, 0.05 * MM);
    // Also off the array's centre along the axis, midway between columns 1 and 2.
    assert_near(&point_load(arc, -3.0 * MM), arc, -3.0 * MM, 0.05 * MM);
}

#[test]
fn point_load_anywhere_on_the_array_interior() {
    // A sweep over 6 mm (three pitches) around the circumference and 2 mm along the
    // axis. The centroid is exact up to the array's truncation of the bell. The other two
    // are exact on a taxel and midway between two (above), and in between show what
    // they are: the thresholded centroid jumps as taxels cross the 50 % cut (it averages
    // only 2–4 taxels), and the quadratic fit of a bell is biased towards the nearest
    // taxel centre or midpoint by up to a tenth of a pitch.
    let n = 121;
    let mut worst = [0.0f64; 3];
    let mut sum_sq = [0.0f64; 3];
    for k in 0..n {
        let arc = -3.0 * MM + k as f64 * 0.05 * MM;
        let axial = 0.7 * MM - k as f64 * (2.0 / 120.0) * MM;
        for (k, (_, e)) in all_three(&point_load(arc, axial)).into_iter().enumerate() {
            let e = e.unwrap();
            let err = (e.arc_m - arc).hypot(e.axial_m - axial);
            worst[k] = worst[k].max(err);
            sum_sq[k] += err * err;
        }
    }
    let rms = sum_sq.map(|s| (s / n as f64).sqrt() / MM);
    let worst = worst.map(|w| w / MM);
    assert!(worst[0] < 0.005, "centroid worst {} mm", worst[0]);
    // Distances in the plane (both axes' errors together).
    assert!(
        worst[1] < 0.6 && rms[1] < 0.3,
        "thresholded {rms:?} {worst:?}"
    );
    assert!(worst[2] < 0.25 && rms[2] < 0.2, "peak {rms:?} {worst:?}");
    eprintln!("sweep: rms {rms:.3?} mm, worst {worst:.3?} mm");
}

#[test]
fn peak_at_the_array_edge_stays_on_the_array_and_is_continuous() {
    let edge = TactileFrame::default().taxel_position_m(7, 0).0;
    // Beyond the edge: reads as the edge taxel, never past it.
    let e = quadratic_peak(&point_load(edge + 1.5 * MM, 0.0), 0.0, PeakShape::Point).unwrap();
    assert!(e.arc_m <= edge + 1e-12 && e.arc_m > edge - PITCH / 2.0);
    // Sweeping the load out over the edge: no jumps larger than the step plus the fit's
    // bias.
    let mut last = None::<f64>;
    for k in 0..=60 {
        let arc = edge - 3.0 * MM + k as f64 * 0.1 * MM;
        let e = quadratic_peak(&point_load(arc, 0.0), 0.0, PeakShape::Point).unwrap();
        assert!(e.arc_m <= edge + 1e-12);
        if let Some(prev) = last {
            assert!(e.arc_m - prev > -1e-9 && e.arc_m - prev < 0.25 * MM);
        }
        last = Some(e.arc_m);
    }
    // Midway between the last two taxels the zero-padded fit is exact, as in the middle.
    let mid = edge - PITCH / 2.0;
    let e = quadratic_peak(&point_load(mid, 0.0), 0.0, PeakShape::Point).unwrap();
    assert!((e.arc_m - mid).abs() < 0.05 * MM, "{}", e.arc_m / MM);
}

/// A flat face along the axis, at `arc0`, whose per-column profile has edge effects: the
/// end columns carry 40 % more and their peaks are pushed ±0.6 mm around the
/// circumference, symmetric about the line, so the line's true location is `arc0`.
fn line_contact(arc0: f64) -> TactileFrame {
    let mut frame = TactileFrame::default();
    for j in 0..TACTILE_COLS {
        let (gain, shift) = match j {
            0 => (1.4, 0.6 * MM),
            7 => (1.4, -0.6 * MM),
            _ => (1.0 + 0.05 * (j as f64 - 3.5).abs(), 0.0),
        };
        for i in 0..TACTILE_ROWS {
            let arc = frame.taxel_position_m(i, j).0 - arc0 - shift;
            frame.pressure_pa[i][j] =
                gain * PEAK_PA * (-arc * arc / (2.0 * SPREAD_M.powi(2))).exp();
        }
    }
    frame
}

#[test]
fn line_contact_along_the_axis_is_averaged_across_the_line() {
    let arc0 = 2.0 * MM;
    let frame = line_contact(arc0);
    let line = quadratic_peak(&frame, 0.0, PeakShape::LineAlongAxis).unwrap();
    let auto = quadratic_peak(&frame, 0.0, PeakShape::Auto).unwrap();
    let point = quadratic_peak(&frame, 0.0, PeakShape::Point).unwrap();
    assert_eq!(auto, line, "Auto recognises the line");
    assert!(
        (line.arc_m - arc0).abs() < 0.01 * MM,
        "line {} mm",
        line.arc_m / MM
    );
    // The line's centre of pressure along the axis is the array's centre (symmetric load).
    assert!(line.axial_m.abs() < 1e-9);
    // Fitting around the single largest taxel follows the edge effect instead.
    assert!(
        (point.arc_m - arc0).abs() > 0.3 * MM,
        "point {} mm",
        point.arc_m / MM
    );
    // The centroids are fine on a line (§3.5: they do better on large contact areas).
    for (name, e) in &all_three(&frame)[..2] {
        let e = e.unwrap();
        assert!(
            (e.arc_m - arc0).abs() < 0.05 * MM,
            "{name} {} mm",
            e.arc_m / MM
        );
    }
}

#[test]
fn line_contact_around_the_circumference() {
    // The transposed situation: a thin rod across the fingertip at axial 1 mm.
    let line = line_contact(1.0 * MM);
    let mut frame = line;
    for i in 0..TACTILE_ROWS {
        for j in 0..TACTILE_COLS {
            frame.pressure_pa[i][j] = line.pressure_pa[j][i];
        }
    }
    let e = quadratic_peak(&frame, 0.0, PeakShape::Auto).unwrap();
    assert!((e.axial_m - 1.0 * MM).abs() < 0.01 * MM && e.arc_m.abs() < 1e-9);
}

#[test]
fn a_point_load_is_not_taken_for_a_line() {
    let frame = point_load(0.3 * MM, -1.1 * MM);
    assert_eq!(
        quadratic_peak(&frame, 0.0, PeakShape::Auto),
        quadratic_peak(&frame, 0.0, PeakShape::Point)
    );
}

#[test]
fn noise_only_gives_nothing() {
    // Calibrated zero-mean noise of 200 Pa per taxel (0.8 mN of force each).
    let mut rng = Lcg(0x9e37_79b9_7f4a_7c15);
    for _ in 0..200 {
        let mut frame = TactileFrame::default();
        for p in frame.pressure_pa.iter_mut().flatten() {
            *p = 350.0 * rng.next();
        }
        for (name, e) in all_three(&frame) {
            assert!(e.is_none(), "{name} answered on noise: {e:?}");
        }
    }
}

#[test]
fn below_the_force_threshold_gives_nothing() {
    let frame = point_load(1.0 * MM, 0.0);
    let total = frame.total_force_n();
    assert!(total > 0.3 && total < 0.7, "{total}");
    for min in [total * 1.001, 10.0] {
        assert!(centroid(&frame, min).is_none());
        assert!(thresholded_centroid(&frame, min, 0.5).is_none());
        assert!(quadratic_peak(&frame, min, PeakShape::Auto).is_none());
    }
    assert!(centroid(&frame, total * 0.999).is_some());
    // A light touch of 0.02 N is below the default threshold.
    let light = frame_from(bell(1.0 * MM, 0.0, PEAK_PA * 0.02 / total));
    assert!(all_three(&light).iter().all(|(_, e)| e.is_none()));
    // An empty or NaN frame never answers, whatever the threshold.
    let mut nan = frame;
    nan.pressure_pa[3][3] = f64::NAN;
    for f in [TactileFrame::default(), nan] {
        assert!(centroid(&f, 0.0).is_none());
        assert!(thresholded_centroid(&f, 0.0, 0.5).is_none());
        assert!(quadratic_peak(&f, 0.0, PeakShape::Auto).is_none());
    }
}

#[test]
fn strip_crosstalk_biases_only_the_plain_centroid() {
    // Pin displaced 3 mm (θ ≈ 0.19 rad, Fig 3.10c) with shear towards +θ: the copper
    // strips carry a small reading (6 % of the peak) far along the contact's columns on
    // the shear side, and a fainter one (3 %) along its row.
    let (arc0, axial0) = (-3.0 * MM, 0.0);
    let mut frame = point_load(arc0, axial0);
    let load = frame;
    for i in 0..TACTILE_ROWS {
        for j in 0..TACTILE_COLS {
            let (arc, axial) = frame.taxel_position_m(i, j);
            if (j == 3 || j == 4) && arc > arc0 + 3.0 * MM {
                frame.pressure_pa[i][j] += 0.06 * PEAK_PA;
            }
            if i == 2 && axial.abs() > 3.0 * MM {
                frame.pressure_pa[i][j] += 0.03 * PEAK_PA;
            }
        }
    }
    let [(_, c), (_, t), (_, p)] = all_three(&frame);
    let (c, t, p) = (c.unwrap(), t.unwrap(), p.unwrap());
    let plain_bias = c.arc_m - arc0;
    assert!(
        plain_bias > 0.3 * MM,
        "plain centroid bias {} mm",
        plain_bias / MM
    );
    // The clean load alone: every localiser exact, so the bias is the crosstalk's.
    assert!((centroid(&load, 0.0).unwrap().arc_m - arc0).abs() < 0.002 * MM);
    assert!(
        (t.arc_m - arc0).abs() < 0.01 * MM,
        "thresholded {} mm",
        t.arc_m / MM
    );
    assert!((t.axial_m - axial0).abs() < 0.01 * MM);
    assert!(
        (p.arc_m - arc0).abs() < 0.01 * MM,
        "peak {} mm",
        p.arc_m / MM
    );
}

#[test]
fn localizer_config_dispatches_and_keeps_the_stamp() {
    let frame = point_load(1.0 * MM, 0.0);
    let finger = FingerPercepts {
        tactile: Some(Stamped {
            value: frame,
            sampled_ns: 33_000_000,
            fresh: true,
        }),
        ..FingerPercepts::default()
    };
    for (loc, direct) in [
        (Localizer::Centroid, centroid(&frame, 0.05)),
        (
            Localizer::default(),
            thresholded_centroid(&frame, 0.05, 0.5),
        ),
        (
            Localizer::QuadraticPeak {
                shape: PeakShape::Auto,
            },
            quadratic_peak(&frame, 0.05, PeakShape::Auto),
        ),
    ] {
        let s = loc.locate_finger(&finger, 0.05).unwrap();
        assert_eq!(Some(s.value), direct);
        assert_eq!((s.sampled_ns, s.fresh), (33_000_000, true));
    }
    assert!(
        Localizer::Centroid
            .locate_finger(&FingerPercepts::default(), 0.0)
            .is_none()
    );
}

/// A test detector: "the contact is within `band_m` of the array's centre line", the
/// shape of check a sensor-space primitive makes on φ (eq 4.6).
struct CentredContact {
    band_m: f64,
    localizer: Localizer,
}

impl Detector for CentredContact {
    fn kind(&self) -> EventKind {
        EventKind::new("CentredContact")
    }
    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        self.localizer
            .locate_finger(&ctx.percepts.fingers[0], DEFAULT_MIN_TOTAL_FORCE_N)
            .is_some_and(|c| c.value.arc_m.abs() < self.band_m)
    }
}

#[test]
fn through_the_harness_every_localiser_tracks_a_rolling_contact() {
    // The contact rolls from −4 mm to +4 mm in 1 mm steps at 30 Hz, with no frame on
    // the first tick and a light touch (below the force threshold) on the second.
    for localizer in [
        Localizer::Centroid,
        Localizer::default(),
        Localizer::QuadraticPeak {
            shape: PeakShape::Auto,
        },
    ] {
        let mut detector = CentredContact {
            band_m: 1.5 * MM,
            localizer,
        };
        let fired = run_detector(&mut detector, 33_333_333, 11, |now, percepts| {
            let k = (now / 33_333_333) as usize;
            percepts.fingers[0].tactile = match k {
                0 => None,
                1 => Some(frame_from(bell(0.0, 0.0, 500.0))),
                _ => Some(point_load((k as f64 - 6.0) * MM, 0.5 * MM)),
            }
            .map(|value| Stamped {
                value,
                sampled_ns: now,
                fresh: true,
            });
            Status::Running
        });
        let expected = [
            false, false, false, false, false, true, true, true, false, false, false,
        ];
        assert_eq!(fired, expected, "{localizer:?}");
    }
}

#[test]
fn all_estimates_equals_the_three_localisers_to_the_bit() {
    let mut rng = Lcg(0x1234_5678_9abc_def1);
    let mut frames = vec![
        TactileFrame::default(),
        line_contact(1.3 * MM),
        point_load(-6.9 * MM, 6.0 * MM),
        frame_from(bell(0.0, 0.0, 300.0)),
    ];
    for k in 0..50 {
        let mut f = point_load((k as f64 * 0.37 - 9.0) * MM, (4.0 - k as f64 * 0.17) * MM);
        for p in f.pressure_pa.iter_mut().flatten() {
            *p += 400.0 * rng.next();
        }
        frames.push(f);
    }
    for frame in &frames {
        for (min, fraction, shape) in [
            (0.05, 0.5, PeakShape::Auto),
            (0.0, 0.3, PeakShape::Point),
            (0.3, 0.8, PeakShape::LineAlongAxis),
            (0.0, 0.5, PeakShape::LineAroundCircumference),
        ] {
            let all = all_estimates(frame, min, fraction, shape);
            assert_eq!(all.centroid, centroid(frame, min));
            assert_eq!(
                all.thresholded_centroid,
                thresholded_centroid(frame, min, fraction)
            );
            assert_eq!(all.quadratic_peak, quadratic_peak(frame, min, shape));
        }
    }
}
