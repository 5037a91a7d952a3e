//! Manipulability of spatial serial chains (after Modern Robotics §5.4).
//!
//! A spatial chain's `6 × n` Jacobian maps joint rates to a twist `V = [ω; v] = J θ̇`. Its rows mix
//! units (rad/s on top, m/s below), so an ellipsoid of the whole twist depends on the choice of units
//! and is hard to picture. As in the book, the two 3 × n blocks are therefore also analysed on their
//! own: the angular block `J_ω` (top rows) and the linear block `J_v` (the tool point's velocity).
//!
//! For a `3 × n` block `B` with SVD `B = U Σ Vᵀ` (`σ₁ ≥ σ₂ ≥ σ₃ ≥ 0`, `uᵢ` the columns of `U`):
//!
//! - **Velocity (manipulability) ellipsoid** `{x : xᵀ A⁻¹ x ≤ 1}` with `A = B Bᵀ`: the velocities
//!   reachable with `‖θ̇‖ ≤ 1`. Its semi-axes are `√λᵢ(A) = σᵢ` along `uᵢ`. They are taken from the
//!   SVD of `B` itself, not from an eigen-decomposition of `A`: forming `A` squares the singular values
//!   and loses the small ones to rounding right where a lesson looks (near a singularity).
//! - **Force ellipsoid** `{f : fᵀ A f ≤ 1}`: the forces (or moments) at the tool point that joint
//!   torques `‖τ‖ = ‖Bᵀ f‖ ≤ 1` can resist. Same axes, semi-axes `1/σᵢ`, infinite along a singular
//!   direction.
//! - **Yoshikawa's measure** `w = √det(A) = σ₁ σ₂ σ₃` (the book's μ₃, proportional to the ellipsoid's
//!   volume), **condition number** `κ = σ₁/σ₃` (the book's μ₁; its μ₂ is `κ²`) and **isotropy**
//!   `1/κ`.
//!
//! The same measures of the whole `6 × n` Jacobian come from [`analyze`]. They
//! depend on the frame: `Jˢ = Ad_T Jᵇ` and `Ad_T` is not orthogonal, so `Jˢ` and `Jᵇ` have different
//! singular values (but the same rank). The block ellipsoids do not depend on the frame in shape,
//! only in orientation: `Jᵇ`'s blocks are `Rᵀ` times the space-frame blocks at the tool point.
//!
//! Singular values at or below [`rank_tolerance`]`(σ₁)` count as zero, as in the rest of the module:
//! then the velocity semi-axis is exactly `0`, the force semi-axis `∞`, `w = 0` exactly, `κ = ∞` and
//! the isotropy `0` — never `NaN`.
//!
//! [`resolved_rate`] turns a desired tool twist into joint rates (damped least squares), which is what
//! the "drive the tool" mode of a lesson shows blowing up near a singularity, and
//! [`ur5_singularities`] lists configurations of the UR5 where it happens.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX, Matrix4, Matrix6xX, SVD, Vector3, Vector6};

use super::{
    MAX_JACOBIAN_DIM, Manipulability, ManipulabilityError, SVD_MAX_ITERATIONS, analyze,
    rank_tolerance,
};
use crate::kinematics::{fk_space, geometric_split, jacobian_body, jacobian_space};
use crate::robot::Robot;
use crate::se3;

/// The largest number of rings (latitude bands) [`ellipsoid_mesh`] makes; more are clamped to it.
pub const MAX_MESH_RINGS: usize = 64;

/// The largest number of segments (longitude slices) [`ellipsoid_mesh`] makes; more are clamped to it.
pub const MAX_MESH_SEGMENTS: usize = 128;

/// The largest semi-axis [`ellipsoid_mesh`] draws: longer (and infinite) semi-axes are drawn this
/// long, so an unbounded force ellipsoid still gives finite vertices. Scale an ellipsoid for display
/// before meshing it if its axes can be long.
pub const MAX_MESH_SEMI_AXIS: f64 = 1e6;

