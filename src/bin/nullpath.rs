//! `nullpath`: run a task, check gradients, benchmark, serve the HTTP API.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand};

use nullpath::control::{Controller, GradientMode};
use nullpath::math::VecN;
use nullpath::sim::{self, GradcheckOptions, RunOutput};
use nullpath::task::{self, Limits, Task, TaskSpec};

/// `println!` that returns the write's error instead of panicking: a
/// reader that closes the pipe early (`nullpath retime ... | head`) ends the
/// command quietly (see `main`).
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*)
    }};
}

#[path = "cli/moveit.rs"]
mod moveit_cli;

#[derive(Parser)]
#[command(
    name = "nullpath",
    version,
    about = "Collision-aware task-priority trajectories for redundant arms"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario (default: the embedded study) and print a summary.
    Run {
        /// Scenario file (JSON task spec) or embedded name; default: study.
        scenario: Option<String>,
        /// Print the full result (samples + report) as JSON on stdout.
        #[arg(long)]
        json: bool,
        /// Write trajectory.csv, report.json and every plot (SVG + PNG) into this directory.
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// No progress bar on stderr.
        #[arg(long, short = 'q')]
        quiet: bool,
    },
    /// Compare analytic and numeric grad V at random collision-free configurations.
    Gradcheck {
        /// Scenario file or embedded name (its robot and obstacles); default: study.
        scenario: Option<String>,
        /// Number of configurations.
        #[arg(short = 'n', long, default_value_t = 100)]
        samples: usize,
        /// RNG seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
    },
    /// Serve the HTTP API.
    Serve {
        /// Address to bind (loopback by default).
        #[arg(long, default_value = "127.0.0.1:8080")]
        addr: std::net::SocketAddr,
        /// Concurrent computations (default: number of cores).
        #[arg(long)]
        max_concurrency: Option<usize>,
        /// Per-request time limit [s].
        #[arg(long, default_value_t = 30.0)]
        timeout_s: f64,
        /// Longest wait for a free worker before 503 busy [s].
        #[arg(long, default_value_t = 5.0)]
        queue_timeout_s: f64,
        /// Largest request body [bytes].
        #[arg(long, default_value_t = 1 << 20)]
        body_limit: usize,
        /// Largest number of control steps per plan (duration / dt).
        #[arg(long, default_value_t = 10_000_000)]
        max_steps: u64,
        /// Longest time to receive a request body before 408 [s].
        #[arg(long, default_value_t = 10.0)]
        body_timeout_s: f64,
        /// Longest time to receive request headers (or to idle between
        /// requests on a kept-alive connection) before closing it [s].
        #[arg(long, default_value_t = 10.0)]
        header_timeout_s: f64,
        /// Longest time a client may take no bytes of a response before its
        /// connection is closed [s].
        #[arg(long, default_value_t = 10.0)]
        write_timeout_s: f64,
        /// Largest response body [bytes] (an upper bound computed at
        /// validation; a plan over it is a 422 on output.sample_dt).
        #[arg(long, default_value_t = 128 << 20)]
        max_response_bytes: u64,
        /// Memory budget of all requests in flight together [bytes]: their
        /// samples and responses, held until each body is sent.
        #[arg(long, default_value_t = 512 << 20)]
        memory_budget_bytes: u64,
        /// Log format on stderr: `text`, or `json` (one object a line, with
        /// the request id of each request's span).
        #[arg(long, default_value = "text", value_parser = ["text", "json"])]
        log_format: String,
        /// Bearer token every /v1 route requires (default: the NULLPATH_TOKEN
        /// environment variable; none: no authentication). Prefer the
        /// variable: arguments are visible to other local users.
        #[arg(long)]
        token: Option<String>,
        /// Directory of the embedded SQLite store (`nullpath.db`, created
        /// if missing); unused with a database URL.
        #[arg(long, default_value = "nullpath-data")]
        data_dir: std::path::PathBuf,
        /// PostgreSQL store instead of SQLite, for several replicas:
        /// `postgres://user:password@host:5432/db` (default: the
        /// NULLPATH_DATABASE_URL environment variable). Prefer the variable:
        /// arguments are visible to other local users.
        #[arg(long)]
        database_url: Option<String>,
        /// Most stored plans kept (the oldest go first).
        #[arg(long, default_value_t = 1000)]
        retain_plans: u64,
        /// Most bytes of stored plans kept (compressed) [bytes].
        #[arg(long, default_value_t = 1 << 30)]
        retain_bytes: u64,
        /// The only directory obstacle `file`s of requests are read from
        /// (relative paths inside it; none: a spec naming a file is a 422).
        #[arg(long)]
        scene_dir: Option<PathBuf>,
        /// Most named scenes kept (a PUT past it is a 507).
        #[arg(long, default_value_t = 256)]
        retain_scenes: u64,
        /// Most bytes of named scenes kept, their JSON [bytes] (a PUT past
        /// it is a 507).
        #[arg(long, default_value_t = 256 << 20)]
        retain_scene_bytes: u64,
        /// Most open client connections; one more is answered 503 and
        /// closed.
        #[arg(long, default_value_t = 1024)]
        max_connections: usize,
        /// Longest time in-flight requests may take to finish after SIGTERM
        /// or SIGINT [s]; then the process exits, whatever still runs.
        #[arg(long, default_value_t = 10.0)]
        drain_timeout_s: f64,
    },
    /// Run every control mode on one scenario and print a comparison table.
    Compare {
        /// Scenario file or embedded name; default: study.
        scenario: Option<String>,
        /// Print the table as JSON instead.
        #[arg(long)]
        json: bool,
    },
    /// Robot models: inspect a URDF (or a built-in robot).
    Robot {
        #[command(subcommand)]
        command: RobotCommand,
    },
    /// Time the control step on a scenario: us per step and steps/s.
    Bench {
        /// Scenario file or embedded name; default: study.
        scenario: Option<String>,
        /// Control steps to time (per gradient mode).
        #[arg(long, default_value_t = 80_000)]
        steps: u64,
        /// Replace the obstacles by the N-obstacle scale scene (cylinders,
        /// spheres, boxes around the study path, clear of its start).
        #[arg(long)]
        obstacles: Option<usize>,
        /// Seed of the scale scene.
        #[arg(long, default_value_t = 1)]
        seed: u64,
    },
    /// Time-optimal retiming (TOPP-RA) of a joint path within the joint
    /// velocity and acceleration limits: prints the duration, the binding
    /// constraints and the limit check of the output samples.
    Retime {
        /// A joint-path file `{"robot"?, "waypoints": [[..]..],
        /// "velocity_limits"?, "acceleration_limits"?}`, or a scenario (file
        /// or embedded name): the joint path of its run's first full stroke
        /// is retimed.
        input: String,
        /// Output sample interval [s].
        #[arg(long, default_value_t = 1e-3)]
        sample_dt: f64,
        /// Waypoints taken from a scenario's stroke (evenly in time).
        #[arg(long, default_value_t = 200)]
        waypoints: usize,
        /// Print JSON (figures and the samples) instead.
        #[arg(long)]
        json: bool,
    },
    /// Plan a MoveIt problem: a PlanningScene and a MotionPlanRequest (YAML or JSON).
    Moveit {
        /// PlanningScene file.
        scene: PathBuf,
        /// MotionPlanRequest file.
        request: PathBuf,
        /// Built-in robot.
        #[arg(long, default_value = "panda")]
        robot: String,
        /// Print the plan as JSON (solved, waypoints, timing, clearance, certified, samples).
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        planner: moveit_cli::PlannerArgs,
    },
    /// Plan every sceneNNNN.yaml / requestNNNN.yaml pair of the folders
    /// (one family per folder) and print the benchmark table.
    BenchmarkMoveit {
        /// Folders of problems.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Built-in robot.
        #[arg(long, default_value = "panda")]
        robot: String,
        /// Print the per-problem records and the summaries as JSON.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        planner: moveit_cli::PlannerArgs,
        #[command(flatten)]
        bench: moveit_cli::BenchArgs,
    },
}

