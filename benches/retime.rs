//! Criterion benchmarks of the retimer (`trajectory::retime::topp_ra`): a
//! 1000-waypoint 7-joint path (the synthetic case of `tests/toppra_check.py`:
//! q_j(i) = sin(0.1 i (1 + 0.3 j)), the xArm-like limits of that script),
//! retimed with output samples every 10 ms (the script's case) and every
//! 1 ms (the default).
//!
//! `cargo bench --bench retime` runs them all. With
//! `NULLPATH_PROFILE_RETIMES=N` the binary instead retimes the 1000-waypoint
//! path N times (10 ms samples) and exits: a clean target for `perf record`.

use std::hint::black_box;
use std::time::Duration;

use criterion::Criterion;
use nullpath::math::VecN;
use nullpath::trajectory::retime::{topp_ra, RetimeOptions};

const VEL: [f64; 7] = [2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0];
const ACC: [f64; 7] = [5.0, 4.0, 6.0, 5.0, 8.0, 8.0, 10.0];

/// The toppra_check script's synthetic path of `n` waypoints.
fn synthetic(n: usize) -> Vec<VecN> {
    (0..n)
        .map(|i| {
            let x = 0.1 * i as f64;
            VecN::from_iterator(7, (0..7).map(|j| (x * (1.0 + 0.3 * j as f64)).sin()))
        })
        .collect()
}

fn options(sample_dt: f64) -> RetimeOptions {
    RetimeOptions {
        sample_dt,
        ..RetimeOptions::default()
    }
}

fn retime(c: &mut Criterion) {
    let path = synthetic(1000);
    let mut group = c.benchmark_group("retime");
    group.sample_size(20);
    group.measurement_time(Duration::from_secs(4));
    for (name, dt) in [
        ("waypoints_1000_dt_10ms", 1e-2),
        ("waypoints_1000_dt_1ms", 1e-3),
    ] {
        let o = options(dt);
        group.bench_function(name, |b| {
            b.iter(|| topp_ra(black_box(&path), &VEL, &ACC, &o).unwrap())
        });
    }
    group.finish();
}

/// `NULLPATH_PROFILE_RETIMES=N`: N retimes, no criterion (for perf).
fn profile(times: usize) {
    let path = synthetic(1000);
    let o = options(1e-2);
    let started = std::time::Instant::now();
    let mut r = None;
    for _ in 0..times {
        r = Some(topp_ra(&path, &VEL, &ACC, &o).unwrap());
    }
    let ms = started.elapsed().as_secs_f64() * 1e3 / times as f64;
    if let Some(r) = r {
        println!(
            "retimed 1000 waypoints {times} times: {ms:.3} ms each, duration {:.6} s, {} rounds, ratios v {:.9} a {:.9}, {} samples",
            r.duration_s,
            r.rounds,
            r.max_velocity_ratio,
            r.max_acceleration_ratio,
            r.samples.len()
        );
    }
}

fn main() {
    if let Ok(n) = std::env::var("NULLPATH_PROFILE_RETIMES") {
        profile(n.parse().expect("NULLPATH_PROFILE_RETIMES: a count"));
        return;
    }
    let mut c = Criterion::default().configure_from_args();
    retime(&mut c);
    c.final_summary();
}