/// An ellipsoid in ℝ³ without a centre: `{R y : Σᵢ (yᵢ / aᵢ)² ≤ 1}`, semi-axis `aᵢ = semi_axes[i]`
/// along the unit axis `R eᵢ` (column `i` of `rotation`).
///
/// From [`analyze_block`] the axes are orthonormal and right-handed (`det R = +1`) and the semi-axes
/// are `σ₁ ≥ σ₂ ≥ σ₃` (velocity ellipsoid) or their reciprocals `1/σᵢ` in the same order (force
/// ellipsoid, so its longest axis is the last). A semi-axis may be `0` (a flat ellipsoid: a disc, a
/// segment or a point) or `f64::INFINITY` (unbounded).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipsoid3 {
    /// The semi-axis lengths `aᵢ ≥ 0`, one per axis.
    pub semi_axes: Vector3<f64>,
    /// The rotation `R` whose columns are the unit axes.
    pub rotation: Matrix3<f64>,
}

impl Ellipsoid3 {
    /// The unit axis directions `R e₁, R e₂, R e₃` (the columns of [`Self::rotation`]).
    pub fn axes(&self) -> [Vector3<f64>; 3] {
        [
            self.rotation.column(0).into_owned(),
            self.rotation.column(1).into_owned(),
            self.rotation.column(2).into_owned(),
        ]
    }

    /// The same ellipsoid seen in another frame: axes `Q R`, semi-axes unchanged. With `Q = R_sb`
    /// (the tool's orientation) this turns an ellipsoid of the body Jacobian (tool coordinates) into
    /// space coordinates, for drawing.
    #[must_use]
    pub fn rotated(&self, q: &Matrix3<f64>) -> Self {
        Self {
            semi_axes: self.semi_axes,
            rotation: q * self.rotation,
        }
    }

    /// The shape matrix `A = R diag(a₁², a₂², a₃²) Rᵀ`, so that the ellipsoid is `{x : xᵀ A⁻¹ x ≤ 1}`
    /// (for a velocity ellipsoid of a block `B`, `A = B Bᵀ`). `None` if a semi-axis is not finite.
    pub fn shape_matrix(&self) -> Option<Matrix3<f64>> {
        if !self.semi_axes.iter().all(|a| a.is_finite()) {
            return None;
        }
        let d = Matrix3::from_diagonal(&self.semi_axes.component_mul(&self.semi_axes));
        Some(self.rotation * d * self.rotation.transpose())
    }

    /// The volume `(4/3) π a₁ a₂ a₃`: `0` if any semi-axis is `0` (even if another is infinite), `∞`
    /// if one is infinite and none is `0`.
    ///
    /// ```
    /// use nalgebra::{Matrix3, Vector3};
    /// use rbot_core::manipulability::Ellipsoid3;
    /// let e = Ellipsoid3 { semi_axes: Vector3::new(1.0, 1.0, 1.0), rotation: Matrix3::identity() };
    /// assert!((e.volume() - 4.0 / 3.0 * std::f64::consts::PI).abs() < 1e-15);
    /// ```
    pub fn volume(&self) -> f64 {
        if self.semi_axes.iter().any(|&a| a == 0.0) {
            return 0.0;
        }
        4.0 / 3.0 * std::f64::consts::PI * self.semi_axes.iter().product::<f64>()
    }
}

/// The analysis of one `3 × n` block `B` of a spatial Jacobian (the angular rows, or the linear
/// velocity of the tool point): see the [module documentation](self) for the formulas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlockManipulability {
    /// `σ₁ ≥ σ₂ ≥ σ₃ ≥ 0` of `B` as computed (not rounded to zero; zero-padded when `n < 3`).
    pub singular_values: Vector3<f64>,
    /// Numerical rank: the number of `σᵢ >` [`rank_tolerance`]`(σ₁)`.
    pub rank: usize,
    /// `w = √det(B Bᵀ) = σ₁ σ₂ σ₃`; exactly `0` when `rank < 3`.
    pub yoshikawa: f64,
    /// `κ = σ₁ / σ₃`; `f64::INFINITY` when `rank < 3`.
    pub condition_number: f64,
    /// `1/κ = σ₃ / σ₁ ∈ [0, 1]`; exactly `0` when `rank < 3`.
    pub isotropy: f64,
    /// The velocity ellipsoid `{x : xᵀ (B Bᵀ)⁻¹ x ≤ 1}`: semi-axes `σᵢ` along `uᵢ`, exactly `0`
    /// beyond the rank.
    pub velocity: Ellipsoid3,
    /// The force ellipsoid `{f : fᵀ (B Bᵀ) f ≤ 1}`: the same axes, semi-axes `1/σᵢ`, `f64::INFINITY`
    /// beyond the rank (a force along a singular direction needs no torque at all).
    pub force: Ellipsoid3,
}

