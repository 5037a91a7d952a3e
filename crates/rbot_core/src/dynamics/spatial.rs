//! The spatial algebra of [`super::Chain`]'s algorithms without 6 × 6 adjoint matrices: a rigid
//! transform kept as its rotation and translation, applied to twists, wrenches and inertias by
//! the block formulas of `Ad_T = [[R, 0], [[p]R, R]]`, and each joint's exponential from its
//! axis's precomputed cross products. Twists are `[ω; v]`, wrenches `[m; f]`.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use crate::{se3, so3};

/// A rigid transform `T = (R, p)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Xform {
    pub(super) r: Matrix3<f64>,
    pub(super) p: Vector3<f64>,
}

impl Xform {
    /// The rotation and translation of a 4 × 4 transform.
    #[inline]
    pub(super) fn from_matrix(t: &nalgebra::Matrix4<f64>) -> Self {
        Self {
            r: t.fixed_view::<3, 3>(0, 0).into_owned(),
            p: t.fixed_view::<3, 1>(0, 3).into_owned(),
        }
    }

    /// The identity transform.
    #[inline]
    pub(super) fn identity() -> Self {
        Self {
            r: Matrix3::identity(),
            p: Vector3::zeros(),
        }
    }

    /// `T⁻¹ = (Rᵀ, −Rᵀp)`.
    #[inline]
    pub(super) fn inverse(&self) -> Self {
        let rt = self.r.transpose();
        Self {
            p: -(rt * self.p),
            r: rt,
        }
    }

    /// `T₁ T₂ = (R₁R₂, R₁p₂ + p₁)`.
    #[inline]
    pub(super) fn then(&self, other: &Self) -> Self {
        Self {
            r: self.r * other.r,
            p: self.r * other.p + self.p,
        }
    }

    /// `Ad_T V = [Rω; p × Rω + Rv]`.
    #[inline]
    pub(super) fn motion(&self, twist: &Vector6<f64>) -> Vector6<f64> {
        let w = self.r * twist.fixed_rows::<3>(0);
        let v = self.p.cross(&w) + self.r * twist.fixed_rows::<3>(3);
        se3::stack(&w, &v)
    }

    /// `Ad_Tᵀ F = [Rᵀ(m − p × f); Rᵀ f]`.
    #[inline]
    pub(super) fn force_back(&self, wrench: &Vector6<f64>) -> Vector6<f64> {
        let m = wrench.fixed_rows::<3>(0).into_owned();
        let f = wrench.fixed_rows::<3>(3).into_owned();
        se3::stack(&self.r.tr_mul(&(m - self.p.cross(&f))), &self.r.tr_mul(&f))
    }

    /// `Ad_Tᵀ M Ad_T` for any 6 × 6 `M = [[A, B], [C, D]]`: `A' = A + BP − PC − PDP`,
    /// `B' = B − PD`, `C' = C + DP`, each block then turned to `Rᵀ · R`.
    #[inline]
    pub(super) fn congruence(&self, m: &Matrix6<f64>) -> Matrix6<f64> {
        let a = m.fixed_view::<3, 3>(0, 0).into_owned();
        let b = m.fixed_view::<3, 3>(0, 3).into_owned();
        let c = m.fixed_view::<3, 3>(3, 0).into_owned();
        let d = m.fixed_view::<3, 3>(3, 3).into_owned();
        let p = so3::hat(&self.p);
        let pd = p * d;
        let a2 = a + b * p - p * c - pd * p;
        let b2 = b - pd;
        let c2 = c + d * p;
        let rt = self.r.transpose();
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(rt * a2 * self.r));
        out.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(rt * b2 * self.r));
        out.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(rt * c2 * self.r));
        out.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(rt * d * self.r));
        out
    }
}

/// A constant transform of a chain, with its rotation's structure: robots are mostly described
/// with right angles between their frames, and then the rotation is a signed permutation (one
/// `±1` per column), so that `T C` only moves columns of `T`'s rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct FixedXform {
    pub(super) xform: Xform,
    /// `Some((k, σ))` when column `j` of `R` is `σⱼ e_{kⱼ}`.
    permutation: Option<([usize; 3], [f64; 3])>,
}

