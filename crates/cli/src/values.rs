//! Flag value parsers: numbers in range are checked when the flags are read, so the error
//! names the flag (clap exits 2).

use clap::builder::TypedValueParser;

/// A finite number > 0.
pub fn positive(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("must be a positive number, got {v}"))
    }
}

/// A finite number >= 0.
pub fn non_negative(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("must be a finite number >= 0, got {v}"))
    }
}

/// A finite number.
pub fn number(s: &str) -> Result<f64, String> {
    let v: f64 = s.trim().parse().map_err(|e| format!("{e}"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("must be a finite number, got {v}"))
    }
}

/// An angle from 0 to 180 degrees.
pub fn half_turn_degrees(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if (0.0..=180.0).contains(&v) {
        Ok(v)
    } else {
        Err(format!("must be between 0 and 180 degrees, got {v}"))
    }
}

/// Most worker threads a command starts: more than this is a typing mistake, not a
/// machine.
pub const MAX_THREADS: usize = 1024;

/// A worker-thread count from 1 to [`MAX_THREADS`].
pub fn threads(s: &str) -> Result<usize, String> {
    count_in(s, 1, MAX_THREADS)
}

/// Vertices around a ring: 3 to [`graspkit::mesh::MAX_SEGMENTS`].
pub fn segments(s: &str) -> Result<usize, String> {
    count_in(s, 3, graspkit::mesh::MAX_SEGMENTS)
}

/// Rings along a shape: 1 to [`graspkit::mesh::MAX_SEGMENTS`].
pub fn rings(s: &str) -> Result<usize, String> {
    count_in(s, 1, graspkit::mesh::MAX_SEGMENTS)
}

fn count_in(s: &str, lo: usize, hi: usize) -> Result<usize, String> {
    let n: usize = s.trim().parse().map_err(|e| format!("{e}"))?;
    if (lo..=hi).contains(&n) {
        Ok(n)
    } else {
        Err(format!("must be between {lo} and {hi}, got {n}"))
    }
}

/// A count of at least 1.
pub fn at_least_one(s: &str) -> Result<usize, String> {
    let n: usize = s.trim().parse().map_err(|e| format!("{e}"))?;
    if n >= 1 {
        Ok(n)
    } else {
        Err("must be at least 1".into())
    }
}

/// A count of at least 1 (u64).
pub fn at_least_one_u64(s: &str) -> Result<u64, String> {
    let n: u64 = s.trim().parse().map_err(|e| format!("{e}"))?;
    if n >= 1 {
        Ok(n)
    } else {
        Err("must be at least 1".into())
    }
}

/// A size in bytes: a whole number with an optional K, M or G (powers of 1024), at least 1.
pub fn byte_size(s: &str) -> Result<u64, String> {
    let t = s.trim();
    let (digits, shift) = match t.char_indices().last() {
        Some((i, c)) if c.eq_ignore_ascii_case(&'k') => (&t[..i], 10),
        Some((i, c)) if c.eq_ignore_ascii_case(&'m') => (&t[..i], 20),
        Some((i, c)) if c.eq_ignore_ascii_case(&'g') => (&t[..i], 30),
        _ => (t, 0),
    };
    let n: u64 = digits
        .trim()
        .parse()
        .map_err(|_| format!("expected a size such as 4096, 64K, 16M or 1G, got '{s}'"))?;
    n.checked_mul(1 << shift)
        .filter(|&b| b >= 1)
        .ok_or_else(|| format!("must be between 1 byte and 2^64 bytes, got '{s}'"))
}

/// A flag taking one of the names the library's values `all` serialize as, so that flags,
/// launch files and JSON reports share one vocabulary (and `--help` lists them).
pub fn named<T>(all: &'static [T]) -> impl TypedValueParser<Value = T>
where
    T: serde::Serialize + Clone + Send + Sync + 'static,
{
    let named: Vec<(String, T)> = all
        .iter()
        .filter_map(|v| {
            Some((
                serde_json::to_value(v).ok()?.as_str()?.to_owned(),
                v.clone(),
            ))
        })
        .collect();
    let names: Vec<String> = named.iter().map(|(n, _)| n.clone()).collect();
    clap::builder::PossibleValuesParser::new(names).try_map(move |s| {
        named
            .iter()
            .find(|(n, _)| *n == s)
            .map(|(_, v)| v.clone())
            .ok_or_else(|| format!("unknown value '{s}'"))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_enforced() {
        assert_eq!(positive("0.5"), Ok(0.5));
        assert!(positive("0").is_err() && positive("-1").is_err() && positive("inf").is_err());
        assert!(positive("NaN").is_err() && positive("abc").is_err());
        assert_eq!(non_negative("0"), Ok(0.0));
        assert!(non_negative("-0.1").is_err());
        assert!(half_turn_degrees("180").is_ok() && half_turn_degrees("200").is_err());
        assert_eq!(threads("2"), Ok(2));
        assert!(threads("0").is_err() && threads("100000").is_err());
        assert!(at_least_one("0").is_err() && at_least_one_u64("0").is_err());
    }

    #[test]
    fn named_values_are_the_library_s_names() {
        let cmd = clap::Command::new("t");
        let parser = named(&graspkit::PlannerName::ALL);
        let parse = |s: &str| parser.parse_ref(&cmd, None, std::ffi::OsStr::new(s));
        assert_eq!(
            parse("antipodal").unwrap(),
            graspkit::PlannerName::Antipodal
        );
        assert_eq!(parse("sa").unwrap(), graspkit::PlannerName::Sa);
        let e = parse("annealing").unwrap_err().to_string();
        assert!(e.contains("sa, normal, antipodal"), "{e}");
    }

    #[test]
    fn sizes_take_binary_suffixes_and_refuse_nonsense() {
        assert_eq!(byte_size("4096"), Ok(4096));
        assert_eq!(byte_size("64k"), Ok(64 << 10));
        assert_eq!(byte_size("16M"), Ok(16 << 20));
        assert_eq!(byte_size("1G"), Ok(1 << 30));
        for bad in ["", "0", "-1", "1.5M", "12Q", "99999999999G"] {
            assert!(byte_size(bad).is_err(), "{bad}");
        }
    }
}