#[derive(Subcommand)]
enum RobotCommand {
    /// Print the chain, the links and their capsules with fit figures, the
    /// disabled and checked self-collision pairs and the named states.
    Inspect {
        /// URDF file, or a built-in robot name (xarm7, panda).
        urdf: String,
        /// SRDF file (disabled pairs, named states); default: computed pairs.
        #[arg(long)]
        srdf: Option<PathBuf>,
        /// Directory holding packages for `package://NAME/...` mesh paths (repeatable).
        #[arg(long = "package-path", value_name = "DIR")]
        package_path: Vec<PathBuf>,
        /// Base link (default: the SRDF's chain, else the URDF's root).
        #[arg(long)]
        base: Option<String>,
        /// Tip link (default: the SRDF's chain, else the end of the longest chain).
        #[arg(long)]
        tip: Option<String>,
        /// Capsule file (JSON) overriding the fitted capsules.
        #[arg(long)]
        capsules: Option<PathBuf>,
        /// Print the robot description as JSON.
        #[arg(long)]
        json: bool,
    },
}

fn robot_inspect(command: RobotCommand) -> Result<()> {
    use nullpath::robot::{self, JointKind, MeshFiles, Robot, RobotDescription};
    let RobotCommand::Inspect {
        urdf,
        srdf,
        package_path,
        base,
        tip,
        capsules,
        json,
    } = command;
    let model: std::sync::Arc<Robot> = match robot::builtin(&urdf) {
        Some(r) if !std::path::Path::new(&urdf).exists() => r,
        _ => {
            let path = PathBuf::from(&urdf);
            let text = std::fs::read_to_string(&path)
                .with_context(|| format!("cannot read URDF {}", path.display()))?;
            let srdf_text = srdf
                .as_ref()
                .map(|p| {
                    std::fs::read_to_string(p)
                        .with_context(|| format!("cannot read SRDF {}", p.display()))
                })
                .transpose()?;
            let capsules_text = capsules
                .as_ref()
                .map(|p| {
                    std::fs::read_to_string(p)
                        .with_context(|| format!("cannot read capsules {}", p.display()))
                })
                .transpose()?;
            let meshes = MeshFiles {
                base_dir: path.parent().map(PathBuf::from).unwrap_or_default(),
                package_paths: package_path,
            };
            let desc = RobotDescription {
                urdf: &text,
                base_link: base.as_deref(),
                tip_link: tip.as_deref(),
                srdf: srdf_text.as_deref(),
                capsules_json: capsules_text.as_deref(),
                fit: Default::default(),
                acm: Default::default(),
                cancel: None,
            };
            std::sync::Arc::new(
                Robot::load(&desc, &meshes).with_context(|| format!("robot {}", path.display()))?,
            )
        }
    };
    let r = &*model;
    if json {
        let v = serde_json::json!({
            "name": r.name,
            "base_link": r.base_link,
            "tip_link": r.tip_link,
            "joints": r.joints.iter().map(|j| serde_json::json!({
                "name": j.name, "kind": j.kind, "lower": j.lower, "upper": j.upper,
                "velocity_limit": j.velocity_limit})).collect::<Vec<_>>(),
            "links": r.links.iter().map(|l| serde_json::json!({"name": l.name, "frame": l.frame})).collect::<Vec<_>>(),
            "capsules": r.capsules.iter().map(|c| serde_json::json!({
                "link": c.link, "frame": c.frame, "from_frame": [c.a_frame.x, c.a_frame.y, c.a_frame.z],
                "to_frame": [c.b_frame.x, c.b_frame.y, c.b_frame.z], "radius": c.radius})).collect::<Vec<_>>(),
            "fits": r.fits,
            "solids": r.solids.iter().map(|s| serde_json::json!({
                "link": s.link, "kind": s.solid.kind(), "vertices": s.solid.vertices(),
                "convex": s.solid.is_convex(),
                "hull_deviation_m": s.solid.hull_deviation_m()})).collect::<Vec<_>>(),
            "disabled_pairs": r.disabled_pairs,
            "self_pairs": r.self_pairs.len(),
            "named_states": r.named_states,
        });
        outln!("{}", serde_json::to_string_pretty(&v)?)?;
        return Ok(());
    }
    outln!(
        "robot '{}': {} joints, chain {} -> {}",
        r.name,
        r.dof(),
        r.base_link,
        r.tip_link
    )?;
    for (i, j) in r.joints.iter().enumerate() {
        let (unit, kind) = match j.kind {
            JointKind::Revolute => ("rad", "revolute"),
            JointKind::Prismatic => ("m", "prismatic"),
        };
        outln!(
            "  joint {} {:20} {:9} [{:+.4}, {:+.4}] {unit}, |v| <= {:.4} {unit}/s, child {}",
            i + 1,
            j.name,
            kind,
            j.lower,
            j.upper,
            j.velocity_limit,
            r.frame_links[i + 1]
        )?;
    }
    outln!(
        "links ({}), their real solids (URDF <collision>) and bounding capsules in the link's chain frame [m]:",
        r.links.len()
    )?;
    for l in &r.links {
        let caps: Vec<_> = r.capsules.iter().filter(|c| c.link == l.name).collect();
        let fit = r.fits.iter().find(|f| f.link == l.name);
        let fit_text = fit.map_or(String::new(), |f| {
            format!(
                ", fit: {} capsule(s), volume {:.3e} m^3 = {:.2} x hull",
                f.capsules,
                f.capsule_volume_m3,
                f.volume_ratio.unwrap_or(f64::NAN)
            )
        });
        outln!("  {:20} frame {}{}", l.name, l.frame, fit_text)?;
        for s in r.solids.iter().filter(|s| s.link == l.name) {
            let hull = s.solid.hull_deviation_m().map_or(String::new(), |d| {
                format!(", its convex hull up to {:.3} mm off it", d * 1e3)
            });
            outln!(
                "      solid {:?}{}, {}{hull}",
                s.solid.kind(),
                if s.solid.vertices() > 0 {
                    format!(" of {} vertices", s.solid.vertices())
                } else {
                    String::new()
                },
                if s.solid.is_convex() {
                    "convex"
                } else {
                    "not convex"
                },
            )?;
        }
        for c in caps {
            outln!(
                "      capsule ({:+.4}, {:+.4}, {:+.4}) - ({:+.4}, {:+.4}, {:+.4}), r = {:.4}",
                c.a_frame.x,
                c.a_frame.y,
                c.a_frame.z,
                c.b_frame.x,
                c.b_frame.y,
                c.b_frame.z,
                c.radius
            )?;
        }
    }
    outln!(
        "self-collision: {} capsule pairs checked, {} link pairs disabled:",
        r.self_pairs.len(),
        r.disabled_pairs.len()
    )?;
    for p in &r.disabled_pairs {
        outln!("  {:20} {:20} {}", p.link1, p.link2, p.reason)?;
    }
    for (name, q) in &r.named_states {
        outln!("named state '{name}': {q:?}")?;
    }
    Ok(())
}

