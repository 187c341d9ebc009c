//! Top (x-y) and side (x-z) views of the arm: the link capsules at several
//! instants, coloured by time, drawn to scale between the obstacles, with
//! the desired and actual end-effector paths.
//!
//! Orthographic projections: a capsule projects exactly to a 2-D capsule
//! (a "stadium") of the same radius around the projected axis segment, a
//! sphere to a disc; cylinders and boxes are drawn as the convex hull of
//! their projected rims or corners.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::series::split_sharp_turns;
use super::style::{self, palette, time_colour};
use crate::geometry::{ObstacleShape, Outline};
use crate::math::{Pose, Vec3};
use crate::robot::Robot;
use crate::sim::RunOutput;
use crate::task::Task;

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Arm poses drawn at evenly spaced samples (first and last included).
const INSTANTS: usize = 8;
/// Points per full circle of an outline.
const CIRCLE_POINTS: usize = 72;
/// Width of the legend column [px].
const LEGEND_W: u32 = 270;
/// Chart margin, x and y label area sizes [px].
const MARGIN: u32 = 10;
const X_LABELS: u32 = 46;
const Y_LABELS: u32 = 72;

/// A view direction: which world axes become the plot's x and y.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum View {
    /// Looking down -z: (x, y).
    Top,
    /// Looking along +y: (x, z).
    Side,
}

impl View {
    fn project(self, p: &Vec3) -> (f64, f64) {
        match self {
            View::Top => (p.x, p.y),
            View::Side => (p.x, p.z),
        }
    }

    fn name(self) -> &'static str {
        match self {
            View::Top => "top view (x-y)",
            View::Side => "side view (x-z)",
        }
    }

    fn y_desc(self) -> &'static str {
        match self {
            View::Top => "y [m]",
            View::Side => "z [m]",
        }
    }
}

/// Polygon of the 2-D capsule of radius `r` around the segment a-b.
pub(super) fn stadium(a: (f64, f64), b: (f64, f64), r: f64) -> Vec<(f64, f64)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy);
    if len.is_nan() || len <= 1e-12 {
        return circle(a, r);
    }
    let (ux, uy) = (dx / len, dy / len);
    // Normal to the left of a -> b.
    let (nx, ny) = (-uy, ux);
    let half = CIRCLE_POINTS / 2;
    let mut pts = Vec::with_capacity(2 * (half + 1));
    for (centre, sign) in [(b, 1.0), (a, -1.0)] {
        for k in 0..=half {
            let th = std::f64::consts::PI * k as f64 / half as f64;
            // From +n (at b) or -n (at a) around the cap, through +-u.
            let (c, s) = (th.cos(), th.sin());
            pts.push((
                centre.0 + sign * r * (-c * nx + s * ux),
                centre.1 + sign * r * (-c * ny + s * uy),
            ));
        }
    }
    pts
}

/// Polygon of the circle around `c` of radius `r`.
fn circle(c: (f64, f64), r: f64) -> Vec<(f64, f64)> {
    (0..CIRCLE_POINTS)
        .map(|k| {
            let th = std::f64::consts::TAU * k as f64 / CIRCLE_POINTS as f64;
            (c.0 + r * th.cos(), c.1 + r * th.sin())
        })
        .collect()
}