impl BlockManipulability {
    /// `true` when the block has lost rank: some direction of ℝ³ cannot be produced.
    pub fn is_singular(&self) -> bool {
        self.rank < 3
    }
}

/// Analyses a `3 × n` block by the SVD `B = U Σ Vᵀ`: singular values, rank, `w = σ₁σ₂σ₃`,
/// `κ = σ₁/σ₃`, isotropy `σ₃/σ₁`, and the velocity (semi-axes `σᵢ`) and force (semi-axes `1/σᵢ`)
/// ellipsoids along the columns of `U`, made right-handed by flipping the last axis if `det U = −1`.
///
/// # Errors
/// As [`analyze`]: a non-finite entry, more than [`MAX_JACOBIAN_DIM`] columns, or (not seen for finite
/// input) an SVD that does not converge.
///
/// # Example
/// A block that moves the tool twice as fast along `x` as along `y`, and not at all along `z`:
/// ```
/// use nalgebra::Matrix3xX;
/// use rbot_core::manipulability::analyze_block;
/// let b = Matrix3xX::from_column_slice(&[2.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
/// let m = analyze_block(&b).unwrap();
/// assert_eq!(m.rank, 2);
/// assert_eq!(m.velocity.semi_axes.as_slice(), &[2.0, 1.0, 0.0]);
/// assert_eq!(m.force.semi_axes[2], f64::INFINITY);
/// assert_eq!(m.yoshikawa, 0.0);
/// assert_eq!(m.condition_number, f64::INFINITY);
/// ```
pub fn analyze_block(b: &Matrix3xX<f64>) -> Result<BlockManipulability, ManipulabilityError> {
    let analysis = analyze(&DMatrix::from_column_slice(3, b.ncols(), b.as_slice()))?;
    Ok(block_from(&analysis))
}

/// Builds the block result from the analysis of a 3-row matrix.
fn block_from(m: &Manipulability) -> BlockManipulability {
    let mut rotation = Matrix3::from_fn(|r, c| m.axes[(r, c)]);
    if rotation.determinant() < 0.0 {
        // Flipping an axis leaves the ellipsoid unchanged and makes the frame right-handed.
        rotation.column_mut(2).neg_mut();
    }
    let effective = m.effective_singular_values();
    let semi_axes = Vector3::new(effective[0], effective[1], effective[2]);
    let force_axes = semi_axes.map(|s| if s > 0.0 { 1.0 / s } else { f64::INFINITY });
    BlockManipulability {
        singular_values: Vector3::new(
            m.singular_values[0],
            m.singular_values[1],
            m.singular_values[2],
        ),
        rank: m.rank,
        yoshikawa: m.yoshikawa,
        condition_number: m.condition_number,
        isotropy: m.isotropy,
        velocity: Ellipsoid3 {
            semi_axes,
            rotation,
        },
        force: Ellipsoid3 {
            semi_axes: force_axes,
            rotation,
        },
    }
}

/// Which Jacobian a spatial report uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum JacobianFrame {
    /// The space Jacobian `Jˢ`: `Vₛ = Jˢ θ̇`, coordinates of the fixed space frame.
    #[default]
    Space,
    /// The body Jacobian `Jᵇ`: `V_b = Jᵇ θ̇`, coordinates of the moving tool frame.
    Body,
}