fn load(scenario: Option<&str>) -> Result<Task> {
    let (name, spec) = load_spec(scenario)?;
    Task::from_spec(&spec, &Limits::default()).map_err(|e| anyhow::anyhow!("scenario {name}: {e}"))
}

/// `run` of a goal task: plan it, print the summary or the JSON
/// (`{"samples", "report"}`), and with `--out` write report.json and
/// trajectory.csv (t_s, q<i>_rad, qd<i>_rad_s).
fn run_goal(
    name: &str,
    spec: &TaskSpec,
    json: bool,
    out_dir: Option<&std::path::Path>,
) -> Result<()> {
    let task = task::GoalTask::from_spec(spec, &Limits::default())
        .map_err(|e| anyhow::anyhow!("scenario {name}: {e}"))?;
    let run = sim::run_goal(&task).map_err(|e| anyhow::anyhow!("scenario {name}: {e}"))?;
    if let Some(dir) = out_dir {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        std::fs::write(
            dir.join("report.json"),
            serde_json::to_vec_pretty(&run.report)?,
        )?;
        let n = task.robot.dof();
        let mut csv = String::from("t_s");
        for i in 1..=n {
            csv.push_str(&format!(",q{i}_rad"));
        }
        for i in 1..=n {
            csv.push_str(&format!(",qd{i}_rad_s"));
        }
        csv.push('\n');
        for s in &run.samples {
            csv.push_str(&format!("{}", s.t));
            for v in s.q.iter().chain(&s.q_dot) {
                csv.push_str(&format!(",{v}"));
            }
            csv.push('\n');
        }
        std::fs::write(dir.join("trajectory.csv"), csv)?;
    }
    if json {
        let stdout = std::io::stdout().lock();
        serde_json::to_writer(std::io::BufWriter::new(stdout), &run)?;
        outln!()?;
    } else {
        outln!("{}", run.summary())?;
    }
    Ok(())
}

