//! Range checks for planner options read from files or flags: each names the option and
//! the range it must lie in, so a launch file's mistake is reported, not run.

use crate::error::PlannerError;

fn out_of_range(name: &str, range: String, value: String) -> PlannerError {
    PlannerError::OutOfRange {
        option: name.to_string(),
        range,
        value,
    }
}

/// A number for a message: plain, or in exponent form when very large or small (1e308
/// written out is 309 digits).
fn show(v: f64) -> String {
    if v.is_finite() && v != 0.0 && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// `Ok` when `value` is finite and within `lo..=hi`.
pub(crate) fn within(name: &str, value: f64, lo: f64, hi: f64) -> Result<(), PlannerError> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(out_of_range(
            name,
            format!("between {} and {}", show(lo), show(hi)),
            show(value),
        ))
    }
}

/// `Ok` when `value` is finite and strictly positive, at most `hi`.
pub(crate) fn positive(name: &str, value: f64, hi: f64) -> Result<(), PlannerError> {
    if value.is_finite() && value > 0.0 && value <= hi {
        Ok(())
    } else {
        Err(out_of_range(
            name,
            format!("> 0 and at most {}", show(hi)),
            show(value),
        ))
    }
}

/// `Ok` when the count `value` is within `lo..=hi`.
pub(crate) fn count(name: &str, value: u64, lo: u64, hi: u64) -> Result<(), PlannerError> {
    if (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(out_of_range(
            name,
            format!("between {lo} and {hi}"),
            value.to_string(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_option_and_its_range() {
        assert!(within("a", 0.5, 0.0, 1.0).is_ok());
        assert_eq!(
            within("a", f64::NAN, 0.0, 1.0).unwrap_err().to_string(),
            "a must be between 0 and 1 (got NaN)"
        );
        assert!(positive("t0", 0.0, 1e12).is_err());
        assert_eq!(
            positive("t0", 1e300, 1e12).unwrap_err().to_string(),
            "t0 must be > 0 and at most 1e12 (got 1e300)"
        );
        assert!(count("steps", 0, 1, 10).is_err());
        assert!(count("steps", 10, 1, 10).is_ok());
        // Regression: `within` wrote 1e308 out as 309 digits, and its bounds too.
        assert_eq!(
            within("delta_offset", 1e308, 0.0, 10.0)
                .unwrap_err()
                .to_string(),
            "delta_offset must be between 0 and 10 (got 1e308)"
        );
        assert_eq!(
            within("max_energy", f64::INFINITY, -1e12, 1e12)
                .unwrap_err()
                .to_string(),
            "max_energy must be between -1e12 and 1e12 (got inf)"
        );
    }
}
