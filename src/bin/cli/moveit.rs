//! `nullpath moveit` and `nullpath benchmark-moveit`: plan MoveIt problems.

use std::path::PathBuf;

use anyhow::{anyhow, Context, Result};
use clap::Args;

use nullpath::plan::PlannerOptions;
use nullpath::robot::{self, Robot};
use nullpath::sim::benchmark::{problems_in, run_problem_best_of, summarize, ProblemRecord, Stats};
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
    /// The geometry motions are certified on: exact (the links' real
    /// collision shapes, the default) or capsules (their bounding capsules
    /// alone).
    #[arg(long)]
    collision_model: Option<nullpath::collision::CollisionModel>,
}

/// Benchmark settings on the command line.
#[derive(Args, Clone, Debug)]
pub(crate) struct BenchArgs {
    /// Also print where the time goes: per phase (read, parse, goal,
    /// checks, search, simplification, certification, timing, report),
    /// time [us] and clearance evaluations over the solved problems.
    #[arg(long)]
    profile: bool,
    /// Plan each problem this many times and keep the fastest run (the
    /// search is deterministic for a seed: the runs differ by machine noise
    /// only).
    #[arg(long, default_value_t = 1)]
    repeat: usize,
}

impl PlannerArgs {
    fn options(&self) -> Result<PlannerOptions> {
        let mut o = PlannerOptions::default();
        if let Some(s) = self.seed {
            o.seed = s;
        }
        if let Some(t) = self.time_limit {
            o.time_limit_s = t;
        }
        if let Some(r) = self.range {
            o.range = r;
        }
        if let Some(g) = self.goal_bias {
            o.goal_bias = g;
        }
        if let Some(a) = self.simplify_attempts {
            o.simplify_attempts = a;
        }
        if let Some(m) = self.collision_model {
            o.collision_model = m;
        }
        // The library's ranges, as the service checks them.
        o.check().map_err(|e| {
            let flag = match e.field {
                "time_limit_s" => "--time-limit".to_string(),
                other => format!("--{}", other.replace('_', "-")),
            };
            anyhow::anyhow!("{flag}: {}", e.message)
        })?;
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
    bench: &BenchArgs,
) -> Result<()> {
    let model = robot_named(robot)?;
    let options = planner.options()?;
    anyhow::ensure!(
        (1..=1000).contains(&bench.repeat),
        "--repeat must be in [1, 1000]"
    );
    let mut problems = Vec::new();
    for d in dirs {
        problems.extend(problems_in(d)?);
    }
    let records: Vec<_> = problems
        .iter()
        .map(|p| run_problem_best_of(&model, p, &options, bench.repeat))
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
        outln!("{}", row("total CPU [us]", &s.total_cpu_us))?;
        let len = |n: &str, s: &Stats| {
            format!(
                "  {n:22} {:>10.3} {:>10.3} {:>10.3} {:>10.3} {:>10.3}",
                s.min, s.median, s.mean, s.p95, s.max
            )
        };
        outln!("{}", len("length before [rad]", &s.raw_length_rad))?;
        outln!("{}", len("length after [rad]", &s.length_rad))?;
    }
    if bench.profile {
        print_profile(&records)?;
    }
    Ok(())
}

/// The phase table of `--profile`: time [us] and evaluations per phase over
/// the solved problems.
fn print_profile(records: &[ProblemRecord]) -> std::io::Result<()> {
    let solved: Vec<_> = records
        .iter()
        .filter(|r| r.solved())
        .filter_map(|r| r.profile.as_ref())
        .collect();
    outln!(
        "profile over {} solved problems: time [us] (median, p95, mean) and evaluations (median, p95, mean)",
        solved.len()
    )?;
    type Phase = (
        &'static str,
        fn(&nullpath::sim::benchmark::ProblemProfile) -> (f64, f64),
    );
    let phases: [Phase; 12] = [
        ("read files", |p| (p.read_us, 0.0)),
        ("parse + world", |p| (p.parse_us, 0.0)),
        ("goal (IK)", |p| (p.goal_us, 0.0)),
        ("check start, goal", |p| {
            (
                p.solve.check_states.us,
                p.solve.check_states.evaluations as f64,
            )
        }),
        ("validator setup", |p| (p.solve.validator.us, 0.0)),
        ("direct motion", |p| {
            (p.solve.direct.us, p.solve.direct.evaluations as f64)
        }),
        ("search", |p| {
            (p.solve.search.us, p.solve.search.evaluations as f64)
        }),
        ("simplify", |p| {
            (p.solve.simplify.us, p.solve.simplify.evaluations as f64)
        }),
        ("certify", |p| {
            (p.solve.certify.us, p.solve.certify.evaluations as f64)
        }),
        ("timing + samples", |p| (p.solve.timing.us, 0.0)),
        ("clearance report", |p| {
            (p.solve.report.us, p.solve.report.evaluations as f64)
        }),
        ("end to end", |p| (p.end_to_end_us, 0.0)),
    ];
    outln!(
        "  {:22} {:>10} {:>10} {:>10} {:>8} {:>8} {:>8}",
        "",
        "median",
        "p95",
        "mean",
        "ev med",
        "ev p95",
        "ev mean"
    )?;
    type Cpu = (&'static str, fn(&nullpath::plan::PlanProfile) -> f64);
    let cpu: [Cpu; 4] = [
        ("direct CPU", |p| p.direct.cpu_us),
        ("search CPU", |p| p.search.cpu_us),
        ("simplify CPU", |p| p.simplify.cpu_us),
        ("certify CPU", |p| p.certify.cpu_us),
    ];
    for (name, f) in cpu {
        let t = Stats::of(&solved.iter().map(|p| f(&p.solve)).collect::<Vec<_>>());
        outln!(
            "  {name:22} {:>10.1} {:>10.1} {:>10.1}",
            t.median,
            t.p95,
            t.mean
        )?;
    }
    for (name, f) in phases {
        let t = Stats::of(&solved.iter().map(|p| f(p).0).collect::<Vec<_>>());
        let e = Stats::of(&solved.iter().map(|p| f(p).1).collect::<Vec<_>>());
        outln!(
            "  {name:22} {:>10.1} {:>10.1} {:>10.1} {:>8.0} {:>8.0} {:>8.0}",
            t.median,
            t.p95,
            t.mean,
            e.median,
            e.p95,
            e.mean
        )?;
    }
    Ok(())
}
