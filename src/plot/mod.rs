//! Figures of a run, drawn with plotters as SVG (text) or PNG (bytes): the
//! end-effector motion against its analytic reference, the tracking error,
//! joint angles and velocities, clearances, and top and side views of the
//! arm between the obstacles.
//!
//! Text is laid out with the embedded DejaVu Sans (`assets/fonts/`), so
//! rendering needs no system fonts and looks the same everywhere.

mod series;
mod style;
mod views;

use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::sim::RunOutput;
use crate::task::Task;

/// Errors while rendering or writing figures.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// No figure of that name.
    #[error("unknown figure '{name}' (known: position, tracking_error, joints, joint_velocities, clearance, views)")]
    UnknownFigure {
        /// The name asked for.
        name: String,
    },
    /// The run has no samples to plot.
    #[error("the run has no samples to plot")]
    NoSamples,
    /// The embedded font could not be loaded.
    #[error("the embedded font assets/fonts/DejaVuSans.ttf could not be loaded")]
    Font,
    /// The drawing backend failed.
    #[error("drawing the {figure} figure failed: {message}")]
    Draw {
        /// Figure name.
        figure: &'static str,
        /// The backend's message.
        message: String,
    },
    /// PNG encoding failed.
    #[error("encoding the {figure} figure as PNG failed: {source}")]
    Png {
        /// Figure name.
        figure: &'static str,
        /// The cause.
        source: png::EncodingError,
    },
    /// Writing a file failed.
    #[error("cannot write {}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

/// One figure of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Figure {
    /// Desired vs actual end-effector position, velocity and acceleration (x, y, z).
    Position,
    /// Tracking error |e| over time [mm].
    TrackingError,
    /// The joint angles [rad].
    Joints,
    /// The joint velocities [rad/s].
    JointVelocities,
    /// Minimum and per-link clearance over time [mm], with the safety margin.
    Clearance,
    /// Top (x-y) and side (x-z) views of the link capsules at several instants.
    Views,
    /// Orientation error over time [mrad] (tasks with orientation rows; a
    /// note for the position task).
    OrientationError,
}

impl Figure {
    /// Every figure, in the order [`write_all`] writes them.
    pub const ALL: [Figure; 7] = [
        Figure::Position,
        Figure::TrackingError,
        Figure::Joints,
        Figure::JointVelocities,
        Figure::Clearance,
        Figure::Views,
        Figure::OrientationError,
    ];

    /// The figure's name: file stem and `/v1/plot/{figure}` path segment.
    pub fn name(self) -> &'static str {
        match self {
            Figure::Position => "position",
            Figure::TrackingError => "tracking_error",
            Figure::Joints => "joints",
            Figure::JointVelocities => "joint_velocities",
            Figure::Clearance => "clearance",
            Figure::Views => "views",
            Figure::OrientationError => "orientation_error",
        }
    }

    /// Image size [px] (the SVG's user units and the PNG's pixels).
    pub fn size_px(self) -> (u32, u32) {
        match self {
            Figure::Position => (1500, 1000),
            Figure::TrackingError
            | Figure::Joints
            | Figure::JointVelocities
            | Figure::OrientationError => (1200, 700),
            Figure::Clearance => (1200, 900),
            Figure::Views => (1600, 760),
        }
    }
}

impl fmt::Display for Figure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Figure {
    type Err = PlotError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Figure::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| PlotError::UnknownFigure {
                name: s.to_string(),
            })
    }
}

/// The embedded font (DejaVu Sans, Bitstream Vera licence beside it).
static FONT_TTF: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Register the embedded font as plotters' "sans-serif" (once per process).
fn ensure_font() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, FONT_TTF).is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(PlotError::Font)
    }
}

/// Draw `figure` onto `root` (any backend).
fn draw<DB: DrawingBackend>(
    figure: Figure,
    root: &DrawingArea<DB, Shift>,
    task: &Task,
    out: &RunOutput,
) -> Result<(), PlotError> {
    let result = (|| {
        root.fill(&WHITE)?;
        match figure {
            Figure::Position => series::position(root, out),
            Figure::TrackingError => series::tracking_error(root, out),
            Figure::Joints => series::joints(root, out, false),
            Figure::JointVelocities => series::joints(root, out, true),
            Figure::Clearance => series::clearance(root, out),
            Figure::Views => views::views(root, task, out),
            Figure::OrientationError => series::orientation_error(root, out),
        }?;
        root.present()
    })();
    result.map_err(|e| PlotError::Draw {
        figure: figure.name(),
        message: e.to_string(),
    })
}

/// The figure as an SVG document.
///
/// # Errors
/// [`PlotError::NoSamples`] for a run without samples; drawing errors.
pub fn render_svg(figure: Figure, task: &Task, out: &RunOutput) -> Result<String, PlotError> {
    ensure_font()?;
    if out.samples.is_empty() {
        return Err(PlotError::NoSamples);
    }
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, figure.size_px()).into_drawing_area();
        draw(figure, &root, task, out)?;
    }
    Ok(text)
}