/// Convex hull, counter-clockwise (Andrew's monotone chain).
pub(super) fn convex_hull(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    pts.retain(|p| p.0.is_finite() && p.1.is_finite());
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(pts.len() + 1);
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// Outline of an obstacle's projection.
pub(super) fn obstacle_outline(shape: &ObstacleShape, view: View) -> Vec<(f64, f64)> {
    match shape.outline() {
        Outline::Ball { center, radius } => circle(view.project(&center), radius),
        Outline::Capsule { from, to, radius } => {
            stadium(view.project(&from), view.project(&to), radius)
        }
        Outline::Hull(points)
        | Outline::Mesh {
            vertices: points, ..
        } => convex_hull(points.iter().map(|p| view.project(p)).collect()),
        // A cloud: the hull of its projected points (each a ball of radius r
        // at this scale, which the hull's stroke covers for r below a pixel).
        Outline::Points { points, .. } => {
            convex_hull(points.iter().map(|p| view.project(p)).collect())
        }
    }
}

/// World axis segments and radii of every link capsule at `q` [rad]
/// (empty when `q` does not fit the robot).
pub(super) fn link_segments(
    robot: &Robot,
    q: &[f64],
    poses_w: &mut Vec<Pose>,
) -> Vec<(Vec3, Vec3, f64)> {
    if robot.check_q(q).is_err() || !q.iter().all(|v| v.is_finite()) {
        return Vec::new();
    }
    robot.forward_kinematics_into(q, poses_w);
    robot
        .capsules
        .iter()
        .filter_map(|cap| {
            let pose = poses_w.get(cap.frame)?;
            let a = pose.rotation * cap.a_frame + pose.translation.vector;
            let b = pose.rotation * cap.b_frame + pose.translation.vector;
            Some((a, b, cap.radius))
        })
        .collect()
}

/// Indices of `count` evenly spaced samples of `n` (first and last included).
pub(super) fn instants(n: usize, count: usize) -> Vec<usize> {
    if n == 0 {
        return Vec::new();
    }
    if n <= count || count < 2 {
        return (0..n.min(count.max(1))).collect();
    }
    (0..count)
        .map(|i| ((i * (n - 1)) as f64 / (count - 1) as f64).round() as usize)
        .collect()
}

/// Everything one view draws, in world metres projected.
struct Scene {
    /// Obstacle outlines, names (empty: no label) and, for a moving
    /// obstacle drawn at one of the instants, that instant's colour.
    obstacles: Vec<ObstacleDrawing>,
    /// Per drawn instant: its colour, and each capsule's (axis a, axis b, outline).
    arms: Vec<(RGBColor, u32, Vec<Segment2>)>,
    /// Desired and actual end-effector paths.
    desired: Vec<(f64, f64)>,
    actual: Vec<(f64, f64)>,
}

/// An obstacle outline, its label (empty: none) and the colour of the
/// instant it is drawn at (moving obstacles only).
type ObstacleDrawing = (Vec<(f64, f64)>, String, Option<RGBColor>);

/// A projected capsule: axis endpoints and outline.
type Segment2 = ((f64, f64), (f64, f64), Vec<(f64, f64)>);

impl Scene {
    /// Bounds of everything drawn along the plot's x and y.
    fn bounds(&self) -> [Option<(f64, f64)>; 2] {
        let pts = || {
            self.obstacles
                .iter()
                .flat_map(|(o, _, _)| o.iter())
                .chain(
                    self.arms
                        .iter()
                        .flat_map(|(_, _, segs)| segs.iter().flat_map(|s| s.2.iter())),
                )
                .chain(&self.desired)
                .chain(&self.actual)
        };
        [
            style::bounds(pts().map(|p| p.0)),
            style::bounds(pts().map(|p| p.1)),
        ]
    }
}

/// The instants drawn: (sample index, colour, outline width [px], label).
fn drawn_instants(out: &RunOutput) -> Vec<(usize, RGBColor, u32, String)> {
    let samples = &out.samples;
    let t0 = samples.first().map_or(0.0, |s| s.t);
    let t1 = samples.last().map_or(0.0, |s| s.t);
    let mut list: Vec<(usize, RGBColor, u32, String)> = instants(samples.len(), INSTANTS)
        .into_iter()
        .map(|i| {
            let u = if t1 > t0 {
                (samples[i].t - t0) / (t1 - t0)
            } else {
                0.0
            };
            (i, time_colour(u), 2, format!("t = {:.1} s", samples[i].t))
        })
        .collect();
    if let Some(t_min) = out.report.clearance.min_t_s {
        let nearest = samples
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1.t - t_min).abs().total_cmp(&(b.1.t - t_min).abs()))
            .map(|(i, _)| i);
        if let Some(i) = nearest {
            list.push((
                i,
                palette(3),
                3,
                format!("t = {:.2} s (closest)", samples[i].t),
            ));
        }
    }
    list
}