fn load_spec(scenario: Option<&str>) -> Result<(String, TaskSpec)> {
    let name = scenario.unwrap_or("study");
    let text = match task::scenario(name) {
        Some(text) if !std::path::Path::new(name).exists() => text.to_string(),
        _ => {
            let path = PathBuf::from(name);
            std::fs::read_to_string(&path)
                .with_context(|| format!("cannot read scenario file {}", path.display()))?
        }
    };
    let mut spec =
        TaskSpec::from_json(&text).map_err(|e| anyhow::anyhow!("scenario {name}: {e}"))?;
    // Obstacle files are read relative to the spec file (embedded: the
    // working directory).
    let base = std::path::Path::new(name)
        .parent()
        .filter(|p| std::path::Path::new(name).exists() && !p.as_os_str().is_empty())
        .map_or_else(|| PathBuf::from("."), PathBuf::from);
    task::inline_files(&mut spec, &task::FileAccess::Local(base))
        .map_err(|e| anyhow::anyhow!("scenario {name}: {e}"))?;
    Ok((name.to_string(), spec))
}

/// One row of `compare`.
#[derive(serde::Serialize)]
struct CompareRow {
    mode: &'static str,
    max_error_m: f64,
    mean_error_m: f64,
    min_clearance_m: Option<f64>,
    time_below_margin_s: f64,
    collision: bool,
    max_joint_speed_rad_s: f64,
    q_dot_variation_rad_s2: f64,
    pair_switches_per_s: f64,
    joint_limits_crossed: usize,
    qp_relaxed_steps: u64,
    us_per_step: f64,
}

/// `nullpath retime`: a joint-path file or a scenario's run, retimed.
fn retime(input: &str, sample_dt: f64, waypoints_wanted: usize, json: bool) -> Result<()> {
    use nullpath::trajectory::retime::{topp_ra, RetimeOptions};
    let file: Option<serde_json::Value> = std::fs::read_to_string(input)
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .filter(|v: &serde_json::Value| v.get("waypoints").is_some());
    let floats = |v: &serde_json::Value, what: &str| -> Result<Vec<f64>> {
        v.as_array()
            .with_context(|| format!("{what}: an array of numbers"))?
            .iter()
            .map(|x| x.as_f64().with_context(|| format!("{what}: numbers")))
            .collect()
    };
    let (robot, waypoints) = match &file {
        Some(v) => {
            let name = v.get("robot").and_then(|r| r.as_str()).unwrap_or("xarm7");
            let robot = nullpath::robot::embedded(name)
                .with_context(|| format!("robot: {name} is not built in"))?;
            let points = v["waypoints"]
                .as_array()
                .context("waypoints: an array of joint vectors")?
                .iter()
                .enumerate()
                .map(|(i, p)| floats(p, &format!("waypoints[{i}]")).map(VecN::from_vec))
                .collect::<Result<Vec<_>>>()?;
            (robot, points)
        }
        None => {
            // The run's first full stroke (turn to turn of the time law),
            // `waypoints` samples evenly spaced in time.
            let task = load(Some(input))?;
            let out = sim::run(&task)?;
            let half = task.trajectory.law.half_period();
            let first_turn = (task.t_start / half).ceil() * half - task.t_start;
            let stroke: Vec<&sim::Sample> = out
                .samples
                .iter()
                .filter(|s| s.t >= first_turn - 1e-9 && s.t <= first_turn + half + 1e-9)
                .collect();
            if stroke.len() < 2 {
                bail!("the run is shorter than one stroke of the time law");
            }
            let every = (stroke.len() / waypoints_wanted.max(2)).max(1);
            let mut path: Vec<VecN> = Vec::with_capacity(waypoints_wanted + 1);
            for (i, s) in stroke.iter().enumerate() {
                let p = VecN::from_vec(s.q.clone());
                let keep = i % every == 0 || i + 1 == stroke.len();
                if keep && path.last().is_none_or(|l| (&p - l).norm() > 1e-9) {
                    path.push(p);
                }
            }
            (task.robot, path)
        }
    };
    let pick = |key: &str, default: Vec<f64>| -> Result<Vec<f64>> {
        match file.as_ref().and_then(|v| v.get(key)) {
            Some(v) => floats(v, key),
            None => Ok(default),
        }
    };
    let vel = pick(
        "velocity_limits",
        robot.joints.iter().map(|j| j.velocity_limit).collect(),
    )?;
    let acc = pick(
        "acceleration_limits",
        nullpath::robot::limits::acceleration_limits(&robot, None),
    )?;
    let options = RetimeOptions {
        sample_dt,
        ..RetimeOptions::default()
    };
    let started = Instant::now();
    let r = topp_ra(&waypoints, &vel, &acc, &options)?;
    let ms = started.elapsed().as_secs_f64() * 1e3;
    if json {
        let body = serde_json::json!({
            "waypoints": waypoints.len(),
            "path_q": waypoints.iter().map(|w| w.as_slice().to_vec()).collect::<Vec<_>>(),
            "duration_s": r.duration_s,
            "binding": r.binding,
            "max_velocity_ratio": r.max_velocity_ratio,
            "max_acceleration_ratio": r.max_acceleration_ratio,
            "rounds": r.rounds,
            "velocity_limits": vel,
            "acceleration_limits": acc,
            "compute_ms": ms,
            "samples": r.samples,
        });
        outln!("{body}")?;
    } else {
        outln!(
            "{} waypoints retimed in {ms:.2} ms: duration {:.6} s; max |q_dot|/v_max {:.9}, max |q_ddot|/a_max {:.9} (finite differences of the samples every {sample_dt} s; {} tightening rounds)",
            waypoints.len(),
            r.duration_s,
            r.max_velocity_ratio,
            r.max_acceleration_ratio,
            r.rounds
        )?;
        for b in r.binding.iter().take(6) {
            outln!(
                "  binding: joint {} {:?} at {:.1} % of the grid",
                robot.joints[b.joint].name,
                b.kind,
                100.0 * b.fraction
            )?;
        }
    }
    Ok(())
}