/// The figure as PNG bytes (8-bit RGB).
///
/// # Errors
/// [`PlotError::NoSamples`] for a run without samples; drawing or encoding errors.
pub fn render_png(figure: Figure, task: &Task, out: &RunOutput) -> Result<Vec<u8>, PlotError> {
    ensure_font()?;
    if out.samples.is_empty() {
        return Err(PlotError::NoSamples);
    }
    let (w, h) = figure.size_px();
    let mut rgb = vec![255_u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        draw(figure, &root, task, out)?;
    }
    let png_err = |source| PlotError::Png {
        figure: figure.name(),
        source,
    };
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, w, h);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::High);
    let mut writer = encoder.write_header().map_err(png_err)?;
    writer.write_image_data(&rgb).map_err(png_err)?;
    writer.finish().map_err(png_err)?;
    Ok(bytes)
}

/// Write every figure as `<name>.svg` and `<name>.png` into `dir` (created
/// if needed); returns the paths written.
///
/// # Errors
/// Rendering errors, or [`PlotError::Io`] naming the file that could not be written.
pub fn write_all(dir: &Path, task: &Task, out: &RunOutput) -> Result<Vec<PathBuf>, PlotError> {
    std::fs::create_dir_all(dir).map_err(|source| PlotError::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let mut written = Vec::with_capacity(2 * Figure::ALL.len());
    for figure in Figure::ALL {
        let svg = render_svg(figure, task, out)?;
        let png = render_png(figure, task, out)?;
        for (ext, bytes) in [("svg", svg.as_bytes()), ("png", png.as_slice())] {
            let path = dir.join(format!("{}.{ext}", figure.name()));
            std::fs::write(&path, bytes).map_err(|source| PlotError::Io {
                path: path.clone(),
                source,
            })?;
            written.push(path);
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim;
    use crate::task::{Limits, TaskSpec};

    fn short_run(duration_s: f64, obstacles: bool) -> (Task, RunOutput) {
        let mut v: serde_json::Value =
            serde_json::from_str(crate::task::scenario("study").unwrap()).unwrap();
        v["timing"]["duration"] = duration_s.into();
        if !obstacles {
            v["obstacles"] = serde_json::json!([]);
        }
        let spec = TaskSpec::from_json(&v.to_string()).unwrap();
        let task = Task::from_spec(&spec, &Limits::default()).unwrap();
        let out = sim::run(&task).unwrap();
        (task, out)
    }

    #[test]
    fn figure_names_round_trip_and_unknown_is_an_error() {
        for f in Figure::ALL {
            assert_eq!(f.name().parse::<Figure>().unwrap(), f);
            assert_eq!(f.to_string(), f.name());
        }
        assert!(matches!(
            "nope".parse::<Figure>(),
            Err(PlotError::UnknownFigure { name }) if name == "nope"
        ));
    }

    #[test]
    fn every_figure_renders_as_svg_and_png() {
        let (task, out) = short_run(0.3, true);
        for f in Figure::ALL {
            let svg = render_svg(f, &task, &out).unwrap();
            assert!(svg.starts_with("<svg"), "{f}");
            assert!(svg.contains("study"), "{f}: the title names the scenario");
            assert!(svg.len() > 2000, "{f}");
            let png = render_png(f, &task, &out).unwrap();
            assert_eq!(&png[1..4], b"PNG", "{f}");
            assert!(png.len() > 2000, "{f}");
        }
    }

    /// The orientation-error figure of a pose task plots its samples' error
    /// (its key gives the report's maximum).
    #[test]
    fn orientation_error_figure_shows_the_pose_task_error() {
        let mut v: serde_json::Value =
            serde_json::from_str(crate::task::scenario("pose_study").unwrap()).unwrap();
        v["timing"]["duration"] = 0.3.into();
        let spec = TaskSpec::from_json(&v.to_string()).unwrap();
        let task = Task::from_spec(&spec, &Limits::default()).unwrap();
        let out = sim::run(&task).unwrap();
        let svg = render_svg(Figure::OrientationError, &task, &out).unwrap();
        let max = out
            .report
            .tracking
            .orientation
            .as_ref()
            .unwrap()
            .max_error_rad;
        assert!(svg.contains(&format!("max {:.4} mrad", max * 1e3)), "{max}");
        assert!(svg.contains("<polyline") || svg.contains("<path"));
        // The position task: a note instead of a curve.
        let (task, out) = short_run(0.3, true);
        let svg = render_svg(Figure::OrientationError, &task, &out).unwrap();
        assert!(svg.contains("no orientation rows"));
    }

    #[test]
    fn figures_without_obstacles_and_with_one_sample_render() {
        let (task, out) = short_run(0.005, false);
        assert_eq!(out.samples.len(), 1);
        for f in Figure::ALL {
            render_svg(f, &task, &out).unwrap();
        }
    }

    #[test]
    fn a_run_without_samples_is_an_error_not_a_panic() {
        let (task, mut out) = short_run(0.005, true);
        out.samples.clear();
        assert!(matches!(
            render_svg(Figure::Views, &task, &out),
            Err(PlotError::NoSamples)
        ));
    }
}
