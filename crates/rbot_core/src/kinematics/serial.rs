//! Forward kinematics and Jacobians of spatial serial chains by the product of exponentials.
//!
//! With space screw axes `Sᵢ`, body screw axes `Bᵢ = Ad_{M⁻¹} Sᵢ` and home pose `M`
//! (see [`crate::robot`]):
//!
//! ```text
//! space form:  T(θ) = e^{[S₁]θ₁} e^{[S₂]θ₂} ⋯ e^{[Sₙ]θₙ} M
//! body form:   T(θ) = M e^{[B₁]θ₁} e^{[B₂]θ₂} ⋯ e^{[Bₙ]θₙ}
//! space Jacobian column i:  Jˢᵢ = Ad_{e^{[S₁]θ₁}⋯e^{[Sᵢ₋₁]θᵢ₋₁}} Sᵢ      (Jˢ₁ = S₁)
//! body Jacobian column i:   Jᵇᵢ = Ad_{e^{−[Bₙ]θₙ}⋯e^{−[Bᵢ₊₁]θᵢ₊₁}} Bᵢ   (Jᵇₙ = Bₙ)
//! and Jˢ = Ad_{T(θ)} Jᵇ,  Vₛ = Jˢ θ̇,  V_b = Jᵇ θ̇.
//! ```
//!
//! (The notes' (4.6.4) and (4.6.6b) use the wrong partial products; see [`crate::errata`].)
//!
//! The kernels work on a rotation–translation pair instead of 4 × 4 matrices and evaluate each
//! exponential in closed form: for a screw `[ω; v]` with `ω ≠ 0`, with `k = ω/‖ω‖`, `u = v/‖ω‖` and
//! the angle `φ = ‖ω‖θ`,
//!
//! ```text
//! R = I + sin φ [k] + (1 − cos φ)[k]²,
//! p = φ u + (1 − cos φ) k × u + (φ − sin φ)(k (k · u) − u),
//! ```
//!
//! and for `ω = 0`, `R = I`, `p = vθ` — the same values as [`crate::se3::exp`], without forming
//! `[ω]` and `[ω]²`. The translation is evaluated in the equal form
//! `p = sin φ u + (1 − cos φ) k × u + (φ − sin φ)(k · u) k` (expand `(φ − sin φ)(k (k · u) − u)`),
//! which for a revolute joint (`k · u = 0`) is just `sin φ u + (1 − cos φ) k × u`.
//!
//! The hot paths ([`poe_space`], [`poe_body`] and the Jacobians) allocate nothing but their result:
//! the screw columns are read in place, an exactly unit `ω` (every preset's and every URDF revolute
//! joint's) skips the normalisation, the sines and cosines of a chain are evaluated together before
//! the products, in SIMD lanes ([`super::trig::sin_cos_array`]), an `ω` along a coordinate axis
//! (every preset's; see `Exp`) rotates only two columns of the running product, which is kept as
//! four padded columns (each product a sum of column multiples, which the compiler vectorises),
//! and [`space_jacobian_into`] / [`body_jacobian_into`] fill a caller's `6 × n` matrix (for solvers
//! that evaluate the Jacobian many times). `benches/kinematics.rs` measures them against `k`.

#![allow(
    clippy::inline_always,
    reason = "measured with benches/kinematics.rs: out of line, the exponential returns its twelve \
              numbers through memory and the product loops spill their accumulator"
)]

use nalgebra::{DVector, Matrix3, Matrix3xX, Matrix4, Matrix6xX, Vector3, Vector6};

use super::trig;
use crate::robot::{Robot, RobotError};
use crate::se3;

/// A rigid transform as `(R, p)`: the kernels' working form of `[[R, p], [0, 1]]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation.
    pub r: Matrix3<f64>,
    /// Translation.
    pub p: Vector3<f64>,
}

impl Pose {
    /// The identity.
    pub fn identity() -> Self {
        Self {
            r: Matrix3::identity(),
            p: Vector3::zeros(),
        }
    }

    /// From a homogeneous matrix (the bottom row is not read).
    pub fn from_matrix(t: &Matrix4<f64>) -> Self {
        let (r, p) = se3::parts(t);
        Self { r, p }
    }

    /// `[[R, p], [0, 1]]`.
    pub fn to_matrix(&self) -> Matrix4<f64> {
        se3::from_parts(&self.r, &self.p)
    }

    /// The composition `self · other = (R₁R₂, R₁p₂ + p₁)`.
    #[inline]
    #[must_use]
    pub fn compose(&self, other: &Self) -> Self {
        Self {
            r: self.r * other.r,
            p: self.r * other.p + self.p,
        }
    }

    /// `Ad_T V = [Rω; Rv + p × Rω]` without forming the 6 × 6 adjoint.
    #[inline]
    pub fn adjoint_apply(&self, s: &Vector6<f64>) -> Vector6<f64> {
        Vector6::from(self.adjoint_apply_slice(s.as_slice()))
    }

    /// The screw exponential `e^{[S]θ}` in closed form (see the module docs), for any screw `S`.
    #[inline]
    pub fn exp(s: &Vector6<f64>, theta: f64) -> Self {
        Self::exp_slice(s.as_slice(), theta).to_pose()
    }

