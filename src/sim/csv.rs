//! Samples as CSV: one row per output sample, units in the header.

use std::fmt::Write;

use super::{Report, Sample};

/// The CSV text of `samples` (columns named with units; joint columns per
/// joint, per-link clearance columns in `report.links` order).
pub fn samples_to_csv(report: &Report, samples: &[Sample]) -> String {
    let mut out = Vec::with_capacity(samples.len() * (40 + 40 * report.joint_names.len()));
    write_csv(report, samples, &mut out).expect("writing to memory does not fail");
    String::from_utf8(out).expect("the CSV is UTF-8")
}

/// [`samples_to_csv`] into any writer, a row at a time (a writer that
/// refuses, at a cap or on cancellation, stops it).
///
/// # Errors
/// The writer's error.
pub fn write_csv(
    report: &Report,
    samples: &[Sample],
    w: &mut impl std::io::Write,
) -> std::io::Result<()> {
    let n = report.joint_names.len();
    let mut out = String::with_capacity(256 + 40 * n);
    let mut header = vec!["t_s".to_string()];
    header.extend((1..=n).map(|i| format!("q{i}_rad")));
    header.extend((1..=n).map(|i| format!("qd{i}_rad_s")));
    for prefix in ["", "d", "des_", "des_d", "des_dd"] {
        let unit = match prefix {
            "" | "des_" => "m",
            "d" | "des_d" => "m_s",
            _ => "m_s2",
        };
        header.extend(
            ["x", "y", "z"]
                .iter()
                .map(|a| format!("{prefix}{a}_{unit}")),
        );
    }
    header.extend(
        [
            "ex_m",
            "ey_m",
            "ez_m",
            "e_m",
            "clearance_m",
            "closest_link",
            "closest_obstacle",
        ]
        .map(String::from),
    );
    header.extend(
        report
            .links
            .iter()
            .map(|l| quote(&format!("clearance_{l}_m"))),
    );
    // Tasks with orientation rows: the tool and desired orientations (unit
    // quaternions, world frame), the orientation error and the weighted
    // task error.
    let oriented = samples.iter().any(|s| s.rotation.is_some());
    if oriented {
        for prefix in ["rot_", "rot_des_"] {
            header.extend(
                ["qx", "qy", "qz", "qw"]
                    .iter()
                    .map(|c| format!("{prefix}{c}")),
            );
        }
        header.extend(["e_rot_rad", "e_task_m"].map(String::from));
    }
    out.push_str(&header.join(","));
    out.push('\n');
    w.write_all(out.as_bytes())?;
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:e}"));
    for s in samples {
        out.clear();
        let _ = write!(out, "{}", s.t);
        for v in s.q.iter().chain(&s.q_dot) {
            let _ = write!(out, ",{v:e}");
        }
        for v in
            s.p.iter()
                .chain(&s.p_dot)
                .chain(&s.p_desired)
                .chain(&s.p_desired_dot)
                .chain(&s.p_desired_ddot)
                .chain(&s.error)
        {
            let _ = write!(out, ",{v:e}");
        }
        let (link, obstacle) = s
            .closest
            .as_ref()
            .map_or((String::new(), String::new()), |c| {
                (quote(&c.link), quote(&c.obstacle))
            });
        let _ = write!(
            out,
            ",{:e},{},{link},{obstacle}",
            s.error_m,
            opt(s.clearance)
        );
        for c in &s.link_clearance {
            let _ = write!(out, ",{}", opt(*c));
        }
        if oriented {
            for q in [s.rotation, s.rotation_desired] {
                for c in 0..4 {
                    let _ = write!(out, ",{}", opt(q.map(|q| q[c])));
                }
            }
            let _ = write!(
                out,
                ",{},{}",
                opt(s.orientation_error_rad),
                opt(s.task_error_m)
            );
        }
        out.push('\n');
        w.write_all(out.as_bytes())?;
    }
    Ok(())
}

/// RFC 4180 quoting for names that contain separators or quotes.
fn quote(field: &str) -> String {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_string()
    }
}
