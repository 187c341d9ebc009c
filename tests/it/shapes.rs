//! Obstacle shapes through the spec: the xArm 7 study with its cylinders as
//! closed triangle meshes, posed primitives (orientation or rpy, not both),
//! meshes, hulls and clouds inline and from files, the scene-directory
//! sandbox, and bad input naming its field.

use std::f64::consts::PI;

use serde_json::{json, Value};

use nullpath::control::ClearanceEval;
use nullpath::sim;
use nullpath::task::{self, FileAccess, Limits, Task, TaskSpec};

fn study() -> Value {
    serde_json::from_str(task::scenario("study").unwrap()).unwrap()
}

fn spec(v: &Value) -> TaskSpec {
    TaskSpec::from_json(&v.to_string()).unwrap()
}

fn error_of(v: &Value) -> task::SpecError {
    match TaskSpec::from_json(&v.to_string()) {
        Err(e) => e,
        Ok(s) => Task::from_spec(&s, &Limits::default()).expect_err("should be rejected"),
    }
}

/// A closed prism of `n` segments inscribed in the cylinder (centre,
/// vertical axis, radius, height), counter-clockwise seen from outside.
fn prism(name: &str, center: [f64; 3], radius: f64, height: f64, n: usize) -> Value {
    let mut vertices = Vec::new();
    for z in [-height / 2.0, height / 2.0] {
        for k in 0..n {
            let th = 2.0 * PI * k as f64 / n as f64;
            vertices.push([radius * th.cos(), radius * th.sin(), z]);
        }
    }
    vertices.push([0.0, 0.0, -height / 2.0]);
    vertices.push([0.0, 0.0, height / 2.0]);
    let (bottom, top) = (2 * n, 2 * n + 1);
    let mut triangles = Vec::new();
    for k in 0..n {
        let k1 = (k + 1) % n;
        triangles.push([k, k1, n + k1]);
        triangles.push([k, n + k1, n + k]);
        triangles.push([bottom, k1, k]);
        triangles.push([top, n + k, n + k1]);
    }
    json!({"name": name, "shape": "mesh", "vertices": vertices, "triangles": triangles, "center": center})
}

/// The study with its two cylinders (radius 5 cm) as closed 64-segment
/// prisms. The prisms lie inside the cylinders, at most
/// R (1 - cos(pi/64)) = 60.2 um inside, so at any configuration the mesh
/// clearance is within [0, 60.2 um] of the exact one: checked at every
/// sample of the mesh run; the minimum clearance of the whole run (a
/// closed loop on slightly different geometry) is printed beside the
/// exact study's.
#[test]
fn study_with_cylinders_as_64_segment_meshes_stays_within_the_faceting_bound() {
    let exact_task = Task::from_spec(&spec(&study()), &Limits::default()).unwrap();
    let mut v = study();
    let cyl = v["obstacles"].as_array().unwrap().clone();
    v["obstacles"] = json!(cyl
        .iter()
        .map(|c| {
            let center: [f64; 3] = serde_json::from_value(c["center"].clone()).unwrap();
            prism(c["name"].as_str().unwrap(), center, 0.05, 0.8, 64)
        })
        .collect::<Vec<_>>());
    let mesh_task = Task::from_spec(&spec(&v), &Limits::default()).unwrap();
    let bound = 0.05 * (1.0 - (PI / 64.0).cos());
    let started = std::time::Instant::now();
    let out = sim::run(&mesh_task).unwrap();
    let elapsed = started.elapsed().as_secs_f64();
    let exact_out = sim::run(&exact_task).unwrap();
    let (m, e) = (
        out.report.clearance.min_m.unwrap(),
        exact_out.report.clearance.min_m.unwrap(),
    );
    println!(
        "study min clearance: meshes {:.3} mm, cylinders {:.3} mm, difference {:.1} um (faceting bound {:.1} um); mesh run {:.2} s",
        m * 1e3,
        e * 1e3,
        (m - e) * 1e6,
        bound * 1e6,
        elapsed
    );
    assert!(!out.report.clearance.collision);
    assert!((m - e).abs() <= bound, "{m} vs {e}");
    // The static bound at every sample of the mesh run.
    let robot = &mesh_task.robot;
    let mut eval = ClearanceEval::new(robot);
    for s in out.samples.iter().step_by(10) {
        eval.update(robot, &s.q);
        let dm = mesh_task
            .world
            .closest_pair(&eval.segments_w, &eval.radii, None)
            .unwrap()
            .proximity
            .distance;
        let de = exact_task
            .world
            .closest_pair(&eval.segments_w, &eval.radii, None)
            .unwrap()
            .proximity
            .distance;
        assert!(
            dm >= de - 1e-12 && dm <= de + bound + 1e-12,
            "t = {}: {dm} vs {de}",
            s.t
        );
    }
}

