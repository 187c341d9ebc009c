//! Time-series figures: end-effector motion, tracking error, joint angles
//! and velocities, clearances.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::style::{self, palette};
use crate::sim::{RunOutput, Sample};

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Points per curve after decimation: two per bucket, about two per pixel column.
const BUCKETS: usize = 1200;

/// How a line is drawn.
#[derive(Clone, Copy)]
pub(super) enum Stroke {
    /// Solid.
    Solid(ShapeStyle),
    /// Dashed.
    Dashed(ShapeStyle),
}

/// A curve of a panel.
pub(super) struct Line {
    /// Points (t [s], value) in plot units; non-finite values split the curve.
    pub(super) points: Vec<(f64, f64)>,
    /// Its stroke.
    pub(super) stroke: Stroke,
}

impl Line {
    fn new(points: Vec<(f64, f64)>, stroke: Stroke) -> Self {
        Self { points, stroke }
    }
}

/// One x-y panel: axis texts, ranges, curves, horizontal lines and bands.
pub(super) struct Panel<'a> {
    /// Caption above the panel ("" for none).
    pub(super) caption: &'a str,
    /// x axis description with unit.
    pub(super) x_desc: &'a str,
    /// y axis description with unit.
    pub(super) y_desc: &'a str,
    /// x range.
    pub(super) x: (f64, f64),
    /// y range.
    pub(super) y: (f64, f64),
    /// The curves, drawn in order.
    pub(super) lines: Vec<Line>,
    /// Shaded x intervals (drawn first).
    pub(super) bands: Vec<(f64, f64, RGBAColor)>,
    /// A note drawn in the middle of the panel (e.g. "no obstacles").
    pub(super) note: Option<String>,
}

/// Draw a panel; returns nothing but errors.
pub(super) fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel<'_>,
) -> DrawResult<DB> {
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(8)
        .margin_right(18)
        .x_label_area_size(46)
        .y_label_area_size(78);
    if !panel.caption.is_empty() {
        builder.caption(panel.caption, style::caption_font());
    }
    let mut chart = builder.build_cartesian_2d(panel.x.0..panel.x.1, panel.y.0..panel.y.1)?;
    let (x_span, y_span) = (panel.x.1 - panel.x.0, panel.y.1 - panel.y.0);
    let x_fmt = move |v: &f64| style::tick(*v, x_span);
    let y_fmt = move |v: &f64| style::tick(*v, y_span);
    chart
        .configure_mesh()
        .x_desc(panel.x_desc)
        .y_desc(panel.y_desc)
        .x_labels(10)
        .y_labels(7)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style(style::label_font())
        .axis_desc_style(style::axis_font())
        .max_light_lines(1)
        .light_line_style(RGBColor(240, 240, 240))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    for &(a, b, colour) in &panel.bands {
        chart.draw_series(std::iter::once(Rectangle::new(
            [(a, panel.y.0), (b, panel.y.1)],
            colour.filled(),
        )))?;
    }
    for line in &panel.lines {
        let pieces: Vec<Vec<(f64, f64)>> = finite_runs(&line.points)
            .iter()
            .flat_map(|run| split_sharp_turns(run, |p| chart.backend_coord(p)))
            .collect();
        for piece in pieces {
            match line.stroke {
                Stroke::Solid(s) => {
                    chart.draw_series(std::iter::once(PathElement::new(piece, s)))?;
                }
                Stroke::Dashed(s) => {
                    chart.draw_series(std::iter::once(DashedPathElement::new(piece, 10, 6, s)))?;
                }
            }
        }
    }
    if let Some(note) = &panel.note {
        let (w, h) = chart.plotting_area().dim_in_pixel();
        let font = style::caption_font().pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Center,
        ));
        let origin = chart.plotting_area().get_base_pixel();
        area.draw_text(
            note,
            &font,
            (
                origin.0 - area.get_base_pixel().0 + w as i32 / 2,
                origin.1 - area.get_base_pixel().1 + h as i32 / 2,
            ),
        )?;
    }
    Ok(())
}

/// Maximal runs of finite points, decimated.
fn finite_runs(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    points
        .split(|p| !(p.0.is_finite() && p.1.is_finite()))
        .filter(|run| !run.is_empty())
        .map(|run| style::decimate(run, BUCKETS))
        .collect()
}