    /// A tiny but non-zero rotation: the general formula with its small-angle series.
    #[cold]
    #[inline(never)]
    fn exp_tiny(s: &[f64], theta: f64) -> Self {
        let twist = Vector6::from_column_slice(s) * theta;
        Self::from_matrix(&se3::exp(&twist))
    }

    /// [`Self::exp`] of the screw `s = [ω; v]` given as six numbers (a column of a screw list).
    #[inline(always)]
    fn exp_slice(s: &[f64], theta: f64) -> Exp {
        Self::exp_with(s, theta, trig::sin_cos(screw_angle(s, theta)))
    }

    /// [`Self::exp_slice`] given `(sin φ, cos φ)` of `φ =` [`screw_angle`]`(s, θ)`.
    #[inline(always)]
    #[allow(
        clippy::float_cmp,
        reason = "an exactly unit ω skips the normalisation; any other norm takes the general path"
    )]
    fn exp_with(s: &[f64], theta: f64, (sn, cs): (f64, f64)) -> Exp {
        let (wx, wy, wz) = (s[0], s[1], s[2]);
        let (vx, vy, vz) = (s[3], s[4], s[5]);
        let n2 = wx * wx + wy * wy + wz * wz;
        if n2 == 0.0 {
            return Exp::Translation([vx * theta, vy * theta, vz * theta]);
        }
        if n2 == 1.0 {
            // k = ω, u = v, φ = θ; with two zero components the third is exactly ±1.
            let u = [vx, vy, vz];
            return match (wx == 0.0, wy == 0.0, wz == 0.0) {
                (false, true, true) => Exp::aligned(0, wx, u, theta, sn, cs),
                (true, false, true) => Exp::aligned(1, wy, u, theta, sn, cs),
                (true, true, false) => Exp::aligned(2, wz, u, theta, sn, cs),
                _ => Exp::General(Self::exp_unit([wx, wy, wz], u, theta, sn, cs)),
            };
        }
        let wn = n2.sqrt();
        if wn < 1e-9 {
            return Exp::General(Self::exp_tiny(s, theta));
        }
        // k = ω/‖ω‖, u = v/‖ω‖, φ = ‖ω‖θ.
        let inv = 1.0 / wn;
        Exp::General(Self::exp_unit(
            [wx * inv, wy * inv, wz * inv],
            [vx * inv, vy * inv, vz * inv],
            wn * theta,
            sn,
            cs,
        ))
    }

    /// `R = I + sin φ [k] + (1 − cos φ)[k]²` and
    /// `p = sin φ u + (1 − cos φ) k × u + (φ − sin φ)(k · u) k` for a unit `k`, given `sin φ` and
    /// `cos φ`.
    #[inline(always)]
    fn exp_unit(k: [f64; 3], u: [f64; 3], phi: f64, sn: f64, cs: f64) -> Self {
        let [x, y, z] = k;
        let [ux, uy, uz] = u;
        let one_c = 1.0 - cs;
        let (cx, cy, cz) = (one_c * x, one_c * y, one_c * z);
        let (sx, sy, sz) = (sn * x, sn * y, sn * z);
        let (cxy, cxz, cyz) = (cx * y, cx * z, cy * z);
        let r = Matrix3::new(
            cs + cx * x,
            cxy - sz,
            cxz + sy,
            cxy + sz,
            cs + cy * y,
            cyz - sx,
            cxz - sy,
            cyz + sx,
            cs + cz * z,
        );
        let h = (x * ux + y * uy + z * uz) * (phi - sn);
        let p = Vector3::new(
            sn * ux + one_c * (y * uz - z * uy) + h * x,
            sn * uy + one_c * (z * ux - x * uz) + h * y,
            sn * uz + one_c * (x * uy - y * ux) + h * z,
        );
        Self { r, p }
    }

    /// `Ad_T S` for the screw given as six numbers.
    #[inline]
    fn adjoint_apply_slice(&self, s: &[f64]) -> [f64; 6] {
        let r = &self.r;
        let w = Vector3::new(
            r.m11 * s[0] + r.m12 * s[1] + r.m13 * s[2],
            r.m21 * s[0] + r.m22 * s[1] + r.m23 * s[2],
            r.m31 * s[0] + r.m32 * s[1] + r.m33 * s[2],
        );
        let p = &self.p;
        [
            w.x,
            w.y,
            w.z,
            r.m11 * s[3] + r.m12 * s[4] + r.m13 * s[5] + (p.y * w.z - p.z * w.y),
            r.m21 * s[3] + r.m22 * s[4] + r.m23 * s[5] + (p.z * w.x - p.x * w.z),
            r.m31 * s[3] + r.m32 * s[4] + r.m33 * s[5] + (p.x * w.y - p.y * w.x),
        ]
    }
}

