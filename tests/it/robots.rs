//! Any arm from its URDF: the built-in Panda through the service (plan on
//! a MotionBenchMaker scene, self-collision in the clearance), gradcheck
//! over self pairs.

use axum::http::{Method, StatusCode};
use serde_json::{json, Value};

use nullpath::service::{AppState, ServiceConfig};

use super::common;
use nullpath::sim::{self, GradcheckOptions};
use nullpath::task::{self, Limits, Task, TaskSpec};

async fn call(method: Method, uri: &str, body: Option<&Value>) -> (StatusCode, Value) {
    common::call(common::state(), method, uri, body).await
}

fn panda_scene() -> Value {
    serde_json::from_str(task::scenario("panda_table_pick").unwrap()).unwrap()
}

#[tokio::test]
async fn panda_plan_on_an_mbm_scene_runs_with_self_collision() {
    let mut spec = panda_scene();
    spec["timing"]["duration"] = json!(1.0);
    let (s, v) = call(Method::POST, "/v1/plan", Some(&spec)).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let report = &v["report"];
    assert_eq!(report["clearance"]["collision"], false, "{report}");
    let min = report["clearance"]["min_m"].as_f64().unwrap();
    assert!(min > 0.0, "{min}");
    // The closest pair of the run is a link-link pair (link5 vs link7 near
    // the ready pose): self-collision is on.
    let pair = &report["clearance"]["min_pair"];
    assert_eq!(pair["self_collision"], true, "{pair}");
    let samples = v["samples"].as_array().unwrap();
    assert!(samples
        .iter()
        .all(|s| s["clearance"].as_f64().unwrap() > 0.0));
}

