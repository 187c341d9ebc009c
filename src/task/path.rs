//! The spec's `path` and `timing` into a [`Path`] and a [`TimeLaw`], with
//! errors naming the field (`path.blend_radius`, `path.through`,
//! `path.points[3]`, `timing.cruise_fraction`).

use super::domain::{self, in_range, in_range_open_low, position};
use super::spec::{PathSpec, TimeLawKind, TimingSpec};
use super::SpecError;
use crate::math::Vec3;
use crate::trajectory::{Path, PathError, Quintic, QuinticPeriodic, TimeLaw, Trapezoidal};

/// Most waypoints of a polyline or spline.
const MAX_POINTS: usize = 10_000;
/// Largest trapezoidal speed along the path [m/s].
const MAX_PATH_SPEED: f64 = 1e3;
/// Largest trapezoidal acceleration along the path [m/s^2].
const MAX_PATH_ACCEL: f64 = 1e4;

/// Validate the spec's path.
pub(super) fn path(spec: &PathSpec) -> Result<Path, SpecError> {
    match spec {
        PathSpec::Line { from, to } => {
            Path::line(position(from, "path.from")?, position(to, "path.to")?)
                .map_err(|e| SpecError::invalid("path", e.to_string()))
        }
        PathSpec::Polyline {
            points,
            blend_radius,
        } => {
            let pts = waypoints(points)?;
            match blend_radius {
                None => Path::polyline(pts),
                Some(r) => {
                    in_range(*r, 0.0, domain::MAX_SIZE_M, "path.blend_radius", "m")?;
                    Path::blended(pts, *r)
                }
            }
            .map_err(|e| points_error(e, "path"))
        }
        PathSpec::Spline { points } => {
            Path::spline(waypoints(points)?).map_err(|e| points_error(e, "path"))
        }
        PathSpec::Arc {
            center,
            start,
            normal,
            angle,
            through,
        } => match through {
            Some(through) => {
                let given = [
                    ("center", center.is_some()),
                    ("start", start.is_some()),
                    ("normal", normal.is_some()),
                    ("angle", angle.is_some()),
                ];
                if let Some((name, _)) = given.iter().find(|(_, g)| *g) {
                    return Err(SpecError::invalid(
                        format!("path.{name}"),
                        "give either center, start, normal and angle, or through",
                    ));
                }
                if through.len() != 3 {
                    return Err(SpecError::invalid("path.through", "exactly three points"));
                }
                let p = |i: usize| position(&through[i], &format!("path.through[{i}]"));
                Path::arc_through(p(0)?, p(1)?, p(2)?)
                    .map_err(|e| SpecError::invalid("path.through", e.to_string()))
            }
            None => {
                let need = |v: Option<&[f64; 3]>, name: &str| match v {
                    Some(v) => position(v, &format!("path.{name}")),
                    None => Err(SpecError::invalid(
                        format!("path.{name}"),
                        "required (center, start, normal and angle; or through)",
                    )),
                };
                let c = need(center.as_ref(), "center")?;
                let s = need(start.as_ref(), "start")?;
                let n = need(normal.as_ref(), "normal")?;
                let Some(angle) = *angle else {
                    return Err(SpecError::invalid(
                        "path.angle",
                        "required (center, start, normal and angle; or through)",
                    ));
                };
                Path::arc(c, s, n, angle).map_err(|e| {
                    let field = match e {
                        PathError::BadNormal => "path.normal",
                        PathError::BadAngle | PathError::ZeroLength => "path.angle",
                        _ => "path.start",
                    };
                    SpecError::invalid(field, e.to_string())
                })
            }
        },
    }
}

/// Waypoints, each a position named `path.points[i]`.
fn waypoints(points: &[[f64; 3]]) -> Result<Vec<Vec3>, SpecError> {
    if points.len() > MAX_POINTS {
        return Err(SpecError::invalid(
            "path.points",
            format!("at most {MAX_POINTS} points"),
        ));
    }
    points
        .iter()
        .enumerate()
        .map(|(i, p)| position(p, &format!("path.points[{i}]")))
        .collect()
}

/// A polyline's or spline's error, on the field it concerns.
fn points_error(e: PathError, whole: &str) -> SpecError {
    let field = match &e {
        PathError::TooFewPoints { .. } => "path.points".to_string(),
        PathError::Coincident { index } | PathError::NotFinite { index } => {
            format!("path.points[{index}]")
        }
        PathError::BlendTooLarge { .. } | PathError::BadBlendRadius => {
            "path.blend_radius".to_string()
        }
        _ => whole.to_string(),
    };
    SpecError::invalid(field, e.to_string())
}