/// Obstacle outlines: a static obstacle once, a moving one where it is at
/// each drawn instant (its motion is a translation, and so is its outline's).
fn obstacle_outlines(
    task: &Task,
    out: &RunOutput,
    view: View,
    instants: &[(usize, RGBColor, u32, String)],
) -> Vec<ObstacleDrawing> {
    let world = &task.world;
    let mut list = Vec::new();
    for (k, o) in world.obstacles().iter().enumerate() {
        let outline = obstacle_outline(&o.shape, view);
        let motion = world.motion(crate::geometry::ObstacleId(k));
        if motion.is_static() {
            list.push((outline, o.name.clone(), None));
            continue;
        }
        for (n, (i, colour, _, _)) in instants.iter().enumerate() {
            let d = view.project(&motion.offset(out.samples[*i].t));
            let moved = outline.iter().map(|p| (p.0 + d.0, p.1 + d.1)).collect();
            let name = if n == 0 {
                o.name.clone()
            } else {
                String::new()
            };
            list.push((moved, name, Some(*colour)));
        }
    }
    list
}

fn scene(task: &Task, out: &RunOutput, view: View) -> Scene {
    let robot = &task.robot;
    let mut poses = Vec::with_capacity(robot.dof() + 1);
    let instants = drawn_instants(out);
    let obstacles = obstacle_outlines(task, out, view, &instants);
    let arms = instants
        .into_iter()
        .map(|(i, colour, width, _)| {
            let segs = link_segments(robot, &out.samples[i].q, &mut poses)
                .into_iter()
                .map(|(a, b, r)| {
                    let (a, b) = (view.project(&a), view.project(&b));
                    (a, b, stadium(a, b, r))
                })
                .collect();
            (colour, width, segs)
        })
        .collect();
    Scene {
        obstacles,
        arms,
        desired: out
            .samples
            .iter()
            .map(|s| view.project(&Vec3::from(s.p_desired)))
            .collect(),
        actual: out
            .samples
            .iter()
            .map(|s| view.project(&Vec3::from(s.p)))
            .collect(),
    }
}

fn closed(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if let Some(first) = pts.first().copied() {
        pts.push(first);
    }
    pts
}

const OBSTACLE_FILL: RGBColor = RGBColor(160, 160, 160);
const OBSTACLE_EDGE: RGBColor = RGBColor(80, 80, 80);
const ACTUAL_PATH: RGBColor = RGBColor(0, 0, 0);
const DESIRED_PATH: RGBColor = RGBColor(255, 127, 14);
/// Opacity of a capsule's fill (overlapping instants add up).
const ARM_FILL: f64 = 0.06;

fn draw_view<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: View,
    scene: &Scene,
    x: (f64, f64),
    y: (f64, f64),
) -> DrawResult<DB> {
    let mut chart = ChartBuilder::on(area)
        .margin(MARGIN)
        .x_label_area_size(X_LABELS)
        .y_label_area_size(Y_LABELS)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)?;
    let (xs, ys) = (x.1 - x.0, y.1 - y.0);
    let x_fmt = move |v: &f64| style::tick(*v, xs);
    let y_fmt = move |v: &f64| style::tick(*v, ys);
    chart
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc(view.y_desc())
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style(style::label_font())
        .axis_desc_style(style::axis_font())
        .max_light_lines(1)
        .light_line_style(RGBColor(242, 242, 242))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    let name_font = style::label_font().pos(Pos::new(HPos::Center, VPos::Top));
    // Obstacle names below their outlines; names that would overlap (e.g.
    // two cylinders one behind the other) share one label.
    let mut labels: Vec<((f64, f64), String)> = Vec::new();
    for (outline, name, instant) in &scene.obstacles {
        // A moving obstacle: lighter, edged in the colour of its instant.
        let (fill, edge) = match instant {
            None => (OBSTACLE_FILL.mix(0.6), OBSTACLE_EDGE.stroke_width(2)),
            Some(colour) => (OBSTACLE_FILL.mix(0.2), colour.stroke_width(2)),
        };
        chart.draw_series(std::iter::once(Polygon::new(
            outline.clone(),
            fill.filled(),
        )))?;
        chart.draw_series(std::iter::once(PathElement::new(
            closed(outline.clone()),
            edge,
        )))?;
        if name.is_empty() {
            continue;
        }
        if let (Some((x0, x1)), Some((y0, _))) = (
            style::bounds(outline.iter().map(|p| p.0)),
            style::bounds(outline.iter().map(|p| p.1)),
        ) {
            let at = (0.5 * (x0 + x1), y0 - 0.01 * ys);
            match labels
                .iter_mut()
                .find(|(p, _)| (p.0 - at.0).abs() < 0.05 * xs && (p.1 - at.1).abs() < 0.03 * ys)
            {
                Some((_, text)) => {
                    text.push_str(", ");
                    text.push_str(name);
                }
                None => labels.push((at, name.clone())),
            }
        }
    }
    chart.draw_series(
        labels
            .into_iter()
            .map(|(at, text)| Text::new(text, at, name_font.clone())),
    )?;
    for (colour, width, segs) in &scene.arms {
        for (a, b, outline) in segs {
            chart.draw_series(std::iter::once(Polygon::new(
                outline.clone(),
                colour.mix(ARM_FILL).filled(),
            )))?;
            chart.draw_series(std::iter::once(PathElement::new(
                closed(outline.clone()),
                colour.stroke_width(*width),
            )))?;
            chart.draw_series(std::iter::once(PathElement::new(
                vec![*a, *b],
                colour.mix(0.8).stroke_width(2),
            )))?;
            chart.draw_series(
                [*a, *b]
                    .into_iter()
                    .map(|p| Circle::new(p, 3, colour.filled())),
            )?;
        }
    }
    // Thick: split where the path reverses (see `split_sharp_turns`).
    let desired = split_sharp_turns(&scene.desired, |p| chart.backend_coord(p));
    chart.draw_series(
        desired
            .into_iter()
            .map(|piece| PathElement::new(piece, DESIRED_PATH.mix(0.7).stroke_width(6))),
    )?;
    chart.draw_series(std::iter::once(PathElement::new(
        scene.actual.clone(),
        ACTUAL_PATH.stroke_width(1),
    )))?;
    Ok(())
}

