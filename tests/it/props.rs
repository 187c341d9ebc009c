//! Property tests (proptest): task-spec parsing and validation never panic
//! and name the offending field; kinematic invariants; clearance symmetric
//! in translation and exact for capsule-capsule; the time law periodic and
//! C2. Also the replay of the committed fuzz corpora (`fuzz/corpus/plan`,
//! `fuzz/corpus/shapes`, `fuzz/corpus/documents`).
//!
//! Seeds are fixed (set `PROPTEST_RNG_SEED` / `PROPTEST_CASES` to explore);
//! the whole suite takes a few seconds in release.

use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use serde_json::Value;

use nullpath::geometry::{Obstacle, ObstacleId, ObstacleShape, World};
use nullpath::math::{rot_from_rpy, Jac3, Vec3};
use nullpath::robot::{self, Robot};
use nullpath::task::{self, SpecError, Task, TaskSpec};
use nullpath::trajectory::QuinticPeriodic;

#[path = "../../fuzz/common/documents.rs"]
mod fuzz_documents;
#[path = "../../fuzz/common/plan.rs"]
mod fuzz_plan;
#[path = "../../fuzz/common/shapes.rs"]
mod fuzz_shapes;

/// `cases` cases from a fixed seed, unless the environment asks otherwise;
/// no regression files are written.
fn config(cases: u32) -> Config {
    let base = Config::default();
    let env = |name: &str| std::env::var_os(name).is_some();
    Config {
        cases: if env("PROPTEST_CASES") {
            base.cases
        } else {
            cases
        },
        rng_seed: if env("PROPTEST_RNG_SEED") {
            base.rng_seed
        } else {
            RngSeed::Fixed(0x6e75_6c6c)
        },
        failure_persistence: None,
        ..base
    }
}

fn study_json() -> Value {
    serde_json::from_str(task::scenario("study").unwrap()).unwrap()
}

// --- task specs ----------------------------------------------------------------

/// A JSON value of any type, biased towards the edge cases of numbers and
/// the spec's own words.
fn junk() -> impl Strategy<Value = Value> {
    let word = prop::sample::select(vec![
        "xarm7",
        "line",
        "polyline",
        "cylinder",
        "sphere",
        "capsule",
        "box",
        "analytic",
        "numeric",
        "nullspace_gradient",
        "link4",
        "",
        "\u{0}\u{feff}",
    ]);
    let special = prop::sample::select(vec![
        0.0,
        -0.0,
        -1.0,
        1.0,
        0.1,
        1e-6,
        1e-300,
        5e-324,
        1e9,
        1e12,
        1e300,
        f64::MAX,
        -f64::MAX,
        u64::MAX as f64,
    ]);
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::from),
        any::<i64>().prop_map(Value::from),
        special.prop_map(Value::from),
        (-10.0..10.0f64).prop_map(Value::from),
        word.prop_map(Value::from),
        "[a-z_]{0,12}".prop_map(Value::from),
    ];
    leaf.prop_recursive(2, 12, 4, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..4).prop_map(Value::from),
            prop::collection::vec(("[a-z_]{1,8}", inner), 0..3)
                .prop_map(|kv| Value::Object(kv.into_iter().collect())),
        ]
    })
}

/// One edit of a JSON document, at the `at`-th node (pre-order).
#[derive(Clone, Debug)]
enum Edit {
    Replace(usize, Value),
    Delete(usize),
    InsertKey(usize, String, Value),
    Push(usize, Value),
    Scale(usize, f64),
    Stringify(usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    let at = any::<usize>();
    prop_oneof![
        3 => (at, junk()).prop_map(|(i, v)| Edit::Replace(i, v)),
        2 => at.prop_map(Edit::Delete),
        1 => (at, "[a-z_]{1,10}", junk()).prop_map(|(i, k, v)| Edit::InsertKey(i, k, v)),
        1 => (at, junk()).prop_map(|(i, v)| Edit::Push(i, v)),
        3 => (at, prop::sample::select(vec![0.0, -1.0, 1e-9, 1e6, 1e300, 2.0])).prop_map(|(i, f)| Edit::Scale(i, f)),
        1 => at.prop_map(Edit::Stringify),
    ]
}

/// JSON pointers of every node below the root, pre-order.
fn pointers(v: &Value, here: String, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            for (k, c) in m {
                let p = format!("{here}/{}", k.replace('~', "~0").replace('/', "~1"));
                out.push(p.clone());
                pointers(c, p, out);
            }
        }
        Value::Array(a) => {
            for (i, c) in a.iter().enumerate() {
                let p = format!("{here}/{i}");
                out.push(p.clone());
                pointers(c, p, out);
            }
        }
        _ => {}
    }
}