impl FixedXform {
    /// `C`, its rotation taken as a signed permutation when every entry is within `10⁻¹⁴` of 0 or
    /// ±1 (a right angle in a file rounds to `cos(π/2) ≈ 6·10⁻¹⁷`), and then snapped to it.
    pub(super) fn new(c: Xform) -> Self {
        let tol = 1e-14;
        let mut cols = [0; 3];
        let mut signs = [0.0; 3];
        let mut r = Matrix3::zeros();
        let mut exact = true;
        for j in 0..3 {
            let col = c.r.column(j);
            let k = col.iamax();
            let unit = (col[k].abs() - 1.0).abs() <= tol;
            let rest = (0..3).all(|i| i == k || col[i].abs() <= tol);
            exact &= unit && rest;
            cols[j] = k;
            signs[j] = col[k].signum();
            r[(k, j)] = signs[j];
        }
        if exact {
            Self {
                xform: Xform { r, p: c.p },
                permutation: Some((cols, signs)),
            }
        } else {
            Self {
                xform: c,
                permutation: None,
            }
        }
    }

    /// `T C = (R_T R_C, R_T p_C + p_T)`; for a signed permutation, column `j` of `R_T R_C` is
    /// `σⱼ` times column `kⱼ` of `R_T`.
    #[inline]
    pub(super) fn after(&self, t: &Xform) -> Xform {
        match &self.permutation {
            Some((cols, signs)) => {
                let mut r = Matrix3::zeros();
                for j in 0..3 {
                    r.set_column(j, &(t.r.column(cols[j]) * signs[j]));
                }
                Xform {
                    r,
                    p: t.r * self.xform.p + t.p,
                }
            }
            None => t.then(&self.xform),
        }
    }
}

/// `ad_V W = [ω × ω'; ω × v' + v × ω']` for `V = [ω; v]`, `W = [ω'; v']`.
#[inline]
pub(super) fn ad(twist: &Vector6<f64>, other: &Vector6<f64>) -> Vector6<f64> {
    let w = twist.fixed_rows::<3>(0);
    let v = twist.fixed_rows::<3>(3);
    let w2 = other.fixed_rows::<3>(0);
    let v2 = other.fixed_rows::<3>(3);
    se3::stack(&w.cross(&w2), &(w.cross(&v2) + v.cross(&w2)))
}

/// `−ad_Vᵀ F = [ω × m + v × f; ω × f]` for `V = [ω; v]`, `F = [m; f]`.
#[inline]
pub(super) fn minus_ad_transpose(twist: &Vector6<f64>, wrench: &Vector6<f64>) -> Vector6<f64> {
    let w = twist.fixed_rows::<3>(0);
    let v = twist.fixed_rows::<3>(3);
    let m = wrench.fixed_rows::<3>(0);
    let f = wrench.fixed_rows::<3>(3);
    se3::stack(&(w.cross(&m) + v.cross(&f)), &w.cross(&f))
}

/// A rigid body's spatial inertia `G = [[I_o, [h]], [[h]ᵀ, m 1]]` in some frame, by its mass `m`,
/// first moment `h = m c` and rotational inertia `I_o` about the frame's origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct RigidInertia {
    mass: f64,
    moment: Vector3<f64>,
    rotational: Matrix3<f64>,
}

impl RigidInertia {
    /// `G` read as a rigid body's inertia when it is one, to within `10⁻¹²` of its largest entry:
    /// `I_o` symmetric, the upper-right block skew (`[h]`), the lower-left its transpose and the
    /// lower-right `m 1`. (Products of adjoints leave such round-off in a body's `G`.)
    #[inline]
    pub(super) fn from_matrix(g: &Matrix6<f64>) -> Option<Self> {
        let i_o = g.fixed_view::<3, 3>(0, 0).into_owned();
        let h_hat = g.fixed_view::<3, 3>(0, 3).into_owned();
        let lower_left = g.fixed_view::<3, 3>(3, 0).into_owned();
        let d = g.fixed_view::<3, 3>(3, 3).into_owned();
        let mass = d.trace() / 3.0;
        let moment = so3::vee(&((h_hat - h_hat.transpose()) * 0.5));
        let tol = 1e-12 * g.amax();
        let near = |a: &Matrix3<f64>, b: &Matrix3<f64>| (a - b).amax() <= tol;
        let rigid = near(&i_o, &i_o.transpose())
            && near(&h_hat, &so3::hat(&moment))
            && near(&lower_left, &h_hat.transpose())
            && near(&d, &(Matrix3::identity() * mass));
        rigid.then(|| Self {
            mass,
            moment,
            rotational: (i_o + i_o.transpose()) * 0.5,
        })
    }

