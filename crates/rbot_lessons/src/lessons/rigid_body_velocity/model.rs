//! What the lesson computes from its state with `rbot_core::velocity`: the start pose `T0`, the
//! motion `T(t)` with a constant body or spatial twist, the twists in both frames and the adjoint,
//! the finite differences of `T(t)`, the picked point's velocity, and the presets.

use nalgebra::{Matrix4, Vector3, Vector6};
use rbot_core::{se3, so3, velocity};

use super::{BODY_HALF, FD_STEP, RigidBodyVelocity};

/// Which twist the sliders hold constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TwistFrame {
    /// `V_b` is constant: `T(t) = T0 e^{[V_b] t}`.
    Body,
    /// `V_s` is constant: `T(t) = e^{[V_s] t} T0`.
    Space,
}

/// Everything shown at the current time, from `rbot_core`.
#[derive(Clone, Debug)]
pub struct Report {
    /// `T(t)`.
    pub t: Matrix4<f64>,
    /// `V_s` at `t`.
    pub spatial: Vector6<f64>,
    /// `V_b` at `t`.
    pub body: Vector6<f64>,
    /// `Ad_{T(t)}`.
    pub adjoint: nalgebra::Matrix6<f64>,
    /// `dT/dt` by central finite differences.
    pub t_dot_fd: Matrix4<f64>,
    /// `ω_s = (dR/dt Rᵀ)^∨` from the finite differences.
    pub omega_s_fd: Result<Vector3<f64>, velocity::VelocityError>,
    /// `ω_b = (Rᵀ dR/dt)^∨` from the finite differences.
    pub omega_b_fd: Result<Vector3<f64>, velocity::VelocityError>,
    /// `(dT/dt T⁻¹)^∨` from the finite differences.
    pub spatial_fd: Result<Vector6<f64>, velocity::VelocityError>,
    /// `(T⁻¹ dT/dt)^∨` from the finite differences.
    pub body_fd: Result<Vector6<f64>, velocity::VelocityError>,
    /// The picked point in space coordinates.
    pub point_s: Vector3<f64>,
    /// Its velocity in space coordinates, `ω_s × p_s + v_s`.
    pub point_vel_s: Vector3<f64>,
    /// Its velocity in body coordinates, `ω_b × p_b + v_b`.
    pub point_vel_b: Vector3<f64>,
}

/// Why the start pose cannot be built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseError {
    /// The rotation axis of `T0` is zero or not finite.
    ZeroAxis,
}

impl RigidBodyVelocity {
    /// The start pose `T0 = [[e^{[ŵ]angle}, p0], [0, 1]]`.
    ///
    /// # Errors
    /// [`PoseError::ZeroAxis`] for a zero or non-finite rotation axis.
    pub fn start_pose(&self) -> Result<Matrix4<f64>, PoseError> {
        let axis = so3::unit_axis(&Vector3::from(self.axis)).map_err(|_| PoseError::ZeroAxis)?;
        let r = so3::exp(&(axis * self.angle_deg.to_radians()));
        Ok(se3::from_parts(&r, &Vector3::from(self.p0)))
    }

    /// `T(t)` at time `time`.
    ///
    /// # Errors
    /// As [`Self::start_pose`].
    pub fn pose_at(&self, time: f64) -> Result<Matrix4<f64>, PoseError> {
        let t0 = self.start_pose()?;
        let v = self.twist();
        Ok(match self.frame {
            TwistFrame::Body => velocity::motion_with_body_twist(&t0, &v, time),
            TwistFrame::Space => velocity::motion_with_spatial_twist(&t0, &v, time),
        })
    }

    /// Everything shown at the current time.
    ///
    /// # Errors
    /// As [`Self::start_pose`].
    pub fn report(&self) -> Result<Report, PoseError> {
        let t = self.pose_at(self.clock.t)?;
        let v = self.twist();
        let (spatial, body) = match self.frame {
            TwistFrame::Body => (velocity::spatial_from_body(&t, &v), v),
            TwistFrame::Space => (v, velocity::body_from_spatial(&t, &v)),
        };
        let t_dot_fd = (self.pose_at(self.clock.t + FD_STEP)?
            - self.pose_at(self.clock.t - FD_STEP)?)
            / (2.0 * FD_STEP);
        let (r, _) = se3::parts(&t);
        let (r_dot, _) = se3::parts(&t_dot_fd);
        let p_b = self.point();
        let point_s = se3::transform_point(&t, &p_b);
        Ok(Report {
            t,
            spatial,
            body,
            adjoint: se3::adjoint(&t),
            t_dot_fd,
            omega_s_fd: velocity::spatial_angular_velocity(&r, &r_dot),
            omega_b_fd: velocity::body_angular_velocity(&r, &r_dot),
            spatial_fd: velocity::spatial_twist(&t, &t_dot_fd),
            body_fd: velocity::body_twist(&t, &t_dot_fd),
            point_s,
            point_vel_s: velocity::point_velocity(&spatial, &point_s),
            point_vel_b: velocity::point_velocity(&body, &p_b),
        })
    }

    /// Homework 12: a point on the body turning about the `x` axis of `{s}` at 1 rad/s.
    pub fn preset_homework_12(&mut self) {
        self.frame = TwistFrame::Body;
        self.omega = [1.0, 0.0, 0.0];
        self.vel = [0.0; 3];
        self.axis = [1.0, 0.0, 0.0];
        self.angle_deg = 0.0;
        self.p0 = [0.0; 3];
        self.point = [0.0, 1.0, 0.0];
        self.clock.t = 0.0;
    }

    pub(super) fn preset_offset_spin(&mut self) {
        self.frame = TwistFrame::Body;
        self.omega = [0.0, 0.0, 1.0];
        self.vel = [0.0; 3];
        self.axis = [0.0, 0.0, 1.0];
        self.angle_deg = 0.0;
        self.p0 = [1.0, 0.0, 0.5];
        self.point = BODY_HALF;
        self.clock.t = 0.0;
    }

    pub(super) fn preset_translation(&mut self) {
        self.omega = [0.0; 3];
        self.vel = [0.3, 0.2, 0.05];
        self.clock.t = 2.0;
    }
}

/// `true` when the spatial twist is a pure rotation about the `x` axis of `{s}` (homework 12):
/// `ω_s ∥ x` and `v_s = 0` (the axis passes through the origin).
pub(super) fn is_rotation_about_x_through_origin(spatial: &Vector6<f64>) -> bool {
    let w = se3::angular(spatial);
    w.x.abs() > rbot_core::NEAR_ZERO
        && w.y.abs().max(w.z.abs()) <= rbot_core::NEAR_ZERO
        && se3::linear(spatial).norm() <= rbot_core::NEAR_ZERO
}
