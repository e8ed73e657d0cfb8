//! The plain and the thresholded pressure centroid (eq 3.2 and its 50 % variant).

use deft_framework::{TACTILE_ROWS, TactileFrame};

use super::lanes::{F2, PAIRS, largest, load_row, total};
use super::{ContactEstimate, Sweep, accept, axial_moment, loaded, offset_pitches, sweep};

/// The pressure centroid over every taxel (eq 3.2); `None` if the array's total force is
/// below `min_total_force_n` (or not positive).
///
/// Taxels enter with their signed calibrated pressure, as in eq 3.2: zero-mean noise on
/// unloaded taxels then averages out instead of pulling the centroid towards the array
/// centre, as clipping it at zero would. The price is the plain centroid's known weakness:
/// every small reading far from the contact — strip crosstalk, shear-induced strain —
/// biases it (§3.2.2, Fig 3.10c).
pub fn centroid(frame: &TactileFrame, min_total_force_n: f64) -> Option<ContactEstimate> {
    from_sweep(
        frame,
        min_total_force_n,
        &sweep::<true, false>(&frame.pressure_pa),
    )
}

/// [`centroid`] from the column sums and arc moment of a sweep over `frame`.
#[inline(always)]
pub(super) fn from_sweep(
    frame: &TactileFrame,
    min_total_force_n: f64,
    sweep: &Sweep,
) -> Option<ContactEstimate> {
    let total_pa = total(&sweep.sums);
    let arc = sweep.arc_moment.sum() / total_pa;
    let axial = axial_moment(&sweep.sums) / total_pa;
    accept(frame, total_pa, min_total_force_n, arc, axial)
}

/// The pressure centroid over the taxels whose pressure is at least `fraction` of the
/// largest one (the thesis used `fraction` = 0.5, [`super::DEFAULT_THRESHOLD_FRACTION`]);
/// `None` if the array's total force is below `min_total_force_n`.
///
/// `fraction` is clamped to [0, 1]. The force threshold applies to the whole array's
/// total, which is also the reported force; the threshold only chooses which taxels
/// place the contact. Far-field readings below the fraction are ignored, which is what
/// makes this localiser robust to shear (Table 3.1, pin rotation off centre). Its price
/// is quantisation: a point load covers only 2–4 taxels above 50 %, and the estimate
/// jumps when a taxel crosses the cut (exact for a load on a taxel or midway between
/// two, up to about a quarter pitch off in between).
pub fn thresholded_centroid(
    frame: &TactileFrame,
    min_total_force_n: f64,
    fraction: f64,
) -> Option<ContactEstimate> {
    let sweep = sweep::<false, true>(&frame.pressure_pa);
    thresholded_from_sweep(frame, min_total_force_n, fraction, &sweep)
}

/// [`thresholded_centroid`] from the column sums and maxima of a sweep over `frame`.
#[inline(always)]
pub(super) fn thresholded_from_sweep(
    frame: &TactileFrame,
    min_total_force_n: f64,
    fraction: f64,
    sweep: &Sweep,
) -> Option<ContactEstimate> {
    let total_pa = total(&sweep.sums);
    loaded(frame, total_pa, min_total_force_n)?;
    let cut = F2::splat(fraction.clamp(0.0, 1.0) * largest(&sweep.maxima));

    // A second sweep over the taxels that pass the cut only. (Skipping the rows with
    // none, as a point contact would allow, measured slower: the branches cost more
    // than the straight sweep.)
    let mut kept = [F2::splat(0.0); PAIRS];
    let mut kept_arc_moment = F2::splat(0.0);
    for (i, row) in frame.pressure_pa.iter().enumerate() {
        let v = load_row(row).map(|v| v.keep_at_least(cut));
        for c in 0..PAIRS {
            kept[c] = kept[c].add(v[c]);
        }
        let row_sum = v[0].add(v[1]).add(v[2].add(v[3]));
        kept_arc_moment =
            kept_arc_moment.add(F2::splat(offset_pitches(i, TACTILE_ROWS)).mul(row_sum));
    }
    // The maximum taxel always passes, so `kept_pa` > 0 unless `fraction` was NaN,
    // and then the location is NaN and refused.
    let kept_pa = total(&kept);
    let arc = kept_arc_moment.sum() / kept_pa;
    let axial = axial_moment(&kept) / kept_pa;
    accept(frame, total_pa, min_total_force_n, arc, axial)
}
