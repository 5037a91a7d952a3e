//! A branch-free `(sin x, cos x)` for the product-of-exponentials kernels.
//!
//! The sines and cosines of the joint angles (one pair per joint) are a large share of the
//! kinematics kernels' time (a quarter of the space Jacobian's with glibc's `sincos`, more with the
//! software `sin_cos` of the wasm build). The platform's `sin_cos` handles every argument up to
//! `f64::MAX` with branches for its range reduction and its quadrant; joint angles are small
//! numbers, evaluated a chain at a time, so a straight-line version lets the compiler evaluate the
//! joints side by side in SIMD lanes. For `|x| ≤` [`REDUCED_RANGE`]:
//!
//! ```text
//! k = round(x · 2/π),   r = x − k·π/2 ∈ [−π/4, π/4]      (Cody–Waite: π/2 = P₁ + P₂, P₁ with 33
//!                                                          significant bits, so k·P₁ is exact)
//! sin r = r + r z (S₁ + z S₂ + … + z⁵ S₆),               z = r²  (by Estrin's scheme)
//! cos r = 1 − z/2 + z² (C₁ + z C₂ + … + z⁵ C₆)
//! (sin x, cos x) = (sin r, cos r), (cos r, −sin r), (−sin r, −cos r), (−cos r, sin r)  for k mod 4 = 0…3
//! ```
//!
//! with the minimax coefficients of fdlibm's `__kernel_sin` / `__kernel_cos` (both polynomials
//! are within one unit in the last place on `[−π/4, π/4]`). `P₂` carries π/2 to 86 bits, so the
//! reduced argument is off by at most `|k| · 2⁻⁸⁶ · π/2` — below `10⁻²⁰` for the range used. Larger
//! and non-finite arguments go to the platform's `sin_cos` (the same NaN for NaN and ±∞).

/// Up to this `|x|` the reduction above is used; beyond it, `f64::sin_cos`.
pub const REDUCED_RANGE: f64 = 65_536.0;

/// `(sin x, cos x)`, absolute error below `2.3 · 10⁻¹⁶` for `|x| ≤` [`REDUCED_RANGE`] and equal
/// to `x.sin_cos()` elsewhere (see the module docs for the formulas).
#[inline(always)]
#[must_use]
#[allow(
    clippy::inline_always,
    reason = "called once per joint in loops the compiler should interleave"
)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() > REDUCED_RANGE {
        return x.sin_cos();
    }
    reduced(x)
}

/// [`sin_cos`] of every element: `out[i] = sin_cos(xs[i])`, the same numbers. When every element
/// is within [`REDUCED_RANGE`] (the usual case) the lanes are evaluated together without a branch,
/// which the compiler turns into SIMD instructions; otherwise element by element.
#[inline(always)]
#[must_use]
#[allow(
    clippy::inline_always,
    reason = "the array stays in registers only when inlined into the kinematics loops"
)]
pub fn sin_cos_array<const N: usize>(xs: &[f64; N]) -> [(f64, f64); N] {
    if xs.iter().all(|x| x.abs() <= REDUCED_RANGE) {
        std::array::from_fn(|i| reduced(xs[i]))
    } else {
        std::array::from_fn(|i| sin_cos(xs[i]))
    }
}

