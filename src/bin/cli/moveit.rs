//! `nullpath moveit` and `nullpath benchmark-moveit`: plan MoveIt problems.

use std::path::PathBuf;

use anyhow::{anyhow, Context, Result};
use clap::Args;

use nullpath::plan::PlannerOptions;
use nullpath::robot::{self, Robot};
use nullpath::sim::benchmark::{problems_in, run_problem, summarize, Stats};
use nullpath::task::moveit::MoveitProblem;

/// Planner settings on the command line (defaults: `PlannerOptions`).
#[derive(Args, Clone, Debug)]
pub(crate) struct PlannerArgs {
    /// Seed of the sampler.
    #[arg(long)]
    seed: Option<u64>,
    /// Time limit of the search [s].
    #[arg(long)]
    time_limit: Option<f64>,
    /// Longest RRT-Connect extension [rad].
    #[arg(long)]
    range: Option<f64>,
    /// Goal bias in [0, 1].
    #[arg(long)]
    goal_bias: Option<f64>,
    /// Random shortcut attempts of the simplification.
    #[arg(long)]
    simplify_attempts: Option<usize>,
}

impl PlannerArgs {
    fn options(&self) -> Result<PlannerOptions> {
        let mut o = PlannerOptions::default();
        if let Some(s) = self.seed {
            o.seed = s;
        }
        if let Some(t) = self.time_limit {
            anyhow::ensure!(
                t.is_finite() && t > 0.0 && t <= 3600.0,
                "--time-limit must be in (0, 3600] [s]"
            );
            o.time_limit_s = t;
        }
        if let Some(r) = self.range {
            anyhow::ensure!(r.is_finite() && r > 0.0, "--range must be > 0 [rad]");
            o.range = r;
        }
        if let Some(g) = self.goal_bias {
            anyhow::ensure!((0.0..=1.0).contains(&g), "--goal-bias must be in [0, 1]");
            o.goal_bias = g;
        }
        if let Some(a) = self.simplify_attempts {
            o.simplify_attempts = a;
        }
        Ok(o)
    }
}

fn robot_named(name: &str) -> Result<std::sync::Arc<Robot>> {
    robot::builtin(name).ok_or_else(|| {
        anyhow!(
            "unknown robot '{name}' (built-in: {})",
            robot::BUILTIN_ROBOTS.join(", ")
        )
    })
}

fn read(path: &PathBuf) -> Result<String> {
    std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))
}

/// `nullpath moveit SCENE REQUEST`.
pub(crate) fn moveit(
    scene: &PathBuf,
    request: &PathBuf,
    robot: &str,
    json: bool,
    planner: &PlannerArgs,
) -> Result<()> {
    let model = robot_named(robot)?;
    let options = planner.options()?;
    let problem = MoveitProblem::from_yaml(&model, &read(scene)?, &read(request)?)
        .map_err(|e| anyhow!("{e}"))?;
    let out = problem.solve(&options).map_err(|e| anyhow!("{e}"))?;
    if json {
        let stdout = std::io::stdout().lock();
        serde_json::to_writer(std::io::BufWriter::new(stdout), &out)?;
        outln!()?;
        return Ok(());
    }
    if !out.solved {
        outln!(
            "not solved: {} ({:.0} us)",
            out.failure.as_deref().unwrap_or("no path"),
            out.timing.total_us
        )?;
        return Ok(());
    }
    outln!(
        "solved: {} waypoints ({} before simplification), length {:.3} rad ({:.3} before), certified: {}",
        out.waypoints.len(),
        out.raw_waypoints.len(),
        out.length_rad,
        out.raw_length_rad,
        out.certified
    )?;
    outln!(
        "time: planning {:.0} us, simplification {:.0} us, total {:.0} us; {} clearance evaluations, {} nodes",
        out.timing.planning_us,
        out.timing.simplification_us,
        out.timing.total_us,
        out.evaluations,
        out.nodes
    )?;
    if let Some(c) = &out.clearance {
        outln!(
            "clearance: min {:.2} mm ({} - {}{})",
            c.min_m * 1e3,
            c.link,
            c.obstacle,
            if c.self_collision { ", self" } else { "" }
        )?;
    }
    outln!(
        "trajectory: {:.3} s, {} samples",
        out.duration_s,
        out.samples.len()
    )?;
    Ok(())
}

fn row(name: &str, s: &Stats) -> String {
    format!(
        "  {name:22} {:>10.1} {:>10.1} {:>10.1} {:>10.1} {:>10.1}",
        s.min, s.median, s.mean, s.p95, s.max
    )
}

/// `nullpath benchmark-moveit DIR...`.
pub(crate) fn benchmark(
    dirs: &[PathBuf],
    robot: &str,
    json: bool,
    planner: &PlannerArgs,
) -> Result<()> {
    let model = robot_named(robot)?;
    let options = planner.options()?;
    let mut problems = Vec::new();
    for d in dirs {
        problems.extend(problems_in(d)?);
    }
    let records: Vec<_> = problems
        .iter()
        .map(|p| run_problem(&model, p, &options))
        .collect();
    if json {
        let v = serde_json::json!({"problems": records, "summary": summarize(&records)});
        let stdout = std::io::stdout().lock();
        serde_json::to_writer(std::io::BufWriter::new(stdout), &v)?;
        outln!()?;
        return Ok(());
    }
    for r in records.iter().filter(|r| !r.valid) {
        outln!(
            "invalid {}/{}: {}",
            r.family,
            r.name,
            r.invalid.as_deref().unwrap_or("")
        )?;
    }
    for s in summarize(&records) {
        outln!(
            "{}: solved {} / valid {} / total {} (certified {})",
            s.family,
            s.solved,
            s.valid,
            s.total,
            s.certified
        )?;
        outln!(
            "  {:22} {:>10} {:>10} {:>10} {:>10} {:>10}",
            "",
            "min",
            "median",
            "mean",
            "p95",
            "max"
        )?;
        outln!("{}", row("planning [us]", &s.planning_us))?;
        outln!("{}", row("simplification [us]", &s.simplification_us))?;
        outln!("{}", row("total [us]", &s.total_us))?;
        let len = |n: &str, s: &Stats| {
            format!(
                "  {n:22} {:>10.3} {:>10.3} {:>10.3} {:>10.3} {:>10.3}",
                s.min, s.median, s.mean, s.p95, s.max
            )
        };
        outln!("{}", len("length before [rad]", &s.raw_length_rad))?;
        outln!("{}", len("length after [rad]", &s.length_rad))?;
    }
    Ok(())
}