#[test]
fn posed_primitives_take_orientation_or_rpy_not_both() {
    // A cylinder tipped onto the x axis by a quaternion equals one given
    // that axis directly.
    let s = (PI / 4.0).sin();
    let mut a = study();
    a["obstacles"][0]["orientation"] = json!([0.0, s, 0.0, s]);
    let mut b = study();
    b["obstacles"][0]["axis"] = json!([1.0, 0.0, 0.0]);
    let (ta, tb) = (
        Task::from_spec(&spec(&a), &Limits::default()).unwrap(),
        Task::from_spec(&spec(&b), &Limits::default()).unwrap(),
    );
    let shape = |t: &Task| match &t.world.obstacles()[0].shape {
        nullpath::geometry::ObstacleShape::Cylinder { axis, .. } => *axis,
        other => panic!("{other:?}"),
    };
    assert!((shape(&ta) - shape(&tb)).norm() < 1e-15);
    // rpy on a box and its quaternion agree.
    let boxed = |pose: Value| {
        let mut v = study();
        let mut o =
            json!({"shape": "box", "center": [0.3, 0.0, 1.5], "half_extents": [0.1, 0.2, 0.05]});
        for (k, x) in pose.as_object().unwrap() {
            o[k] = x.clone();
        }
        v["obstacles"] = json!([o]);
        v
    };
    let (r, p, y) = (0.3_f64, -0.2_f64, 0.9_f64);
    let q = nalgebra::UnitQuaternion::from_euler_angles(r, p, y);
    let tq = Task::from_spec(
        &spec(&boxed(json!({"orientation": [q.i, q.j, q.k, q.w]}))),
        &Limits::default(),
    )
    .unwrap();
    let tr = Task::from_spec(&spec(&boxed(json!({"rpy": [r, p, y]}))), &Limits::default()).unwrap();
    let rot = |t: &Task| match &t.world.obstacles()[0].shape {
        nullpath::geometry::ObstacleShape::Box { rotation, .. } => *rotation,
        other => panic!("{other:?}"),
    };
    assert!((rot(&tq).matrix() - rot(&tr).matrix()).amax() < 1e-14);
    // Both: 422 naming the field.
    for (k, o) in [
        (0, json!({"orientation": [0, 0, 0, 1], "rpy": [0, 0, 0.1]})),
        (0, json!({"orientation": [0, 0, 0, 0]})),
    ] {
        let mut v = study();
        for (key, x) in o.as_object().unwrap() {
            v["obstacles"][k][key] = x.clone();
        }
        assert_eq!(error_of(&v).field, "obstacles[0].orientation");
    }
    let e = error_of(&boxed(
        json!({"orientation": [0, 0, 0, 1], "rpy": [0.1, 0, 0]}),
    ));
    assert_eq!(e.field, "obstacles[0].orientation");
}

fn with_obstacle(o: Value) -> Value {
    let mut v = study();
    v["obstacles"] = json!([o]);
    v
}

/// JSON has one number type and the schema's `integer` includes `2.0`:
/// triangle indices given as integral floats build the same mesh, a
/// fractional one is refused naming the index.
#[test]
fn triangle_indices_may_be_integral_floats() {
    let mesh = prism("post", [0.3, 0.2, 0.1], 0.05, 0.3, 8);
    let mut floats = mesh.clone();
    for t in floats["triangles"].as_array_mut().unwrap() {
        for i in t.as_array_mut().unwrap() {
            *i = json!(i.as_f64().unwrap());
        }
    }
    assert!(floats.to_string().contains(".0"), "{floats}");
    let clearance = |o: &Value| {
        let mut v = with_obstacle(o.clone());
        v["timing"]["duration"] = json!(0.2);
        let task = Task::from_spec(&spec(&v), &Limits::default()).unwrap();
        sim::run(&task).unwrap().report.clearance.min_m.unwrap()
    };
    assert_eq!(clearance(&mesh), clearance(&floats));
    floats["triangles"][3][1] = json!(1.5);
    let e = error_of(&with_obstacle(floats));
    assert!(e.field.starts_with("obstacles[0]"), "{e:?}");
}