/// Everything a spatial-manipulability lesson shows at one configuration; see [`spatial_report`].
#[derive(Clone, Debug, PartialEq)]
pub struct SpatialManipulability {
    /// The frame of [`Self::jacobian`] and of the ellipsoids.
    pub frame: JacobianFrame,
    /// The tool pose `T(θ)` (space frame), e.g. to place and orient the ellipsoids.
    pub tool: Matrix4<f64>,
    /// The `6 × n` Jacobian used: `Jˢ(θ)` or `Jᵇ(θ)`, rows `[ω; v]`.
    pub jacobian: Matrix6xX<f64>,
    /// The analysis of the whole `6 × n` Jacobian: `w = √det(J Jᵀ) = σ₁⋯σ₆` (exactly `0` when
    /// `rank < 6`, in particular whenever `n < 6`), `κ = σ₁/σ₆` (`∞` when singular), isotropy `1/κ`,
    /// rank.
    pub full: Manipulability,
    /// The linear block: with [`JacobianFrame::Space`] the tool point's velocity in the space frame
    /// (`ṗ = Σᵢ (vᵢ + ωᵢ × p) θ̇ᵢ` for the columns `[ωᵢ; vᵢ]` of `Jˢ`: the geometric split at the
    /// tool origin `p`); with
    /// [`JacobianFrame::Body`] the bottom three rows of `Jᵇ`, the tool point's velocity `Rᵀṗ` in the
    /// tool frame.
    pub linear: BlockManipulability,
    /// The angular block: the top three rows of the Jacobian (`ω` in the space or the tool frame).
    pub angular: BlockManipulability,
    /// Unit twists `[ω; v]` (in the report's frame) that the tool cannot perform: an orthonormal basis
    /// of the null space of `Jᵀ` (the left singular vectors with `σ` counted as zero). Empty unless
    /// the chain is singular; never empty when `n < 6`. Each is signed so that its largest entry is
    /// positive.
    pub singular_directions: Vec<Vector6<f64>>,
    /// Unit joint-rate vectors `θ̇` with `J θ̇ = 0`: an orthonormal basis of the null space of `J`
    /// (`n − rank` of them). For a redundant arm (`n > 6`) these are the self-motions, which move the
    /// joints without moving the tool; for a singular non-redundant arm they are the joint motions the
    /// tool does not feel to first order. Each is signed so that its largest entry is positive.
    pub joint_null_directions: Vec<DVector<f64>>,
}

impl SpatialManipulability {
    /// Yoshikawa's measure of the whole Jacobian, `w = √det(J Jᵀ) = σ₁⋯σ₆` (`0` exactly when
    /// singular).
    pub fn yoshikawa(&self) -> f64 {
        self.full.yoshikawa
    }

    /// The condition number `κ = σ₁/σ₆` of the whole Jacobian (`∞` when singular).
    pub fn condition_number(&self) -> f64 {
        self.full.condition_number
    }

    /// The isotropy `1/κ = σ₆/σ₁ ∈ [0, 1]` of the whole Jacobian (`0` when singular).
    pub fn isotropy(&self) -> f64 {
        self.full.isotropy
    }

    /// The rank of the whole Jacobian (at most `min(6, n)`).
    pub fn rank(&self) -> usize {
        self.full.rank
    }

    /// `true` when `rank < 6`: some twist cannot be produced.
    pub fn is_singular(&self) -> bool {
        self.full.is_singular()
    }
}

/// The manipulability of a serial robot at `θ`, from `Jˢ(θ)` or `Jᵇ(θ)`: the whole Jacobian's
/// `w = √det(J Jᵀ)` (as a product of singular values), `κ`, isotropy and rank; the linear and angular
/// blocks' velocity and force ellipsoids (see [`analyze_block`]); the twists the tool cannot perform;
/// and the joint motions that do not move the tool. See [`SpatialManipulability`] for which block is
/// which.
///
/// # Errors
/// [`ManipulabilityError::Robot`] for a configuration of the wrong length or with a non-finite entry;
/// [`ManipulabilityError::NonFinite`] if the Jacobian overflows (joint values so large that the tool
/// is out of `f64`'s range).
///
/// # Example
/// A 1R arm (the axis `z` through the origin, the tool 1 m out along `x`) can only spin about `z`,
/// with the tool point moving along `y` at 1 m/s per rad/s:
/// ```
/// use nalgebra::{DVector, Matrix4, Vector3};
/// use rbot_core::manipulability::{JacobianFrame, spatial_report};
/// use rbot_core::robot::{JointKind, Robot};
/// let mut m = Matrix4::identity();
/// m[(0, 3)] = 1.0;
/// let arm = Robot::from_axes("1R", &[(JointKind::Revolute, Vector3::z(), Vector3::zeros())], m)
///     .unwrap();
/// let r = spatial_report(&arm, &DVector::from_element(1, 0.0), JacobianFrame::Space).unwrap();
/// assert_eq!(r.rank(), 1);
/// assert_eq!(r.yoshikawa(), 0.0);
/// assert_eq!(r.singular_directions.len(), 5);
/// assert_eq!(r.linear.velocity.semi_axes.as_slice(), &[1.0, 0.0, 0.0]);
/// assert!((r.linear.velocity.axes()[0].y.abs() - 1.0).abs() < 1e-15);
/// ```
pub fn spatial_report(
    robot: &Robot,
    theta: &DVector<f64>,
    frame: JacobianFrame,
) -> Result<SpatialManipulability, ManipulabilityError> {
    let tool = fk_space(robot, theta)?;
    let (jacobian, linear, angular) = match frame {
        JacobianFrame::Space => {
            let j = jacobian_space(robot, theta)?;
            let split = geometric_split(&j, &se3::parts(&tool).1);
            (j, split.linear, split.angular)
        }
        JacobianFrame::Body => {
            let j = jacobian_body(robot, theta)?;
            let linear = j.fixed_rows::<3>(3).into_owned();
            let angular = j.fixed_rows::<3>(0).into_owned();
            (j, linear, angular)
        }
    };
    let full = analyze(&DMatrix::from_column_slice(
        6,
        jacobian.ncols(),
        jacobian.as_slice(),
    ))?;
    let linear = analyze_block(&linear)?;
    let angular = analyze_block(&angular)?;
    let singular_directions = full
        .singular_directions()
        .iter()
        .map(|d| canonical_sign(Vector6::from_column_slice(d.as_slice())))
        .collect();
    let joint_null_directions = joint_null_space(&jacobian, full.rank)?;
    Ok(SpatialManipulability {
        frame,
        tool,
        jacobian,
        full,
        linear,
        angular,
        singular_directions,
        joint_null_directions,
    })
}

