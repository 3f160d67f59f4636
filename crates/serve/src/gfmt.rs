//! Numbers as SimSpark prints them.
//!
//! The monitor's scene graph is written with C++ streams at their default precision: `%g`
//! with 6 significant digits (`-8.74228e-08`, `0.396076`, `1e+06`, `-0`). Percepts use
//! `%.2f` (`-0.00` included), which Rust's `{:.2}` already matches.

use std::fmt::Write;

/// Appends `v` as C's `%g` (precision 6) would print it.
pub fn push_g(out: &mut String, v: f64) {
    if v.is_nan() {
        out.push_str("nan");
        return;
    }
    if v.is_infinite() {
        out.push_str(if v > 0.0 { "inf" } else { "-inf" });
        return;
    }
    if v == 0.0 {
        out.push_str(if v.is_sign_negative() { "-0" } else { "0" });
        return;
    }
    // The exponent after rounding to 6 significant digits decides the style (C99 7.21.6.1).
    let sci = format!("{v:.5e}");
    let (mant, exp) = sci.split_once('e').expect("{:e} has an exponent");
    let exp: i32 = exp.parse().expect("{:e} exponent is an integer");
    if !(-4..6).contains(&exp) {
        out.push_str(trim_zeros(mant));
        let _ = write!(out, "e{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs());
    } else {
        let decimals = (5 - exp) as usize;
        let fixed = format!("{v:.decimals$}");
        out.push_str(trim_zeros(&fixed));
    }
}

fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn g(v: f64) -> String {
        let mut s = String::new();
        push_g(&mut s, v);
        s
    }

    #[test]
    fn matches_cpp_stream_output_seen_in_real_monitor_messages() {
        // Values copied from a full state of the real rcssserver3d (tests/data).
        assert_eq!(g(-8.742278e-08), "-8.74228e-08");
        assert_eq!(g(0.3960759), "0.396076");
        assert_eq!(g(1e6), "1e+06");
        assert_eq!(g(-0.0), "-0");
        assert_eq!(g(1.0), "1");
        assert_eq!(g(-15.3), "-15.3");
        assert_eq!(g(0.0417605), "0.0417605");
        assert_eq!(g(1.91069e-15), "1.91069e-15");
        assert_eq!(g(-0.9100006), "-0.910001");
        assert_eq!(g(123456.7), "123457");
        assert_eq!(g(1234567.0), "1.23457e+06");
        assert_eq!(g(0.0001), "0.0001");
        assert_eq!(g(0.00001), "1e-05");
        // Rounding that carries into a new digit changes the exponent: 9.999995 -> 10.
        assert_eq!(g(9.9999996), "10");
        assert_eq!(g(f64::NAN), "nan");
    }
}