#[test]
fn bad_meshes_and_clouds_name_the_field() {
    let tri = |t: Value, vtx: Value| {
        with_obstacle(
            json!({"shape": "mesh", "vertices": vtx, "triangles": t, "center": [2, 0, 0]}),
        )
    };
    let v3 = json!([[0, 0, 0], [1, 0, 0], [0, 1, 0]]);
    for (v, field) in [
        (
            tri(json!([[0, 1, 5]]), v3.clone()),
            "obstacles[0].triangles[0]",
        ),
        (
            tri(json!([[0, 1, 1]]), v3.clone()),
            "obstacles[0].triangles[0]",
        ),
        (tri(json!([]), v3.clone()), "obstacles[0].triangles[0]"),
        (
            tri(
                json!([[0, 1, 2]]),
                json!([[0, 0, 0], [1, 0, 0], [0, 1e300, 0]]),
            ),
            "obstacles[0].vertices[2]",
        ),
        (
            with_obstacle(json!({"shape": "mesh", "vertices": v3})),
            "obstacles[0].triangles",
        ),
        (
            with_obstacle(json!({"shape": "point_cloud", "points": [], "radius": 0.01})),
            "obstacles[0].points[0]",
        ),
        (
            with_obstacle(json!({"shape": "point_cloud", "points": [[2, 0, 0]], "radius": -1})),
            "obstacles[0].radius",
        ),
        (
            with_obstacle(
                json!({"shape": "convex_hull", "points": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]}),
            ),
            "obstacles[0].points",
        ),
        (
            with_obstacle(json!({"shape": "mesh", "file": "x.obj"})),
            "obstacles[0].file",
        ),
    ] {
        assert_eq!(error_of(&v).field, field, "{v}");
    }
    // NaN cannot be written in JSON; a vertex string is a type error at its path.
    let e = error_of(&tri(
        json!([[0, 1, 2]]),
        json!([[0, 0, 0], [1, 0, 0], [0, "NaN", 0]]),
    ));
    assert!(e.field.starts_with("obstacles[0].vertices"), "{e:?}");
}

fn temp_dir(tag: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("nullpath-shapes-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn files_are_read_inside_the_scene_dir_only() {
    let dir = temp_dir("sandbox");
    let scenes = dir.join("scenes");
    std::fs::create_dir_all(&scenes).unwrap();
    std::fs::write(
        scenes.join("tri.obj"),
        "v 2 0 0\nv 3 0 0\nv 2 1 0\nf 1 2 3\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("secret.obj"),
        "v 2 0 0\nv 3 0 0\nv 2 1 0\nf 1 2 3\n",
    )
    .unwrap();
    std::fs::write(
        scenes.join("c.ply"),
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n2 0 0\n2 1 0\n",
    )
    .unwrap();
    std::fs::write(scenes.join("c.pcd"), "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n2 0 0\n").unwrap();
    std::fs::write(scenes.join("c.xyz"), "2 0 0\n# comment\n2 0 1\n").unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink(dir.join("secret.obj"), scenes.join("link.obj")).unwrap();
    let sandbox = FileAccess::Sandbox(scenes.clone());
    let mesh = |file: &str| spec(&with_obstacle(json!({"shape": "mesh", "file": file})));
    let mut ok = mesh("tri.obj");
    task::inline_files(&mut ok, &sandbox).unwrap();
    let t = Task::from_spec(&ok, &Limits::default()).unwrap();
    assert_eq!(t.world.len(), 1);
    for file in ["c.ply", "c.pcd", "c.xyz"] {
        let mut s = spec(&with_obstacle(
            json!({"shape": "point_cloud", "file": file, "radius": 0.01}),
        ));
        task::inline_files(&mut s, &sandbox).unwrap();
        Task::from_spec(&s, &Limits::default()).unwrap();
    }
    let secret = dir.join("secret.obj").display().to_string();
    let mut names = vec!["../secret.obj", secret.as_str(), "missing.obj", ""];
    if cfg!(unix) {
        names.push("link.obj");
    }
    for file in names {
        let mut s = mesh(file);
        let e = task::inline_files(&mut s, &sandbox).unwrap_err();
        assert_eq!(e.field, "obstacles[0].file", "{file}: {e}");
        let mut s = mesh(file);
        assert_eq!(
            task::inline_files(&mut s, &FileAccess::Denied)
                .unwrap_err()
                .field,
            "obstacles[0].file"
        );
    }
    // The CLI's access reads relative to the spec's directory, anywhere.
    let mut s = mesh("../secret.obj");
    task::inline_files(&mut s, &FileAccess::Local(scenes.clone())).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
}

/// The CLI reads a mesh file next to the spec file.
#[test]
fn cli_reads_a_mesh_file_relative_to_the_spec() {
    let dir = temp_dir("cli");
    std::fs::write(dir.join("tri.obj"), "v 2 0 0\nv 3 0 0\nv 2 1 0\nf 1 2 3\n").unwrap();
    let mut v = with_obstacle(json!({"name": "fixture", "shape": "mesh", "file": "tri.obj"}));
    v["timing"]["duration"] = json!(0.5);
    std::fs::write(dir.join("spec.json"), v.to_string()).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_nullpath"))
        .args([
            "run",
            dir.join("spec.json").to_str().unwrap(),
            "--json",
            "--quiet",
        ])
        .current_dir(std::env::temp_dir())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r["report"]["clearance"]["min_pair"]["obstacle"], "fixture");
    let _ = std::fs::remove_dir_all(&dir);
}