/// The last `n − rank` right singular vectors of `J` (an orthonormal basis of its null space). `J` is
/// padded with zero rows to `n × n` when `n > 6`, so that the SVD returns all `n` of them; zero rows
/// leave `Jᵀ J`, hence the right singular vectors, unchanged.
fn joint_null_space(
    j: &Matrix6xX<f64>,
    rank: usize,
) -> Result<Vec<DVector<f64>>, ManipulabilityError> {
    let n = j.ncols();
    if rank >= n {
        return Ok(Vec::new());
    }
    let mut padded = DMatrix::zeros(n.max(6), n);
    padded.view_mut((0, 0), (6, n)).copy_from(j);
    let svd = SVD::try_new(padded, false, true, f64::EPSILON, SVD_MAX_ITERATIONS)
        .ok_or(ManipulabilityError::NoConvergence)?;
    let v_t = svd.v_t.ok_or(ManipulabilityError::NoConvergence)?;
    Ok((rank..n)
        .map(|i| canonical_sign(v_t.row(i).transpose()))
        .collect())
}

/// Flips a basis vector so that its entry of largest magnitude (the first such) is positive: a stable
/// choice between `±x` for display.
fn canonical_sign<D>(x: nalgebra::OVector<f64, D>) -> nalgebra::OVector<f64, D>
where
    D: nalgebra::Dim,
    nalgebra::DefaultAllocator: nalgebra::allocator::Allocator<D>,
{
    let mut best = 0.0_f64;
    let mut sign = 1.0;
    for &v in x.iter() {
        if v.abs() > best.abs() {
            best = v;
            sign = if v < 0.0 { -1.0 } else { 1.0 };
        }
    }
    x * sign
}

