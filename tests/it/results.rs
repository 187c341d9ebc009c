//! `nullpath run --out DIR`: the CSV agrees with the JSON samples, the
//! report file with `--json`'s report, and every figure exists as a
//! non-trivial SVG and PNG.

use std::collections::HashSet;
use std::path::Path;

use serde_json::Value;

use nullpath::plot::Figure;

/// One unit in the last printed digit of a number as written in the CSV
/// (`1.25e-3` -> 1e-5, `0.01` -> 1e-2).
fn last_place(text: &str) -> f64 {
    let (mantissa, exp) = match text.split_once(['e', 'E']) {
        Some((m, e)) => (m, e.parse::<i32>().unwrap()),
        None => (text, 0),
    };
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    10f64.powi(exp - decimals)
}

fn assert_agrees(column: &str, row: usize, text: &str, json: &Value) {
    if json.is_null() {
        assert!(text.is_empty(), "{column} row {row}: {text:?} for null");
        return;
    }
    let want = json.as_f64().unwrap_or_else(|| panic!("{column}: {json}"));
    let got: f64 = text
        .parse()
        .unwrap_or_else(|_| panic!("{column} row {row}: {text:?}"));
    assert!(
        (got - want).abs() <= last_place(text) + 1e-15 * want.abs(),
        "{column} row {row}: CSV {text} vs JSON {want}"
    );
}

/// Decoded RGB(A) pixels, width and height of a PNG file.
fn decode_png(path: &Path) -> (Vec<u8>, u32, u32) {
    let file = std::fs::File::open(path).unwrap();
    let decoder = png::Decoder::new(std::io::BufReader::new(file));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    (buf, info.width, info.height)
}

#[test]
fn cli_run_out_writes_csv_report_and_plots() {
    let exe = env!("CARGO_BIN_EXE_nullpath");
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().to_path_buf();
    let mut spec: Value = serde_json::from_str(nullpath::task::scenario("study").unwrap()).unwrap();
    spec["timing"]["duration"] = 2.0.into();
    let file = dir.join("short.json");
    std::fs::write(&file, spec.to_string()).unwrap();
    let out_dir = dir.join("results"); // created by the command
    let out = std::process::Command::new(exe)
        .args(["run", "--json", "--quiet", "--out"])
        .arg(&out_dir)
        .arg(&file)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    let samples = json["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 201);

    // report.json is --json's report.
    let report: Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("report.json")).unwrap())
            .unwrap();
    assert_eq!(report, json["report"]);

    // trajectory.csv: header with units, one row per sample, same values.
    let csv = std::fs::read_to_string(out_dir.join("trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), samples.len());
    assert_eq!(header[0], "t_s");
    let links: Vec<&str> = json["report"]["links"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l.as_str().unwrap())
        .collect();
    let mut expected = vec!["t_s".to_string()];
    expected.extend((1..=7).map(|i| format!("q{i}_rad")));
    expected.extend((1..=7).map(|i| format!("qd{i}_rad_s")));
    for (prefix, unit) in [
        ("", "m"),
        ("d", "m_s"),
        ("des_", "m"),
        ("des_d", "m_s"),
        ("des_dd", "m_s2"),
        ("e", "m"),
    ] {
        expected.extend(["x", "y", "z"].map(|a| format!("{prefix}{a}_{unit}")));
    }
    expected.extend(["e_m", "clearance_m", "closest_link", "closest_obstacle"].map(String::from));
    expected.extend(links.iter().map(|l| format!("clearance_{l}_m")));
    for name in &expected {
        assert!(
            header.contains(&name.as_str()),
            "{name} missing: {header:?}"
        );
    }
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let vec3 = [
        ("", "m", "p"),
        ("d", "m_s", "p_dot"),
        ("des_", "m", "p_desired"),
        ("des_d", "m_s", "p_desired_dot"),
        ("des_dd", "m_s2", "p_desired_ddot"),
        ("e", "m", "error"),
    ];
    for (r, (row, s)) in rows.iter().zip(samples).enumerate() {
        assert_eq!(row.len(), header.len(), "row {r}");
        assert_agrees("t_s", r, row[col("t_s")], &s["t"]);
        for i in 0..7 {
            let q = format!("q{}_rad", i + 1);
            assert_agrees(&q, r, row[col(&q)], &s["q"][i]);
            let qd = format!("qd{}_rad_s", i + 1);
            assert_agrees(&qd, r, row[col(&qd)], &s["q_dot"][i]);
        }
        for (prefix, unit, field) in vec3 {
            for (a, axis) in ["x", "y", "z"].into_iter().enumerate() {
                let name = format!("{prefix}{axis}_{unit}");
                assert_agrees(&name, r, row[col(&name)], &s[field][a]);
            }
        }
        assert_agrees("e_m", r, row[col("e_m")], &s["error_m"]);
        assert_agrees("clearance_m", r, row[col("clearance_m")], &s["clearance"]);
        assert_eq!(
            row[col("closest_link")],
            s["closest"]["link"].as_str().unwrap()
        );
        assert_eq!(
            row[col("closest_obstacle")],
            s["closest"]["obstacle"].as_str().unwrap()
        );
        for (k, l) in links.iter().enumerate() {
            let name = format!("clearance_{l}_m");
            assert_agrees(&name, r, row[col(&name)], &s["link_clearance"][k]);
        }
    }

    // Every figure as SVG and PNG, of the documented size, with content.
    for figure in Figure::ALL {
        let (w, h) = figure.size_px();
        let svg = std::fs::read_to_string(out_dir.join(format!("{figure}.svg"))).unwrap();
        assert!(svg.starts_with("<svg"), "{figure}.svg");
        assert!(svg.trim_end().ends_with("</svg>"), "{figure}.svg");
        assert!(svg.contains("study"), "{figure}.svg names the scenario");
        assert!(svg.len() > 3_000, "{figure}.svg: {} bytes", svg.len());

        let (pixels, pw, ph) = decode_png(&out_dir.join(format!("{figure}.png")));
        assert_eq!((pw, ph), (w, h), "{figure}.png");
        let colours: HashSet<&[u8]> = pixels.chunks(3).collect();
        let ink = pixels
            .chunks(3)
            .filter(|p| p.iter().any(|&c| c < 200))
            .count();
        assert!(
            colours.len() > 20,
            "{figure}.png: {} colours",
            colours.len()
        );
        assert!(
            ink > (w * h) as usize / 200,
            "{figure}.png: only {ink} dark pixels"
        );
    }
}
