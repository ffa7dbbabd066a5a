//! Numbers in messages, as a person reads them: the one formatter of every dimensional number
//! a message prints (the CLI's unit convention, README "Units", rule 4), here in `model` so the
//! analyses' own errors use it too.

/// A number as a person reads it: up to six significant digits, trailing zeros dropped, and
/// scientific notation beyond 1e6 or below 1e-3 (`1e300`, never 301 digits). Zero is `0`;
/// NaN and infinities print as such.
pub fn readable(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e6).contains(&a) {
        let s = format!("{v:.5e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        return format!("{}e{exponent}", trim_zeros(mantissa));
    }
    let decimals = (5 - a.log10().floor() as i32).max(0) as usize;
    trim_zeros(&format!("{v:.decimals$}"))
}

/// `1.500` -> `1.5`, `2.000` -> `2`; a number without a decimal point is left alone.
fn trim_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_readably() {
        assert_eq!(readable(1e300), "1e300");
        assert_eq!(readable(3760.0), "3760");
        assert_eq!(readable(37.6), "37.6");
        assert_eq!(readable(249.651_234), "249.651");
        assert_eq!(readable(0.19), "0.19");
        assert_eq!(readable(2.5e-4), "2.5e-4");
        assert_eq!(readable(-1.234_567e7), "-1.23457e7");
        assert_eq!(readable(2.500_002_5e-304), "2.5e-304");
        assert_eq!(readable(0.0), "0");
        assert_eq!(readable(f64::INFINITY), "inf");
        for v in [1e-300, 1e308, 123_456.7, 0.001, 999_999.0, -0.001_234_567] {
            assert!(readable(v).len() <= 12, "{v}: {}", readable(v));
        }
    }
}