/// Split a polyline where it turns by more than 120 degrees on screen
/// (`to_px` maps a point to pixels). Plotters' raster backend joins thick
/// line segments with unbounded inner mitres, which turn a zig-zag (e.g. a
/// chattering velocity) into spikes across the image; pieces meeting at
/// the turn avoid the join.
pub(super) fn split_sharp_turns(
    points: &[(f64, f64)],
    to_px: impl Fn(&(f64, f64)) -> (i32, i32),
) -> Vec<Vec<(f64, f64)>> {
    let Some(first) = points.first() else {
        return Vec::new();
    };
    let mut pieces = Vec::new();
    let mut piece = vec![*first];
    let mut last_px = to_px(first);
    let mut last_dir: Option<(f64, f64)> = None;
    for p in &points[1..] {
        let px = to_px(p);
        if px != last_px {
            let (dx, dy) = (f64::from(px.0 - last_px.0), f64::from(px.1 - last_px.1));
            let len = dx.hypot(dy);
            let dir = (dx / len, dy / len);
            if last_dir.is_some_and(|d| d.0 * dir.0 + d.1 * dir.1 < -0.5) {
                let corner = piece.last().copied().unwrap_or(*p);
                pieces.push(std::mem::replace(&mut piece, vec![corner]));
            }
            last_dir = Some(dir);
            last_px = px;
        }
        piece.push(*p);
    }
    pieces.push(piece);
    pieces
}

/// Height of one row of a key [px].
const KEY_ROW: u32 = 26;

/// A key above the rest of `area`: a stroke sample and a label per entry,
/// left to right, wrapping onto further rows; returns the area below it.
pub(super) fn key_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, Stroke)],
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let font = style::legend_font();
    let (w, _) = area.dim_in_pixel();
    let (left, right) = (90, w as i32 - 12);
    // Lay out first: (x, row) of each entry.
    let mut at = Vec::with_capacity(entries.len());
    let (mut x, mut row) = (left, 0_u32);
    for (label, _) in entries {
        let (tw, _) = area.estimate_text_size(label, &font)?;
        let width = 42 + tw as i32;
        if x > left && x + width > right {
            x = left;
            row += 1;
        }
        at.push((x, row));
        x += width + 28;
    }
    let rows = entries.len().min(row as usize + 1) as u32;
    let (strip, rest) = area.split_vertically(rows * KEY_ROW + 8);
    for ((label, stroke), (x, row)) in entries.iter().zip(at) {
        let y = (row * KEY_ROW + KEY_ROW / 2 + 4) as i32;
        let sample = vec![(x, y), (x + 34, y)];
        match stroke {
            Stroke::Solid(s) => strip.draw(&PathElement::new(sample, *s))?,
            Stroke::Dashed(s) => strip.draw(&DashedPathElement::new(sample, 8, 4, *s))?,
        }
        let (_, th) = strip.estimate_text_size(label, &font)?;
        strip.draw_text(label, &font, (x + 42, y - th as i32 / 2))?;
    }
    Ok(rest)
}

/// Title on top, then a key; returns the area below both.
fn frame<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    key: &[(String, Stroke)],
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let body = root.margin(6, 0, 0, 0).titled(title, style::title_font())?;
    key_strip(&body, key)
}

fn solid(colour: impl Color, width: u32) -> Stroke {
    Stroke::Solid(colour.stroke_width(width))
}

fn time_range(samples: &[Sample]) -> (f64, f64) {
    let first = samples.first().map_or(0.0, |s| s.t);
    let last = samples.last().map_or(1.0, |s| s.t);
    if last > first {
        (first, last)
    } else {
        (first, first + 1e-3)
    }
}

/// Central differences of `v` over `t`; `NaN` at both ends (undefined).
pub(super) fn central_differences(t: &[f64], v: &[f64]) -> Vec<f64> {
    let n = t.len().min(v.len());
    (0..n)
        .map(|i| {
            if i == 0 || i + 1 >= n {
                f64::NAN
            } else {
                (v[i + 1] - v[i - 1]) / (t[i + 1] - t[i - 1])
            }
        })
        .collect()
}

