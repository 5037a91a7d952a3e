//! Number formatting for display: readable at ordinary sizes, honest at extreme ones.

/// Below this, a residual (how far a computed pose is from its target) is rounding: shown as
/// "< 1e-12" rather than as digits that change with every build of the kernels.
pub const ROUNDING_LEVEL: f64 = 1e-12;

/// A residual or difference that should be zero: `< 1e-12` when it is rounding (below
/// [`ROUNDING_LEVEL`]), else [`number`] with 2 significant digits (`NaN` and `∞` spelled out).
///
/// ```
/// use rbot_lessons::format::residual;
/// assert_eq!(residual(3.1e-16), "< 1e-12");
/// assert_eq!(residual(2.5e-3), "0.0025");
/// assert_eq!(residual(f64::NAN), "NaN");
/// ```
pub fn residual(x: f64) -> String {
    if x.abs() < ROUNDING_LEVEL {
        "< 1e-12".to_owned()
    } else {
        number(x, 2)
    }
}

/// Formats `x` with about `significant` significant digits: plain notation for magnitudes in
/// [10⁻³, 10⁵), scientific otherwise, and `0`, `∞`, `−∞`, `NaN` spelled out (a `NaN` is shown, not
/// hidden).
///
/// ```
/// use rbot_lessons::format::number;
/// assert_eq!(number(1.0, 4), "1.000");
/// assert_eq!(number(-0.61803, 3), "-0.618");
/// assert_eq!(number(0.0012345, 3), "0.00123");
/// assert_eq!(number(12345.6, 3), "12346");
/// assert_eq!(number(1.2e-17, 3), "1.20e-17");
/// assert_eq!(number(0.0, 3), "0");
/// assert_eq!(number(f64::INFINITY, 3), "∞");
/// assert_eq!(number(f64::NAN, 3), "NaN");
/// ```
pub fn number(x: f64, significant: usize) -> String {
    let significant = significant.clamp(1, 17);
    if x.is_nan() {
        return "NaN".to_owned();
    }
    if x.is_infinite() {
        return if x > 0.0 {
            "∞".to_owned()
        } else {
            "−∞".to_owned()
        };
    }
    if x == 0.0 {
        return "0".to_owned();
    }
    let magnitude = x.abs();
    if (1e-3..1e5).contains(&magnitude) {
        // With the decimal exponent e = ⌊log₁₀ |x|⌋ ∈ [−3, 4], `significant` digits need
        // significant − 1 − e decimals; `powers` counts the powers of ten ≤ |x| from 10⁻², so
        // e = powers − 3.
        let powers = [1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4]
            .iter()
            .filter(|&&p| magnitude >= p)
            .count();
        let decimals = (significant + 2).saturating_sub(powers);
        format!("{x:.decimals$}")
    } else {
        let decimals = significant - 1;
        format!("{x:.decimals$e}")
    }
}

/// An angle in radians shown in degrees with one decimal and the degree sign: `90.0°` (and
/// `0.0°`, not `-0.0°`, for a tiny negative angle).
///
/// ```
/// use rbot_lessons::format::degrees;
/// assert_eq!(degrees(std::f64::consts::FRAC_PI_2), "90.0°");
/// assert_eq!(degrees(-1e-9), "0.0°");
/// assert_eq!(degrees(-0.5f64.to_radians()), "-0.5°");
/// ```
pub fn degrees(rad: f64) -> String {
    if rad.is_finite() {
        format!("{}°", decimal(rad.to_degrees(), 1))
    } else {
        number(rad, 3)
    }
}

/// `x` with `decimals` decimals and no padding, a negative number that rounds to zero written
/// without its sign; non-finite values spelled out as in [`number`].
///
/// ```
/// use rbot_lessons::format::decimal;
/// assert_eq!(decimal(-0.0000001, 3), "0.000");
/// assert_eq!(decimal(-0.04, 1), "0.0");
/// assert_eq!(decimal(-2.2204, 2), "-2.22");
/// ```
pub fn decimal(x: f64, decimals: usize) -> String {
    if !x.is_finite() {
        return number(x, 3);
    }
    let mut s = format!("{x:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s.remove(0);
    }
    s
}

/// Fixed-point with `decimals` decimals, right-aligned to 8 characters, `-0.000` written as `0.000`;
/// non-finite values spelled out as in [`number`].
///
/// ```
/// use rbot_lessons::format::fixed;
/// assert_eq!(fixed(1.1e-16, 3), "   0.000");
/// assert_eq!(fixed(-0.0000001, 3), "   0.000");
/// assert_eq!(fixed(-2.2204, 3), "  -2.220");
/// ```
pub fn fixed(x: f64, decimals: usize) -> String {
    format!("{:>8}", decimal(x, decimals))
}
/// A vector written compactly for a prompt: `(1, -2, 0.5)`.
pub fn compact(v: &[f64]) -> String {
    format!(
        "({})",
        v.iter()
            .map(|x| crate::url_state::format_number(*x, 3))
            .collect::<Vec<_>>()
            .join(", ")
    )
}
