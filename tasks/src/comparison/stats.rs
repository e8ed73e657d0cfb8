//! The statistics of a comparison over a run set's values, one per seed, and the two
//! ways of combining values. Every one is NaN when any value it reads is NaN: a run
//! that could not measure its metric must fail the row, not drop out of it.

use super::spec::Statistic;

/// `stat` of `values` (one per seed): NaN if any is NaN, if there are none, or for
/// `Sd` with fewer than two.
pub fn statistic(stat: Statistic, values: &[f64]) -> f64 {
    if values.is_empty() || values.iter().any(|v| v.is_nan()) {
        return f64::NAN;
    }
    let n = values.len() as f64;
    let mean = || values.iter().sum::<f64>() / n;
    match stat {
        Statistic::Mean => mean(),
        Statistic::MeanAbs => values.iter().map(|v| v.abs()).sum::<f64>() / n,
        Statistic::Min => values.iter().copied().fold(f64::INFINITY, f64::min),
        Statistic::Max => values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        // The sample standard deviation: the seeds are a sample of the runs the
        // scenario can give, as the thesis's trials were of the experiment's.
        Statistic::Sd if values.len() < 2 => f64::NAN,
        Statistic::Sd => {
            let m = mean();
            (values.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
        }
    }
}

/// `a / b`; NaN when `b` is 0 or either is not finite, so a ratio to nothing never
/// lands in an `AtMost` band as −∞ would.
pub fn ratio(a: f64, b: f64) -> f64 {
    if !a.is_finite() || !b.is_finite() || b == 0.0 {
        f64::NAN
    } else {
        a / b
    }
}

/// `a − b` (NaN when either is NaN, as subtraction gives).
pub fn difference(a: f64, b: f64) -> f64 {
    a - b
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: [f64; 5] = [2.0, 4.0, 4.0, 5.0, -3.0];

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn the_statistics_of_a_known_sample() {
        assert!(close(statistic(Statistic::Mean, &SAMPLE), 12.0 / 5.0));
        assert!(close(statistic(Statistic::MeanAbs, &SAMPLE), 18.0 / 5.0));
        assert_eq!(statistic(Statistic::Min, &SAMPLE), -3.0);
        assert_eq!(statistic(Statistic::Max, &SAMPLE), 5.0);
        // Deviations from 2.4: -0.4, 1.6, 1.6, 2.6, -5.4; squares sum to 41.2.
        assert!(close(
            statistic(Statistic::Sd, &SAMPLE),
            (41.2_f64 / 4.0).sqrt()
        ));
    }

    #[test]
    fn sd_divides_by_n_minus_one() {
        // Population sd of [1, 3] is 1; the sample sd is √2.
        assert!(close(statistic(Statistic::Sd, &[1.0, 3.0]), 2f64.sqrt()));
        assert_eq!(statistic(Statistic::Sd, &[7.0, 7.0, 7.0]), 0.0);
    }

    #[test]
    fn one_nan_makes_every_statistic_nan() {
        let with_nan = [1.0, f64::NAN, 3.0];
        for stat in [
            Statistic::Mean,
            Statistic::Sd,
            Statistic::Min,
            Statistic::Max,
            Statistic::MeanAbs,
        ] {
            assert!(statistic(stat, &with_nan).is_nan(), "{stat:?}");
            assert!(statistic(stat, &[]).is_nan(), "{stat:?} of nothing");
        }
        assert!(statistic(Statistic::Sd, &[1.0]).is_nan(), "sd of one value");
        assert_eq!(statistic(Statistic::Mean, &[1.0]), 1.0);
    }

    #[test]
    fn ratio_and_difference() {
        assert_eq!(ratio(3.0, 4.0), 0.75);
        assert!(ratio(-1.0, 0.0).is_nan(), "a ratio to zero is no number");
        assert!(ratio(1.0, f64::INFINITY).is_nan());
        assert!(ratio(f64::NAN, 1.0).is_nan());
        assert_eq!(difference(3.0, 4.0), -1.0);
        assert!(difference(f64::NAN, 1.0).is_nan());
    }
}
