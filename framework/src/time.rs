//! Simulated time: integer nanoseconds, so that multi-rate schedules never drift and
//! the same seed gives a bit-identical run.

/// A point or span of simulated time, in nanoseconds since the run started.
pub type Nanos = u64;

/// Nanoseconds in one second.
pub const NANOS_PER_SECOND: Nanos = 1_000_000_000;

/// Converts seconds to nanoseconds, rounding to the nearest nanosecond.
///
/// Returns `None` for negative, non-finite, or unrepresentably large values, so callers
/// can turn bad input into an error instead of a silent clamp.
pub fn seconds_to_nanos(seconds: f64) -> Option<Nanos> {
    if !seconds.is_finite() || seconds < 0.0 || seconds > (u64::MAX / 2) as f64 / 1e9 {
        return None;
    }
    Some((seconds * 1e9).round() as Nanos)
}

/// Converts nanoseconds to seconds.
pub fn nanos_to_seconds(nanos: Nanos) -> f64 {
    // Division, not multiplication by 1e-9: exact to the nearest double below 2⁵³ ns,
    // so a 30 ms tick reads 0.03, not 0.030000000000000002.
    nanos as f64 / NANOS_PER_SECOND as f64
}

/// Converts a rate in hertz to a period in nanoseconds (`None` if the rate is not
/// positive and finite, or the period would round to zero).
pub fn hertz_to_period(hz: f64) -> Option<Nanos> {
    if !hz.is_finite() || hz <= 0.0 {
        return None;
    }
    seconds_to_nanos(1.0 / hz).filter(|&p| p > 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_round_trip_and_reject_bad_input() {
        assert_eq!(seconds_to_nanos(0.002), Some(2_000_000));
        assert_eq!(nanos_to_seconds(2_000_000), 0.002);
        assert_eq!(hertz_to_period(500.0), Some(2_000_000));
        assert_eq!(seconds_to_nanos(-1.0), None);
        assert_eq!(seconds_to_nanos(f64::NAN), None);
        assert_eq!(hertz_to_period(0.0), None);
    }
}