/// Desired vs actual end-effector position, velocity and acceleration, a
/// 3 x 3 grid (rows: quantity, columns: x, y, z). Each row shares one span
/// so that a flat axis looks flat.
pub(super) fn position<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    out: &RunOutput,
) -> DrawResult<DB> {
    let samples = &out.samples;
    let title = format!(
        "{}: end-effector position, velocity and acceleration, desired vs actual",
        out.report.scenario
    );
    let desired = solid(palette(1).mix(0.4), 7);
    let actual = solid(BLACK, 1);
    let key = [
        ("desired (analytic time law)".to_string(), desired),
        (
            "actual (acceleration: central differences of the actual velocity J q_dot between samples)"
                .to_string(),
            actual,
        ),
    ];
    let grid = frame(root, &title, &key)?;

    let t: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let x_range = time_range(samples);
    let accel: [Vec<f64>; 3] = std::array::from_fn(|c| {
        let v: Vec<f64> = samples.iter().map(|s| s.p_dot[c]).collect();
        central_differences(&t, &v)
    });
    // (row name, derivative, unit, scale to the unit) per row.
    let rows: [(&str, &str, &str, f64); 3] = [
        ("position", "", "m", 1.0),
        ("velocity", "d/dt ", "mm/s", 1e3),
        ("acceleration", "d²/dt² ", "mm/s²", 1e3),
    ];
    let value = |row: usize, c: usize, i: usize, desired: bool| -> f64 {
        let s = &samples[i];
        match (row, desired) {
            (0, true) => s.p_desired[c],
            (0, false) => s.p[c],
            (1, true) => s.p_desired_dot[c],
            (1, false) => s.p_dot[c],
            (_, true) => s.p_desired_ddot[c],
            (_, false) => accel[c][i],
        }
    };
    let panels = grid.split_evenly((3, 3));
    for (row, (name, derivative, unit, scale)) in rows.iter().enumerate() {
        let column_bounds: Vec<Option<(f64, f64)>> = (0..3)
            .map(|c| {
                style::bounds(
                    (0..samples.len())
                        .flat_map(|i| [value(row, c, i, true), value(row, c, i, false)])
                        .map(|v| v * scale),
                )
            })
            .collect();
        let span = column_bounds
            .iter()
            .flatten()
            .map(|(lo, hi)| hi - lo)
            .fold(0.0_f64, f64::max);
        for (c, axis) in ["x", "y", "z"].into_iter().enumerate() {
            let y = style::padded(Some(style::centred(column_bounds[c], span)));
            let series = |desired: bool| -> Vec<(f64, f64)> {
                (0..samples.len())
                    .map(|i| (t[i], value(row, c, i, desired) * scale))
                    .collect()
            };
            let caption = format!("{name} {axis}");
            let y_desc = format!("{derivative}{axis} [{unit}]");
            let panel = Panel {
                caption: &caption,
                x_desc: if row == 2 { "t [s]" } else { "" },
                y_desc: &y_desc,
                x: x_range,
                y,
                lines: vec![
                    Line::new(series(true), desired),
                    Line::new(series(false), actual),
                ],
                bands: vec![],
                note: None,
            };
            draw_panel(&panels[3 * row + c], &panel)?;
        }
    }
    Ok(())
}

/// |e| over time [mm], with the report's max, mean and RMS in the key.
/// Orientation error |log(R_d R^T)| over time [mrad] (for `position_axis`
/// the angle between the tool z axis and the desired one), with the
/// report's figures over every control step.
pub(super) fn orientation_error<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    out: &RunOutput,
) -> DrawResult<DB> {
    let title = format!("{}: orientation error", out.report.scenario);
    let figures = out.report.tracking.orientation.as_ref().map_or_else(
        || "position task: no orientation rows".to_string(),
        |o| {
            format!(
                "every control step ({}): max {:.4} mrad at t = {:.2} s, mean {:.4} mrad",
                o.task,
                o.max_error_rad * 1e3,
                o.max_error_t_s,
                o.mean_error_rad * 1e3
            )
        },
    );
    let key = [
        (
            "|e_o| at the output samples".to_string(),
            solid(palette(1), 2),
        ),
        (figures, Stroke::Solid(WHITE.stroke_width(1))),
    ];
    let body = frame(root, &title, &key)?;
    let points: Vec<(f64, f64)> = out
        .samples
        .iter()
        .filter_map(|s| s.orientation_error_rad.map(|e| (s.t, e * 1e3)))
        .collect();
    let hi = style::bounds(points.iter().map(|p| p.1)).map_or(1.0, |b| b.1);
    let note = points
        .is_empty()
        .then(|| "no orientation rows (position task)".to_string());
    let panel = Panel {
        caption: "",
        x_desc: "t [s]",
        y_desc: "|e_o| [mrad]",
        x: time_range(&out.samples),
        y: style::padded(Some((0.0, hi.max(1e-6)))),
        lines: if points.is_empty() {
            vec![]
        } else {
            vec![Line::new(points, solid(palette(1), 2))]
        },
        bands: vec![],
        note,
    };
    draw_panel(&body, &panel)
}