    /// No body: zero mass, moment and inertia.
    #[inline]
    pub(super) fn zero() -> Self {
        Self {
            mass: 0.0,
            moment: Vector3::zeros(),
            rotational: Matrix3::zeros(),
        }
    }

    /// The 6 × 6 matrix `G`.
    #[inline]
    pub(super) fn matrix(&self) -> Matrix6<f64> {
        let h = so3::hat(&self.moment);
        let mut g = Matrix6::zeros();
        g.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotational);
        g.fixed_view_mut::<3, 3>(0, 3).copy_from(&h);
        g.fixed_view_mut::<3, 3>(3, 0).copy_from(&h.transpose());
        g.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(Matrix3::identity() * self.mass));
        g
    }

    /// `G V = [I_o ω + h × v; m v + ω × h]`.
    #[inline]
    pub(super) fn apply(&self, twist: &Vector6<f64>) -> Vector6<f64> {
        let w = twist.fixed_rows::<3>(0);
        let v = twist.fixed_rows::<3>(3);
        se3::stack(
            &(self.rotational * w + self.moment.cross(&v)),
            &(v * self.mass + w.cross(&self.moment)),
        )
    }

    /// `Ad_Tᵀ G Ad_T`: the same body seen from the frame `b` of `T = T_{ab}` (`r_a = R r_b + p`):
    /// `h_b = Rᵀ(h − m p)` and `I_b = Rᵀ (I_o + [h][p] + [p][h] − m[p]²) R`, the inertia about `p`
    /// (the parallel-axis theorem) turned into `b`'s axes; with `[a][b] = b aᵀ − (a·b) 1`.
    #[inline]
    pub(super) fn seen_from(&self, t: &Xform) -> Self {
        // [h][p] + [p][h] − m[p]² = p uᵀ + u pᵀ − 2(p·u) 1 with u = h − m p / 2.
        let (p, m) = (&t.p, self.mass);
        let u = self.moment - p * (0.5 * m);
        let about_p = self.rotational + p * u.transpose() + u * p.transpose()
            - Matrix3::identity() * (2.0 * p.dot(&u));
        Self {
            mass: m,
            moment: t.r.tr_mul(&(self.moment - p * m)),
            rotational: t.r.tr_mul(&about_p) * t.r,
        }
    }

    /// The same body in a frame `b` where this body's frame `a` sits at `T = T_{ba}`
    /// (`r_b = R r_a + p`; the inverse of [`Self::seen_from`]'s argument): `h_b = R h + m p` and
    /// `I_b = R I_o Rᵀ − (p uᵀ + u pᵀ − 2(p·u) 1)` with `u = R h + m p / 2`, the parallel-axis
    /// theorem `I_b = R I_o Rᵀ − [Rh][p] − [p][Rh] − m[p]²` written with `[a][b] = b aᵀ − (a·b) 1`.
    #[inline]
    pub(super) fn moved_to(&self, t: &Xform) -> Self {
        let (p, m, r) = (&t.p, self.mass, &t.r);
        let h = r * self.moment;
        let u = h + p * (0.5 * m);
        let two_pu = 2.0 * p.dot(&u);
        // R I_o Rᵀ is symmetric, and so is the correction: six entries, each
        // (R I_o)_a · R_b − p_a u_b − u_a p_b (+ 2 p·u on the diagonal), then mirrored.
        let ri = r * self.rotational;
        let mut rotational = Matrix3::zeros();
        for a in 0..3 {
            for b in a..3 {
                let rot = ri[(a, 0)] * r[(b, 0)] + ri[(a, 1)] * r[(b, 1)] + ri[(a, 2)] * r[(b, 2)];
                let mut e = rot - p[a] * u[b] - u[a] * p[b];
                if a == b {
                    e += two_pu;
                }
                rotational[(a, b)] = e;
                rotational[(b, a)] = e;
            }
        }
        Self {
            mass: m,
            moment: h + p * m,
            rotational,
        }
    }

    /// The sum of two bodies' inertias in the same frame.
    #[inline]
    pub(super) fn add(&mut self, other: &Self) {
        self.mass += other.mass;
        self.moment += other.moment;
        self.rotational += other.rotational;
    }
}