/// One joint's exponential `e^{[S]θ}` in the form the product loops multiply fastest.
///
/// Most robots' screw axes point along a coordinate axis of the space (or body) frame — every
/// preset's do, as do those of URDF files with axes such as `0 0 1` — and then the rotation touches
/// only two columns of the running product. For `k = σ e_a` (`σ = ±1`, `(a, b, c)` a cyclic order of
/// `(x, y, z)`) and `u = v` the module's formulas reduce to
///
/// ```text
/// R e_a = e_a,   R e_b = cos θ e_b + σ sin θ e_c,   R e_c = −σ sin θ e_b + cos θ e_c,
/// p_a = θ u_a,   p_b = sin θ u_b − σ (1 − cos θ) u_c,   p_c = sin θ u_c + σ (1 − cos θ) u_b,
/// ```
///
/// so `T·e^{[S]θ}` costs twelve multiplications for the rotation instead of 27 (the same
/// specialisation as pinocchio's `JointModelRevoluteX/Y/Z`). A pure translation (`ω = 0`) leaves
/// the rotation alone. Everything else is a general [`Pose`].
#[derive(Clone, Copy, Debug, PartialEq)]
enum Exp {
    /// A rotation about coordinate axis `axis` (0, 1, 2 for x, y, z) with `sin = s` (the sign `σ`
    /// included) and `cos = c`, then the translation `p`.
    Aligned {
        axis: usize,
        s: f64,
        c: f64,
        p: [f64; 3],
    },
    /// `R = I` and the translation `p` (a prismatic joint).
    Translation([f64; 3]),
    /// Any other exponential.
    General(Pose),
}

impl Exp {
    /// The exponential of the screw `[σ e_axis; u]` (unit `ω = σ e_axis`) at `θ`, given
    /// `sin θ` and `cos θ` (see the type's docs).
    #[inline(always)]
    fn aligned(axis: usize, sigma: f64, u: [f64; 3], theta: f64, sn: f64, cs: f64) -> Self {
        let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
        let one_c = sigma * (1.0 - cs);
        let mut p = [0.0; 3];
        p[axis] = theta * u[axis];
        p[b] = sn * u[b] - one_c * u[c];
        p[c] = sn * u[c] + one_c * u[b];
        Self::Aligned {
            axis,
            s: sigma * sn,
            c: cs,
            p,
        }
    }

    /// As a rotation–translation pair.
    fn to_pose(self) -> Pose {
        match self {
            Self::Aligned { axis, s, c, p } => {
                let (b, cc) = ((axis + 1) % 3, (axis + 2) % 3);
                let mut r = Matrix3::zeros();
                r[(axis, axis)] = 1.0;
                r[(b, b)] = c;
                r[(cc, cc)] = c;
                r[(cc, b)] = s;
                r[(b, cc)] = -s;
                Pose {
                    r,
                    p: Vector3::from(p),
                }
            }
            Self::Translation(p) => Pose {
                r: Matrix3::identity(),
                p: Vector3::from(p),
            },
            Self::General(pose) => pose,
        }
    }

    /// The inverse `(Rᵀ, −Rᵀp)`.
    #[inline(always)]
    fn inverse(&self) -> Self {
        match *self {
            Self::Aligned { axis, s, c, p } => {
                let (b, cc) = ((axis + 1) % 3, (axis + 2) % 3);
                let mut q = [0.0; 3];
                q[axis] = -p[axis];
                q[b] = -(c * p[b] + s * p[cc]);
                q[cc] = -(c * p[cc] - s * p[b]);
                Self::Aligned {
                    axis,
                    s: -s,
                    c,
                    p: q,
                }
            }
            Self::Translation(p) => Self::Translation([-p[0], -p[1], -p[2]]),
            Self::General(e) => {
                let rt = e.r.transpose();
                Self::General(Pose {
                    r: rt,
                    p: -(rt * e.p),
                })
            }
        }
    }
}

/// The accumulator of the PoE loops: the columns of `[R p]`, each padded to four lanes, so that
/// every product is a sum of multiples of columns (which the compiler turns into SIMD lanes). The
/// sums are taken in the same order as in [`Pose::compose`], so the values are the same.
#[derive(Clone, Copy)]
struct Frame([[f64; 4]; 4]);