fn apply(doc: &mut Value, e: &Edit) {
    let mut all = Vec::new();
    pointers(doc, String::new(), &mut all);
    if all.is_empty() {
        return;
    }
    let idx = match e {
        Edit::Replace(i, _)
        | Edit::Delete(i)
        | Edit::InsertKey(i, ..)
        | Edit::Push(i, _)
        | Edit::Scale(i, _)
        | Edit::Stringify(i) => *i % all.len(),
    };
    let ptr = &all[idx];
    let (parent, key) = ptr.rsplit_once('/').unwrap();
    match e {
        Edit::Replace(_, v) => *doc.pointer_mut(ptr).unwrap() = v.clone(),
        Edit::Delete(_) => match doc.pointer_mut(parent).unwrap() {
            Value::Object(m) => {
                m.remove(&key.replace("~1", "/").replace("~0", "~"));
            }
            Value::Array(a) => {
                a.remove(key.parse::<usize>().unwrap());
            }
            _ => unreachable!(),
        },
        Edit::InsertKey(_, k, v) => {
            let node = doc.pointer_mut(ptr).unwrap();
            let target = if node.is_object() {
                node
            } else {
                doc.pointer_mut(parent).unwrap()
            };
            if let Value::Object(m) = target {
                m.insert(k.clone(), v.clone());
            }
        }
        Edit::Push(_, v) => {
            if let Value::Array(a) = doc.pointer_mut(ptr).unwrap() {
                a.push(v.clone());
            }
        }
        Edit::Scale(_, f) => {
            let node = doc.pointer_mut(ptr).unwrap();
            if let Some(x) = node.as_f64() {
                *node = Value::from(x * f);
            }
        }
        Edit::Stringify(_) => {
            let node = doc.pointer_mut(ptr).unwrap();
            *node = Value::from(node.to_string());
        }
    }
}