#[tokio::test]
async fn a_folded_panda_reports_a_negative_link_link_clearance() {
    let folded =
        json!({"robot": "panda", "q": [0.0, 0.3, 0.0, -3.0, 0.0, 0.2, 0.0], "obstacles": []});
    let (s, v) = call(Method::POST, "/v1/clearance", Some(&folded)).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let min = v["min_m"].as_f64().unwrap();
    assert!(min < 0.0, "{v}");
    assert_eq!(v["closest"]["self_collision"], true, "{v}");
    let worst = v["pairs"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["self_collision"] == true)
        .map(|p| p["distance_m"].as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(worst, min);
    println!(
        "folded Panda: {} - {} at {:.1} mm",
        v["closest"]["link"],
        v["closest"]["obstacle"],
        min * 1e3
    );
}

#[test]
fn gradcheck_covers_self_pairs_on_the_panda() {
    let spec = TaskSpec::from_json(task::scenario("panda_table_pick").unwrap()).unwrap();
    let task = Task::from_spec(&spec, &Limits::default()).unwrap();
    let link_names: Vec<&str> = task.robot.links.iter().map(|l| l.name.as_str()).collect();
    let report = sim::gradcheck(&task.robot, &task.world, &GradcheckOptions::default());
    let self_checked = report
        .checked
        .iter()
        .filter(|c| link_names.contains(&c.obstacle.as_str()))
        .count();
    println!(
        "Panda gradcheck: {} checked, {self_checked} at a link-link pair, max rel diff {:.2e}",
        report.checked.len(),
        report.max_rel_diff
    );
    assert_eq!(report.checked.len(), 100);
    assert!(self_checked >= 10, "{self_checked}");
    assert!(report.max_rel_diff < 1e-6, "{}", report.max_rel_diff);
}

#[test]
fn study_keeps_link_obstacle_pairs_only() {
    let spec = TaskSpec::from_json(task::scenario("study").unwrap()).unwrap();
    assert!(!spec.self_collision);
    let task = Task::from_spec(&spec, &Limits::default()).unwrap();
    assert!(task.robot.self_pairs.is_empty());
    let narrow = TaskSpec::from_json(task::scenario("narrow_gap").unwrap()).unwrap();
    let task = Task::from_spec(&narrow, &Limits::default()).unwrap();
    assert!(!task.robot.self_pairs.is_empty());
}

fn panda_registration() -> Value {
    use base64::Engine;
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/robots/panda");
    let mut meshes = serde_json::Map::new();
    for entry in std::fs::read_dir(format!("{dir}/meshes/collision")).unwrap() {
        let path = entry.unwrap().path();
        let name = format!(
            "meshes/collision/{}",
            path.file_name().unwrap().to_str().unwrap()
        );
        let b64 = base64::engine::general_purpose::STANDARD.encode(std::fs::read(&path).unwrap());
        meshes.insert(name, json!(b64));
    }
    json!({
        "urdf": std::fs::read_to_string(format!("{dir}/panda.urdf")).unwrap(),
        "srdf": std::fs::read_to_string(format!("{dir}/panda.srdf")).unwrap(),
        "base_link": "panda_link0",
        "tip_link": "panda_link8",
        "meshes": meshes,
    })
}

async fn call_with(
    state: &AppState,
    method: Method,
    uri: &str,
    body: Option<&Value>,
) -> (StatusCode, Value) {
    common::call(state.clone(), method, uri, body).await
}

#[tokio::test]
async fn a_registered_robot_is_usable_everywhere_by_its_id() {
    let state = AppState::new(ServiceConfig {
        body_limit: 8 << 20,
        ..Default::default()
    });
    let body = panda_registration();
    let (s, v) = call_with(&state, Method::POST, "/v1/robots", Some(&body)).await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    let id = v["id"].as_str().unwrap().to_string();
    assert_eq!(v["dof"], 7);
    assert_eq!(v["disabled_pairs"].as_array().unwrap().len(), 34);
    assert_eq!(v["fits"].as_array().unwrap().len(), 11);
    assert!(v["links"]
        .as_array()
        .unwrap()
        .iter()
        .any(|l| l["name"] == "panda_hand" && !l["capsules"].as_array().unwrap().is_empty()));
    // Same content, same id.
    let (s, again) = call_with(&state, Method::POST, "/v1/robots", Some(&body)).await;
    assert_eq!(s, StatusCode::CREATED);
    assert_eq!(again["id"], id.as_str());
    let (_, list) = call_with(&state, Method::GET, "/v1/robots", None).await;
    let ids: Vec<&str> = list["robots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["id"].as_str().unwrap())
        .collect();
    assert_eq!(ids, vec!["xarm7", "panda", id.as_str()]);
    let (s, _) = call_with(&state, Method::GET, &format!("/v1/robots/{id}"), None).await;
    assert_eq!(s, StatusCode::OK);
    // Kinematics by id equals the built-in's; every link frame and 6 x 7.
    let q = json!([0.1, -0.5, 0.2, -2.0, 0.3, 1.4, 0.6]);
    let (s, by_id) = call_with(
        &state,
        Method::POST,
        "/v1/kinematics",
        Some(&json!({"robot": id, "q": q})),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{by_id}");
    let (_, builtin) = call_with(
        &state,
        Method::POST,
        "/v1/kinematics",
        Some(&json!({"robot": "panda", "q": q})),
    )
    .await;
    assert_eq!(by_id["jacobian6"], builtin["jacobian6"]);
    assert_eq!(by_id["jacobian6"].as_array().unwrap().len(), 6);
    assert_eq!(by_id["links"].as_array().unwrap().len(), 13);
    // Plan and clearance by id.
    let mut plan = panda_scene();
    plan["robot"] = json!(id);
    plan["timing"]["duration"] = json!(0.2);
    let (s, v) = call_with(&state, Method::POST, "/v1/plan", Some(&plan)).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (s, v) = call_with(
        &state,
        Method::POST,
        "/v1/clearance",
        Some(&json!({"robot": id, "q": q, "obstacles": []})),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    // Delete: gone everywhere; built-ins stay.
    let (s, _) = call_with(&state, Method::DELETE, &format!("/v1/robots/{id}"), None).await;
    assert_eq!(s, StatusCode::NO_CONTENT);
    let (s, v) = call_with(
        &state,
        Method::POST,
        "/v1/kinematics",
        Some(&json!({"robot": id, "q": q})),
    )
    .await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    assert_eq!(v["error"]["code"], "unknown_robot");
    let (s, _) = call_with(&state, Method::DELETE, &format!("/v1/robots/{id}"), None).await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    let (s, _) = call_with(&state, Method::DELETE, "/v1/robots/panda", None).await;
    assert_eq!(s, StatusCode::CONFLICT);
}

const TWO_LINKS: &str = r#"<robot name="r"><link name="a"/><link name="b">
  <collision><geometry><mesh filename="m.stl"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.3"/>
  <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint></robot>"#;

#[tokio::test]
async fn bad_robots_are_4xx_naming_the_field_or_file() {
    use base64::Engine;
    // A closed tetrahedron (a solid), and a single triangle (no volume).
    let facet = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        format!(
            "facet normal 0 0 0\nouter loop\nvertex {} {} {}\nvertex {} {} {}\nvertex {} {} {}\nendloop\nendfacet\n",
            a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]
        )
    };
    let (o, x, y, z) = (
        [0.0, 0.0, 0.0],
        [0.1, 0.0, 0.0],
        [0.0, 0.1, 0.0],
        [0.0, 0.0, 0.1],
    );
    let tetra = format!(
        "solid t\n{}{}{}{}endsolid t\n",
        facet(o, y, x),
        facet(o, x, z),
        facet(o, z, y),
        facet(x, y, z)
    );
    let stl = base64::engine::general_purpose::STANDARD.encode(tetra);
    let flat = base64::engine::general_purpose::STANDARD
        .encode(format!("solid f\n{}endsolid f\n", facet(o, x, y)));
    let junk = base64::engine::general_purpose::STANDARD.encode(b"this is not a mesh");
    let good =
        json!({"urdf": TWO_LINKS, "base_link": "a", "tip_link": "b", "meshes": {"m.stl": stl}});
    let (s, v) = call(Method::POST, "/v1/robots", Some(&good)).await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    let with = |f: &dyn Fn(&mut Value)| {
        let mut v = good.clone();
        f(&mut v);
        v
    };
    let cases: Vec<(Value, &str, &str)> = vec![
        (
            with(&|v| {
                v["urdf"] = json!(TWO_LINKS.replace("</robot>", r#"<joint name="k" type="fixed"><parent link="b"/><child link="a"/></joint></robot>"#))
            }),
            "urdf",
            "loop",
        ),
        (
            with(&|v| {
                v["urdf"] = json!(TWO_LINKS.replace("</robot>", r#"<link name="c"/></robot>"#))
            }),
            "urdf",
            "more than one root",
        ),
        (with(&|v| v["tip_link"] = json!("zz")), "tip_link", "'zz'"),
        (
            with(&|v| {
                v["urdf"] =
                    json!(TWO_LINKS.replace(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 0"/>"#))
            }),
            "urdf",
            "axis",
        ),
        (
            with(&|v| v["meshes"]["m.stl"] = json!(junk)),
            "meshes.m.stl",
            "m.stl",
        ),
        (
            with(&|v| v["meshes"]["m.stl"] = json!(flat)),
            "meshes.m.stl",
            "no volume",
        ),
        (
            with(&|v| {
                v["urdf"] = json!(TWO_LINKS.replace(
                    r#"<geometry><mesh"#,
                    r#"<origin xyz="0 NaN 0"/><geometry><mesh"#
                ))
            }),
            "urdf",
            "origin must be finite",
        ),
        (
            with(&|v| v["meshes"] = json!({})),
            "meshes.m.stl",
            "link 'b'",
        ),
        (
            with(&|v| v["meshes"]["m.stl"] = json!("%%%")),
            "meshes.m.stl",
            "base64",
        ),
        (
            with(&|v| {
                v["urdf"] = json!(TWO_LINKS.replace(
                    r#"<axis xyz="0 0 1"/>"#,
                    r#"<axis xyz="0 0 1"/><mimic joint="j"/>"#
                ))
            }),
            "urdf",
            "mimic",
        ),
        (
            with(&|v| {
                v["srdf"] = json!("<robot><disable_collisions link1='a' link2='nope'/></robot>")
            }),
            "srdf",
            "'nope'",
        ),
        (with(&|v| v["urdf"] = json!("<robot")), "urdf", "URDF"),
    ];
    for (body, field, needle) in cases {
        let (s, v) = call(Method::POST, "/v1/robots", Some(&body)).await;
        assert!(s.is_client_error(), "{field}: {s} {v}");
        assert_eq!(v["error"]["field"], field, "{v}");
        let message = v["error"]["message"].as_str().unwrap();
        assert!(message.contains(needle), "{field}: {message}");
    }
}

#[tokio::test]
async fn a_self_colliding_start_is_422_naming_both_links() {
    let mut spec = panda_scene();
    spec["start"] = json!({"q": [0.0, 0.3, 0.0, -3.0, 0.0, 0.2, 0.0]});
    let (s, v) = call(Method::POST, "/v1/plan", Some(&spec)).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["error"]["code"], "start_in_collision");
    let message = v["error"]["message"].as_str().unwrap();
    assert!(
        message.contains("panda_link1 and link panda_hand"),
        "{message}"
    );
}

#[test]
fn robot_inspect_prints_chain_capsules_fits_and_pairs() {
    let exe = env!("CARGO_BIN_EXE_nullpath");
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/robots/panda");
    let out = std::process::Command::new(exe)
        .args([
            "robot",
            "inspect",
            &format!("{dir}/panda.urdf"),
            "--srdf",
            &format!("{dir}/panda.srdf"),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "chain panda_link0 -> panda_link8",
        "panda_joint7",
        "panda_hand",
        "x hull",
        "25 capsule pairs checked, 34 link pairs disabled",
        "named state 'ready'",
    ] {
        assert!(text.contains(needle), "{needle}:\n{text}");
    }
    // A missing mesh names the link and the file, exit status non-zero.
    let tmpdir = tempfile::tempdir().unwrap();
    let tmp = tmpdir.path().join("panda.urdf");
    std::fs::write(
        &tmp,
        std::fs::read_to_string(format!("{dir}/panda.urdf")).unwrap(),
    )
    .unwrap();
    let out = std::process::Command::new(exe)
        .args(["robot", "inspect", tmp.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("link 'panda_link0'") && err.contains("meshes/collision/link0.obj"),
        "{err}"
    );
}
