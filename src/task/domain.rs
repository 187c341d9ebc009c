//! The numeric domain of a task: the documented valid range of every length,
//! position, duration and gain, checked at validation so that the exact
//! routines and the integrator only ever see values they are tested on.
//!
//! | quantity | range |
//! |---|---|
//! | positions (obstacle centres and endpoints, path points) | each coordinate within +-[`MAX_COORD_M`] = 1e6 m |
//! | obstacle sizes (radius, height, half extents) | [[`MIN_SIZE_M`], [`MAX_SIZE_M`]] = [1e-9, 1e6] m |
//! | link capsule radius | [0, [`MAX_LINK_RADIUS_M`]] = [0, 1] m |
//! | obstacle speed (linear velocity, sine amplitude * 2 pi / period) | <= [`MAX_OBSTACLE_SPEED`] = 100 m/s |
//! | joint values (start q, IK seed) | within the joint limits; continuous joints within +-[`MAX_JOINT_RAD`] = 1e4 rad |
//! | half period T, stroke time | [dt, 1e9] s |
//! | blend radius | [0, 1e6] m; trapezoidal max_velocity (0, 1e3] m/s, max_acceleration (0, 1e4] m/s^2, cruise_fraction [0, 1) | |
//! | task gain K (each axis) | [0, 2/dt): K dt < 2, the explicit-Euler stability bound of e' = -K e |
//! | null-space gain k0 | [0, 1e3], and k0 dt <= 1 |
//! | damping, max_damping | [0, 1] m |
//! | singularity_threshold | [0, 1] m^3 |
//! | smooth_sharpness | [1, 1e12] 1/m |
//! | safety_margin | [0, 1] m; influence_distance in (safety_margin, 10] m |
//! | damper_gain | [0, 100] m/s; joint_limit_gain (0, 1/dt] 1/s; qp_null_weight [0, 1e6] |
//! | IK damping [0, 1] m, tolerance [1e-15, 1] m, max_step (0, 10] rad | |
//!
//! Messages state the range, never the offending value (a 300-digit number
//! is not echoed back).

use super::SpecError;

pub use crate::geometry::{MAX_COORD_M, MAX_SIZE_M, MIN_SIZE_M};
/// Largest link capsule radius [m].
pub const MAX_LINK_RADIUS_M: f64 = 1.0;
/// Largest obstacle speed [m/s].
pub const MAX_OBSTACLE_SPEED: f64 = 100.0;
/// Largest absolute joint value of a continuous joint [rad].
pub const MAX_JOINT_RAD: f64 = 1e4;
/// Largest time [s] (half period, t_start, motion period).
pub const MAX_TIME_S: f64 = 1e9;

/// `x` in the closed range [lo, hi], else an error naming `field` and the range.
pub(crate) fn in_range(
    x: f64,
    lo: f64,
    hi: f64,
    field: &str,
    unit: &str,
) -> Result<f64, SpecError> {
    checked(x, x >= lo, lo, hi, '[', field, unit)
}

/// `x` in the half-open range (lo, hi].
pub(crate) fn in_range_open_low(
    x: f64,
    lo: f64,
    hi: f64,
    field: &str,
    unit: &str,
) -> Result<f64, SpecError> {
    checked(x, x > lo, lo, hi, '(', field, unit)
}

/// `x` when finite, `above_lo` and <= hi; else the range error (`open` is
/// the bracket of the lower bound).
fn checked(
    x: f64,
    above_lo: bool,
    lo: f64,
    hi: f64,
    open: char,
    field: &str,
    unit: &str,
) -> Result<f64, SpecError> {
    if x.is_finite() && above_lo && x <= hi {
        Ok(x)
    } else {
        Err(SpecError::invalid(
            field,
            format!(
                "must be in {open}{}, {}]{}",
                fmt(lo),
                fmt(hi),
                unit_suffix(unit)
            ),
        ))
    }
}

/// A position: every coordinate finite and within +-[`MAX_COORD_M`].
pub(crate) fn position(v: &[f64; 3], field: &str) -> Result<crate::math::Vec3, SpecError> {
    if v.iter().all(|x| x.is_finite() && x.abs() <= MAX_COORD_M) {
        Ok(crate::math::Vec3::from(*v))
    } else {
        Err(SpecError::invalid(
            field,
            format!(
                "coordinates must be finite and within +-{} [m]",
                fmt(MAX_COORD_M)
            ),
        ))
    }
}

/// An obstacle size in [[`MIN_SIZE_M`], [`MAX_SIZE_M`]].
pub(crate) fn size(x: f64, field: &str) -> Result<f64, SpecError> {
    in_range(x, MIN_SIZE_M, MAX_SIZE_M, field, "m")
}

/// A short, exact rendering of a range bound (1e6, 0.5, 2000).
pub(crate) fn fmt(x: f64) -> String {
    if x != 0.0 && (x.abs() >= 1e5 || x.abs() < 1e-3) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" [{unit}]")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_name_the_field_and_never_echo_the_value() {
        let e = in_range(1e200, 0.0, 1.0, "control.damping", "m").unwrap_err();
        assert_eq!(e.field, "control.damping");
        assert_eq!(e.message, "must be in [0, 1] [m]");
        assert!(in_range(f64::NAN, 0.0, 1.0, "x", "").is_err());
        assert_eq!(in_range(1.0, 0.0, 1.0, "x", "").unwrap(), 1.0);
        assert!(in_range_open_low(0.0, 0.0, 1.0, "x", "").is_err());
        let big = [1e300, 0.0, 0.0];
        let e = position(&big, "obstacles[0].center").unwrap_err();
        assert!(!e.message.contains("300"), "{}", e.message);
        assert!(size(1e300, "r").is_err());
        assert!(size(5e-324, "r").is_err());
        assert_eq!(size(1e6, "r").unwrap(), 1e6);
        assert_eq!(fmt(1e6), "1e6");
        assert_eq!(fmt(0.5), "0.5");
    }
}
