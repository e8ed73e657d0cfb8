//! Contact location on a cylindrical fingertip from one tactile-array frame (§3.2.2).
//!
//! Three localisers, the points along the continuum the thesis compares (Fig 3.3,
//! Table 3.1): [`centroid`] uses every taxel (eq 3.2), [`thresholded_centroid`] only the
//! taxels at or above a fraction of the maximum, and [`quadratic_peak`] interpolates the
//! maximum with a three-point quadratic fit in each direction. Each one first checks the
//! frame's total force against a threshold and returns `None` below it: without contact
//! the peak jumps all over the array and the centroid settles on a meaningless average,
//! so neither may be trusted (end of §3.2.2).
//!
//! Coordinates are those of [`TactileFrame`]: rows run around the circumference, columns
//! along the cylinder axis, and the array is centred on the contact surface.
//!
//! None of the localisers allocates. Their sweeps over the map run on two-lane vectors
//! (`lanes`); on x86_64 an 8×8 frame costs about 170 instructions for the centroid,
//! 410 for the thresholded centroid (two sweeps) and 390 for the peak, and
//! [`all_estimates`] gives all three for about 760 by sharing the sweep
//! (`cargo bench -p deft-primitives --bench localize`).

mod centroid;
mod lanes;
mod peak;
#[cfg(test)]
mod tests;

use deft_framework::{FingerPercepts, Stamped, TACTILE_COLS, TACTILE_ROWS, TactileFrame};
use serde::{Deserialize, Serialize};

pub use centroid::{centroid, thresholded_centroid};
pub use peak::{LINE_MIN_EXTENT, PeakShape, quadratic_peak};

use lanes::{F2, PAIRS, load_row, total};

/// Total array force below which no localiser answers, N, unless told otherwise: the
/// make-contact threshold of deft's grasp-rod task, the least force at which a task acts
/// on a contact. Calibrated noise of a few hundred pascals per taxel sums to a few mN.
pub const DEFAULT_MIN_TOTAL_FORCE_N: f64 = 0.05;

/// Fraction of the maximum taxel a taxel must reach to enter the thresholded centroid
/// (the thesis's 50 %).
pub const DEFAULT_THRESHOLD_FRACTION: f64 = 0.5;

/// Where a contact is on the fingertip, from one tactile frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ContactEstimate {
    /// Location along the circumference, m, measured on the taxel surface from the
    /// fingertip's θ = 0 line, positive towards +θ (α of §4.2.2).
    pub arc_m: f64,
    /// Location along the cylinder axis, m, from the array's centre line.
    pub axial_m: f64,
    /// Force on the whole array (every taxel, whatever the localiser used), N.
    pub total_force_n: f64,
    /// Orientation of a flat-sided object against the cylindrical sensor,
    /// φ = α/ρ with ρ the radius of the taxel surface, rad (§4.2.2). For a point contact
    /// it is the contact's angular position.
    pub object_angle_rad: f64,
}

/// Which localiser to run, with its parameters: what a task file names.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Localizer {
    /// Pressure centroid over every taxel (eq 3.2).
    Centroid,
    /// Pressure centroid over the taxels at or above `fraction` of the maximum.
    ThresholdedCentroid {
        /// Fraction of the maximum taxel, in [0, 1]; the thesis used 0.5.
        fraction: f64,
    },
    /// Three-point quadratic interpolation of the pressure peak.
    QuadraticPeak {
        /// Point contact, line contact, or decide from the frame.
        shape: PeakShape,
    },
}

impl Default for Localizer {
    /// The thresholded centroid at 50 %: the thesis's best compromise under shear.
    fn default() -> Self {
        Localizer::ThresholdedCentroid {
            fraction: DEFAULT_THRESHOLD_FRACTION,
        }
    }
}

impl Localizer {
    /// Runs this localiser on `frame`; `None` below `min_total_force_n`.
    pub fn locate(&self, frame: &TactileFrame, min_total_force_n: f64) -> Option<ContactEstimate> {
        match *self {
            Localizer::Centroid => centroid(frame, min_total_force_n),
            Localizer::ThresholdedCentroid { fraction } => {
                thresholded_centroid(frame, min_total_force_n, fraction)
            }
            Localizer::QuadraticPeak { shape } => quadratic_peak(frame, min_total_force_n, shape),
        }
    }

    /// Runs this localiser on a finger's latest tactile frame, keeping its sample time
    /// and freshness: `None` if the finger has no tactile frame or is below the force
    /// threshold.
    pub fn locate_finger(
        &self,
        finger: &FingerPercepts,
        min_total_force_n: f64,
    ) -> Option<Stamped<ContactEstimate>> {
        let frame = finger.tactile?;
        self.locate(&frame.value, min_total_force_n)
            .map(|value| Stamped {
                value,
                sampled_ns: frame.sampled_ns,
                fresh: frame.fresh,
            })
    }
}

/// Offset of index `k` from the centre of `n` taxels, in pitches (the layout of
/// [`TactileFrame::taxel_position_m`]).
#[inline(always)]
fn offset_pitches(k: usize, n: usize) -> f64 {
    k as f64 - (n as f64 - 1.0) * 0.5
}

/// Σ_k offset(k)·a_k, in pitch·pressure.
#[inline(always)]
fn first_moment<const N: usize>(a: &[f64; N]) -> f64 {
    sum::<N>(&std::array::from_fn(|k| offset_pitches(k, N) * a[k]))
}

