//! Angle helpers: wrapping to a principal range.
//!
//! Angles are radians in this crate; [`f64::to_degrees`] and [`f64::to_radians`] convert for display.

use std::f64::consts::{PI, TAU};

/// Wraps an angle to the half-open interval (−π, π].
///
/// `wrap_to_pi(a) = a − 2π·k` for the integer `k` that lands the result in (−π, π]. Both `π` and `−π`
/// map to `π`. A non-finite input (±∞ or `NaN`) has no angle and gives `NaN`, so a bad value stays
/// visible instead of turning into a plausible number.
///
/// ```
/// use rbot_core::angles::wrap_to_pi;
/// use std::f64::consts::PI;
/// assert!((wrap_to_pi(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
/// assert_eq!(wrap_to_pi(-PI), PI);
/// assert_eq!(wrap_to_pi(0.25), 0.25);
/// ```
pub fn wrap_to_pi(angle_rad: f64) -> f64 {
    if !angle_rad.is_finite() {
        return f64::NAN;
    }
    if angle_rad > -PI && angle_rad <= PI {
        return angle_rad;
    }
    // rem_euclid gives [0, 2π); shift so that the result lies in (−π, π].
    let r = (angle_rad + PI).rem_euclid(TAU) - PI;
    if r <= -PI { r + TAU } else { r }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn wraps_into_principal_range() {
        for k in -5..=5 {
            let base = 0.3;
            let a = base + f64::from(k) * TAU;
            assert!((wrap_to_pi(a) - base).abs() < 1e-12, "k = {k}");
        }
        assert_eq!(wrap_to_pi(PI), PI, "π stays π");
        assert_eq!(wrap_to_pi(-PI), PI, "−π maps to π");
        assert_eq!(wrap_to_pi(3.0 * PI), PI, "3π maps to π");
        assert!(wrap_to_pi(f64::NAN).is_nan(), "NaN stays visible");
        assert!(wrap_to_pi(f64::INFINITY).is_nan(), "∞ has no angle");
    }
}
