//! Peak localisation: a three-point quadratic fit around the maximum (§3.2.2), with
//! row averaging for line contacts (§3.4.4).

use deft_framework::{TACTILE_COLS, TACTILE_ROWS, TactileFrame};
use serde::{Deserialize, Serialize};

use super::lanes::{largest, total, unpack};
use super::{ContactEstimate, PressureMap, Sweep, estimate, loaded, offset_pitches, sum, sweep};

/// What contact [`quadratic_peak`] fits.
///
/// A flat object against the cylinder touches it along a line parallel to the axis. Along
/// such a line the largest taxel jumps from column to column with edge effects and uneven
/// loading, and a fit around the single largest taxel jumps with it (Fig 3.14a). The
/// thesis's fix is to average across the line before fitting (§3.4.4), which is what the
/// line shapes do.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PeakShape {
    /// A point contact: fit around the largest taxel, along its column for the arc and
    /// along its row for the axial position.
    Point,
    /// A line contact parallel to the cylinder axis (a flat face): the arc is the
    /// quadratic peak of the row sums (each the sum across the line), and the axial
    /// position, which a line does not have, is the line's centre of pressure: the
    /// pressure centroid along the axis of the rows whose sum is at least half the
    /// largest row sum (so far-field readings off the line do not enter).
    LineAlongAxis,
    /// A line contact around the circumference (a thin rod across the fingertip): as
    /// `LineAlongAxis` with rows and columns exchanged.
    LineAroundCircumference,
    /// Decide per frame. Count the taxels at or above half the largest one in its row and
    /// in its column (the half-maximum extents along the axis and around the
    /// circumference). An extent of at least [`LINE_MIN_EXTENT`] taxels that is at least
    /// twice the other one is a line in that direction; anything else is a point.
    /// A point load under the 2.4 mm skin spreads over 2–3 taxels both ways and a flat
    /// face over most of the array's length, so the two are far apart.
    #[default]
    Auto,
}

/// Half-maximum extent, in taxels, from which [`PeakShape::Auto`] may call a contact a
/// line (half the array).
pub const LINE_MIN_EXTENT: usize = 4;

/// The contact location at the interpolated pressure peak; `None` if the array's total
/// force is below `min_total_force_n` (or not positive).
///
/// In each direction a parabola is put through the largest value and its two neighbours,
/// and its vertex, which is always within half a pitch of the largest value, is the
/// estimate. At the edge of the array the missing neighbour is taken as zero pressure —
/// nothing is sensed beyond the edge — so the estimate can move from the edge taxel
/// towards the array, never past the edge, and is continuous where the maximum moves
/// from the last-but-one taxel to the last. A contact beyond the edge therefore reads as
/// the edge taxel. A fit on a sampled bell-shaped load is exact for a load centred on a
/// taxel or midway between two, and biased towards the nearer of those in between, by up
/// to about a tenth of a pitch (0.17 mm for a bell of σ = 1.5 mm on the 2 mm pitch).
pub fn quadratic_peak(
    frame: &TactileFrame,
    min_total_force_n: f64,
    shape: PeakShape,
) -> Option<ContactEstimate> {
    let sweep = sweep::<false, true>(&frame.pressure_pa);
    from_sweep(frame, min_total_force_n, shape, &sweep)
}

/// [`quadratic_peak`] from the column sums and maxima of a sweep over `frame`.
#[inline(always)]
pub(super) fn from_sweep(
    frame: &TactileFrame,
    min_total_force_n: f64,
    shape: PeakShape,
    sweep: &Sweep,
) -> Option<ContactEstimate> {
    let p = &frame.pressure_pa;
    let (sums, maxima) = (&sweep.sums, &sweep.maxima);
    let total_force_n = loaded(frame, total(sums), min_total_force_n)?;

    // The largest taxel: its column from the column maxima, then its row.
    let best = largest(maxima);
    let col_max = unpack(maxima);
    let bj = first_equal(&col_max, best);
    let column: [f64; TACTILE_ROWS] = std::array::from_fn(|i| p[i][bj]);
    let bi = first_equal(&column, best);

    let shape = match shape {
        PeakShape::Auto => auto_shape(p, &column, bi, best),
        s => s,
    };
    let (arc, axial) = match shape {
        PeakShape::LineAlongAxis => {
            let rows: [f64; TACTILE_ROWS] = std::array::from_fn(|i| sum(&p[i]));
            let ri = argmax(&rows);
            let line = line_profile_along_axis(p, &rows, rows[ri]);
            (peak_at(&rows, ri), centroid_of(&line))
        }
        PeakShape::LineAroundCircumference => {
            let cols = unpack(sums);
            let cj = argmax(&cols);
            let line = line_profile_around(p, &cols, cols[cj]);
            (centroid_of(&line), peak_at(&cols, cj))
        }
        _ => (peak_at(&column, bi), peak_at(&p[bi], bj)),
    };
    Some(estimate(frame, arc, axial, total_force_n))
}