impl Frame {
    const IDENTITY: Self = Self([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 0.0],
    ]);

    #[inline(always)]
    fn from_pose(t: &Pose) -> Self {
        let (r, p) = (&t.r, &t.p);
        Self([
            [r.m11, r.m21, r.m31, 0.0],
            [r.m12, r.m22, r.m32, 0.0],
            [r.m13, r.m23, r.m33, 0.0],
            [p.x, p.y, p.z, 0.0],
        ])
    }

    /// `R (x, y, z)`.
    #[inline(always)]
    fn rotate(&self, x: f64, y: f64, z: f64) -> [f64; 4] {
        let c = &self.0;
        std::array::from_fn(|i| c[0][i] * x + c[1][i] * y + c[2][i] * z)
    }

    /// `self · e`.
    #[inline(always)]
    fn mul(&self, e: &Pose) -> Self {
        let r = &e.r;
        let mut p = self.rotate(e.p.x, e.p.y, e.p.z);
        for (pi, ti) in p.iter_mut().zip(self.0[3]) {
            *pi += ti;
        }
        Self([
            self.rotate(r.m11, r.m21, r.m31),
            self.rotate(r.m12, r.m22, r.m32),
            self.rotate(r.m13, r.m23, r.m33),
            p,
        ])
    }

    /// `self · e` for an exponential in any of its forms.
    #[inline(always)]
    fn mul_exp(&self, e: &Exp) -> Self {
        match e {
            Exp::Aligned { axis: 0, s, c, p } => self.mul_aligned::<0, 1, 2>(*s, *c, p),
            Exp::Aligned { axis: 1, s, c, p } => self.mul_aligned::<1, 2, 0>(*s, *c, p),
            Exp::Aligned { s, c, p, .. } => self.mul_aligned::<2, 0, 1>(*s, *c, p),
            Exp::Translation(p) => {
                let mut out = *self;
                out.0[3] = self.translate(p);
                out
            }
            Exp::General(pose) => self.mul(pose),
        }
    }

    /// `R p + t`.
    #[inline(always)]
    fn translate(&self, p: &[f64; 3]) -> [f64; 4] {
        let mut out = self.rotate(p[0], p[1], p[2]);
        for (o, t) in out.iter_mut().zip(self.0[3]) {
            *o += t;
        }
        out
    }

    /// `self · [[Rot(e_A, φ), p], [0, 1]]` with `sin φ = s`, `cos φ = c` and `(A, B, C)` cyclic.
    #[inline(always)]
    fn mul_aligned<const A: usize, const B: usize, const C: usize>(
        &self,
        s: f64,
        c: f64,
        p: &[f64; 3],
    ) -> Self {
        let cols = &self.0;
        let mut out = *self;
        out.0[B] = std::array::from_fn(|i| c * cols[B][i] + s * cols[C][i]);
        out.0[C] = std::array::from_fn(|i| c * cols[C][i] - s * cols[B][i]);
        out.0[3] = self.translate(p);
        out
    }

    /// `Ad_T S = [Rω; Rv + p × Rω]` for the screw given as six numbers.
    #[inline(always)]
    #[allow(
        clippy::float_cmp,
        reason = "an ω along a coordinate axis (exact zeros elsewhere) picks one column of R"
    )]
    fn adjoint_apply(&self, s: &[f64]) -> [f64; 6] {
        // Rω is ω_a times column a when ω is along axis a: the same numbers as the full product,
        // whose other two terms are zeros.
        let c = &self.0;
        let w = match (s[0] == 0.0, s[1] == 0.0, s[2] == 0.0) {
            (false, true, true) => c[0].map(|x| x * s[0]),
            (true, false, true) => c[1].map(|x| x * s[1]),
            (true, true, false) => c[2].map(|x| x * s[2]),
            _ => self.rotate(s[0], s[1], s[2]),
        };
        let v = self.rotate(s[3], s[4], s[5]);
        let p = &c[3];
        [
            w[0],
            w[1],
            w[2],
            v[0] + (p[1] * w[2] - p[2] * w[1]),
            v[1] + (p[2] * w[0] - p[0] * w[2]),
            v[2] + (p[0] * w[1] - p[1] * w[0]),
        ]
    }

    fn to_matrix(self) -> Matrix4<f64> {
        let c = &self.0;
        Matrix4::new(
            c[0][0], c[1][0], c[2][0], c[3][0], c[0][1], c[1][1], c[2][1], c[3][1], c[0][2],
            c[1][2], c[2][2], c[3][2], 0.0, 0.0, 0.0, 1.0,
        )
    }
}

fn column(screws: &Matrix6xX<f64>, i: usize) -> Vector6<f64> {
    screws.fixed_view::<6, 1>(0, i).into_owned()
}

/// The rotation angle `φ = ‖ω‖θ` of `e^{[S]θ}` for the screw `s = [ω; v]` (`θ` itself for a unit
/// `ω`; `0` for `ω = 0`, whose sine and cosine are then not used).
#[inline(always)]
#[allow(
    clippy::float_cmp,
    reason = "the same exact test as in Pose::exp_with, so both see the same φ"
)]
fn screw_angle(s: &[f64], theta: f64) -> f64 {
    let n2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
    if n2 == 1.0 { theta } else { n2.sqrt() * theta }
}

/// Joints whose sines and cosines are evaluated together, before the products that use them: a
/// libm call inside the product loop makes the compiler save and restore the whole accumulator
/// around every call, and [`trig::sin_cos_array`] evaluates a batch in SIMD lanes (eight covers
/// every preset in one batch; longer chains take several).
const TRIG_BATCH: usize = 8;

/// `(sin φᵢ, cos φᵢ)` for `φᵢ =` [`screw_angle`]`(Sᵢ, sign · θᵢ)`, `i ∈ range` (at most
/// [`TRIG_BATCH`] joints), at index `i − range.start`.
#[inline(always)]
fn batch_sin_cos(
    screws: &Matrix6xX<f64>,
    theta: &DVector<f64>,
    range: std::ops::Range<usize>,
    sign: f64,
) -> [(f64, f64); TRIG_BATCH] {
    let mut phi = [0.0; TRIG_BATCH];
    for (o, i) in phi.iter_mut().zip(range) {
        *o = screw_angle(screw(screws, i), sign * theta[i]);
    }
    trig::sin_cos_array(&phi)
}