fn compare(scenario: Option<&str>, json: bool) -> Result<()> {
    let (name, spec) = load_spec(scenario)?;
    let mut rows = Vec::new();
    for mode in nullpath::control::ControlMode::ALL {
        let mut spec = spec.clone();
        spec.control.mode = mode;
        let task = Task::from_spec(&spec, &Limits::default())
            .map_err(|e| anyhow::anyhow!("scenario {name}: {e}"))?;
        let r = sim::run(&task)
            .map_err(|e| anyhow::anyhow!("{}: run failed: {e}", mode.name()))?
            .report;
        rows.push(CompareRow {
            mode: mode.name(),
            max_error_m: r.tracking.max_error_m,
            mean_error_m: r.tracking.mean_error_m,
            min_clearance_m: r.clearance.min_m,
            time_below_margin_s: r.clearance.time_below_margin_s,
            collision: r.clearance.collision,
            max_joint_speed_rad_s: r
                .joints
                .iter()
                .map(|j| j.max_abs_velocity_rad_s)
                .fold(0.0, f64::max),
            q_dot_variation_rad_s2: r.smoothness.q_dot_variation_rad_s2,
            pair_switches_per_s: r.smoothness.pair_switches_per_s,
            joint_limits_crossed: r
                .joints
                .iter()
                .filter(|j| j.position_limit_violated)
                .count(),
            qp_relaxed_steps: r.smoothness.qp_relaxed_steps,
            us_per_step: r.timing.us_per_step,
        });
    }
    if json {
        outln!("{}", serde_json::to_string_pretty(&rows)?)?;
        return Ok(());
    }
    outln!(
        "nullpath compare: scenario '{name}' (safety margin {} m)",
        spec.safety_margin
    )?;
    outln!(
        "| {:<18} | {:>13} | {:>14} | {:>15} | {:>12} | {:>13} | {:>17} | {:>13} | {:>13} | {:>9} |",
        "mode", "max error mm", "mean error mm", "min clearance mm", "below margin s", "max abs qd rad/s",
        "qd variation rad/s2", "switches /s", "limits crossed", "us/step"
    )?;
    outln!("|{}|", ["-"; 10].map(|_| "---").join("|"))?;
    for r in &rows {
        outln!(
            "| {:<18} | {:>13.4} | {:>14.4} | {:>15} | {:>12.3} | {:>13.4} | {:>17.4} | {:>13.2} | {:>13} | {:>9.2} |",
            r.mode,
            r.max_error_m * 1e3,
            r.mean_error_m * 1e3,
            r.min_clearance_m.map_or("-".to_string(), |m| format!("{:.3}{}", m * 1e3, if r.collision { " (collision)" } else { "" })),
            r.time_below_margin_s,
            r.max_joint_speed_rad_s,
            r.q_dot_variation_rad_s2,
            r.pair_switches_per_s,
            r.joint_limits_crossed,
            r.us_per_step
        )?;
    }
    Ok(())
}

fn mm(x: f64) -> String {
    format!("{:.4} mm", x * 1e3)
}