/// The interpolated peak of `a` around its maximum at `k`, in pitches from the centre.
#[inline(always)]
fn peak_at<const N: usize>(a: &[f64; N], k: usize) -> f64 {
    let before = if k > 0 { a[k - 1] } else { 0.0 };
    let after = if k + 1 < N { a[k + 1] } else { 0.0 };
    offset_pitches(k, N) + vertex(before, a[k], after)
}

/// Vertex of the parabola through (−1, `before`), (0, `at`), (1, `after`), for `at` the
/// largest of the three; 0 for a flat top.
#[inline(always)]
fn vertex(before: f64, at: f64, after: f64) -> f64 {
    let curvature = before - 2.0 * at + after;
    if curvature < 0.0 {
        (0.5 * (before - after) / curvature).clamp(-0.5, 0.5)
    } else {
        0.0
    }
}

#[inline(always)]
fn argmax<const N: usize>(a: &[f64; N]) -> usize {
    let mut k = 0;
    for (i, &v) in a.iter().enumerate() {
        if v > a[k] {
            k = i;
        }
    }
    k
}

/// Centroid of a profile in pitches from the centre (0 if the profile does not sum to a
/// positive value, which only noise far above the contact can cause).
#[inline(always)]
fn centroid_of<const N: usize>(a: &[f64; N]) -> f64 {
    let total = sum(a);
    if total > 0.0 {
        super::first_moment(a) / total
    } else {
        0.0
    }
}

/// The first index holding `value` (0 if none does), without an early exit.
#[inline(always)]
fn first_equal<const N: usize>(a: &[f64; N], value: f64) -> usize {
    let mut k = 0;
    for i in (0..N).rev() {
        if a[i] == value {
            k = i;
        }
    }
    k
}

/// Per column, the sum over the rows whose row sum is at least half the largest,
/// `best_row`: the pressure along the line, without the far field.
#[inline(always)]
fn line_profile_along_axis(
    p: &PressureMap,
    rows: &[f64; TACTILE_ROWS],
    best_row: f64,
) -> [f64; TACTILE_COLS] {
    let mut out = [0.0; TACTILE_COLS];
    for (row, &row_sum) in p.iter().zip(rows) {
        let keep = if row_sum >= 0.5 * best_row { 1.0 } else { 0.0 };
        for j in 0..TACTILE_COLS {
            out[j] += keep * row[j];
        }
    }
    out
}

/// Per row, the sum over the columns whose column sum is at least half the largest.
#[inline(always)]
fn line_profile_around(
    p: &PressureMap,
    cols: &[f64; TACTILE_COLS],
    best_col: f64,
) -> [f64; TACTILE_ROWS] {
    let keep = cols.map(|c| if c >= 0.5 * best_col { 1.0 } else { 0.0 });
    std::array::from_fn(|i| {
        let mut s = [0.0; TACTILE_COLS];
        for j in 0..TACTILE_COLS {
            s[j] = keep[j] * p[i][j];
        }
        sum(&s)
    })
}

/// The shape [`PeakShape::Auto`] picks for a frame whose largest taxel is `best` at
/// (`bi`, `bj`), with `column` its column.
#[inline(always)]
fn auto_shape(p: &PressureMap, column: &[f64; TACTILE_ROWS], bi: usize, best: f64) -> PeakShape {
    let half = 0.5 * best;
    let along: usize = p[bi].iter().map(|&v| usize::from(v >= half)).sum();
    let around: usize = column.iter().map(|&v| usize::from(v >= half)).sum();
    if along >= LINE_MIN_EXTENT && along >= 2 * around {
        PeakShape::LineAlongAxis
    } else if around >= LINE_MIN_EXTENT && around >= 2 * along {
        PeakShape::LineAroundCircumference
    } else {
        PeakShape::Point
    }
}