/// `e^{[Sᵢ] sign·θᵢ}` for `i ∈ joints`, in increasing order (`forward`) or in decreasing order,
/// passed to `f` with `i`; the sines and cosines are evaluated in batches of [`TRIG_BATCH`].
#[inline(always)]
fn for_each_exp(
    screws: &Matrix6xX<f64>,
    theta: &DVector<f64>,
    joints: std::ops::Range<usize>,
    sign: f64,
    forward: bool,
    mut f: impl FnMut(usize, Exp),
) {
    let (lo, hi) = (joints.start, joints.end.max(joints.start));
    let mut done = 0;
    while lo + done < hi {
        let count = (hi - lo - done).min(TRIG_BATCH);
        let batch = if forward {
            lo + done..lo + done + count
        } else {
            hi - done - count..hi - done
        };
        let sc = batch_sin_cos(screws, theta, batch.clone(), sign);
        let start = batch.start;
        let mut step = |i: usize| {
            f(
                i,
                Pose::exp_with(screw(screws, i), sign * theta[i], sc[i - start]),
            );
        };
        if forward {
            batch.for_each(&mut step);
        } else {
            batch.rev().for_each(&mut step);
        }
        done += count;
    }
}

/// The entries of `j`, column-major, after resizing it to `6 × n` if needed (a reused matrix of
/// the right size is not reallocated); `None` for `n = 0`.
#[inline]
fn jacobian_columns(j: &mut Matrix6xX<f64>, n: usize) -> Option<&mut [f64]> {
    if j.ncols() != n {
        *j = Matrix6xX::zeros(n);
    }
    (n > 0).then(|| j.as_mut_slice())
}

/// Column `i` of a screw list as six numbers, in place.
#[inline]
fn screw(screws: &Matrix6xX<f64>, i: usize) -> &[f64] {
    &screws.as_slice()[6 * i..6 * i + 6]
}

/// `e^{[S₁]θ₁}⋯e^{[Sₙ]θₙ} M` for any screw list (MR's `FKinSpace`); `θ` may be shorter than the
/// list (the remaining joints stay at zero) but not longer.
///
/// # Panics
/// If `theta` has more entries than `slist` has columns (a programming error; [`fk_space`] checks
/// user input first).
pub fn poe_space(m: &Matrix4<f64>, slist: &Matrix6xX<f64>, theta: &DVector<f64>) -> Matrix4<f64> {
    let mut t = Frame::IDENTITY;
    for_each_exp(slist, theta, 0..theta.len(), 1.0, true, |_, e| {
        t = t.mul_exp(&e);
    });
    t.mul(&Pose::from_matrix(m)).to_matrix()
}

/// `M e^{[B₁]θ₁}⋯e^{[Bₙ]θₙ}` for any screw list (MR's `FKinBody`).
///
/// # Panics
/// If `theta` has more entries than `blist` has columns.
pub fn poe_body(m: &Matrix4<f64>, blist: &Matrix6xX<f64>, theta: &DVector<f64>) -> Matrix4<f64> {
    let mut t = Frame::from_pose(&Pose::from_matrix(m));
    for_each_exp(blist, theta, 0..theta.len(), 1.0, true, |_, e| {
        t = t.mul_exp(&e);
    });
    t.to_matrix()
}

/// The space Jacobian `[Jˢ₁ … Jˢₙ]`, `Jˢᵢ = Ad_{e^{[S₁]θ₁}⋯e^{[Sᵢ₋₁]θᵢ₋₁}} Sᵢ` (MR's
/// `JacobianSpace`), for any screw list with one `θ` per column.
///
/// # Panics
/// If `theta.len()` differs from the number of columns.
pub fn space_jacobian(slist: &Matrix6xX<f64>, theta: &DVector<f64>) -> Matrix6xX<f64> {
    let mut j = Matrix6xX::zeros(slist.ncols());
    space_jacobian_into(slist, theta, &mut j);
    j
}

/// [`space_jacobian`] written into `j` (resized to `6 × n` if needed, so a reused matrix is never
/// reallocated).
///
/// # Panics
/// If `theta.len()` differs from the number of columns of `slist`.
pub fn space_jacobian_into(slist: &Matrix6xX<f64>, theta: &DVector<f64>, j: &mut Matrix6xX<f64>) {
    let n = slist.ncols();
    assert_eq!(theta.len(), n, "one joint value per screw axis");
    let Some(out) = jacobian_columns(j, n) else {
        return;
    };
    out[..6].copy_from_slice(screw(slist, 0));
    // Joints counted from 0: once the exponentials of joints 0 to i are multiplied, column i + 1 is
    // the adjoint of that product applied to screw i + 1.
    let mut t = Frame::IDENTITY;
    for_each_exp(slist, theta, 0..n - 1, 1.0, true, |i, e| {
        t = t.mul_exp(&e);
        out[6 * (i + 1)..6 * (i + 2)].copy_from_slice(&t.adjoint_apply(screw(slist, i + 1)));
    });
}

/// The body Jacobian `[Jᵇ₁ … Jᵇₙ]`, `Jᵇᵢ = Ad_{e^{−[Bₙ]θₙ}⋯e^{−[Bᵢ₊₁]θᵢ₊₁}} Bᵢ` (MR's
/// `JacobianBody`), for any screw list with one `θ` per column.
///
/// # Panics
/// If `theta.len()` differs from the number of columns.
pub fn body_jacobian(blist: &Matrix6xX<f64>, theta: &DVector<f64>) -> Matrix6xX<f64> {
    let mut j = Matrix6xX::zeros(blist.ncols());
    body_jacobian_into(blist, theta, &mut j);
    j
}