/// Validate the spec's time law (`dt` the control step [s]; `path` for the
/// trapezoidal limits along it).
pub(super) fn time_law(timing: &TimingSpec, dt: f64, path: &Path) -> Result<TimeLaw, SpecError> {
    let only = |given: bool, field: &str, laws: &str| {
        if given {
            Err(SpecError::invalid(
                format!("timing.{field}"),
                format!("only with law {laws}"),
            ))
        } else {
            Ok(())
        }
    };
    let stroke = |timing: &TimingSpec| -> Result<f64, SpecError> {
        let (t, field) = match timing.stroke_time {
            Some(t) => (t, "timing.stroke_time"),
            None => (timing.duration, "timing.duration"),
        };
        in_range(t, dt, domain::MAX_TIME_S, field, "s; at least control.dt")
    };
    match timing.law {
        TimeLawKind::QuinticPeriodic => {
            for (given, field) in [
                (timing.stroke_time.is_some(), "stroke_time"),
                (timing.cruise_fraction.is_some(), "cruise_fraction"),
                (timing.max_velocity.is_some(), "max_velocity"),
                (timing.max_acceleration.is_some(), "max_acceleration"),
            ] {
                only(given, field, "quintic or trapezoidal")?;
            }
            let Some(half_period) = timing.half_period else {
                return Err(SpecError::invalid(
                    "timing.half_period",
                    "required by law quintic_periodic [s]",
                ));
            };
            in_range(
                half_period,
                dt,
                domain::MAX_TIME_S,
                "timing.half_period",
                "s; at least control.dt",
            )?;
            QuinticPeriodic::new(half_period)
                .map(TimeLaw::QuinticPeriodic)
                .ok_or_else(|| {
                    SpecError::invalid("timing.half_period", "must be finite and > 0 [s]")
                })
        }
        TimeLawKind::Quintic => {
            only(
                timing.half_period.is_some(),
                "half_period",
                "quintic_periodic",
            )?;
            for (given, field) in [
                (timing.cruise_fraction.is_some(), "cruise_fraction"),
                (timing.max_velocity.is_some(), "max_velocity"),
                (timing.max_acceleration.is_some(), "max_acceleration"),
            ] {
                only(given, field, "trapezoidal")?;
            }
            let t = stroke(timing)?;
            Quintic::new(t)
                .map(TimeLaw::Quintic)
                .ok_or_else(|| SpecError::invalid("timing.stroke_time", "must be > 0 [s]"))
        }
        TimeLawKind::Trapezoidal => {
            only(
                timing.half_period.is_some(),
                "half_period",
                "quintic_periodic",
            )?;
            let limits = timing.max_velocity.is_some() || timing.max_acceleration.is_some();
            match (timing.cruise_fraction, limits) {
                (Some(_), true) => Err(SpecError::invalid(
                    "timing.cruise_fraction",
                    "give either cruise_fraction or max_velocity and max_acceleration",
                )),
                (None, false) => Err(SpecError::invalid(
                    "timing.cruise_fraction",
                    "law trapezoidal needs cruise_fraction, or max_velocity and max_acceleration",
                )),
                (Some(f), false) => {
                    let t = stroke(timing)?;
                    if !(f.is_finite() && (0.0..1.0).contains(&f)) {
                        return Err(SpecError::invalid(
                            "timing.cruise_fraction",
                            "must be in [0, 1)",
                        ));
                    }
                    Trapezoidal::with_cruise_fraction(t, f)
                        .map(TimeLaw::Trapezoidal)
                        .ok_or_else(|| {
                            SpecError::invalid("timing.cruise_fraction", "must be in [0, 1)")
                        })
                }
                (None, true) => {
                    only(
                        timing.stroke_time.is_some(),
                        "stroke_time",
                        "quintic or trapezoidal with cruise_fraction (the limits set it)",
                    )?;
                    let required = |v: Option<f64>, field: &str, hi: f64, unit: &str| match v {
                        Some(v) => in_range_open_low(v, 0.0, hi, field, unit),
                        None => Err(SpecError::invalid(
                            field,
                            "required with max_velocity / max_acceleration",
                        )),
                    };
                    let v = required(
                        timing.max_velocity,
                        "timing.max_velocity",
                        MAX_PATH_SPEED,
                        "m/s",
                    )?;
                    let a = required(
                        timing.max_acceleration,
                        "timing.max_acceleration",
                        MAX_PATH_ACCEL,
                        "m/s^2",
                    )?;
                    let length = path.length();
                    let law = Trapezoidal::with_limits(v / length, a / length);
                    match law {
                        Some(l) if l.duration() >= dt && l.duration() <= domain::MAX_TIME_S => {
                            Ok(TimeLaw::Trapezoidal(l))
                        }
                        _ => Err(SpecError::invalid(
                            "timing.max_velocity",
                            format!(
                                "the stroke these limits give must last between control.dt \
                                 and {} [s]",
                                domain::fmt(domain::MAX_TIME_S)
                            ),
                        )),
                    }
                }
            }
        }
    }
}