/// A triangle mesh of the ellipsoid's surface placed at `centre`: vertex `centre + R (a ⊙ s)` for
/// each point `s` of a latitude–longitude unit sphere (`a` the semi-axes, `R` the rotation), so every
/// vertex `x` satisfies `(x − c)ᵀ A⁻¹ (x − c) = 1` for the shape matrix `A = R diag(a²) Rᵀ`.
///
/// - `rings` latitude bands (clamped to `2 ..=` [`MAX_MESH_RINGS`]) and `segments` longitude slices
///   (clamped to `3 ..=` [`MAX_MESH_SEGMENTS`]): `2 + (rings − 1) · segments` vertices (two poles
///   on the third axis) and `2 · (rings − 1) · segments` triangles, counter-clockwise seen from
///   outside when `det R > 0`.
/// - Semi-axes are drawn as `min(|aᵢ|, `[`MAX_MESH_SEMI_AXIS`]`)` (`NaN` as `0`), so an infinite force
///   axis still gives finite vertices. A zero semi-axis flattens the mesh into a (two-sided) disc, two
///   zeros into a segment and three into a point: degenerate triangles, never `NaN`.
/// - A non-finite centre or rotation entry gives an empty mesh.
///
/// ```
/// use nalgebra::{Matrix3, Vector3};
/// use rbot_core::manipulability::{Ellipsoid3, ellipsoid_mesh};
/// let disc = Ellipsoid3 { semi_axes: Vector3::new(2.0, 1.0, 0.0), rotation: Matrix3::identity() };
/// let (vertices, triangles) = ellipsoid_mesh(&disc, &Vector3::zeros(), 8, 16);
/// assert_eq!((vertices.len(), triangles.len()), (2 + 7 * 16, 2 * 7 * 16));
/// assert!(vertices.iter().all(|v| v.z == 0.0 && (v.x / 2.0).powi(2) + v.y.powi(2) <= 1.0 + 1e-12));
/// ```
pub fn ellipsoid_mesh(
    e: &Ellipsoid3,
    centre: &Vector3<f64>,
    rings: usize,
    segments: usize,
) -> (Vec<Vector3<f64>>, Vec<[u32; 3]>) {
    if !(centre.iter().all(|x| x.is_finite()) && e.rotation.iter().all(|x| x.is_finite())) {
        return (Vec::new(), Vec::new());
    }
    let rings = rings.clamp(2, MAX_MESH_RINGS);
    let segments = segments.clamp(3, MAX_MESH_SEGMENTS);
    let a = e.semi_axes.map(|s| {
        if s.is_nan() {
            0.0
        } else {
            s.abs().min(MAX_MESH_SEMI_AXIS)
        }
    });
    let place = |s: Vector3<f64>| centre + e.rotation * a.component_mul(&s);

    let mut vertices = Vec::with_capacity(2 + (rings - 1) * segments);
    vertices.push(place(Vector3::z()));
    for r in 1..rings {
        let (sin_p, cos_p) = (std::f64::consts::PI * r as f64 / rings as f64).sin_cos();
        for s in 0..segments {
            let (sin_a, cos_a) = (std::f64::consts::TAU * s as f64 / segments as f64).sin_cos();
            vertices.push(place(Vector3::new(sin_p * cos_a, sin_p * sin_a, cos_p)));
        }
    }
    vertices.push(place(-Vector3::z()));

    // Indices are below 2 + 63 · 128, far inside u32.
    let index = |i: usize| u32::try_from(i).unwrap_or(u32::MAX);
    let ring = |r: usize, s: usize| index(1 + (r - 1) * segments + s % segments);
    let south = index(vertices.len() - 1);
    let mut triangles = Vec::with_capacity(2 * (rings - 1) * segments);
    for s in 0..segments {
        triangles.push([0, ring(1, s), ring(1, s + 1)]);
    }
    for r in 1..rings - 1 {
        for s in 0..segments {
            let (a0, b0) = (ring(r, s), ring(r, s + 1));
            let (c0, d0) = (ring(r + 1, s), ring(r + 1, s + 1));
            triangles.push([a0, c0, d0]);
            triangles.push([a0, d0, b0]);
        }
    }
    for s in 0..segments {
        triangles.push([ring(rings - 1, s), south, ring(rings - 1, s + 1)]);
    }
    (vertices, triangles)
}

/// The joint rates of resolved-rate control, with what they cost and what they miss.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedRate {
    /// `θ̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ V` (one entry per joint).
    pub theta_dot: DVector<f64>,
    /// The largest joint speed `max |θ̇ᵢ|` (`0` for a chain without joints).
    pub max_joint_speed: f64,
    /// `V − J θ̇`: the part of the asked twist that is not produced (zero at a regular configuration
    /// without damping; the component along singular directions at a singularity).
    pub residual: Vector6<f64>,
}

impl ResolvedRate {
    /// `NaN` everywhere: the answer for input that has none.
    fn undefined(n: usize) -> Self {
        Self {
            theta_dot: DVector::from_element(n, f64::NAN),
            max_joint_speed: f64::NAN,
            residual: Vector6::repeat(f64::NAN),
        }
    }
}