/// Σ_k a_k, as a pairwise tree (the top half folded onto the bottom half until one is
/// left): lane-parallel adds instead of a chain of dependent ones.
#[inline(always)]
fn sum<const N: usize>(a: &[f64; N]) -> f64 {
    let mut b = *a;
    let mut n = N;
    while n > 1 {
        let half = n / 2;
        for k in 0..half {
            b[k] += b[k + n - half];
        }
        n -= half;
    }
    b[0]
}

/// A frame's pressure map, rows around the circumference, columns along the axis.
type PressureMap = [[f64; TACTILE_COLS]; TACTILE_ROWS];

// The sweep walks the map row by row and accumulates per column, in lanes. Every
// localiser's sums come from the same add sequence, so [`all_estimates`] and the
// separate localisers agree to the bit.

/// What one sweep over the map gathers; each localiser asks only for what it needs (the
/// rest is compiled out).
struct Sweep {
    /// Per column, the sum over the rows.
    sums: [F2; PAIRS],
    /// Σ_i offset(i)·p_ij, summed over the columns of each lane (if `MOMENT`).
    arc_moment: F2,
    /// Per column, the largest value (if `MAXIMA`).
    maxima: [F2; PAIRS],
}

#[inline(always)]
fn sweep<const MOMENT: bool, const MAXIMA: bool>(p: &PressureMap) -> Sweep {
    let mut out = Sweep {
        sums: [F2::splat(0.0); PAIRS],
        arc_moment: F2::splat(0.0),
        maxima: load_row(&p[0]),
    };
    for (i, row) in p.iter().enumerate() {
        let v = load_row(row);
        for (c, &vc) in v.iter().enumerate() {
            out.sums[c] = out.sums[c].add(vc);
            if MAXIMA {
                out.maxima[c] = out.maxima[c].max(vc);
            }
        }
        if MOMENT {
            let row_sum = v[0].add(v[1]).add(v[2].add(v[3]));
            let x = F2::splat(offset_pitches(i, TACTILE_ROWS));
            out.arc_moment = out.arc_moment.add(x.mul(row_sum));
        }
    }
    out
}

/// The three localisers' answers on one frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct AllEstimates {
    /// [`centroid`].
    pub centroid: Option<ContactEstimate>,
    /// [`thresholded_centroid`].
    pub thresholded_centroid: Option<ContactEstimate>,
    /// [`quadratic_peak`].
    pub quadratic_peak: Option<ContactEstimate>,
}

/// All three localisers on one frame, sharing their sweep over it: what a comparison
/// like Table 3.1 runs on every frame. Equal, to the bit, to calling [`centroid`],
/// [`thresholded_centroid`] with `fraction` and [`quadratic_peak`] with `shape`, and
/// about three quarters of their time together.
pub fn all_estimates(
    frame: &TactileFrame,
    min_total_force_n: f64,
    fraction: f64,
    shape: PeakShape,
) -> AllEstimates {
    let sweep = sweep::<true, true>(&frame.pressure_pa);
    AllEstimates {
        centroid: centroid::from_sweep(frame, min_total_force_n, &sweep),
        thresholded_centroid: centroid::thresholded_from_sweep(
            frame,
            min_total_force_n,
            fraction,
            &sweep,
        ),
        quadratic_peak: peak::from_sweep(frame, min_total_force_n, shape, &sweep),
    }
}

/// Σ_j offset(j)·a_j over columns held as lanes.
#[inline(always)]
fn axial_moment(a: &[F2; PAIRS]) -> f64 {
    let weighted: [F2; PAIRS] = std::array::from_fn(|c| {
        let w = [
            offset_pitches(2 * c, TACTILE_COLS),
            offset_pitches(2 * c + 1, TACTILE_COLS),
        ];
        F2::load(&w).mul(a[c])
    });
    total(&weighted)
}

/// Whether a frame whose pressures sum to `total_pa` is loaded enough to localise:
/// the total force is finite, positive and at least `min_total_force_n`.
#[inline(always)]
fn loaded(frame: &TactileFrame, total_pa: f64, min_total_force_n: f64) -> Option<f64> {
    let total_force_n = total_pa * frame.taxel_area_m2;
    // Plain comparisons, all false for NaN.
    (total_force_n > 0.0 && total_force_n >= min_total_force_n && total_force_n < f64::INFINITY)
        .then_some(total_force_n)
}

/// The estimate at (`arc_pitches`, `axial_pitches`) if the frame is [`loaded`] and the
/// location finite. Deciding after the moments are taken, on the moments too, keeps the
/// compiler from deferring them past the test, which costs it spills of the whole map.
#[inline(always)]
fn accept(
    frame: &TactileFrame,
    total_pa: f64,
    min_total_force_n: f64,
    arc_pitches: f64,
    axial_pitches: f64,
) -> Option<ContactEstimate> {
    let total_force_n = total_pa * frame.taxel_area_m2;
    // `&`, not `&&`: one combined test, not a first test that the moments could wait on.
    let ok = (total_force_n > 0.0)
        & (total_force_n >= min_total_force_n)
        & (total_force_n < f64::INFINITY)
        & (arc_pitches + axial_pitches).is_finite();
    ok.then(|| estimate(frame, arc_pitches, axial_pitches, total_force_n))
}

/// The estimate at (`arc_pitches`, `axial_pitches`) from the array centre.
#[inline(always)]
fn estimate(
    frame: &TactileFrame,
    arc_pitches: f64,
    axial_pitches: f64,
    total_force_n: f64,
) -> ContactEstimate {
    let arc_m = arc_pitches * frame.pitch_m;
    ContactEstimate {
        arc_m,
        axial_m: axial_pitches * frame.pitch_m,
        total_force_n,
        object_angle_rad: arc_m / frame.radius_m,
    }
}