/// [`body_jacobian`] written into `j` (resized to `6 × n` if needed).
///
/// # Panics
/// If `theta.len()` differs from the number of columns of `blist`.
pub fn body_jacobian_into(blist: &Matrix6xX<f64>, theta: &DVector<f64>, j: &mut Matrix6xX<f64>) {
    let n = blist.ncols();
    assert_eq!(theta.len(), n, "one joint value per screw axis");
    let Some(out) = jacobian_columns(j, n) else {
        return;
    };
    out[6 * (n - 1)..].copy_from_slice(screw(blist, n - 1));
    // Joints counted from 0: once the exponentials e^{−[B]θ} of joints n − 1 down to i are
    // multiplied, column i − 1 is the adjoint of that product applied to screw i − 1.
    let mut t = Frame::IDENTITY;
    for_each_exp(blist, theta, 1..n, -1.0, false, |i, e| {
        t = t.mul_exp(&e);
        out[6 * (i - 1)..6 * i].copy_from_slice(&t.adjoint_apply(screw(blist, i - 1)));
    });
}

/// The exponentials `Eᵢ = e^{[Sᵢ]θᵢ}` of one configuration, evaluated once and shared by the forward
/// kinematics and the Jacobian of the same screw list (what each Newton step of the numerical IK
/// needs): [`ChainExps::fk_space`] / [`ChainExps::fk_body`] multiply them out, and
/// [`ChainExps::space_jacobian_into`] / [`ChainExps::body_jacobian_into`] give the same columns as
/// [`space_jacobian`] / [`body_jacobian`] (the body form uses `Eᵢ⁻¹ = (Rᵀ, −Rᵀp)` for
/// `e^{−[Bᵢ]θᵢ}`), without evaluating a sine twice. Reusing one value keeps its buffer.
#[derive(Clone, Debug, Default)]
pub struct ChainExps {
    exps: Vec<Exp>,
}

impl ChainExps {
    /// Evaluates `Eᵢ = e^{[Sᵢ]θᵢ}` for every joint of `screws` at `theta`.
    ///
    /// # Panics
    /// If `theta` has more entries than `screws` has columns.
    pub fn evaluate(&mut self, screws: &Matrix6xX<f64>, theta: &DVector<f64>) {
        self.exps.clear();
        let exps = &mut self.exps;
        for_each_exp(screws, theta, 0..theta.len(), 1.0, true, |_, e| {
            exps.push(e);
        });
    }

    /// `E₁⋯Eₙ M` (the space form, for a list of space screws).
    pub fn fk_space(&self, m: &Matrix4<f64>) -> Matrix4<f64> {
        let mut t = Frame::IDENTITY;
        for e in &self.exps {
            t = t.mul_exp(e);
        }
        t.mul(&Pose::from_matrix(m)).to_matrix()
    }

    /// `M E₁⋯Eₙ` (the body form, for a list of body screws).
    pub fn fk_body(&self, m: &Matrix4<f64>) -> Matrix4<f64> {
        let mut t = Frame::from_pose(&Pose::from_matrix(m));
        for e in &self.exps {
            t = t.mul_exp(e);
        }
        t.to_matrix()
    }

    /// The space Jacobian of `slist` (the screws these exponentials were evaluated for) into `j`.
    ///
    /// # Panics
    /// If `slist` has fewer columns than there are exponentials.
    pub fn space_jacobian_into(&self, slist: &Matrix6xX<f64>, j: &mut Matrix6xX<f64>) {
        let n = self.exps.len();
        let Some(out) = jacobian_columns(j, n) else {
            return;
        };
        out[..6].copy_from_slice(screw(slist, 0));
        let mut t = Frame::IDENTITY;
        for i in 0..n - 1 {
            t = t.mul_exp(&self.exps[i]);
            out[6 * (i + 1)..6 * (i + 2)].copy_from_slice(&t.adjoint_apply(screw(slist, i + 1)));
        }
    }

    /// The body Jacobian of `blist` (the screws these exponentials were evaluated for) into `j`.
    ///
    /// # Panics
    /// If `blist` has fewer columns than there are exponentials.
    pub fn body_jacobian_into(&self, blist: &Matrix6xX<f64>, j: &mut Matrix6xX<f64>) {
        let n = self.exps.len();
        let Some(out) = jacobian_columns(j, n) else {
            return;
        };
        out[6 * (n - 1)..].copy_from_slice(screw(blist, n - 1));
        let mut t = Frame::IDENTITY;
        for i in (1..n).rev() {
            t = t.mul_exp(&self.exps[i].inverse());
            out[6 * (i - 1)..6 * i].copy_from_slice(&t.adjoint_apply(screw(blist, i - 1)));
        }
    }
}

/// The tool pose `T(θ)` by the space form of the product of exponentials.
///
/// # Errors
/// [`RobotError::Configuration`] for a wrong length or a non-finite joint value.
pub fn fk_space(robot: &Robot, theta: &DVector<f64>) -> Result<Matrix4<f64>, RobotError> {
    robot.check_configuration(theta)?;
    Ok(poe_space(robot.home(), robot.space_screws(), theta))
}