/// Every rejection of valid JSON names a field (or, at the top level, the
/// message names it); validation errors always name one.
fn check_rejection(text: &str) -> Result<(), TestCaseError> {
    let limits = fuzz_plan::limits();
    let is_json = serde_json::from_str::<Value>(text).is_ok();
    let named = |e: &SpecError| !e.field.is_empty() || fuzz_plan::names_a_field(&e.message);
    match TaskSpec::from_json(text) {
        Err(e) if e.is_syntax() => prop_assert!(!is_json, "valid JSON called malformed: {e}"),
        Err(e) => prop_assert!(!is_json || named(&e), "no field named: {e:?}"),
        Ok(spec) => {
            if let Err(e) = Task::from_spec(&spec, &limits) {
                prop_assert!(!e.is_syntax() && !e.field.is_empty(), "{e:?}");
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(512))]

    #[test]
    fn mutated_study_specs_never_panic_and_name_the_field(edits in prop::collection::vec(edit(), 1..4)) {
        let mut doc = study_json();
        for e in &edits {
            apply(&mut doc, e);
        }
        check_rejection(&doc.to_string())?;
    }

    #[test]
    fn mutated_spec_text_never_panics(
        cut in any::<prop::sample::Index>(),
        insert in prop::sample::select(vec!["", "{", "}", "[", "]", ",", ":", "\"", "1e999", "-", "\\u0000", "\u{feff}", "null", " "]),
        drop in 0usize..4,
    ) {
        let text = study_json().to_string();
        let at = cut.index(text.len());
        let end = (at + drop).min(text.len());
        prop_assume!(text.is_char_boundary(at) && text.is_char_boundary(end));
        let mutated = format!("{}{insert}{}", &text[..at], &text[end..]);
        check_rejection(&mutated)?;
    }

    #[test]
    fn arbitrary_text_never_panics(text in any::<String>()) {
        check_rejection(&text)?;
        prop_assert!(fuzz_plan::plan(text.as_bytes()) != fuzz_plan::Outcome::Planned);
    }
}

#[test]
fn top_level_rejections_name_the_field_in_the_message() {
    let mut v = study_json();
    v.as_object_mut().unwrap().remove("timing");
    let e = TaskSpec::from_json(&v.to_string()).unwrap_err();
    assert!(
        e.field == "timing" && e.message.contains("missing field `timing`"),
        "{e:?}"
    );
    let e = TaskSpec::from_json("3").unwrap_err();
    assert!(
        !e.is_syntax() && fuzz_plan::names_a_field(&e.message),
        "{e:?}"
    );
    let e = TaskSpec::from_json(r#"{"robot": "xarm7", "robot": "xarm7"}"#).unwrap_err();
    assert!(
        !e.is_syntax() && fuzz_plan::names_a_field(&e.message),
        "{e:?}"
    );
    // A wrong type for an enum is valid JSON: 422 naming the field, not 400.
    let mut v = study_json();
    v["control"]["gradient"] = serde_json::json!([]);
    let e = TaskSpec::from_json(&v.to_string()).unwrap_err();
    assert!(!e.is_syntax() && e.field == "control.gradient", "{e:?}");
}

// --- kinematics ------------------------------------------------------------------

fn xarm7() -> Robot {
    robot::embedded("xarm7").unwrap()
}

fn any_q() -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(-7.0..7.0f64, 7)
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn frame_rotations_are_orthonormal_with_det_1(q in any_q()) {
        let poses = xarm7().forward_kinematics(&q).unwrap();
        for (i, pose) in poses.iter().enumerate() {
            let r: Matrix3<f64> = *pose.rotation.matrix();
            let off = (r.transpose() * r - Matrix3::identity()).abs().max();
            prop_assert!(off < 1e-13, "frame {i}: |R^T R - I| = {off:e}");
            prop_assert!((r.determinant() - 1.0).abs() < 1e-13, "frame {i}: det {}", r.determinant());
        }
    }

    #[test]
    fn point_jacobians_equal_central_differences(
        q in any_q(),
        frame in 1usize..=7,
        p_frame in prop::array::uniform3(-0.3..0.3f64),
    ) {
        let robot = xarm7();
        let p_frame = Vec3::from(p_frame);
        let point = |q: &[f64], frame: usize| {
            let poses = robot.forward_kinematics(q).unwrap();
            if frame == 0 { robot.ee_position(&poses) } else { (poses[frame] * nalgebra::Point3::from(p_frame)).coords }
        };
        let h = 1e-6;
        for (frame, which) in [(frame, "point"), (0, "ee")] {
            let poses = robot.forward_kinematics(&q).unwrap();
            let mut jac = Jac3::zeros(7);
            if frame == 0 {
                robot.ee_jacobian_into(&poses, &mut jac);
            } else {
                robot.point_jacobian_into(&poses, frame, &point(&q, frame), &mut jac);
            }
            for j in 0..7 {
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[j] += h;
                qm[j] -= h;
                let fd = (point(&qp, frame) - point(&qm, frame)) / (2.0 * h);
                let diff = (jac.column(j) - fd).abs().max();
                prop_assert!(diff < 1e-8, "{which} jacobian on frame {frame}, column {j}: {diff:e}");
            }
        }
    }
}

// --- clearance -------------------------------------------------------------------

fn v3(range: f64) -> impl Strategy<Value = Vec3> {
    prop::array::uniform3(-range..range).prop_map(Vec3::from)
}

fn obstacle_shape() -> impl Strategy<Value = ObstacleShape> {
    let size = 0.01..0.4f64;
    prop_oneof![
        (v3(0.5), v3(1.0), size.clone(), size.clone()).prop_filter_map(
            "zero axis",
            |(c, a, r, h)| {
                (a.norm() > 0.1).then_some(ObstacleShape::Cylinder {
                    center: c,
                    axis: a,
                    radius: r,
                    height: h,
                })
            }
        ),
        (v3(0.5), size.clone())
            .prop_map(|(center, radius)| ObstacleShape::Sphere { center, radius }),
        (v3(0.5), v3(0.5), size.clone()).prop_map(|(from, to, radius)| ObstacleShape::Capsule {
            from,
            to,
            radius
        }),
        (v3(0.5), prop::array::uniform3(size), v3(3.2)).prop_map(|(center, h, rpy)| {
            ObstacleShape::Box {
                center,
                half_extents: Vec3::from(h),
                rotation: rot_from_rpy(rpy.x, rpy.y, rpy.z),
            }
        }),
    ]
}

fn translated(shape: &ObstacleShape, t: &Vec3) -> ObstacleShape {
    let mut s = shape.clone();
    match &mut s {
        ObstacleShape::Cylinder { center, .. }
        | ObstacleShape::Sphere { center, .. }
        | ObstacleShape::Box { center, .. } => *center += t,
        ObstacleShape::Capsule { from, to, .. } => {
            *from += t;
            *to += t;
        }
        ObstacleShape::Mesh { translation, .. } => *translation += t,
        _ => unreachable!("the strategies draw primitives and meshes"),
    }
    s
}

fn world(shape: ObstacleShape) -> World {
    World::new(&[Obstacle {
        name: "o".into(),
        shape,
    }])
    .unwrap()
}

/// Squared distance between the segments a-b and c-d by a different route
/// than the library's: the minimum of the convex quadratic
/// |a + s u - c - t v|^2 on [0, 1]^2 is at its interior critical point or on
/// one of the four edges, where it is a clamped 1-D minimum.
fn segment_distance_sq(a: &Vec3, b: &Vec3, c: &Vec3, d: &Vec3) -> f64 {
    let point_segment = |p: &Vec3, a: &Vec3, b: &Vec3| {
        let u = b - a;
        let s = if u.norm_squared() > 0.0 {
            ((p - a).dot(&u) / u.norm_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (a + u * s - p).norm_squared()
    };
    let mut best = [
        point_segment(a, c, d),
        point_segment(b, c, d),
        point_segment(c, a, b),
        point_segment(d, a, b),
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min);
    let (u, v, w) = (b - a, d - c, a - c);
    let (uu, uv, vv, uw, vw) = (u.dot(&u), u.dot(&v), v.dot(&v), u.dot(&w), v.dot(&w));
    let det = uu * vv - uv * uv;
    if det > 1e-12 * uu * vv {
        let s = (uv * vw - vv * uw) / det;
        let t = (uu * vw - uv * uw) / det;
        if (0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t) {
            best = best.min((w + u * s - v * t).norm_squared());
        }
    }
    best
}

proptest! {
    #![proptest_config(config(512))]

    #[test]
    fn clearance_is_invariant_under_translation(
        shape in obstacle_shape(),
        a in v3(0.8),
        b in v3(0.8),
        radius in 0.0..0.1f64,
        t in v3(2.0),
    ) {
        let (w0, w1) = (world(shape.clone()), world(translated(&shape, &t)));
        let p0 = w0.proximity(&a, &b, radius, ObstacleId(0));
        let p1 = w1.proximity(&(a + t), &(b + t), radius, ObstacleId(0));
        if p0.distance > 0.0 {
            // Exact routines: the same to rounding, witnesses moved by t.
            prop_assert!((p0.distance - p1.distance).abs() < 1e-12, "{} vs {}", p0.distance, p1.distance);
            prop_assert!((p1.point_on_link - t - p0.point_on_link).norm() < 1e-9);
            prop_assert!((p1.point_on_obstacle - t - p0.point_on_obstacle).norm() < 1e-9);
            prop_assert!((p1.normal - p0.normal).norm() < 1e-9);
        } else {
            // Penetration (EPA where the axis enters the core): same sign, close depth.
            prop_assert!(p1.distance <= 1e-12, "{} vs {}", p0.distance, p1.distance);
            prop_assert!((p0.distance - p1.distance).abs() < 1e-6, "{} vs {}", p0.distance, p1.distance);
        }
        prop_assert!((p0.normal.norm() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn capsule_capsule_clearance_matches_the_closed_form(
        a in v3(0.8), b in v3(0.8), c in v3(0.8), d in v3(0.8),
        r_link in 0.0..0.1f64, r_obstacle in 0.001..0.2f64,
    ) {
        let core = segment_distance_sq(&a, &b, &c, &d).sqrt();
        prop_assume!(core > 1e-6);
        let w = world(ObstacleShape::Capsule { from: c, to: d, radius: r_obstacle });
        let p = w.proximity(&a, &b, r_link, ObstacleId(0));
        let expected = core - r_link - r_obstacle;
        prop_assert!((p.distance - expected).abs() < 1e-13, "{} vs {expected}", p.distance);
        // Witnesses: on both surfaces, joined along the normal.
        let on_axis = |p: &Vec3, a: &Vec3, b: &Vec3| segment_distance_sq(p, p, a, b).sqrt();
        prop_assert!((on_axis(&p.point_on_link, &a, &b) - r_link).abs() < 1e-12);
        prop_assert!((on_axis(&p.point_on_obstacle, &c, &d) - r_obstacle).abs() < 1e-12);
        let gap: Vector3<f64> = p.point_on_link - p.point_on_obstacle;
        prop_assert!((gap - p.normal * p.distance).norm() < 1e-12);
    }
}

// --- time law --------------------------------------------------------------------

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn time_law_has_period_2t(half_period in 0.05..100.0f64, t in -1e3..1e3f64) {
        let law = QuinticPeriodic::new(half_period).unwrap();
        let (s0, v0, a0) = law.eval(t);
        let (s1, v1, a1) = law.eval(t + 2.0 * half_period);
        let big_t = half_period;
        prop_assert!((0.0..=1.0).contains(&s0));
        prop_assert!((s0 - s1).abs() < 1e-9, "s {s0} vs {s1}");
        prop_assert!((v0 - v1).abs() < 1e-9 / big_t, "s' {v0} vs {v1}");
        prop_assert!((a0 - a1).abs() < 1e-9 / (big_t * big_t), "s'' {a0} vs {a1}");
    }

    #[test]
    fn time_law_is_c2_across_turns(
        half_period in 0.05..100.0f64,
        turn in -20i32..20,
        offset in -1.0..1.0f64,
        h_rel in 1e-9..1e-3f64,
    ) {
        // t near the turn k T (or anywhere when |offset| is large).
        let big_t = half_period;
        let law = QuinticPeriodic::new(big_t).unwrap();
        let t = turn as f64 * big_t + offset * offset.abs() * big_t;
        let h = h_rel * big_t;
        let (s0, v0, a0) = law.eval(t);
        let (s1, v1, a1) = law.eval(t + h);
        // Lipschitz bounds from the largest |s'|, |s''|, |s'''| of the quintic
        // (15/8 T^-1, 10/sqrt(3) T^-2, 60 T^-3), plus rounding of t.
        let round = 1e-12 * (1.0 + t.abs() / big_t);
        prop_assert!((s1 - s0).abs() <= 15.0 / 8.0 * h / big_t * (1.0 + 1e-9) + round);
        prop_assert!((v1 - v0).abs() <= (10.0 / 3f64.sqrt() * h / big_t + round) / big_t);
        prop_assert!((a1 - a0).abs() <= (60.0 * h / big_t + round) / (big_t * big_t), "s'' jumps {a0} -> {a1}");
    }
}

// --- fuzz corpus ------------------------------------------------------------------

#[test]
fn fuzz_corpus_replays_without_panic() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/plan");
    let mut outcomes = std::collections::BTreeMap::new();
    for entry in std::fs::read_dir(&dir).expect("fuzz/corpus/plan exists") {
        let path = entry.unwrap().path();
        let data = std::fs::read(&path).unwrap();
        let outcome = std::panic::catch_unwind(|| fuzz_plan::plan(&data))
            .unwrap_or_else(|_| panic!("{} panicked", path.display()));
        *outcomes.entry(outcome).or_insert(0) += 1;
    }
    println!("fuzz corpus: {outcomes:?}");
    let planned = outcomes
        .get(&fuzz_plan::Outcome::Planned)
        .copied()
        .unwrap_or(0);
    assert!(planned >= 5, "the seeds plan: {outcomes:?}");
    // The study seed itself plans.
    let seed = std::fs::read(dir.join("seed-study-1s.json")).unwrap();
    assert_eq!(fuzz_plan::plan(&seed), fuzz_plan::Outcome::Planned);
}

/// The committed mesh and cloud seeds (`fuzz/corpus/shapes`): valid ones
/// are queried against the brute force, bad ones refused naming the field.
#[test]
fn fuzz_shapes_corpus_replays_without_panic() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/shapes");
    let mut outcomes = std::collections::BTreeMap::new();
    for entry in std::fs::read_dir(&dir).expect("fuzz/corpus/shapes exists") {
        let path = entry.unwrap().path();
        let data = std::fs::read(&path).unwrap();
        let outcome = std::panic::catch_unwind(|| fuzz_shapes::shapes(&data))
            .unwrap_or_else(|_| panic!("{} panicked", path.display()));
        *outcomes.entry(outcome).or_insert(0) += 1;
    }
    println!("fuzz shapes corpus: {outcomes:?}");
    let count = |o| outcomes.get(&o).copied().unwrap_or(0);
    assert!(count(fuzz_shapes::Outcome::Queried) >= 5, "{outcomes:?}");
    assert!(count(fuzz_shapes::Outcome::Refused) >= 8, "{outcomes:?}");
    let seed = std::fs::read(dir.join("seed-box-mesh.bin")).unwrap();
    assert_eq!(fuzz_shapes::shapes(&seed), fuzz_shapes::Outcome::Queried);
}

#[test]
fn the_non_finite_scan_ignores_names() {
    assert!(fuzz_plan::has_non_finite("A { x: NaN }"));
    assert!(fuzz_plan::has_non_finite("[1.0, -inf]"));
    assert!(fuzz_plan::has_non_finite("Some(inf)"));
    assert!(!fuzz_plan::has_non_finite(
        r#"A { name: "NaN inf", info: 1.0, x_inf: 2.0 }"#
    ));
    assert!(!fuzz_plan::has_non_finite(
        r#"A { name: "a\" NaN", infinite: false }"#
    ));
}

// --- the whole numeric domain ---------------------------------------------------

/// A size drawn log-uniformly over the whole accepted range [1e-9, 1e6] m.
fn domain_size() -> impl Strategy<Value = f64> {
    (-9.0..6.0f64).prop_map(|e| 10f64.powf(e))
}

/// A position near the arm (within a few sizes of it) or anywhere in the
/// domain (+-1e6 m).
fn domain_point(size: f64) -> impl Strategy<Value = Vec3> {
    let near = (-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64)
        .prop_map(move |(x, y, z)| Vec3::new(0.4 + x * size, y * size, 0.4 + z * size));
    let anywhere =
        (-1e6..1e6f64, -1e6..1e6f64, -1e6..1e6f64).prop_map(|(x, y, z)| Vec3::new(x, y, z));
    prop_oneof![3 => near, 1 => anywhere].prop_map(|v: Vec3| v.map(|c| c.clamp(-1e6, 1e6)))
}

fn domain_obstacle() -> impl Strategy<Value = ObstacleShape> {
    (
        domain_size(),
        domain_size(),
        domain_size(),
        0..4usize,
        v3(1.0),
        v3(3.0),
    )
        .prop_flat_map(|(a, b, c, kind, axis, rpy)| {
            (domain_point(a.max(b)), domain_point(a.max(b))).prop_map(move |(p, p2)| {
                let axis = if axis.norm() > 1e-3 { axis } else { Vec3::z() };
                match kind {
                    0 => ObstacleShape::Cylinder {
                        center: p,
                        axis,
                        radius: a,
                        height: b,
                    },
                    1 => ObstacleShape::Sphere {
                        center: p,
                        radius: a,
                    },
                    2 => ObstacleShape::Capsule {
                        from: p,
                        to: p2,
                        radius: a,
                    },
                    _ => ObstacleShape::Box {
                        center: p,
                        half_extents: Vec3::new(a, b, c),
                        rotation: rot_from_rpy(rpy.x, rpy.y, rpy.z),
                    },
                }
            })
        })
}

proptest! {
    #![proptest_config(config(400))]

    /// Over the whole accepted domain the exact routines give finite
    /// answers (no panic, no NaN, a unit normal), their lower bounds hold,
    /// and the closest pair is the minimum of all pairs.
    #[test]
    fn clearance_is_finite_and_the_minimum_over_the_whole_domain(
        shapes in prop::collection::vec(domain_obstacle(), 1..8),
        q in any_q(),
    ) {
        let obstacles: Vec<Obstacle> = shapes
            .into_iter()
            .enumerate()
            .map(|(i, shape)| Obstacle { name: format!("o{i}"), shape })
            .collect();
        let world = World::new(&obstacles).unwrap();
        let robot = xarm7();
        let poses = robot.forward_kinematics(&q).unwrap();
        let mut segments = Vec::new();
        let mut radii = Vec::new();
        for c in &robot.capsules {
            let p = &poses[c.frame];
            segments.push(((p * nalgebra::Point3::from(c.a_frame)).coords, (p * nalgebra::Point3::from(c.b_frame)).coords));
            radii.push(c.radius);
        }
        let mut brute = f64::INFINITY;
        for ((a, b), r) in segments.iter().zip(&radii) {
            for o in 0..world.len() {
                let p = world.proximity(a, b, *r, ObstacleId(o));
                prop_assert!(p.distance.is_finite(), "{p:?}");
                prop_assert!(p.point_on_link.iter().chain(&p.point_on_obstacle).all(|v| v.is_finite()), "{p:?}");
                prop_assert!((p.normal.norm() - 1.0).abs() < 1e-6, "{p:?}");
                let lb = world.lower_bound(a, b, *r, ObstacleId(o));
                prop_assert!(lb <= p.distance, "lower bound {lb} above {}", p.distance);
                brute = brute.min(p.distance);
            }
        }
        let got = world.closest_pair(&segments, &radii, None).unwrap();
        prop_assert_eq!(got.proximity.distance, brute);
    }
}

/// A short study run with `extra` obstacles added, its report without the
/// timing figures.
fn run_with_obstacles(obstacles: &[Value], mode: &str) -> Option<(Value, Value)> {
    let mut v = study_json();
    v["timing"]["duration"] = serde_json::json!(0.3);
    v["control"]["mode"] = serde_json::json!(mode);
    v["obstacles"] = Value::Array(obstacles.to_vec());
    let task = Task::from_spec(
        &TaskSpec::from_json(&v.to_string()).unwrap(),
        &Default::default(),
    )
    .unwrap();
    let out = nullpath::sim::run(&task).ok()?;
    let mut report = serde_json::to_value(&out.report).unwrap();
    report["timing"] = Value::Null;
    Some((serde_json::to_value(&out.samples).unwrap(), report))
}

proptest! {
    #![proptest_config(config(24))]

    /// Permuting the obstacles leaves the run unchanged in every mode:
    /// samples and report (ties are broken, and pairs summed, in an order of
    /// the obstacles' content, not of their place in the list).
    #[test]
    fn permuting_obstacles_leaves_the_run_unchanged(
        extra in prop::collection::vec((0.2..0.6f64, -0.5..0.5f64, 0.0..0.8f64, 0.02..0.08f64), 0..5),
        perm in any::<u64>(),
        mode in prop::sample::select(vec!["nullspace_gradient", "nullspace_smooth", "qp"]),
    ) {
        let mut obstacles: Vec<Value> = study_json()["obstacles"].as_array().unwrap().clone();
        for (i, (x, y, z, r)) in extra.iter().enumerate() {
            // Mirror images of each other where possible: exact ties.
            obstacles.push(serde_json::json!({"name": format!("s{i}"), "shape": "sphere", "center": [x + 0.3, *y, *z], "radius": r}));
            obstacles.push(serde_json::json!({"name": format!("t{i}"), "shape": "sphere", "center": [x + 0.3, -*y, *z], "radius": r}));
        }
        // A random placement can put the start inside an obstacle.
        let reference = run_with_obstacles(&obstacles, mode);
        prop_assume!(reference.is_some());
        let reference = reference.unwrap();
        let mut shuffled = obstacles.clone();
        let mut state = perm | 1;
        for i in (1..shuffled.len()).rev() {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            shuffled.swap(i, (state % (i as u64 + 1)) as usize);
        }
        let permuted = run_with_obstacles(&shuffled, mode).unwrap();
        prop_assert_eq!(&reference.1, &permuted.1);
        prop_assert!(reference.0 == permuted.0, "samples differ");
    }
}

/// The committed document seeds (`fuzz/corpus/documents`): the real URDF,
/// SRDF, scene and request are read, the deep ones refused for their depth.
#[test]
fn fuzz_documents_corpus_replays_without_panic() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/documents");
    let mut outcomes = std::collections::BTreeMap::new();
    for entry in std::fs::read_dir(&dir).expect("fuzz/corpus/documents exists") {
        let path = entry.unwrap().path();
        let data = std::fs::read(&path).unwrap();
        let outcome = std::panic::catch_unwind(|| fuzz_documents::documents(&data))
            .unwrap_or_else(|_| panic!("{} panicked", path.display()));
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if name.starts_with("seed-deep-") {
            assert_eq!(outcome, fuzz_documents::Outcome::TooDeep, "{name}");
        } else if name.starts_with("seed-") {
            assert_eq!(outcome, fuzz_documents::Outcome::Read, "{name}");
        }
        *outcomes.entry(outcome).or_insert(0) += 1;
    }
    println!("documents corpus: {outcomes:?}");
}