/// A joint's exponential `e^{−[A]θ}` in the joint's own frame, where its screw `A` is as simple
/// as it can be (see [`joint_frame`]), applied on the left of a constant transform `C`.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum JointExp {
    /// A revolute joint about the frame's z axis, `A = [e_z; 0]`: `e^{−[A]θ} = Rz(−θ)`.
    RevoluteZ,
    /// A prismatic joint along z, `A = [0; e_z]`: a translation by `−θ e_z`.
    PrismaticZ,
    /// Any other screw: [`se3::exp`] of `−Aθ`.
    General(Vector6<f64>),
}

impl JointExp {
    /// `e^{−[A]θ} C`. For `Rz(φ)`, `φ = −θ`, only the first two rows of `C` mix:
    /// `r₀' = cos φ r₀ − sin φ r₁`, `r₁' = sin φ r₀ + cos φ r₁`.
    #[inline]
    pub(super) fn then(&self, theta: f64, c: &Xform) -> Xform {
        match self {
            Self::RevoluteZ => {
                let (s, co) = (-theta).sin_cos();
                let mut r = c.r;
                let mut p = c.p;
                for j in 0..3 {
                    let (a, b) = (c.r[(0, j)], c.r[(1, j)]);
                    r[(0, j)] = co * a - s * b;
                    r[(1, j)] = s * a + co * b;
                }
                let (a, b) = (c.p[0], c.p[1]);
                p[0] = co * a - s * b;
                p[1] = s * a + co * b;
                Xform { r, p }
            }
            Self::PrismaticZ => {
                let mut p = c.p;
                p[2] -= theta;
                Xform { r: c.r, p }
            }
            Self::General(a) => Xform::from_matrix(&se3::exp(&(-a * theta))).then(c),
        }
    }
}

impl JointExp {
    /// `T e^{[A]θ}`, the joint's motion on the right of `T` (the inverse of what
    /// [`Self::then`] puts on the left). For `Rz(θ)` only the first two columns of `R` mix:
    /// `r'₀ = cos θ r₀ + sin θ r₁`, `r'₁ = −sin θ r₀ + cos θ r₁`; a prismatic joint moves `p` by
    /// `θ R e_z`.
    #[inline]
    pub(super) fn after(&self, t: &Xform, theta: f64) -> Xform {
        match self {
            Self::RevoluteZ => {
                let (s, c) = theta.sin_cos();
                let mut r = t.r;
                for row in 0..3 {
                    let (a, b) = (t.r[(row, 0)], t.r[(row, 1)]);
                    r[(row, 0)] = c * a + s * b;
                    r[(row, 1)] = c * b - s * a;
                }
                Xform { r, p: t.p }
            }
            Self::PrismaticZ => Xform {
                r: t.r,
                p: t.p + t.r.column(2) * theta,
            },
            Self::General(a) => t.then(&Xform::from_matrix(&se3::exp(&(a * theta)))),
        }
    }

    /// The joint's screw `A` (in its frame `{j}`) seen from a frame where `{j}` sits at `T`:
    /// `Ad_T A`, which is `[z; p × z]` for a revolute and `[0; z]` for a prismatic joint, with
    /// `z = R e_z`.
    #[inline]
    pub(super) fn axis_seen_from(&self, t: &Xform, axis: &Vector6<f64>) -> Vector6<f64> {
        match self {
            Self::RevoluteZ => {
                let z = t.r.column(2).into_owned();
                se3::stack(&z, &t.p.cross(&z))
            }
            Self::PrismaticZ => se3::stack(&Vector3::zeros(), &t.r.column(2).into_owned()),
            Self::General(_) => t.motion(axis),
        }
    }
}