/// Resolved-rate control: the joint rates `θ̇` that produce the twist `V` as well as possible,
/// `θ̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ V` (damped least squares, `λ = damping`; its sign does not matter).
///
/// With the SVD `J = Σᵢ σᵢ uᵢ vᵢᵀ` this is `θ̇ = Σᵢ σᵢ / (σᵢ² + λ²) (uᵢ · V) vᵢ`, which is how it is
/// computed (no `J Jᵀ` is formed or inverted). Singular values at or below [`rank_tolerance`]`(σ₁)`
/// count as exactly zero, with or without damping, so rounding noise at a singularity is never
/// amplified. With `λ = 0` it is the pseudo-inverse `J⁺ V` (`1/σᵢ` for the others), so at a
/// singularity the unreachable part of `V` is dropped (it stays in the residual) instead of asking
/// for infinite speed. Close to a
/// singularity the speeds grow like `1/σ_min` without damping and stay below `‖V‖ / (2λ)` with it
/// (`σ / (σ² + λ²) ≤ 1/(2λ)`), at the price of a residual. For a square, invertible `J` and `λ = 0`
/// this is `J⁻¹ V`, the notes' (4.6.10), which holds only then (see [`crate::errata`]).
///
/// The computation is scaled by the largest entries of `J` and `V`, so finite input never gives
/// `NaN`; a speed beyond `f64`'s range is reported as `±∞`. A non-finite entry of `J` or `V`, a
/// non-finite `damping` or more than [`MAX_JACOBIAN_DIM`] columns give `NaN` everywhere (there is no
/// honest answer to show).
///
/// # Example
/// ```
/// use nalgebra::{Matrix6xX, Vector6};
/// use rbot_core::manipulability::resolved_rate;
/// // Two joint screws whose twists are e₁ and 2 e₂: θ̇ = (V₁, V₂ / 2).
/// let j = Matrix6xX::from_column_slice(&[
///     1.0, 0.0, 0.0, 0.0, 0.0, 0.0, //
///     0.0, 2.0, 0.0, 0.0, 0.0, 0.0,
/// ]);
/// let r = resolved_rate(&j, &Vector6::new(3.0, 4.0, 0.0, 0.0, 0.0, 0.0), 0.0);
/// assert_eq!(r.theta_dot.as_slice(), &[3.0, 2.0]);
/// assert_eq!(r.max_joint_speed, 3.0);
/// assert!(r.residual.norm() < 1e-15);
/// // An unreachable twist is dropped, not divided by zero.
/// let r = resolved_rate(&j, &Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0), 0.0);
/// assert_eq!((r.max_joint_speed, r.residual[2]), (0.0, 1.0));
/// ```
pub fn resolved_rate(j: &Matrix6xX<f64>, twist: &Vector6<f64>, damping: f64) -> ResolvedRate {
    let n = j.ncols();
    let finite = j.iter().all(|x| x.is_finite())
        && twist.iter().all(|x| x.is_finite())
        && damping.is_finite();
    if !finite || n > MAX_JACOBIAN_DIM {
        return ResolvedRate::undefined(n);
    }
    let j_scale = j.amax();
    let v_scale = twist.amax();
    if n == 0 || j_scale == 0.0 || v_scale == 0.0 {
        return ResolvedRate {
            theta_dot: DVector::zeros(n),
            max_joint_speed: 0.0,
            residual: *twist,
        };
    }
    // J = a Ĵ, V = b V̂ with max |Ĵᵢⱼ| = max |V̂ᵢ| = 1: θ̇ = (b/a) θ̂, θ̂ = Ĵᵀ(ĴĴᵀ + (λ/a)² I)⁻¹ V̂.
    let j_hat = DMatrix::from_column_slice(6, n, j.as_slice()) / j_scale;
    let v_hat = twist / v_scale;
    let lambda_hat = damping.abs() / j_scale;
    let Some(svd) = SVD::try_new(j_hat.clone(), true, true, f64::EPSILON, SVD_MAX_ITERATIONS)
    else {
        return ResolvedRate::undefined(n);
    };
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return ResolvedRate::undefined(n);
    };
    let sigma = svd.singular_values;
    // ‖Ĵ‖ ≥ 1 since an entry is ±1, so σ̂₁ ≥ 1 and the kept σ̂ᵢ are ≥ RANK_RTOL: θ̂ is bounded.
    let tol = rank_tolerance(sigma[0]);
    let mut theta_hat = DVector::zeros(n);
    for (i, &s) in sigma.iter().enumerate() {
        let gain = if s <= tol {
            0.0
        } else if lambda_hat == 0.0 {
            1.0 / s
        } else {
            // σ / (σ² + λ²), written so that neither square can overflow into ∞/∞.
            1.0 / (s + lambda_hat * (lambda_hat / s))
        };
        if gain != 0.0 {
            let coefficient = gain * u.column(i).dot(&v_hat);
            theta_hat += v_t.row(i).transpose() * coefficient;
        }
    }
    let produced = &j_hat * &theta_hat;
    let residual_hat = Vector6::from_fn(|r, _| v_hat[r] - produced[r]);
    // (θ̂ᵢ b) / a: ±∞ if the speed overflows, never 0 · ∞.
    let theta_dot = theta_hat.map(|t| (t * v_scale) / j_scale);
    ResolvedRate {
        max_joint_speed: theta_dot.amax(),
        theta_dot,
        residual: residual_hat * v_scale,
    }
}

