//! The fast multipole method against direct summation (the symmetric
//! kernel, each pair once), in one run: time
//! and largest error (over the largest velocity) of the wake's
//! self-induction at N = 1e3 to 1e5, for three expansion orders, on a
//! wake-like sheet with a rolled-up end (one thread each).
//!
//! Run with `cargo bench -p aeroflutter --bench fmm`; `FMM_LEAF=n` and
//! `FMM_THETA=x` override the leaf size and the separation parameter,
//! `FMM_ORDERS=10,20,32` the orders, `FMM_SIZES=1000,...` the sizes, and
//! `FMM_CLOUD=uniform` replaces the wake by a compact random cloud,
//! `FMM_CLOUD=PATH.csv` by the vortices of a `wake.csv` written by
//! `aeroflutter simulate` (its first `N` rows for each size), and
//! `FMM_GROUPING=sequence` groups the tree by sequence,
//! `FMM_GROUPING=adaptive` as the lattice does for a wake shed at the
//! trailing edge alone (by sequence unless that is tangled), and
//! `FMM_TEAM=1` times the FMM on the step's two-thread team instead of one
//! thread; the tree's construction (with the upward pass) is timed apart.

use aeroflutter::aero::lattice::Sources;
use aeroflutter::aero::lattice::fmm::{FmmOptions, Grouping, WakeTree};
use aeroflutter::aero::lattice::{CoreModel, VortexKernel};
use std::time::Instant;

fn wake(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (mut x, mut y, mut g) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..n {
        let k = i as f64;
        if i % 10 == 0 {
            // a rolled-up vortex every so often
            let t = (i / 10) as f64 * 0.7;
            x.push(20.0 + 0.5 * k + 0.3 * t.cos());
            y.push(2.0 * (0.05 * k).sin() + 0.3 * t.sin());
        } else {
            x.push(20.0 + 0.5 * k);
            y.push(2.0 * (0.05 * k).sin());
        }
        g.push(1e-3 * (0.05 * k).cos());
    }
    (x, y, g)
}

/// `n` vortices uniformly at random in a square of side `sqrt(n)` (one per
/// unit area), circulations uniform in (-1e-3, 1e-3): the compact cloud
/// of `FMM_CLOUD=uniform`.
fn uniform(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut s = 12345u64;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let side = (n as f64).sqrt();
    let (mut x, mut y, mut g) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..n {
        x.push(side * next());
        y.push(side * next());
        g.push(2e-3 * (next() - 0.5));
    }
    (x, y, g)
}

/// The first `n` vortices of a `wake.csv` (columns `x,y,gamma` first).
fn from_file(path: &str, n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let text = std::fs::read_to_string(path).expect("FMM_CLOUD: a readable wake.csv");
    let (mut x, mut y, mut g) = (Vec::new(), Vec::new(), Vec::new());
    for line in text.lines().skip(1).take(n) {
        let f: Vec<f64> = line
            .split(',')
            .take(3)
            .map(|t| t.parse().expect("wake.csv: numbers in x,y,gamma"))
            .collect();
        x.push(f[0]);
        y.push(f[1]);
        g.push(f[2]);
    }
    (x, y, g)
}

fn main() {
    let cloud = std::env::var("FMM_CLOUD").unwrap_or_else(|_| "sheet".into());
    let kernel = VortexKernel {
        model: CoreModel::LambOseen,
        radius: 0.05,
    };
    println!("# FMM against direct summation (1 thread), {cloud} cloud");
    let team = std::env::var("FMM_TEAM").is_ok_and(|s| s == "1");
    println!(
        "| N | direct (s) | order | FMM (s){} | speed-up | max error / max velocity | of which the tree (s) |",
        if team { ", team of 2" } else { "" }
    );
    println!("|---|---|---|---|---|---|---|");
    let env_list = |name: &str, default: &[usize]| -> Vec<usize> {
        std::env::var(name)
            .ok()
            .map(|s| s.split(',').filter_map(|t| t.trim().parse().ok()).collect())
            .unwrap_or_else(|| default.to_vec())
    };
    let defaults = FmmOptions::default();
    let leaf_size = env_list("FMM_LEAF", &[defaults.leaf_size])[0];
    let theta = std::env::var("FMM_THETA")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(defaults.theta);
    let orders = env_list("FMM_ORDERS", &[10, 20, 32]);
    let sizes = env_list("FMM_SIZES", &[1_000, 4_000, 10_000, 30_000, 100_000]);
    let grouping = match std::env::var("FMM_GROUPING").as_deref() {
        Ok("sequence") => Grouping::Sequence,
        Ok("adaptive") => Grouping::Adaptive,
        _ => Grouping::Space,
    };
    println!("(leaves of {leaf_size} points, theta = {theta}, {grouping:?} grouping)");
    let mut fmm_times = std::collections::BTreeMap::new();
    for &n in &sizes {
        let (x, y, g) = if cloud == "uniform" {
            uniform(n)
        } else if cloud.ends_with(".csv") {
            from_file(&cloud, n)
        } else {
            wake(n)
        };
        let n = x.len();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let (ud, vd, td) = pool.install(|| {
            let (mut ud, mut vd) = (vec![0.0; n], vec![0.0; n]);
            let t = Instant::now();
            kernel.add_self_velocities(&x, &y, &g, &mut ud, &mut vd);
            (ud, vd, t.elapsed().as_secs_f64())
        });
        let scale = ud
            .iter()
            .zip(&vd)
            .fold(0.0f64, |m, (a, b)| m.max(a.hypot(*b)));
        for &order in &orders {
            let options = FmmOptions {
                order,
                leaf_size,
                theta,
                grouping,
            };
            // Best of three, on one thread like the direct sum (or, with
            // `FMM_TEAM=1`, on the step's two-thread team), the tree's
            // construction (with the upward pass) timed apart.
            let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
            let (mut tf, mut tb) = (f64::INFINITY, f64::INFINITY);
            let sources = Sources {
                x: &x,
                y: &y,
                gamma: &g,
            };
            let mut once = || {
                u.fill(0.0);
                v.fill(0.0);
                let t = Instant::now();
                let tree = WakeTree::new(&kernel, sources, &options);
                let built = t.elapsed().as_secs_f64();
                tree.add_self_velocities(&mut u, &mut v);
                (t.elapsed().as_secs_f64(), built)
            };
            for _ in 0..3 {
                let (t, b) = if team {
                    once()
                } else {
                    pool.install(&mut once)
                };
                tf = tf.min(t);
                tb = tb.min(b);
            }
            let err = (0..n).fold(0.0f64, |m, i| m.max((u[i] - ud[i]).hypot(v[i] - vd[i]))) / scale;
            fmm_times.insert((order, n), tf);
            println!(
                "| {n} | {td:.4} | {order} | {tf:.4} | {:.2} | {err:.1e} | {tb:.4} |",
                td / tf
            );
        }
    }
    for &order in &orders {
        let (Some(a), Some(b)) = (
            fmm_times.get(&(order, 10_000)),
            fmm_times.get(&(order, 100_000)),
        ) else {
            continue;
        };
        let r = b / a;
        println!(
            "order {order}: t(1e5) / t(1e4) = {r:.2} (slope {:.2})",
            r.log10()
        );
    }
}