/// A frame `{j}` for a joint whose screw is `A = [ω; v]` in its link frame, as `K = T_{link,j}`,
/// with the joint's kind there and its screw `Ad_{K⁻¹} A`:
/// - revolute (`‖ω‖ = 1`, pitch `ω·v = 0`): z along `ω`, origin at the axis's point `ω × v`, so
///   the screw is `[e_z; 0]`;
/// - prismatic (`ω = 0`, `‖v‖ = 1`): z along `v`, the screw `[0; e_z]`;
/// - anything else keeps the link frame (`K = 1`).
#[inline]
pub(super) fn joint_frame(a: &Vector6<f64>) -> (Xform, JointExp, Vector6<f64>) {
    let w = a.fixed_rows::<3>(0).into_owned();
    let v = a.fixed_rows::<3>(3).into_owned();
    let tol = 1e-12;
    let basis = |z: &Vector3<f64>| {
        // Any unit x perpendicular to z: z crossed with the axis it is least along.
        let other = if z.x.abs() <= z.y.abs() && z.x.abs() <= z.z.abs() {
            Vector3::x()
        } else if z.y.abs() <= z.z.abs() {
            Vector3::y()
        } else {
            Vector3::z()
        };
        let x = other.cross(z).normalize();
        let y = z.cross(&x);
        Matrix3::from_columns(&[x, y, *z])
    };
    let scale = 1.0 + v.norm();
    if (w.norm_squared() - 1.0).abs() <= tol && w.dot(&v).abs() <= tol * scale {
        let k = Xform {
            r: basis(&w),
            p: w.cross(&v),
        };
        let screw = Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0);
        (k, JointExp::RevoluteZ, screw)
    } else if w.norm_squared() == 0.0 && (v.norm_squared() - 1.0).abs() <= tol {
        let k = Xform {
            r: basis(&v),
            p: Vector3::zeros(),
        };
        let screw = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
        (k, JointExp::PrismaticZ, screw)
    } else {
        (Xform::identity(), JointExp::General(*a), *a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn transform() -> nalgebra::Matrix4<f64> {
        se3::exp(&Vector6::new(0.3, -0.5, 0.7, 0.2, 1.1, -0.4))
    }

    fn matrix() -> Matrix6<f64> {
        Matrix6::from_fn(|i, j| ((i * 7 + j * 3) as f64 * 0.37).sin())
    }

    #[test]
    fn block_formulas_equal_the_adjoint_matrices() {
        let t = transform();
        let x = Xform::from_matrix(&t);
        let ad_t = se3::adjoint(&t);
        let twist = Vector6::new(0.4, -1.2, 0.3, 2.0, 0.1, -0.7);
        assert!((x.motion(&twist) - ad_t * twist).norm() < 1e-13);
        assert!((x.force_back(&twist) - ad_t.transpose() * twist).norm() < 1e-13);
        let m = matrix();
        assert!((x.congruence(&m) - ad_t.transpose() * m * ad_t).norm() < 1e-12);
        let other = Vector6::new(-0.3, 0.8, 1.5, 0.2, -0.6, 0.9);
        assert!((ad(&twist, &other) - se3::small_adjoint(&twist) * other).norm() < 1e-14);
        assert!(
            (minus_ad_transpose(&twist, &other) + se3::small_adjoint(&twist).transpose() * other)
                .norm()
                < 1e-14
        );
    }

    #[test]
    fn fixed_transforms_by_signed_permutations_compose_like_any_other() {
        let t = Xform::from_matrix(&transform());
        let right_angles = Xform {
            // Rx(π/2) Rz(−π/2) as a file gives it: cos(π/2) rounds to 6·10⁻¹⁷.
            r: so3::exp(&Vector3::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0))
                * so3::exp(&Vector3::new(0.0, 0.0, -std::f64::consts::FRAC_PI_2)),
            p: Vector3::new(0.1, -0.2, 0.3),
        };
        let fixed = FixedXform::new(right_angles);
        assert!(fixed.permutation.is_some(), "{:?}", right_angles.r);
        assert!((fixed.xform.r - right_angles.r).amax() < 1e-15);
        let general = FixedXform::new(t);
        assert!(general.permutation.is_none());
        for (c, f) in [(right_angles, fixed), (t, general)] {
            let direct = t.then(&c);
            let fast = f.after(&t);
            assert!((fast.r - direct.r).amax() < 1e-15 && (fast.p - direct.p).amax() < 1e-15);
        }
    }

    #[test]
    fn rigid_inertia_is_read_applied_and_moved_as_its_matrix() {
        let body = crate::robot::Inertial {
            mass: 2.5,
            com: Vector3::new(0.1, -0.2, 0.3),
            inertia: Matrix3::new(0.4, 0.01, -0.02, 0.01, 0.5, 0.03, -0.02, 0.03, 0.6),
        };
        // About the link origin, so that the first moment h = m c is not zero.
        let g = body.spatial_inertia_at_link_origin();
        let rigid = RigidInertia::from_matrix(&g).expect("a body's inertia is rigid");
        assert!((rigid.matrix() - g).norm() < 1e-13);
        let twist = Vector6::new(0.4, -1.2, 0.3, 2.0, 0.1, -0.7);
        assert!((rigid.apply(&twist) - g * twist).norm() < 1e-13);
        let t = transform();
        let ad_t = se3::adjoint(&t);
        let moved = rigid.seen_from(&Xform::from_matrix(&t)).matrix();
        assert!((moved - ad_t.transpose() * g * ad_t).norm() < 1e-12);
        // moved_to(T) is seen_from(T⁻¹): Ad_{T⁻¹}ᵀ G Ad_{T⁻¹}.
        let ad_t_inv = se3::adjoint(&se3::inverse(&t));
        let moved = rigid.moved_to(&Xform::from_matrix(&t)).matrix();
        assert!((moved - ad_t_inv.transpose() * g * ad_t_inv).norm() < 1e-12);
        assert_eq!(RigidInertia::from_matrix(&matrix()), None);
    }

    #[test]
    fn joint_frames_make_the_screw_simple_and_keep_the_exponential() {
        let c = Xform::from_matrix(&transform());
        let revolute = {
            let w = Vector3::new(0.0, 0.6, 0.8);
            let q = Vector3::new(0.3, -0.2, 0.5);
            se3::stack(&w, &(-w.cross(&q)))
        };
        let prismatic = Vector6::new(0.0, 0.0, 0.0, 0.6, 0.0, 0.8);
        let helical = Vector6::new(0.0, 0.0, 1.0, 0.3, 0.1, 0.2);
        for (a, general) in [(revolute, false), (prismatic, false), (helical, true)] {
            let (k, kind, screw) = joint_frame(&a);
            assert_eq!(matches!(kind, JointExp::General(_)), general, "{a:?}");
            assert!((k.r.transpose() * k.r - Matrix3::identity()).norm() < 1e-14);
            assert!((k.r.determinant() - 1.0).abs() < 1e-14);
            let k_matrix = se3::from_parts(&k.r, &k.p);
            let ad_k_inv = se3::adjoint(&se3::inverse(&k_matrix));
            assert!((ad_k_inv * a - screw).norm() < 1e-14, "{a:?}");
            for theta in [-2.5, -0.3, 0.0, 1e-9, 0.7, 3.1] {
                // e^{−[A']θ} C in the joint frame is K⁻¹ e^{−[A]θ} K C.
                let fast = kind.then(theta, &c);
                let t = se3::inverse(&k_matrix)
                    * se3::exp(&(-a * theta))
                    * k_matrix
                    * se3::from_parts(&c.r, &c.p);
                let t = Xform::from_matrix(&t);
                assert!((fast.r - t.r).norm() < 1e-14, "{a:?} {theta}");
                assert!((fast.p - t.p).norm() < 1e-14, "{a:?} {theta}");
                // C e^{[A']θ} = C K⁻¹ e^{[A]θ} K, and the screw A' seen from there.
                let after = kind.after(&c, theta);
                let t = se3::from_parts(&c.r, &c.p)
                    * se3::inverse(&k_matrix)
                    * se3::exp(&(a * theta))
                    * k_matrix;
                let tx = Xform::from_matrix(&t);
                assert!((after.r - tx.r).norm() < 1e-14, "{a:?} {theta}");
                assert!((after.p - tx.p).norm() < 1e-14, "{a:?} {theta}");
                let seen = kind.axis_seen_from(&after, &screw);
                assert!(
                    (seen - se3::adjoint(&t) * screw).norm() < 1e-13,
                    "{a:?} {theta}"
                );
            }
        }
        let x = Xform::from_matrix(&transform());
        let back = x.then(&x.inverse());
        assert!((back.r - Matrix3::identity()).norm() < 1e-14 && back.p.norm() < 1e-14);
    }
}