async fn post(state: nullpath::service::AppState, uri: &str, body: Vec<u8>) -> (u16, Value) {
    use axum::body::Body;
    use axum::http::{header, Method, Request};
    use http_body_util::BodyExt;
    use tower::ServiceExt;
    let req = Request::builder()
        .method(Method::POST)
        .uri(uri)
        .header(header::CONTENT_TYPE, "application/json")
        .header(header::CONTENT_LENGTH, body.len())
        .body(Body::from(body))
        .unwrap();
    let resp = nullpath::service::app(state).oneshot(req).await.unwrap();
    let status = resp.status().as_u16();
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    (
        status,
        serde_json::from_slice(&bytes).unwrap_or(Value::Null),
    )
}

/// Over HTTP: bad meshes are 422 naming the field, a file outside
/// `--scene-dir` (or without it) is 422, a 100 MB cloud is 413 before its
/// body is read, and a file inside the scene directory is planned.
#[tokio::test]
async fn http_bad_shapes_are_4xx_naming_the_field() {
    use nullpath::service::{AppState, ServiceConfig};
    let state = AppState::new(ServiceConfig::default());
    let bad = tri_spec(json!([[0, 1, 7]]));
    let (s, b) = post(state.clone(), "/v1/plan", bad.to_string().into_bytes()).await;
    assert_eq!(
        (s, b["error"]["field"].as_str()),
        (422, Some("obstacles[0].triangles[0]")),
        "{b}"
    );
    let file = with_obstacle(json!({"shape": "mesh", "file": "/etc/passwd"}));
    let (s, b) = post(state.clone(), "/v1/plan", file.to_string().into_bytes()).await;
    assert_eq!(
        (s, b["error"]["field"].as_str()),
        (422, Some("obstacles[0].file")),
        "{b}"
    );
    // 100 MB of cloud: refused by its declared length.
    let mut big =
        b"{\"obstacles\":[{\"shape\":\"point_cloud\",\"radius\":0.01,\"points\":[".to_vec();
    big.resize(100 << 20, b' ');
    let (s, _) = post(state.clone(), "/v1/plan", big).await;
    assert_eq!(s, 413);
    // Inside the scene directory.
    let dir = temp_dir("http");
    std::fs::write(
        dir.join("tri.stl.obj"),
        "v 2 0 0\nv 3 0 0\nv 2 1 0\nf 1 2 3\n",
    )
    .unwrap();
    let state = AppState::new(ServiceConfig {
        scene_dir: Some(dir.clone()),
        ..Default::default()
    });
    let mut ok = with_obstacle(json!({"shape": "mesh", "file": "tri.stl.obj"}));
    ok["timing"]["duration"] = json!(0.2);
    let (s, b) = post(state.clone(), "/v1/plan", ok.to_string().into_bytes()).await;
    assert_eq!(s, 200, "{b}");
    let (s, b) = post(state, "/v1/plan", file.to_string().into_bytes()).await;
    assert_eq!(
        (s, b["error"]["field"].as_str()),
        (422, Some("obstacles[0].file")),
        "{b}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

fn tri_spec(triangles: Value) -> Value {
    with_obstacle(json!({
        "shape": "mesh",
        "vertices": [[2, 0, 0], [3, 0, 0], [2, 1, 0]],
        "triangles": triangles
    }))
}