/// The legend column: instants, obstacles, paths, scale note.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    items: &[(usize, RGBColor, u32, String)],
    radius_note: &str,
    moving: bool,
) -> DrawResult<DB> {
    let font = style::legend_font();
    let mut y = 60;
    let x = 12;
    area.draw_text("arm at", &style::caption_font(), (x, y - 30))?;
    let row = |area: &DrawingArea<DB, Shift>, y: i32, label: &str| -> DrawResult<DB> {
        let (_, th) = area.estimate_text_size(label, &font)?;
        area.draw_text(label, &font, (x + 44, y - th as i32 / 2))?;
        Ok(())
    };
    for (_, colour, width, label) in items {
        area.draw(&Rectangle::new(
            [(x, y - 8), (x + 34, y + 8)],
            colour.mix(ARM_FILL).filled(),
        ))?;
        area.draw(&Rectangle::new(
            [(x, y - 8), (x + 34, y + 8)],
            colour.stroke_width(*width),
        ))?;
        row(area, y, label)?;
        y += 28;
    }
    y += 14;
    area.draw(&Rectangle::new(
        [(x, y - 8), (x + 34, y + 8)],
        OBSTACLE_FILL.mix(0.6).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [(x, y - 8), (x + 34, y + 8)],
        OBSTACLE_EDGE.stroke_width(2),
    ))?;
    row(area, y, "obstacle")?;
    y += 28;
    if moving {
        area.draw(&Rectangle::new(
            [(x, y - 8), (x + 34, y + 8)],
            OBSTACLE_FILL.mix(0.2).filled(),
        ))?;
        area.draw(&Rectangle::new(
            [(x, y - 8), (x + 34, y + 8)],
            items.first().map_or(OBSTACLE_EDGE, |i| i.1).stroke_width(2),
        ))?;
        row(area, y, "moving: at each instant")?;
        y += 28;
    }
    area.draw(&PathElement::new(
        vec![(x, y), (x + 34, y)],
        DESIRED_PATH.mix(0.7).stroke_width(6),
    ))?;
    row(area, y, "desired path")?;
    y += 28;
    area.draw(&PathElement::new(
        vec![(x, y), (x + 34, y)],
        ACTUAL_PATH.stroke_width(1),
    ))?;
    row(area, y, "actual path")?;
    y += 40;
    for line in ["capsules to scale,", radius_note, "equal axis scales"] {
        area.draw_text(line, &font, (x, y))?;
        y += 22;
    }
    Ok(())
}

