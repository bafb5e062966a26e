use super::super::kernel::same_bits;
use super::*;

fn rng(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The Lamb-Oseen kernel of the wakes (core radius 0.05).
fn wake_kernel() -> VortexKernel {
    VortexKernel {
        model: CoreModel::LambOseen,
        radius: 0.05,
    }
}

/// The largest of `|(u - ud, v - vd)|`.
fn largest_difference(u: &[f64], v: &[f64], ud: &[f64], vd: &[f64]) -> f64 {
    (0..u.len()).fold(0.0f64, |m, i| m.max((u[i] - ud[i]).hypot(v[i] - vd[i])))
}

/// Error allowed at points other than the tree's, relative to the
/// largest velocity, at orders 12, 24 and 32.
fn point_tolerance(order: usize) -> f64 {
    match order {
        12 => 1e-6,
        24 => 1e-12,
        _ => 1e-14,
    }
}

/// The largest of the speeds `|(u, v)|`.
fn largest_speed(u: &[f64], v: &[f64]) -> f64 {
    u.iter().zip(v).fold(0.0f64, |m, (a, b)| m.max(a.hypot(*b)))
}

/// `f` in a rayon pool of `threads` threads.
fn on_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

/// Largest error over the largest direct velocity.
fn error(
    x: &[f64],
    y: &[f64],
    g: &[f64],
    kernel: &VortexKernel,
    order: usize,
    grouping: Grouping,
) -> f64 {
    let n = x.len();
    let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
    self_velocities(
        kernel,
        x,
        y,
        g,
        &mut u,
        &mut v,
        &FmmOptions {
            order,
            grouping,
            ..FmmOptions::default()
        },
    );
    let (mut ud, mut vd) = (vec![0.0; n], vec![0.0; n]);
    kernel.add_velocities(x, y, Sources { x, y, gamma: g }, &mut ud, &mut vd);
    let scale = largest_speed(&ud, &vd);
    largest_difference(&u, &v, &ud, &vd) / scale
}

/// Every grouping of the tree.
const GROUPINGS: [Grouping; 3] = [Grouping::Space, Grouping::Sequence, Grouping::Adaptive];

/// A named point set: `(name, x, y, gamma)`.
type Cloud = (&'static str, Vec<f64>, Vec<f64>, Vec<f64>);

fn distributions() -> Vec<Cloud> {
    let mut r = rng(3);
    let n = 3000;
    let mut out = Vec::new();
    let (mut x, mut y, mut g) = (vec![], vec![], vec![]);
    for _ in 0..n {
        x.push(100.0 * r());
        y.push(100.0 * r());
        g.push(r() - 0.5);
    }
    out.push(("uniform", x, y, g));
    let (mut x, mut y, mut g) = (vec![], vec![], vec![]);
    for i in 0..n {
        let c = (i % 5) as f64 * 40.0;
        let rad = 2.0 * r().powi(3);
        let th = std::f64::consts::TAU * r();
        x.push(c + rad * th.cos());
        y.push(0.3 * c + rad * th.sin());
        g.push(r() - 0.5);
    }
    out.push(("clustered", x, y, g));
    let (mut x, mut y, mut g) = (vec![], vec![], vec![]);
    for i in 0..n {
        let t = i as f64 / n as f64 * 40.0;
        x.push(50.0 + t * (t).cos());
        y.push(t * (t).sin());
        g.push(0.01);
    }
    out.push(("rolled-up spiral", x, y, g));
    let (mut x, mut y, mut g) = (vec![], vec![], vec![]);
    for i in 0..n {
        x.push(i as f64);
        y.push(3.0 * (0.02 * i as f64).sin());
        g.push(1e-3 * (0.02 * i as f64).cos());
    }
    out.push(("thin sheet", x, y, g));
    out.push(wound_core(n));
    out
}

/// A tangled sequence, like a wake rolled up into a core: `n` vortices
/// wound 100 times about one centre, consecutive ones neighbours, so that
/// the runs of a tree by sequence (half a turn each) all overlap.
fn wound_core(n: usize) -> Cloud {
    let (mut x, mut y, mut g) = (vec![], vec![], vec![]);
    for i in 0..n {
        let s = i as f64 / n as f64;
        let (r, th) = (0.2 + 5.0 * s, std::f64::consts::TAU * 100.0 * s);
        x.push(30.0 + r * th.cos());
        y.push(r * th.sin());
        g.push(0.01 * (1.0 - s));
    }
    ("wound core", x, y, g)
}

#[test]
fn fmm_gives_the_same_bits_on_one_and_two_threads() {
    let kernel = wake_kernel();
    let (_, x, y, g) = distributions().swap_remove(1);
    let run = |threads: usize| {
        on_threads(threads, || {
            let (mut u, mut v) = (vec![0.0; x.len()], vec![0.0; x.len()]);
            self_velocities(&kernel, &x, &y, &g, &mut u, &mut v, &FmmOptions::default());
            (u, v)
        })
    };
    let (a, b) = (run(1), run(2));
    assert!(same_bits(&a.0, &b.0) && same_bits(&a.1, &b.1));
}

#[test]
fn fmm_matches_direct_summation_to_the_requested_precision() {
    let kernel = wake_kernel();
    // Grouped by position, and in the points' order (correct for any
    // order; the scattered clouds are only slower).
    for grouping in GROUPINGS {
        for (name, x, y, g) in distributions() {
            let e10 = error(&x, &y, &g, &kernel, 10, grouping);
            let e20 = error(&x, &y, &g, &kernel, 20, grouping);
            let e32 = error(&x, &y, &g, &kernel, 32, grouping);
            eprintln!(
                "{name} ({grouping:?}): max error / max velocity at order 10: {e10:.1e}, 20: {e20:.1e}, 32: {e32:.1e}"
            );
            assert!(e10 < 1e-4, "{name} order 10: {e10:e}");
            assert!(e20 < 1e-8, "{name} order 20: {e20:e}");
            assert!(e32 < 1e-10, "{name} order 32: {e32:e}");
        }
    }
}

/// The adaptive grouping keeps the tree by sequence on an untangled wake
/// (the thin sheet: the same bits as [`Grouping::Sequence`]) and groups by
/// position a tangled one (the wound core: the same bits as
/// [`Grouping::Space`], with fewer direct pairs than by sequence).
#[test]
fn adaptive_grouping_groups_a_tangled_wake_by_position() {
    let kernel = wake_kernel();
    let field = |x: &[f64], y: &[f64], g: &[f64], grouping| {
        let (mut u, mut v) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        let options = FmmOptions {
            grouping,
            ..FmmOptions::default()
        };
        self_velocities(&kernel, x, y, g, &mut u, &mut v, &options);
        (u, v)
    };
    let clouds = distributions();
    let (_, x, y, g) = clouds.iter().find(|c| c.0 == "thin sheet").unwrap();
    let (a, s) = (
        field(x, y, g, Grouping::Adaptive),
        field(x, y, g, Grouping::Sequence),
    );
    assert!(same_bits(&a.0, &s.0) && same_bits(&a.1, &s.1), "thin sheet");
    let (_, x, y, g) = wound_core(3000);
    let (a, s) = (
        field(&x, &y, &g, Grouping::Adaptive),
        field(&x, &y, &g, Grouping::Space),
    );
    assert!(same_bits(&a.0, &s.0) && same_bits(&a.1, &s.1), "wound core");
    let options = FmmOptions::default();
    let cut = GAUSSIAN_CUTOFF * kernel.radius;
    let by_sequence = tree::build_in_sequence(&x, &y, &g, options.leaf_size);
    let by_position = tree::build(&x, &y, &g, options.leaf_size);
    let (ps, pp) = (
        direct_pairs(&by_sequence, options.theta, cut),
        direct_pairs(&by_position, options.theta, cut),
    );
    let limit = TANGLED_PAIRS_PER_LEAF_POINT * (options.leaf_size * x.len()) as f64;
    eprintln!("wound core: direct pairs by sequence {ps}, by position {pp}, limit {limit}");
    assert!(ps as f64 > limit && pp < ps, "{ps} {pp} {limit}");
}

/// A plate-like cluster of 21 vortices (20 bound along 10 chords just
/// ahead of the first point, one shed at its end) outside the tree.
fn plate_cluster(x0: f64, y0: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (mut x, mut y, mut g) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..21 {
        x.push(x0 - 21.0 + j as f64);
        y.push(y0 + 0.3 * (0.4 * j as f64).sin());
        g.push(0.05 * (1.0 + 0.1 * j as f64));
    }
    (x, y, g)
}

/// The self-induction with other vortices as one more node, against
/// direct sums (the tree's vortices on one another and the others on
/// them), at orders 12, 24 and 32; the same bits on one and two threads.
#[test]
fn other_vortices_as_one_node_match_direct_summation() {
    let kernel = wake_kernel();
    for grouping in GROUPINGS {
        for (name, x, y, g) in distributions() {
            let n = x.len();
            let (ox, oy, og) = plate_cluster(x[0], y[0]);
            let others = Sources {
                x: &ox,
                y: &oy,
                gamma: &og,
            };
            let sources = Sources {
                x: &x,
                y: &y,
                gamma: &g,
            };
            let (mut ud, mut vd) = (vec![0.0; n], vec![0.0; n]);
            kernel.add_velocities(&x, &y, sources, &mut ud, &mut vd);
            let (mut uo, mut vo) = (vec![0.0; n], vec![0.0; n]);
            kernel.add_velocities(&x, &y, others, &mut uo, &mut vo);
            let scale_o = largest_speed(&uo, &vo);
            for i in 0..n {
                ud[i] += uo[i];
                vd[i] += vo[i];
            }
            let scale = largest_speed(&ud, &vd);
            for order in [12usize, 24, 32] {
                let options = FmmOptions {
                    order,
                    grouping,
                    ..FmmOptions::default()
                };
                let tree = WakeTree::new(&kernel, sources, &options);
                let run = |threads: usize| {
                    on_threads(threads, || {
                        let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
                        tree.add_self_velocities_with(others, &mut u, &mut v);
                        (u, v)
                    })
                };
                let (u, v) = run(2);
                let one = run(1);
                assert!(same_bits(&u, &one.0) && same_bits(&v, &one.1));
                let err = largest_difference(&u, &v, &ud, &vd) / scale;
                // The others' share alone: with them less without them.
                let (mut us, mut vs) = (vec![0.0; n], vec![0.0; n]);
                tree.add_self_velocities(&mut us, &mut vs);
                let share = (0..n).fold(0.0f64, |m, i| {
                    let (a, b) = (u[i] - us[i], v[i] - vs[i]);
                    m.max((a - uo[i]).hypot(b - vo[i]))
                }) / scale_o;
                eprintln!(
                    "{name} ({grouping:?}) with others, order {order}: {err:.1e}, their share: {share:.1e}"
                );
                let tol = match order {
                    12 => 1e-5,
                    24 => 1e-9,
                    _ => 1e-11,
                };
                assert!(err < tol, "{name} {grouping:?} order {order}: {err:e}");
                assert!(
                    share < tol,
                    "{name} {grouping:?} order {order}: share {share:e}"
                );
            }
        }
    }
}

/// The tree evaluated at other points (a plate of 40 points just
/// ahead of the sheet, points inside the cloud, and far away) against
/// direct summation.
#[test]
fn tree_velocities_at_other_points_match_direct_summation() {
    let kernel = wake_kernel();
    let mut r = rng(21);
    for (name, x, y, g) in distributions() {
        let (mut tx, mut ty) = (Vec::new(), Vec::new());
        for j in 0..40 {
            tx.push(x[0] - 25.0 + 0.5 * j as f64);
            ty.push(y[0] + 0.1 * (j as f64).sin());
        }
        for _ in 0..200 {
            let k = (r() * x.len() as f64) as usize % x.len();
            tx.push(x[k] + 0.3 * (r() - 0.5));
            ty.push(y[k] + 0.3 * (r() - 0.5));
        }
        tx.push(1e4);
        ty.push(-3e3);
        let n = tx.len();
        let (mut ud, mut vd) = (vec![0.0; n], vec![0.0; n]);
        kernel.add_velocities(
            &tx,
            &ty,
            Sources {
                x: &x,
                y: &y,
                gamma: &g,
            },
            &mut ud,
            &mut vd,
        );
        let scale = largest_speed(&ud, &vd);
        for order in [12usize, 24, 32] {
            let tree = WakeTree::new(
                &kernel,
                Sources {
                    x: &x,
                    y: &y,
                    gamma: &g,
                },
                &FmmOptions {
                    order,
                    ..FmmOptions::default()
                },
            );
            let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
            tree.add_velocities(&tx, &ty, &mut u, &mut v);
            let err = largest_difference(&u, &v, &ud, &vd) / scale;
            eprintln!("{name}: other points, order {order}: {err:.1e}");
            let tol = point_tolerance(order);
            assert!(err < tol, "{name} order {order}: {err:e}");
        }
    }
}

/// A prepared region about a plate of 40 points just ahead of each
/// cloud: at the plate (all inside) the region's field against direct
/// summation, at orders 12, 24 and 32, with the tolerances of the
/// traversal; with one point outside, the traversal's own bits.
#[test]
fn prepared_region_matches_direct_summation_and_falls_back_outside() {
    let kernel = wake_kernel();
    for grouping in GROUPINGS {
        for (name, x, y, g) in distributions() {
            let sources = Sources {
                x: &x,
                y: &y,
                gamma: &g,
            };
            let (tx, ty): (Vec<f64>, Vec<f64>) = (0..40)
                .map(|j| (x[0] - 25.0 + 0.5 * j as f64, y[0] + 0.1 * (j as f64).sin()))
                .unzip();
            let n = tx.len();
            let (mut ud, mut vd) = (vec![0.0; n], vec![0.0; n]);
            kernel.add_velocities(&tx, &ty, sources, &mut ud, &mut vd);
            let scale = largest_speed(&ud, &vd);
            for order in [12usize, 24, 32] {
                let options = FmmOptions {
                    order,
                    grouping,
                    ..FmmOptions::default()
                };
                let plain = WakeTree::new(&kernel, sources, &options);
                let mut tree = plain.clone();
                tree.prepare_region((x[0] - 15.25, y[0]), 13.0);
                assert!(tree.region.as_ref().unwrap().holds(&tx, &ty));
                let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
                tree.add_velocities(&tx, &ty, &mut u, &mut v);
                let err = largest_difference(&u, &v, &ud, &vd) / scale;
                eprintln!("{name} ({grouping:?}): region, order {order}: {err:.1e}");
                let tol = point_tolerance(order);
                assert!(err < tol, "{name} {grouping:?} order {order}: {err:e}");
                // One target outside the disc: the whole set by traversal.
                let (mut ox, oy) = (tx.clone(), ty.clone());
                ox[7] = x[0] + 40.0;
                let (mut u1, mut v1) = (vec![0.0; n], vec![0.0; n]);
                let (mut u2, mut v2) = (vec![0.0; n], vec![0.0; n]);
                tree.add_velocities(&ox, &oy, &mut u1, &mut v1);
                plain.add_velocities(&ox, &oy, &mut u2, &mut v2);
                assert!(same_bits(&u1, &u2) && same_bits(&v1, &v2));
            }
        }
    }
}

/// The mirror image of a wake (`y -> -y`, circulations negated) gets
/// mirrored velocities to the last bit, on itself and at mirrored points.
#[test]
fn mirror_images_give_mirrored_velocities_exactly() {
    let kernel = wake_kernel();
    for (name, x, y, g) in distributions() {
        let (ym, gm): (Vec<f64>, Vec<f64>) = y.iter().zip(&g).map(|(a, b)| (-a, -b)).unzip();
        let (tx, ty): (Vec<f64>, Vec<f64>) = (0..40)
            .map(|j| (x[0] - 20.0 + 0.5 * j as f64, 0.2 + y[0]))
            .unzip();
        let tym: Vec<f64> = ty.iter().map(|a| -a).collect();
        for grouping in GROUPINGS {
            let options = FmmOptions {
                grouping,
                ..FmmOptions::default()
            };
            let run = |y: &[f64], g: &[f64], ty: &[f64]| {
                let tree = WakeTree::new(&kernel, Sources { x: &x, y, gamma: g }, &options);
                let (mut u, mut v) = (vec![0.0; x.len()], vec![0.0; x.len()]);
                tree.add_self_velocities(&mut u, &mut v);
                let (mut pu, mut pv) = (vec![0.0; tx.len()], vec![0.0; tx.len()]);
                tree.add_velocities(&tx, ty, &mut pu, &mut pv);
                (u, v, pu, pv)
            };
            let (a, b) = (run(&y, &g, &ty), run(&ym, &gm, &tym));
            let neg = |v: &[f64]| v.iter().map(|a| -a).collect::<Vec<f64>>();
            assert!(
                same_bits(&a.0, &b.0) && same_bits(&a.2, &b.2),
                "{name} {grouping:?}: u"
            );
            assert!(
                same_bits(&a.1, &neg(&b.1)) && same_bits(&a.3, &neg(&b.3)),
                "{name} {grouping:?}: v"
            );
        }
    }
}