pub(super) fn tracking_error<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    out: &RunOutput,
) -> DrawResult<DB> {
    let tr = &out.report.tracking;
    let title = format!(
        "{}: tracking error |e| = |p_desired - p|",
        out.report.scenario
    );
    let key = [
        (
            "|e| at the output samples".to_string(),
            solid(palette(3), 2),
        ),
        (
            format!(
                "every control step: max {:.4} mm at t = {:.2} s, mean {:.4} mm, RMS {:.4} mm",
                tr.max_error_m * 1e3,
                tr.max_error_t_s,
                tr.mean_error_m * 1e3,
                tr.rms_error_m * 1e3
            ),
            Stroke::Solid(WHITE.stroke_width(1)),
        ),
    ];
    let body = frame(root, &title, &key)?;
    let points: Vec<(f64, f64)> = out.samples.iter().map(|s| (s.t, s.error_m * 1e3)).collect();
    let hi = style::bounds(points.iter().map(|p| p.1)).map_or(1.0, |b| b.1);
    let panel = Panel {
        caption: "",
        x_desc: "t [s]",
        y_desc: "|e| [mm]",
        x: time_range(&out.samples),
        y: style::padded(Some((0.0, hi.max(1e-6)))),
        lines: vec![Line::new(points, solid(palette(3), 2))],
        bands: vec![],
        note: None,
    };
    draw_panel(&body, &panel)
}

/// The joint angles [rad] or velocities [rad/s], one curve per joint.
pub(super) fn joints<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    out: &RunOutput,
    velocities: bool,
) -> DrawResult<DB> {
    let names = &out.report.joint_names;
    let (what, symbol, unit) = if velocities {
        ("joint velocities", "q_dot", "rad/s")
    } else {
        ("joint angles", "q", "rad")
    };
    let title = format!("{}: {what} {symbol} [{unit}]", out.report.scenario);
    let key: Vec<(String, Stroke)> = names
        .iter()
        .enumerate()
        .map(|(i, n)| (format!("{symbol}{} ({n})", i + 1), solid(palette(i), 2)))
        .collect();
    let body = frame(root, &title, &key)?;
    let value = |s: &Sample, j: usize| {
        if velocities {
            s.q_dot.get(j).copied().unwrap_or(f64::NAN)
        } else {
            s.q.get(j).copied().unwrap_or(f64::NAN)
        }
    };
    let lines: Vec<Line> = (0..names.len())
        .map(|j| {
            Line::new(
                out.samples.iter().map(|s| (s.t, value(s, j))).collect(),
                solid(palette(j), 2),
            )
        })
        .collect();
    let y = style::padded(style::bounds(
        lines.iter().flat_map(|l| l.points.iter().map(|p| p.1)),
    ));
    let y_desc = format!("{symbol} [{unit}]");
    let panel = Panel {
        caption: "",
        x_desc: "t [s]",
        y_desc: &y_desc,
        x: time_range(&out.samples),
        y,
        lines,
        bands: vec![],
        note: None,
    };
    draw_panel(&body, &panel)
}