fn print_summary(task: &Task, out: &RunOutput) -> std::io::Result<()> {
    let r = &out.report;
    outln!(
        "nullpath: scenario '{}' on {} ({} joints)",
        r.scenario,
        r.robot,
        r.joint_names.len()
    )?;
    outln!(
        "  start: {} (converged {}, residual {:.2e} m, {} iterations)",
        r.start.method,
        r.start.converged,
        r.start.residual_m,
        r.start.iterations
    )?;
    outln!(
        "  run: {:.1} s at dt = {} ms: {} steps, {} samples every {} ms",
        r.timing.duration_s,
        r.timing.dt_s * 1e3,
        r.timing.steps,
        out.samples.len(),
        r.timing.sample_dt_s * 1e3
    )?;
    let t = &r.tracking;
    outln!(
        "  tracking error: max {} at t = {:.3} s, mean {}, rms {}",
        mm(t.max_error_m),
        t.max_error_t_s,
        mm(t.mean_error_m),
        mm(t.rms_error_m)
    )?;
    let c = &r.clearance;
    match (c.min_m, c.min_t_s, &c.min_pair) {
        (Some(m), Some(ts), Some(p)) => outln!(
            "  minimum clearance: {} at t = {:.3} s between {} and {} (collision: {})",
            mm(m),
            ts,
            p.link,
            p.obstacle,
            c.collision
        )?,
        _ => outln!("  minimum clearance: no obstacles")?,
    }
    for l in &c.per_link {
        if let (Some(m), Some(ts), Some(o)) = (l.min_m, l.t_s, &l.obstacle) {
            outln!(
                "    {:<10} min {:>10} at t = {:>7.2} s ({o})",
                l.link,
                mm(m),
                ts
            )?;
        }
    }
    outln!(
        "  safety margin {}: {} interval(s) below, {:.3} s in total; closest pair switched {} times",
        mm(c.safety_margin_m),
        c.below_margin_count,
        c.time_below_margin_s,
        c.closest_pair_switches
    )?;
    for j in &r.joints {
        let flag = if j.position_limit_violated || j.velocity_limit_exceeded {
            "  LIMIT"
        } else {
            ""
        };
        outln!(
            "    {:<7} range [{:+.4}, {:+.4}] rad, max |q_dot| {:.4} rad/s{flag}",
            j.name,
            j.min_rad,
            j.max_rad,
            j.max_abs_velocity_rad_s
        )?;
    }
    outln!(
        "  compute: {:.3} s, {:.3} us per step ({} gradient)",
        r.timing.compute_s,
        r.timing.us_per_step,
        match task.control.gradient {
            GradientMode::Analytic => "analytic",
            GradientMode::Numeric => "numeric",
        }
    )
}

fn bench(task: &Task, steps: u64) -> Result<()> {
    let robot = &task.robot;
    let q0 = match &task.start {
        task::Start::Exact(q) => q.clone(),
        task::Start::Seed(seed, ik) => {
            let target = task.trajectory.desired(task.t_start);
            nullpath::control::solve_task_ik(robot, seed, &task.control_task, &target, ik).q
        }
    };
    outln!(
        "nullpath bench: scenario '{}', {} obstacles, {} steps per mode",
        task.name,
        task.world.len(),
        steps
    )?;
    for gradient in [GradientMode::Analytic, GradientMode::Numeric] {
        let mut options = task.control;
        options.gradient = gradient;
        let mut ctrl =
            Controller::with_task(robot, options, task.control_task, task.posture.clone());
        let mut q = q0.clone();
        let mut q_dot = VecN::zeros(robot.dof());
        let n = if gradient == GradientMode::Numeric {
            steps / 10
        } else {
            steps
        }
        .max(1);
        let start = Instant::now();
        for k in 0..n {
            let t = task.t_start + k as f64 * options.dt;
            let desired = task.trajectory.desired(t);
            ctrl.step(robot, &task.world, &q, &desired, &mut q_dot)?;
            for (qi, vi) in q.iter_mut().zip(q_dot.iter()) {
                *qi += options.dt * vi;
            }
        }
        let secs = start.elapsed().as_secs_f64();
        outln!(
            "  {:<8} gradient: {:>9.3} us per control step, {:>12.0} steps/s ({} steps)",
            format!("{gradient:?}").to_lowercase(),
            secs * 1e6 / n as f64,
            n as f64 / secs,
            n
        )?;
    }
    let start = Instant::now();
    let out = sim::run(task)?;
    let secs = start.elapsed().as_secs_f64();
    outln!(
        "  whole run (IK, loop, samples, report): {:.3} s for {} steps = {:.3} us per step",
        secs,
        out.report.timing.steps,
        secs * 1e6 / out.report.timing.steps as f64
    )?;
    Ok(())
}

/// Run `task` with a progress bar on stderr once it has taken a second
/// (never with `quiet` or when stderr is not a terminal).
fn run_with_progress(task: &Task, quiet: bool) -> Result<RunOutput> {
    let show = !quiet && std::io::IsTerminal::is_terminal(&std::io::stderr());
    let bar = indicatif::ProgressBar::hidden();
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg} [{bar:40}] {percent:>3}% {elapsed_precise} (eta {eta})",
        )?
        .progress_chars("=> "),
    );
    bar.set_message(format!("run {}", task.name));
    let started = Instant::now();
    let mut visible = false;
    let result = sim::run_with(task, None, &mut |step, steps| {
        if show && !visible && started.elapsed().as_secs_f64() >= 1.0 {
            bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            visible = true;
        }
        bar.set_length(steps);
        bar.set_position(step);
    });
    bar.finish_and_clear();
    result.map_err(|e| anyhow::anyhow!("run failed: {e}"))
}