/// The straight-line evaluation for `|x| ≤` [`REDUCED_RANGE`] (no branch, so it vectorises).
#[inline(always)]
#[allow(
    clippy::inline_always,
    reason = "must inline into the lanes of sin_cos_array"
)]
fn reduced(x: f64) -> (f64, f64) {
    // 33 leading bits of π/2, and the next 53 bits; then fdlibm's kernel coefficients (bit
    // patterns, with their decimal values).
    const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000); // 1.5707963267341256
    const PIO2_1T: f64 = f64::from_bits(0x3DD0_B461_1A62_6331); // 6.077100506506192e-11
    const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549); // -0.16666666666666632
    const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6); // 0.00833333333332249
    const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5); // -0.0001984126982985795
    const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D); // 2.7557313707070068e-06
    const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB); // -2.5050760253406863e-08
    const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C); // 1.58969099521155e-10
    const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C); // 0.0416666666666666
    const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177); // -0.001388888888887411
    const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590); // 2.480158728947673e-05
    const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD); // -2.7557314351390663e-07
    const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4); // 2.087572321298175e-09
    const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4); // -1.1359647557788195e-11
    // Adding 1.5 · 2⁵² rounds x · 2/π to the nearest integer (ties to even, the default rounding
    // mode) and leaves that integer in the low bits of the sum: no rounding instruction (which
    // the baseline x86-64 target lacks) and no float-to-integer conversion.
    const SHIFTER: f64 = 6_755_399_441_055_744.0;
    let t = x * std::f64::consts::FRAC_2_PI + SHIFTER;
    let k = t - SHIFTER;
    let r = (x - k * PIO2_1) - k * PIO2_1T;
    let z = r * r;
    // Estrin's scheme: the same polynomials in three independent pairs (a shorter chain of
    // dependent operations than Horner's).
    let z2 = z * z;
    let z4 = z2 * z2;
    let s = r + r * z * ((S1 + z * S2) + z2 * (S3 + z * S4) + z4 * (S5 + z * S6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c = w + (((1.0 - w) - hz) + z2 * ((C1 + z * C2) + z2 * (C3 + z * C4) + z4 * (C5 + z * C6)));
    // Quadrant q = k mod 4: the low bits of t's mantissa (two's complement, so right for k < 0).
    // Odd quadrants swap sine and cosine (selected with a bit mask, not a branch); sin is negated
    // in quadrants 2 and 3, cos in quadrants 1 and 2.
    let q = t.to_bits();
    let swap = (q & 1).wrapping_neg();
    let (sb, cb) = (s.to_bits(), c.to_bits());
    let a = (sb & !swap) | (cb & swap);
    let b = (cb & !swap) | (sb & swap);
    let sin_sign = ((q >> 1) & 1) << 63;
    let cos_sign = (((q + 1) >> 1) & 1) << 63;
    (f64::from_bits(a ^ sin_sign), f64::from_bits(b ^ cos_sign))
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// The largest absolute difference from the platform's `sin_cos` over `xs`.
    fn worst(xs: impl Iterator<Item = f64>) -> (f64, f64) {
        xs.map(|x| {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            ((s - s0).abs().max((c - c0).abs()), x)
        })
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
    }

    #[test]
    fn matches_the_platform_within_two_ulps_of_one_on_joint_ranges() {
        // A dense sweep of ±4π (every joint range of the presets and the sliders) ...
        let (e, x) = worst(
            (-400_000..=400_000).map(|i| f64::from(i) * (4.0 * std::f64::consts::PI / 400_000.0)),
        );
        assert!(e <= 2.3e-16, "error {e:e} at x = {x}");
        // ... the quadrant boundaries and their neighbours ...
        let (e, x) = worst((-64..=64).flat_map(|k| {
            let b = f64::from(k) * std::f64::consts::FRAC_PI_4;
            [b.next_down(), b, b.next_up()]
        }));
        assert!(e <= 2.3e-16, "error {e:e} at x = {x}");
        // ... and sparse samples up to the end of the reduced range.
        let (e, x) = worst(
            (0..20_000).map(|i| -REDUCED_RANGE + f64::from(i) * (2.0 * REDUCED_RANGE / 19_999.0)),
        );
        assert!(e <= 2.3e-16, "error {e:e} at x = {x}");
    }

    #[test]
    fn tiny_and_signed_arguments_keep_their_relative_accuracy() {
        for x in [1e-300, 1e-20, 1e-9, 1e-5, f64::MIN_POSITIVE, 5e-324] {
            for x in [x, -x] {
                let (s, c) = sin_cos(x);
                assert!(
                    (s - x.sin()).abs() <= f64::EPSILON * x.abs(),
                    "sin {x:e}: {s:e}"
                );
                assert!((c - x.cos()).abs() <= f64::EPSILON, "cos {x:e}: {c}");
            }
        }
        let (s, c) = sin_cos(0.0);
        assert_eq!((s.to_bits(), c), (0.0_f64.to_bits(), 1.0));
    }

    #[test]
    fn outside_the_reduced_range_it_is_the_platform_function() {
        for x in [
            REDUCED_RANGE.next_up(),
            -1e6,
            1e22,
            f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            assert_eq!(s.to_bits(), s0.to_bits(), "sin {x:e}");
            assert_eq!(c.to_bits(), c0.to_bits(), "cos {x:e}");
        }
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
    }

    #[test]
    fn the_array_form_gives_the_same_numbers_lane_by_lane() {
        let inside: [f64; 8] = std::array::from_fn(|i| 1.7 * i as f64 - 6.0);
        let mixed = [
            0.3,
            f64::NAN,
            -2.0,
            1e9,
            f64::INFINITY,
            0.0,
            -7.0,
            REDUCED_RANGE,
        ];
        for xs in [inside, mixed] {
            let out = sin_cos_array(&xs);
            for (x, (s, c)) in xs.iter().zip(out) {
                let (s0, c0) = sin_cos(*x);
                assert!(
                    s.to_bits() == s0.to_bits() || (s.is_nan() && s0.is_nan()),
                    "sin {x}"
                );
                assert!(
                    c.to_bits() == c0.to_bits() || (c.is_nan() && c0.is_nan()),
                    "cos {x}"
                );
            }
        }
    }

    #[test]
    fn pythagoras_holds_to_rounding() {
        for i in 0..10_000 {
            let x = f64::from(i) * 0.012_345 - 60.0;
            let (s, c) = sin_cos(x);
            assert!((s * s + c * c - 1.0).abs() <= 4.0 * f64::EPSILON, "x = {x}");
        }
    }
}