/// Minimum clearance (top) and per-link clearances (bottom) [mm], with the
/// safety margin and the intervals below it shaded.
pub(super) fn clearance<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    out: &RunOutput,
) -> DrawResult<DB> {
    let r = &out.report;
    let c = &r.clearance;
    let margin_mm = c.safety_margin_m * 1e3;
    let title = format!("{}: link-obstacle clearance", r.scenario);
    let margin_stroke = Stroke::Dashed(palette(3).stroke_width(2));
    let min_stroke = solid(BLACK, 2);
    let min_text = match (c.min_m, c.min_t_s, &c.min_pair) {
        (Some(m), Some(t), Some(p)) => format!(
            "minimum clearance V(t) (smallest over every step: {:.2} mm at t = {t:.2} s, {} - {})",
            m * 1e3,
            p.link,
            p.obstacle
        ),
        _ => "minimum clearance V(t)".to_string(),
    };
    let key = [
        (min_text, min_stroke),
        (format!("safety margin {margin_mm:.0} mm"), margin_stroke),
    ];
    let body = frame(root, &title, &key)?;
    let (top, bottom) = body.split_vertically(body.dim_in_pixel().1 * 45 / 100);

    let x = time_range(&out.samples);
    let margin_line =
        |x: (f64, f64)| Line::new(vec![(x.0, margin_mm), (x.1, margin_mm)], margin_stroke);
    let bands: Vec<(f64, f64, RGBAColor)> = c
        .below_margin
        .iter()
        .map(|b| {
            (
                b.t_start_s,
                b.t_end_s.max(b.t_start_s + 1e-3),
                palette(3).mix(0.12),
            )
        })
        .collect();
    let min_points: Vec<(f64, f64)> = out
        .samples
        .iter()
        .map(|s| (s.t, s.clearance.map_or(f64::NAN, |v| v * 1e3)))
        .collect();
    let min_bounds = style::bounds(min_points.iter().map(|p| p.1));
    let note = min_bounds
        .is_none()
        .then(|| "no obstacles in the scene".to_string());
    // With the margin and zero in view (also without obstacles).
    let with_margin = |b: Option<(f64, f64)>| {
        let (lo, hi) = b.unwrap_or((0.0, 1.5 * margin_mm));
        style::padded(Some((lo.min(margin_mm).min(0.0), hi.max(margin_mm))))
    };
    let y_top = with_margin(min_bounds);
    draw_panel(
        &top,
        &Panel {
            caption: "minimum over all link-obstacle pairs",
            x_desc: "",
            y_desc: "clearance [mm]",
            x,
            y: y_top,
            lines: vec![margin_line(x), Line::new(min_points, min_stroke)],
            bands: bands.clone(),
            note: note.clone(),
        },
    )?;

    let link_lines: Vec<Line> = r
        .links
        .iter()
        .enumerate()
        .map(|(k, _)| {
            Line::new(
                out.samples
                    .iter()
                    .map(|s| {
                        let v = s.link_clearance.get(k).copied().flatten();
                        (s.t, v.map_or(f64::NAN, |v| v * 1e3))
                    })
                    .collect(),
                solid(palette(k), 2),
            )
        })
        .collect();
    let link_key: Vec<(String, Stroke)> = r
        .links
        .iter()
        .enumerate()
        .map(|(k, name)| (name.clone(), solid(palette(k), 2)))
        .collect();
    let bottom = key_strip(&bottom, &link_key)?;
    let link_bounds = style::bounds(link_lines.iter().flat_map(|l| l.points.iter().map(|p| p.1)));
    let y_bottom = with_margin(link_bounds);
    let mut lines = vec![margin_line(x)];
    lines.extend(link_lines);
    draw_panel(
        &bottom,
        &Panel {
            caption: "per link capsule (smallest over the obstacles)",
            x_desc: "t [s]",
            y_desc: "clearance [mm]",
            x,
            y: y_bottom,
            lines,
            bands,
            note,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zig_zags_are_split_at_their_turns_and_smooth_lines_are_not() {
        let px = |p: &(f64, f64)| ((p.0 * 10.0) as i32, (p.1 * 10.0) as i32);
        let smooth: Vec<(f64, f64)> = (0..50)
            .map(|i| (i as f64, (i as f64 * 0.1).sin()))
            .collect();
        assert_eq!(split_sharp_turns(&smooth, px).len(), 1);
        let zig: Vec<(f64, f64)> = (0..10)
            .map(|i| (i as f64 * 0.1, (i % 2) as f64 * 10.0))
            .collect();
        let pieces = split_sharp_turns(&zig, px);
        assert_eq!(pieces.len(), 9);
        assert!(pieces.windows(2).all(|w| w[0].last() == w[1].first()));
        assert!(split_sharp_turns(&[], px).is_empty());
    }

    #[test]
    fn central_differences_are_exact_on_a_parabola() {
        let t: Vec<f64> = (0..11).map(|i| 0.1 * i as f64).collect();
        let v: Vec<f64> = t.iter().map(|t| 3.0 * t * t).collect();
        let a = central_differences(&t, &v);
        assert!(a[0].is_nan() && a[10].is_nan());
        for (ti, ai) in t.iter().zip(&a).skip(1).take(9) {
            approx::assert_relative_eq!(*ai, 6.0 * ti, epsilon = 1e-12);
        }
    }
}