/// `run --out DIR`: trajectory.csv, report.json and the plots.
fn write_results(dir: &std::path::Path, task: &Task, out: &RunOutput) -> Result<()> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create the output directory {}", dir.display()))?;
    let csv = dir.join("trajectory.csv");
    std::fs::write(&csv, sim::samples_to_csv(&out.report, &out.samples))
        .with_context(|| format!("cannot write {}", csv.display()))?;
    let report = dir.join("report.json");
    let mut text = serde_json::to_string_pretty(&out.report)?;
    text.push('\n');
    std::fs::write(&report, text).with_context(|| format!("cannot write {}", report.display()))?;
    let plots = nullpath::plot::write_all(dir, task, out)?;
    eprintln!(
        "wrote {}, {} and {} plot files into {}",
        csv.file_name().unwrap_or_default().to_string_lossy(),
        report.file_name().unwrap_or_default().to_string_lossy(),
        plots.len(),
        dir.display()
    );
    Ok(())
}

fn main() -> std::process::ExitCode {
    // Errors are for users: the message with its causes, never a backtrace
    // (anyhow would print one whenever RUST_BACKTRACE is set).
    match run_cli() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        // The reader went away (`| head`): what it wanted was written.
        Err(e) if is_broken_pipe(&e) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("Error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// True when the error comes from writing to a closed pipe.
fn is_broken_pipe(e: &anyhow::Error) -> bool {
    let pipe = std::io::ErrorKind::BrokenPipe;
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == pipe)
            || c.downcast_ref::<serde_json::Error>()
                .is_some_and(|j| j.io_error_kind() == Some(pipe))
    })
}

