//! The body of `POST /v1/plan` as one function of bytes, shared by the fuzz
//! target (`fuzz/fuzz_targets/plan.rs`) and the corpus replay test
//! (`tests/it/props.rs`): UTF-8 check, parse, validation with tight limits,
//! run, JSON and CSV serialisation, error mapping. Every invariant is an
//! assertion, so a violation is a crash the fuzzer reports.

use nullpath::service::ApiError;
use nullpath::sim::{self, OutputFormat, RunOutput, SimError, SizeBound};
use nullpath::task::{Limits, SpecError, Task, TaskSpec};

/// Caps that keep one execution short (at most 2000 control steps).
pub(crate) fn limits() -> Limits {
    Limits {
        max_steps: 2000,
        max_samples: 1000,
        max_obstacles: 64,
        ..Limits::default()
    }
}

/// How far an input got, as the service would answer it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum Outcome {
    /// 400: not UTF-8 or not JSON.
    Malformed,
    /// 422: JSON of the wrong shape, or a value that fails validation (404
    /// for an unknown robot name).
    Invalid,
    /// 422 (or 503 when cancelled): the run itself failed (IK, collision, ...).
    RunFailed,
    /// 200: samples and report.
    Planned,
}

/// Feed `data` through the plan path; panics on any broken invariant.
pub(crate) fn plan(data: &[u8]) -> Outcome {
    let Ok(text) = std::str::from_utf8(data) else {
        return Outcome::Malformed;
    };
    let mut spec = match TaskSpec::from_json(text) {
        Ok(spec) => spec,
        Err(e) => return check_parse_error(text, &e),
    };
    // As the server without --scene-dir: a `file` is refused, naming it.
    if let Err(e) = nullpath::task::inline_files(&mut spec, &nullpath::task::FileAccess::Denied) {
        assert!(e.field.ends_with(".file"), "file error names {}", e.field);
        check_api_error(&ApiError::from(e), 422);
        return Outcome::Invalid;
    }
    let limits = limits();
    let task = match Task::from_spec(&spec, &limits) {
        Ok(task) => task,
        Err(e) => {
            assert!(!e.is_syntax(), "validation error classed as syntax: {e}");
            assert!(!e.field.is_empty(), "validation error names no field: {e}");
            let status = if e.kind == nullpath::task::SpecErrorKind::NotFound {
                404
            } else {
                422
            };
            check_api_error(&ApiError::from(e), status);
            return Outcome::Invalid;
        }
    };
    assert!(task.steps <= limits.max_steps, "{} steps", task.steps);
    match sim::run(&task) {
        Ok(out) => {
            check_output(&out, &limits);
            check_bounds(&task, &out);
            check_order_independence(&spec, &out, &limits);
            Outcome::Planned
        }
        Err(e) => {
            if let SimError::NonFinite { t_s, .. } | SimError::Controller { t_s, .. } = &e {
                assert!(t_s.is_finite(), "error time not finite: {e}");
            }
            let status = if matches!(e, SimError::Cancelled { .. }) {
                503
            } else {
                422
            };
            check_api_error(&ApiError::from(e), status);
            Outcome::RunFailed
        }
    }
}

/// A parse error is 400 only for text that is not JSON, and a 422 names the
/// field (or, for the whole document, says which field in the message).
fn check_parse_error(text: &str, e: &SpecError) -> Outcome {
    let is_json = serde_json::from_str::<serde_json::Value>(text).is_ok();
    if e.is_syntax() {
        assert!(!is_json, "valid JSON rejected as malformed: {e}");
        check_api_error(&ApiError::from(e.clone()), 400);
        return Outcome::Malformed;
    }
    if is_json {
        assert!(
            !e.field.is_empty() || names_a_field(&e.message),
            "rejection names no field: {e:?}"
        );
    }
    check_api_error(&ApiError::from(e.clone()), 422);
    Outcome::Invalid
}

/// True for the document-level messages that name the field themselves.
pub(crate) fn names_a_field(message: &str) -> bool {
    message.contains("unknown field `")
        || message.contains("missing field `")
        || message.contains("duplicate field `")
        || message.contains("expected struct TaskSpec")
        || message.contains("expected a JSON object (TaskSpec)")
}

/// The size bounds known before the run hold for what the run produced.
fn check_bounds(task: &Task, out: &RunOutput) {
    let json = serde_json::to_vec(out)
        .expect("a run output serialises")
        .len() as u64;
    let bound = SizeBound::of(task, OutputFormat::Json);
    assert!(
        json <= bound.response_bytes,
        "JSON {json} > bound {}",
        bound.response_bytes
    );
    let csv = sim::samples_to_csv(&out.report, &out.samples).len() as u64;
    let bound = SizeBound::of(task, OutputFormat::Csv);
    assert!(
        csv <= bound.response_bytes,
        "CSV {csv} > bound {}",
        bound.response_bytes
    );
    // The sample's clearance is the smallest of its links' (the closest pair
    // is the minimum of all pairs).
    for s in &out.samples {
        let links = s
            .link_clearance
            .iter()
            .flatten()
            .copied()
            .fold(f64::INFINITY, f64::min);
        if let Some(c) = s.clearance {
            assert_eq!(
                c, links,
                "clearance {c} vs links' minimum {links} at t = {}",
                s.t
            );
        }
    }
}

