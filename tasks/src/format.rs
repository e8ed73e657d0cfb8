//! How numbers are shown to people: one rule for summaries, expectations and tables.

/// A number with about four significant digits, in plain notation when that reads well
/// (0.0312, 2.2013, 786.3) and in scientific notation for small values (3.700e-5).
pub fn number(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs();
    if magnitude == 0.0 {
        return "0".to_owned();
    }
    if (1e-3..1e5).contains(&magnitude) {
        let decimals = (3 - magnitude.log10().floor() as i32).clamp(0, 6) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.3e}")
    }
}

#[cfg(test)]
mod tests {
    use super::number;

    #[test]
    fn four_significant_digits() {
        assert_eq!(number(2.20137), "2.201");
        assert_eq!(number(0.0312345), "0.03123");
        assert_eq!(number(786.34), "786.3");
        assert_eq!(number(3.7e-5), "3.700e-5");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(f64::NAN), "NaN");
    }
}