fn run_cli() -> Result<()> {
    let cli = Cli::parse();
    match cli.command {
        Command::Moveit {
            scene,
            request,
            robot,
            json,
            planner,
        } => moveit_cli::moveit(&scene, &request, &robot, json, &planner)?,
        Command::BenchmarkMoveit {
            dirs,
            robot,
            json,
            planner,
            bench,
        } => moveit_cli::benchmark(&dirs, &robot, json, &planner, &bench)?,
        Command::Run {
            scenario,
            json,
            out: out_dir,
            quiet,
        } => {
            let (name, spec) = load_spec(scenario.as_deref())?;
            if spec.goal.is_some() {
                return run_goal(&name, &spec, json, out_dir.as_deref());
            }
            let task = Task::from_spec(&spec, &Limits::default())
                .map_err(|e| anyhow::anyhow!("scenario {name}: {e}"))?;
            let out = run_with_progress(&task, quiet)?;
            if let Some(dir) = &out_dir {
                write_results(dir, &task, &out)?;
            }
            if json {
                let stdout = std::io::stdout().lock();
                serde_json::to_writer(std::io::BufWriter::new(stdout), &out)?;
                outln!()?;
            } else {
                print_summary(&task, &out)?;
            }
        }
        Command::Gradcheck {
            scenario,
            samples,
            seed,
        } => {
            let task = load(scenario.as_deref())?;
            if task.world.is_empty() {
                bail!("gradcheck needs a scenario with obstacles");
            }
            let options = GradcheckOptions {
                samples,
                seed,
                ..Default::default()
            };
            let report = sim::gradcheck(&task.robot, &task.world, &options);
            for tie in &report.excluded_ties {
                outln!(
                    "  excluded (tie of the min): {}-{} {:.6} m vs {}-{} {:.6} m",
                    tie.first.0,
                    tie.first.1,
                    tie.first.2,
                    tie.second.0,
                    tie.second.1,
                    tie.second.2
                )?;
            }
            let worst = report
                .checked
                .iter()
                .max_by(|a, b| a.rel_diff.total_cmp(&b.rel_diff));
            outln!(
                "gradcheck: {} random collision-free configurations ({} redrawn in collision, {} ties excluded), central differences h = {:e} rad",
                report.checked.len(),
                report.redrawn_in_collision,
                report.excluded_ties.len(),
                options.step
            )?;
            if let Some(w) = worst {
                outln!(
                    "  largest relative difference |analytic - numeric| / max(|analytic|, |numeric|) = {:.3e} (at V = {:.4} m, {}-{})",
                    report.max_rel_diff, w.clearance_m, w.link, w.obstacle
                )?;
            }
            let target = 1e-6;
            outln!(
                "  target < {target:e}: {}",
                if report.max_rel_diff < target {
                    "met"
                } else {
                    "MISSED"
                }
            )?;
            if report.checked.len() < samples {
                bail!(
                    "only {} of {samples} configurations could be checked",
                    report.checked.len()
                );
            }
        }
        Command::Serve {
            addr,
            max_concurrency,
            timeout_s,
            queue_timeout_s,
            body_limit,
            max_steps,
            body_timeout_s,
            header_timeout_s,
            write_timeout_s,
            max_response_bytes,
            memory_budget_bytes,
            log_format,
            token,
            data_dir,
            database_url,
            retain_plans,
            retain_bytes,
            scene_dir,
            retain_scenes,
            retain_scene_bytes,
            max_connections,
            drain_timeout_s,
        } => {
            let filter = || {
                tracing_subscriber::EnvFilter::try_from_default_env()
                    .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"))
            };
            if log_format == "json" {
                tracing_subscriber::fmt()
                    .json()
                    .with_current_span(true)
                    .with_span_list(false)
                    .with_env_filter(filter())
                    .with_writer(std::io::stderr)
                    .init();
            } else {
                tracing_subscriber::fmt()
                    .with_env_filter(filter())
                    .with_writer(std::io::stderr)
                    .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
                    .init();
            }
            let token = token
                .or_else(|| std::env::var("NULLPATH_TOKEN").ok())
                .filter(|t| !t.is_empty());
            if !addr.ip().is_loopback() && token.is_none() {
                tracing::warn!(%addr, "binding a non-loopback address without --token (or NULLPATH_TOKEN): anyone who reaches it can use the API");
            }
            for (name, value) in [
                ("--body-timeout-s", body_timeout_s),
                ("--header-timeout-s", header_timeout_s),
                ("--write-timeout-s", write_timeout_s),
                ("--drain-timeout-s", drain_timeout_s),
            ] {
                if !(value.is_finite() && value > 0.0 && value < 1e6) {
                    bail!("{name} must be in (0, 1e6) s");
                }
            }
            if !(timeout_s.is_finite() && timeout_s > 0.0 && timeout_s < 1e6) {
                bail!("--timeout-s must be in (0, 1e6) s");
            }
            if !(0.0..1e6).contains(&queue_timeout_s) {
                bail!("--queue-timeout-s must be in [0, 1e6) s");
            }
            let mut config = nullpath::service::ServiceConfig::default();
            if let Some(dir) = &scene_dir {
                if !dir.is_dir() {
                    bail!("--scene-dir {} is not a directory", dir.display());
                }
            }
            config.scene_dir = scene_dir;
            if let Some(n) = max_concurrency {
                config.max_concurrency = n.max(1);
            }
            config.request_timeout = std::time::Duration::from_secs_f64(timeout_s);
            config.queue_timeout = std::time::Duration::from_secs_f64(queue_timeout_s);
            config.body_limit = body_limit;
            config.limits.max_steps = max_steps;
            config.body_timeout = std::time::Duration::from_secs_f64(body_timeout_s);
            config.header_timeout = std::time::Duration::from_secs_f64(header_timeout_s);
            config.token = token.map(nullpath::service::Token::new);
            config.write_timeout = std::time::Duration::from_secs_f64(write_timeout_s);
            if max_response_bytes > memory_budget_bytes {
                bail!("--max-response-bytes must not exceed --memory-budget-bytes");
            }
            config.max_response_bytes = max_response_bytes;
            config.memory_budget_bytes = memory_budget_bytes;
            if retain_plans == 0 || retain_bytes == 0 {
                bail!("--retain-plans and --retain-bytes must be positive");
            }
            config.retention = nullpath::store::Retention {
                max_plans: retain_plans,
                max_bytes: retain_bytes,
            };
            if retain_scenes == 0 || retain_scene_bytes == 0 {
                bail!("--retain-scenes and --retain-scene-bytes must be positive");
            }
            config.scene_retention = nullpath::store::SceneRetention {
                max_scenes: retain_scenes,
                max_bytes: retain_scene_bytes,
            };
            if max_connections == 0 {
                bail!("--max-connections must be positive");
            }
            config.max_connections = max_connections;
            config.drain_timeout = std::time::Duration::from_secs_f64(drain_timeout_s);
            let database_url = database_url
                .or_else(|| std::env::var("NULLPATH_DATABASE_URL").ok())
                .filter(|u| !u.is_empty());
            config.database_url = Some(match database_url {
                Some(url) => {
                    if nullpath::store::Backend::of_url(&url).is_none() {
                        bail!(
                            "--database-url: expected postgres://... or sqlite:... (got {})",
                            nullpath::store::redact_url(&url)
                        );
                    }
                    url
                }
                None => {
                    std::fs::create_dir_all(&data_dir).with_context(|| {
                        format!("--data-dir: cannot create {}", data_dir.display())
                    })?;
                    let path = data_dir.join("nullpath.db");
                    let path = path.to_str().context("--data-dir: the path is not UTF-8")?;
                    format!("sqlite://{path}?mode=rwc")
                }
            });
            let runtime = tokio::runtime::Builder::new_multi_thread()
                .enable_all()
                .build()?;
            let served = runtime.block_on(nullpath::service::serve(addr, config));
            // Computations still running after the drain timeout are not
            // waited for: the process ends now (their requests are gone).
            runtime.shutdown_timeout(std::time::Duration::from_millis(200));
            served?;
        }
        Command::Compare { scenario, json } => compare(scenario.as_deref(), json)?,
        Command::Retime {
            input,
            sample_dt,
            json,
            waypoints,
        } => retime(&input, sample_dt, waypoints, json)?,
        Command::Robot { command } => robot_inspect(command)?,
        Command::Bench {
            scenario,
            steps,
            obstacles,
            seed,
        } => {
            let mut task = load(scenario.as_deref())?;
            if let Some(n) = obstacles {
                let scene = nullpath::scenes::scale_scene(seed, n);
                task.world = nullpath::geometry::World::new(&scene)?;
            }
            bench(&task, steps)?;
        }
    }
    Ok(())
}