/// `L₁` of the UR5 in Modern Robotics' Example 4.5 (metres), shoulder to elbow.
const UR5_L1: f64 = 0.425;
/// `L₂` of the same UR5 (metres), elbow to wrist.
const UR5_L2: f64 = 0.392;

/// Three singular configurations of the UR5 (6R), named for the lesson to jump to: `"shoulder"`,
/// `"elbow"` and `"wrist"`. Each has `rank Jˢ = rank Jᵇ = 5`, and is singular for one reason only.
///
/// They are for the UR5 of Modern Robotics' Example 4.5 (`W₁ = 0.109`, `W₂ = 0.082`, `L₁ = 0.425`,
/// `L₂ = 0.392`, `H₁ = 0.089`, `H₂ = 0.095` m; at `θ = 0` the arm is stretched out along `x`, joint 1
/// about `z`, joints 2, 3, 4 about `y`, joint 5 about `−z`, joint 6 about `y`). For that arm
/// `det J = ± L₁ L₂ sin θ₃ sin θ₅ (L₁ cos θ₂ + L₂ cos(θ₂ + θ₃) − H₂ sin(θ₂ + θ₃ + θ₄))`, one factor
/// per kind of singularity (the `W`s and `H₁` do not appear):
///
/// - **elbow**, `θ = (0, −π/4, 0, −π/4, π/2, 0)`: `θ₃ = 0`, the upper arm and forearm in line (the
///   arm stretched, here 45° up). Axes 2, 3, 4 are parallel and lie in one plane, so their three
///   twists span only two dimensions: the wrist cannot move along the arm.
/// - **wrist**, `θ = (0, −π/4, π/2, 0, 0, 0)`: `θ₅ = 0`, so axis 6 is parallel to axis 4. Then axes
///   2, 3, 4 and 6 are four parallel axes, whose twists (rotation about that direction, translation
///   across it) span only three dimensions.
/// - **shoulder**, `θ = (0, −β, −π/2, β + π/2, π/2, 0)` with `β = atan2(L₁, L₂) ≈ 0.8257`: the
///   point where axes 5 and 6 meet (the wrist centre) is straight above the base, in the plane that
///   contains axis 1 and is parallel to axis 2 (`L₁ cos θ₂ + L₂ cos(θ₂ + θ₃) − H₂ sin(θ₂ + θ₃ + θ₄) =
///   0`; the shoulder offset keeps it `W₁` to the side of axis 1 itself, so it is never exactly *on*
///   that axis). Joints 5 and 6 cannot move that point, joints 2–4 move it only across axis 2, and
///   joint 1, whose axis lies in that plane, moves it perpendicular to the plane, which is across
///   axis 2 again: nothing moves it along axis 2.
///
/// ```
/// use rbot_core::manipulability::ur5_singularities;
/// let names: Vec<&str> = ur5_singularities().iter().map(|(name, _)| *name).collect();
/// assert_eq!(names, ["shoulder", "elbow", "wrist"]);
/// ```
pub fn ur5_singularities() -> Vec<(&'static str, DVector<f64>)> {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
    let beta = UR5_L1.atan2(UR5_L2);
    // The shoulder configuration zeroes L₁ cos θ₂ + L₂ cos(θ₂ + θ₃) − H₂ sin(θ₂ + θ₃ + θ₄):
    // θ₂ + θ₃ + θ₄ = 0 kills the H₂ term, and with θ₃ = −π/2, L₁ cos θ₂ + L₂ sin θ₂ = 0 at θ₂ = −β.
    vec![
        (
            "shoulder",
            DVector::from_column_slice(&[0.0, -beta, -FRAC_PI_2, beta + FRAC_PI_2, FRAC_PI_2, 0.0]),
        ),
        (
            "elbow",
            DVector::from_column_slice(&[0.0, -FRAC_PI_4, 0.0, -FRAC_PI_4, FRAC_PI_2, 0.0]),
        ),
        (
            "wrist",
            DVector::from_column_slice(&[0.0, -FRAC_PI_4, FRAC_PI_2, 0.0, 0.0, 0.0]),
        ),
    ]
}