/// The obstacles in reverse order give the same run (checked on short runs
/// with analytic gradients, so that one execution stays short: a numeric
/// soft-min run through a penetrating obstacle costs 0.5 ms a step).
fn check_order_independence(spec: &TaskSpec, out: &RunOutput, limits: &Limits) {
    let analytic = spec.control.gradient == nullpath::control::GradientMode::Analytic;
    if spec.obstacles.len() < 2 || !analytic || out.report.timing.steps > 1000 {
        return;
    }
    let mut reversed = spec.clone();
    reversed.obstacles.reverse();
    // Default names follow the list position: name them as the first run did.
    for (i, o) in reversed.obstacles.iter_mut().enumerate() {
        let original = spec.obstacles.len() - 1 - i;
        o.set_default_name(original);
    }
    let task = Task::from_spec(&reversed, limits).expect("a permutation validates");
    let again = sim::run(&task).expect("a permutation runs");
    assert_eq!(
        again.samples, out.samples,
        "obstacle order changed the samples"
    );
    let (mut a, b) = (again.report.clone(), out.report.clone());
    a.timing = b.timing.clone();
    assert_eq!(a, b, "obstacle order changed the report");
}

fn check_api_error(e: &ApiError, status: u16) {
    assert_eq!(e.status.as_u16(), status, "{e:?}");
    assert!(
        !e.code.as_str().is_empty() && !e.message.is_empty(),
        "{e:?}"
    );
    assert!(e.field.as_ref().is_none_or(|f| !f.is_empty()), "{e:?}");
}

fn finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// No NaN or infinity reaches a 200 answer, and both encodings work.
fn check_output(out: &RunOutput, limits: &Limits) {
    let n = out.samples.len() as u64;
    assert!(n >= 1 && n <= limits.max_samples + 1, "{n} samples");
    for s in &out.samples {
        let ok = finite(&[s.t, s.error_m])
            && finite(&s.q)
            && finite(&s.q_dot)
            && [
                s.p,
                s.p_dot,
                s.p_desired,
                s.p_desired_dot,
                s.p_desired_ddot,
                s.error,
            ]
            .iter()
            .all(|v| finite(v))
            && s.clearance.is_none_or(f64::is_finite)
            && s.link_clearance
                .iter()
                .all(|c| c.is_none_or(f64::is_finite));
        assert!(ok, "non-finite sample at t = {}: {s:?}", s.t);
    }
    let r = &out.report;
    let t = &r.tracking;
    assert!(
        finite(&[
            t.max_error_m,
            t.max_error_t_s,
            t.mean_error_m,
            t.rms_error_m
        ]),
        "{t:?}"
    );
    assert!(r.clearance.min_m.is_none_or(f64::is_finite), "{r:?}");
    for j in &r.joints {
        assert!(
            finite(&[j.min_rad, j.max_rad, j.max_abs_velocity_rad_s]),
            "{j:?}"
        );
    }
    // Whatever fields the report grows: no NaN or inf anywhere in it.
    let text = format!("{:?}", out.report);
    assert!(
        !has_non_finite(&text),
        "non-finite figure in the report: {text}"
    );
    let json = serde_json::to_vec(out).expect("a run output serialises");
    let back: serde_json::Value = serde_json::from_slice(&json).expect("and parses back");
    assert_eq!(
        back["samples"].as_array().map(Vec::len),
        Some(out.samples.len())
    );
    let csv = sim::samples_to_csv(&out.report, &out.samples);
    assert_eq!(csv_records(&csv), out.samples.len() + 1, "{csv}");
}

/// Records of RFC 4180 text: line ends outside double quotes (a quoted
/// name may hold a newline; found by fuzzing).
pub(crate) fn csv_records(csv: &str) -> usize {
    let mut quoted = false;
    let mut records = 0;
    for c in csv.chars() {
        match c {
            '"' => quoted = !quoted,
            '\n' if !quoted => records += 1,
            _ => {}
        }
    }
    assert!(!quoted, "unterminated quote in the CSV");
    records
}

/// True when the `{:?}` text of a value shows a NaN or an infinity outside
/// string literals (which may hold any name).
pub(crate) fn has_non_finite(debug: &str) -> bool {
    let bytes = debug.as_bytes();
    let (mut in_string, mut escaped) = (false, false);
    for (i, &c) in bytes.iter().enumerate() {
        if in_string {
            match (escaped, c) {
                (true, _) => escaped = false,
                (false, b'\\') => escaped = true,
                (false, b'"') => in_string = false,
                _ => {}
            }
        } else if c == b'"' {
            in_string = true;
        } else if (c == b'N' && debug[i..].starts_with("NaN"))
            || (c == b'i' && debug[i..].starts_with("inf"))
        {
            let word = |b: Option<&u8>| b.is_some_and(|b| b.is_ascii_alphanumeric() || *b == b'_');
            if !word(i.checked_sub(1).map(|j| &bytes[j])) && !word(bytes.get(i + 3)) {
                return true;
            }
        }
    }
    false
}