/// The tool pose `T(θ)` by the body form `M e^{[B₁]θ₁}⋯e^{[Bₙ]θₙ}` (equal to [`fk_space`]).
///
/// # Errors
/// As [`fk_space`].
pub fn fk_body(robot: &Robot, theta: &DVector<f64>) -> Result<Matrix4<f64>, RobotError> {
    robot.check_configuration(theta)?;
    Ok(poe_body(robot.home(), robot.body_screws(), theta))
}

/// The space Jacobian `Jˢ(θ)` of a robot.
///
/// # Errors
/// As [`fk_space`].
pub fn jacobian_space(robot: &Robot, theta: &DVector<f64>) -> Result<Matrix6xX<f64>, RobotError> {
    robot.check_configuration(theta)?;
    Ok(space_jacobian(robot.space_screws(), theta))
}

/// The body Jacobian `Jᵇ(θ)` of a robot.
///
/// # Errors
/// As [`fk_space`].
pub fn jacobian_body(robot: &Robot, theta: &DVector<f64>) -> Result<Matrix6xX<f64>, RobotError> {
    robot.check_configuration(theta)?;
    Ok(body_jacobian(robot.body_screws(), theta))
}

/// Every frame of a robot at `θ`: the links (`Tᵢ = e^{[S₁]θ₁}⋯e^{[Sᵢ]θᵢ} Lᵢ`, base first), the
/// partial products `e^{[S₁]θ₁}⋯e^{[Sᵢ]θᵢ}`, the joints' current axes and the tool.
#[derive(Clone, Debug, PartialEq)]
pub struct ChainState {
    /// `n + 1` link frames, base first.
    pub links: Vec<Matrix4<f64>>,
    /// `n + 1` partial products `P₀ = I, Pᵢ = Pᵢ₋₁ e^{[Sᵢ]θᵢ}`; the tool is `Pₙ M`.
    pub partials: Vec<Matrix4<f64>>,
    /// The current position of each joint (`Pᵢ₋₁` applied to its home point).
    pub joint_points: Vec<Vector3<f64>>,
    /// The current direction of each joint's axis (`ω` of `Jˢᵢ`, or `v` for a prismatic joint).
    pub joint_axes: Vec<Vector3<f64>>,
    /// The tool pose `T(θ) = Pₙ M`.
    pub tool: Matrix4<f64>,
}

/// All frames of a robot at `θ` (see [`ChainState`]).
///
/// # Errors
/// As [`fk_space`].
pub fn chain_state(robot: &Robot, theta: &DVector<f64>) -> Result<ChainState, RobotError> {
    robot.check_configuration(theta)?;
    let n = robot.dof();
    let mut partials = Vec::with_capacity(n + 1);
    let mut links = Vec::with_capacity(n + 1);
    let mut joint_points = Vec::with_capacity(n);
    let mut joint_axes = Vec::with_capacity(n);
    let mut t = Pose::identity();
    partials.push(t.to_matrix());
    links.push(robot.link_homes()[0]);
    for i in 0..n {
        let s = robot.space_screw(i);
        let joint = &robot.joints()[i];
        joint_points.push(t.r * joint.point + t.p);
        let axis = match joint.kind {
            crate::robot::JointKind::Revolute => Vector3::new(s[0], s[1], s[2]),
            crate::robot::JointKind::Prismatic => Vector3::new(s[3], s[4], s[5]),
        };
        joint_axes.push(t.r * axis);
        t = t.compose(&Pose::exp(&s, theta[i]));
        partials.push(t.to_matrix());
        links.push(
            t.compose(&Pose::from_matrix(&robot.link_homes()[i + 1]))
                .to_matrix(),
        );
    }
    let tool = t.compose(&Pose::from_matrix(robot.home())).to_matrix();
    Ok(ChainState {
        links,
        partials,
        joint_points,
        joint_axes,
        tool,
    })
}

/// The link frames `Tᵢ(θ)` of a robot, base first (`n + 1` of them).
///
/// # Errors
/// As [`fk_space`].
pub fn link_frames(robot: &Robot, theta: &DVector<f64>) -> Result<Vec<Matrix4<f64>>, RobotError> {
    Ok(chain_state(robot, theta)?.links)
}

/// The space Jacobian split at the tool point into the parts that map `θ̇` to the tool point's
/// linear velocity and the angular velocity, both in the space frame:
/// `ṗ = J_v θ̇` with `J_v = J_lin − [p] J_ω` (from `ṗ = v + ω × p` for a twist `[ω; v]`), and
/// `ω = J_ω θ̇`.
#[derive(Clone, Debug, PartialEq)]
pub struct GeometricJacobian {
    /// `3 × n`: the tool point's linear velocity per unit joint rate.
    pub linear: Matrix3xX<f64>,
    /// `3 × n`: the angular velocity per unit joint rate.
    pub angular: Matrix3xX<f64>,
}