/// Top and side views side by side, sharing one scale, and a legend.
pub(super) fn views<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    task: &Task,
    out: &RunOutput,
) -> DrawResult<DB> {
    let title = format!(
        "{}: link capsules at {} instants and the obstacles",
        out.report.scenario,
        INSTANTS.min(out.samples.len())
    );
    let body = root
        .margin(6, 0, 0, 0)
        .titled(&title, style::title_font())?;
    let (w, _) = body.dim_in_pixel();
    let (plots, legend) = body.split_horizontally(w.saturating_sub(LEGEND_W));
    let panels = plots.split_evenly((1, 2));
    let views = [View::Top, View::Side];
    let scenes = views.map(|v| scene(task, out, v));
    let mut areas = Vec::with_capacity(2);
    for (panel, view) in panels.iter().zip(views) {
        areas.push(panel.titled(view.name(), style::caption_font())?);
    }
    // One scale [px/m] for both views (equal axes), fitted to the larger extent.
    let (pw, ph) = areas.first().map_or((1, 1), |a| {
        let (w, h) = a.dim_in_pixel();
        (
            w.saturating_sub(2 * MARGIN + Y_LABELS).max(1),
            h.saturating_sub(2 * MARGIN + X_LABELS).max(1),
        )
    });
    let bounds = scenes.each_ref().map(Scene::bounds);
    let x_bounds = style::bounds(
        bounds
            .iter()
            .flat_map(|b| b[0].into_iter().flat_map(|(lo, hi)| [lo, hi])),
    );
    let pad = |b: Option<(f64, f64)>| {
        let (lo, hi) = b.unwrap_or((-0.5, 0.5));
        let span = (hi - lo).max(1e-3);
        (lo - 0.04 * span, hi + 0.04 * span)
    };
    let xb = pad(x_bounds);
    let yb = bounds.map(|b| pad(b[1]));
    let scale = yb.iter().fold(pw as f64 / (xb.1 - xb.0), |s, b| {
        s.min(ph as f64 / (b.1 - b.0))
    });
    let fit = |b: (f64, f64), px: u32| {
        let mid = 0.5 * (b.0 + b.1);
        let half = 0.5 * px as f64 / scale;
        (mid - half, mid + half)
    };
    let x = fit(xb, pw);
    for ((area, view), (scene, y)) in areas.iter().zip(views).zip(scenes.iter().zip(yb)) {
        draw_view(area, view, scene, x, fit(y, ph))?;
    }
    let radii = style::bounds(task.robot.capsules.iter().map(|c| c.radius));
    let radius_note = match radii {
        Some((lo, hi)) if hi - lo > 1e-12 => {
            format!("radius {:.0}-{:.0} mm,", lo * 1e3, hi * 1e3)
        }
        Some((r, _)) => format!("radius {:.0} mm,", r * 1e3),
        None => "no capsules,".to_string(),
    };
    draw_legend(
        &legend,
        &drawn_instants(out),
        &radius_note,
        task.world.is_moving(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A moving obstacle is outlined at every drawn instant, where its
    /// motion has taken it then; a static one once, at its pose.
    #[test]
    fn moving_obstacles_are_drawn_where_they_are_at_each_instant() {
        let mut spec =
            crate::task::TaskSpec::from_json(crate::task::scenario("moving_obstacles").unwrap())
                .unwrap();
        spec.timing.as_mut().unwrap().duration = 4.0;
        let mut task = Task::from_spec(&spec, &crate::task::Limits::default()).unwrap();
        // Keep obstacle 1 still: one static and one moving obstacle.
        let still = crate::geometry::ObstacleId(1);
        task.world
            .set_motion(still, crate::geometry::Motion::Static)
            .unwrap();
        let out = crate::sim::run(&task).unwrap();
        let instants = drawn_instants(&out);
        let moving = crate::geometry::ObstacleId(0);
        let motion = *task.world.motion(moving);
        assert!(!motion.is_static());
        for view in [View::Top, View::Side] {
            let list = obstacle_outlines(&task, &out, view, &instants);
            assert_eq!(list.len(), instants.len() + 1);
            let at_rest = obstacle_outline(&task.world.obstacles()[0].shape, view);
            for (n, ((outline, name, colour), (i, c, _, _))) in
                list.iter().zip(&instants).enumerate()
            {
                let d = view.project(&motion.offset(out.samples[*i].t));
                assert_eq!(*colour, Some(*c));
                for (p, q) in outline.iter().zip(&at_rest) {
                    approx::assert_relative_eq!(p.0, q.0 + d.0, epsilon = 1e-15);
                    approx::assert_relative_eq!(p.1, q.1 + d.1, epsilon = 1e-15);
                }
                // Only the first instant carries the name.
                assert_eq!(name.is_empty(), n > 0);
            }
            let (outline, name, colour) = list.last().unwrap();
            assert_eq!(*colour, None);
            assert_eq!(name, &task.world.obstacles()[1].name);
            assert_eq!(
                outline,
                &obstacle_outline(&task.world.obstacles()[1].shape, view)
            );
        }
    }

    #[test]
    fn stadium_is_the_capsule_outline() {
        let pts = stadium((0.0, 0.0), (1.0, 0.0), 0.1);
        for p in &pts {
            // Distance from the segment is the radius.
            let cx = p.0.clamp(0.0, 1.0);
            let d = (p.0 - cx).hypot(p.1);
            approx::assert_relative_eq!(d, 0.1, epsilon = 1e-12);
        }
        let bx = style::bounds(pts.iter().map(|p| p.0)).unwrap();
        let by = style::bounds(pts.iter().map(|p| p.1)).unwrap();
        approx::assert_relative_eq!(bx.0, -0.1, epsilon = 1e-12);
        approx::assert_relative_eq!(bx.1, 1.1, epsilon = 1e-12);
        approx::assert_relative_eq!(by.1, 0.1, epsilon = 1e-12);
        // A point-like segment is a circle.
        assert_eq!(stadium((2.0, 2.0), (2.0, 2.0), 0.5).len(), CIRCLE_POINTS);
    }

    #[test]
    fn vertical_cylinder_is_a_circle_from_above_and_a_rectangle_from_the_side() {
        let shape = ObstacleShape::Cylinder {
            center: Vec3::new(0.3, -0.2, 0.4),
            axis: Vec3::z(),
            radius: 0.05,
            height: 0.8,
        };
        let top = obstacle_outline(&shape, View::Top);
        for p in &top {
            approx::assert_relative_eq!((p.0 - 0.3).hypot(p.1 + 0.2), 0.05, epsilon = 1e-12);
        }
        let side = obstacle_outline(&shape, View::Side);
        let xs = style::bounds(side.iter().map(|p| p.0)).unwrap();
        let zs = style::bounds(side.iter().map(|p| p.1)).unwrap();
        approx::assert_relative_eq!(xs.0, 0.25, epsilon = 1e-12);
        approx::assert_relative_eq!(xs.1, 0.35, epsilon = 1e-12);
        approx::assert_relative_eq!(zs.0, 0.0, epsilon = 1e-12);
        approx::assert_relative_eq!(zs.1, 0.8, epsilon = 1e-12);
        assert_eq!(side.len(), 4, "the hull of the rims is a rectangle");
    }

    #[test]
    fn rotated_box_outline_is_its_hull() {
        let shape = ObstacleShape::Box {
            center: Vec3::zeros(),
            half_extents: Vec3::new(1.0, 1.0, 1.0),
            rotation: crate::math::Rot3::from_axis_angle(
                &Vec3::z_axis(),
                std::f64::consts::FRAC_PI_4,
            ),
        };
        let top = obstacle_outline(&shape, View::Top);
        assert_eq!(top.len(), 4);
        let xs = style::bounds(top.iter().map(|p| p.0)).unwrap();
        approx::assert_relative_eq!(xs.1, 2f64.sqrt(), epsilon = 1e-12);
    }

    #[test]
    fn instants_are_evenly_spaced_with_both_ends() {
        assert_eq!(
            instants(8001, 8),
            vec![0, 1143, 2286, 3429, 4571, 5714, 6857, 8000]
        );
        assert_eq!(instants(3, 8), vec![0, 1, 2]);
        assert!(instants(0, 8).is_empty());
    }

    #[test]
    fn link_segments_of_a_bad_q_are_empty_not_a_panic() {
        let robot = crate::robot::embedded("xarm7").unwrap();
        let mut poses = Vec::new();
        assert!(link_segments(&robot, &[0.0; 3], &mut poses).is_empty());
        let segs = link_segments(&robot, &crate::robot::xarm7_ready_pose(), &mut poses);
        assert_eq!(segs.len(), robot.capsules.len());
    }
}