/// Splits a space Jacobian at the point `p` (the tool origin for the usual "geometric Jacobian").
pub fn geometric_split(j_space: &Matrix6xX<f64>, p: &Vector3<f64>) -> GeometricJacobian {
    let n = j_space.ncols();
    let mut linear = Matrix3xX::zeros(n);
    let mut angular = Matrix3xX::zeros(n);
    for i in 0..n {
        let w = Vector3::new(j_space[(0, i)], j_space[(1, i)], j_space[(2, i)]);
        let v = Vector3::new(j_space[(3, i)], j_space[(4, i)], j_space[(5, i)]);
        angular.set_column(i, &w);
        linear.set_column(i, &(v + w.cross(p)));
    }
    GeometricJacobian { linear, angular }
}

/// The geometric Jacobian of a robot at `θ`: [`geometric_split`] of `Jˢ(θ)` at the tool origin.
///
/// # Errors
/// As [`fk_space`].
pub fn geometric_jacobian(
    robot: &Robot,
    theta: &DVector<f64>,
) -> Result<GeometricJacobian, RobotError> {
    let t = fk_space(robot, theta)?;
    let j = space_jacobian(robot.space_screws(), theta);
    Ok(geometric_split(&j, &se3::parts(&t).1))
}

/// The factors `e^{[S₁]θ₁}, …, e^{[Sₙ]θₙ}` of the space form (for showing the product factor by
/// factor; multiply them in order and then by `M`).
///
/// # Errors
/// As [`fk_space`].
pub fn space_factors(robot: &Robot, theta: &DVector<f64>) -> Result<Vec<Matrix4<f64>>, RobotError> {
    robot.check_configuration(theta)?;
    Ok((0..robot.dof())
        .map(|i| Pose::exp(&robot.space_screw(i), theta[i]).to_matrix())
        .collect())
}

/// The factors `e^{[B₁]θ₁}, …, e^{[Bₙ]θₙ}` of the body form (`M` first, then these in order).
///
/// # Errors
/// As [`fk_space`].
pub fn body_factors(robot: &Robot, theta: &DVector<f64>) -> Result<Vec<Matrix4<f64>>, RobotError> {
    robot.check_configuration(theta)?;
    Ok((0..robot.dof())
        .map(|i| Pose::exp(&column(robot.body_screws(), i), theta[i]).to_matrix())
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// Screws `[σ e_a; v]` along every coordinate axis with both signs, with a `v` that has a
    /// pitch component (`v · ω ≠ 0`), a zero pitch and a pure `ω`; and nearby general screws.
    fn screws() -> Vec<Vector6<f64>> {
        let mut out = Vec::new();
        for a in 0..3 {
            for sigma in [1.0, -1.0] {
                for v in [[0.3, -1.2, 0.7], [0.0, 0.0, 0.0], [-2.0, 0.5, 0.0]] {
                    let mut s = Vector6::zeros();
                    s[a] = sigma;
                    s.fixed_rows_mut::<3>(3).copy_from_slice(&v);
                    out.push(s);
                }
            }
        }
        out.push(Vector6::new(0.6, 0.0, 0.8, 0.1, 0.2, 0.3));
        out.push(Vector6::new(0.0, 0.0, 0.0, 0.0, 0.6, -0.8));
        out.push(Vector6::new(0.0, 0.0, 2.0, 1.0, 0.0, 0.5));
        out
    }

    #[test]
    fn every_form_of_the_exponential_is_the_matrix_exponential() {
        for s in screws() {
            for theta in [0.0, 0.4, -1.3, 3.0, -7.5] {
                let e = Pose::exp_slice(s.as_slice(), theta);
                let expected = se3::exp(&(s * theta));
                let got = e.to_pose().to_matrix();
                assert!((got - expected).norm() < 1e-13, "{e:?} vs {expected}");
                let inverse = e.inverse().to_pose().to_matrix();
                assert!((inverse * expected - Matrix4::identity()).norm() < 1e-13);
                // Multiplying in the specialised form equals the general product.
                let t = Frame::from_pose(&Pose::exp(
                    &Vector6::new(0.2, -0.5, 0.4, 1.0, 2.0, -3.0),
                    0.9,
                ));
                let a = t.mul_exp(&e).to_matrix();
                let b = t.mul(&e.to_pose()).to_matrix();
                assert!((a - b).norm() < 1e-13, "{a} vs {b}");
            }
        }
    }

    #[test]
    fn coordinate_axes_take_the_aligned_form_and_others_do_not() {
        let kind = |s: Vector6<f64>| match Pose::exp_slice(s.as_slice(), 0.5) {
            Exp::Aligned { axis, .. } => format!("aligned {axis}"),
            Exp::Translation(_) => "translation".to_owned(),
            Exp::General(_) => "general".to_owned(),
        };
        assert_eq!(
            kind(Vector6::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0)),
            "aligned 1"
        );
        assert_eq!(
            kind(Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0)),
            "aligned 2"
        );
        assert_eq!(
            kind(Vector6::new(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0)),
            "aligned 0"
        );
        assert_eq!(
            kind(Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0)),
            "translation"
        );
        assert_eq!(kind(Vector6::new(0.6, 0.0, 0.8, 0.0, 0.0, 0.0)), "general");
        assert_eq!(kind(Vector6::new(0.0, 0.0, 2.0, 0.0, 0.0, 0.0)), "general");
    }
}
