use super::*;

fn cloud(n: usize, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut x = Vec::new();
    let mut y = Vec::new();
    let mut g = Vec::new();
    for _ in 0..n {
        x.push(10.0 * next());
        y.push(0.3 * next());
        g.push(next() - 0.5);
    }
    (x, y, g)
}

#[test]
fn vectorised_matches_scalar_for_every_core() {
    let (x, y, g) = cloud(1037, 7);
    let s = Sources {
        x: &x,
        y: &y,
        gamma: &g,
    };
    // A narrow core (the scalar near pass) and a wide one (in lanes).
    for (model, radius) in [
        (CoreModel::Singular, 0.05),
        (CoreModel::Algebraic, 0.05),
        (CoreModel::LambOseen, 0.05),
        (CoreModel::LambOseen, 1.3),
    ] {
        let k = VortexKernel { model, radius };
        for i in (0..x.len()).step_by(97) {
            let (u, v) = k.velocity_at(x[i], y[i], s);
            let (us, vs) = velocity_at_scalar(&k, x[i], y[i], s);
            // (The wide core's near pairs, most of them here, are summed in
            // lanes, in another order than the scalar loop's.)
            let tol = if radius > 1.0 { 3e-14 } else { 1e-14 };
            let scale = us.abs().max(vs.abs());
            assert!((u - us).abs() <= tol * scale, "{model:?} u {u} {us}");
            assert!((v - vs).abs() <= tol * scale, "{model:?} v {v} {vs}");
        }
    }
}

#[test]
fn dispatched_simd_path_is_bit_identical_to_the_portable_lanes() {
    for n in [0, 1, 7, 8, 9, 63, 1000] {
        let (x, y, g) = cloud(n, 11);
        let s = Sources {
            x: &x,
            y: &y,
            gamma: &g,
        };
        for (d2, cut2) in [(0.0, 0.0), (0.0025, 0.0), (0.0, 0.09)] {
            for (tx, ty) in [
                (0.3, 0.1),
                (5.0, 0.2),
                (x.first().copied().unwrap_or(0.0), 0.0),
            ] {
                let a = far_sum(tx, ty, s, d2, cut2);
                let b = far_sum_reference(tx, ty, s, d2, cut2);
                assert_eq!(a.0.to_bits(), b.0.to_bits());
                assert_eq!(a.1.to_bits(), b.1.to_bits());
                assert_eq!(a.2.to_bits(), b.2.to_bits());
            }
        }
    }
}

/// Largest error of `(u, v)` against the plain scalar loop over all
/// sources, relative to the largest speed, and relative to each
/// target's sum of the moduli of its terms (the sum's condition).
fn against_scalar(
    k: &VortexKernel,
    x: &[f64],
    y: &[f64],
    g: &[f64],
    u: &[f64],
    v: &[f64],
) -> (f64, f64) {
    let s = Sources { x, y, gamma: g };
    let (mut worst, mut worst_terms, mut scale) = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..x.len() {
        let (us, vs) = velocity_at_scalar(k, x[i], y[i], s);
        let terms: f64 = (0..x.len())
            .map(|j| {
                let (a, b) = k.unit_velocity(x[i], y[i], x[j], y[j]);
                (g[j] * a).abs() + (g[j] * b).abs()
            })
            .sum();
        let e = (u[i] - us).abs().max((v[i] - vs).abs());
        worst = worst.max(e);
        worst_terms = worst_terms.max(e / terms);
        scale = scale.max(us.abs()).max(vs.abs());
    }
    (worst / scale, worst_terms)
}

#[test]
fn symmetric_self_induction_matches_the_scalar_loop() {
    // Spread out (mostly far pairs) and packed (many pairs inside the
    // Lamb-Oseen cut-off) clouds, sizes around the lane width.
    for (n, spread) in [(1037usize, 1.0), (9, 1.0), (300, 0.02), (2500, 0.3)] {
        let (mut x, mut y, g) = cloud(n, 5);
        for k in 0..n {
            x[k] *= spread;
            y[k] *= spread;
        }
        for (model, radius) in [
            (CoreModel::Singular, 0.05),
            (CoreModel::Algebraic, 0.05),
            (CoreModel::LambOseen, 0.05),
            (CoreModel::LambOseen, 0.6 * spread),
        ] {
            let k = VortexKernel { model, radius };
            let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
            k.add_self_velocities(&x, &y, &g, &mut u, &mut v);
            let (rel, cond) = against_scalar(&k, &x, &y, &g, &u, &v);
            eprintln!(
                "symmetric kernel, {n} vortices x{spread}, {model:?} {radius}: {rel:.1e} of the largest speed, {cond:.1e} of the terms' moduli"
            );
            assert!(
                rel <= 1e-14 && cond <= 1e-14,
                "{model:?} {n}: {rel:e} {cond:e}"
            );
        }
    }
}

#[test]
fn symmetric_self_induction_has_the_same_bits_on_every_path_and_thread_count() {
    let (x, y, g) = cloud(3001, 9);
    let k = VortexKernel {
        model: CoreModel::LambOseen,
        radius: 0.05,
    };
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let (mut u, mut v) = (vec![0.0; x.len()], vec![0.0; x.len()]);
            k.add_self_velocities(&x, &y, &g, &mut u, &mut v);
            (u, v)
        })
    };
    let (a, b) = (run(1), run(2));
    assert!(same_bits(&a.0, &b.0) && same_bits(&a.1, &b.1));
    // The dispatched rows against the portable lanes.
    let s = Sources {
        x: &x,
        y: &y,
        gamma: &g,
    };
    for rows in [1usize, 7, 8, 100, 3000] {
        let (mut u1, mut v1) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        let (mut u2, mut v2) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        k.add_pairs_of_rows(s, rows, &mut u1, &mut v1);
        k.pairs_of_rows_with(s, rows, &mut u2, &mut v2, sym_row_portable);
        assert!(same_bits(&u1, &u2) && same_bits(&v1, &v2), "{rows} rows");
    }
    // Two disjoint sets of lengths that are not multiples of the lanes.
    let part = |r: std::ops::Range<usize>| Sources {
        x: &x[r.clone()],
        y: &y[r.clone()],
        gamma: &g[r],
    };
    let (a, b) = (part(0..13), part(13..x.len()));
    let (mut u1, mut v1) = (vec![0.0; x.len()], vec![0.0; x.len()]);
    let (mut u2, mut v2) = (vec![0.0; x.len()], vec![0.0; x.len()]);
    let (u1a, u1b) = u1.split_at_mut(13);
    let (v1a, v1b) = v1.split_at_mut(13);
    k.add_pairs_between(a, b, (u1a, v1a), (u1b, v1b));
    let (u2a, u2b) = u2.split_at_mut(13);
    let (v2a, v2b) = v2.split_at_mut(13);
    k.pairs_between_with(a, b, (u2a, v2a), (u2b, v2b), sym_row_portable);
    assert!(same_bits(&u1, &u2) && same_bits(&v1, &v2));
}

#[test]
fn over_targets_kernel_matches_the_scalar_loop_and_its_portable_lanes() {
    let (x, y, g) = cloud(203, 13);
    let (tx, ty, _) = cloud(1030, 17);
    let s = Sources {
        x: &x[..20],
        y: &y[..20],
        gamma: &g[..20],
    };
    let k = VortexKernel {
        model: CoreModel::LambOseen,
        radius: 0.05,
    };
    let (mut u, mut v) = (vec![0.0; tx.len()], vec![0.0; tx.len()]);
    k.add_velocities_over_targets(&tx, &ty, s, &mut u, &mut v);
    for i in 0..tx.len() {
        let (us, vs) = velocity_at_scalar(&k, tx[i], ty[i], s);
        let scale = us.abs().max(vs.abs());
        assert!((u[i] - us).abs() <= 1e-14 * scale && (v[i] - vs).abs() <= 1e-14 * scale);
    }
    let (d2, cut2) = k.far_parameters();
    for i in (0..1000).step_by(8) {
        let a = far_sum_over_targets(&tx[i..i + 8], &ty[i..i + 8], s, d2, cut2);
        let b = far_sum_over_targets_portable(&tx[i..i + 8], &ty[i..i + 8], s, d2, cut2);
        for l in 0..8 {
            assert_eq!(a.0[l].to_bits(), b.0[l].to_bits());
            assert_eq!(a.1[l].to_bits(), b.1[l].to_bits());
            assert_eq!(a.2[l].to_bits(), b.2[l].to_bits());
        }
    }
}

/// The paths the dispatch picks on processors without AVX-512 (AVX
/// with FMA, and the portable lanes compiled with FMA), run directly
/// where this processor has the features: the portable bits.
#[cfg(target_arch = "x86_64")]
#[test]
fn fma_paths_without_avx512_give_the_portable_bits() {
    if !std::arch::is_x86_feature_detected!("avx") || !std::arch::is_x86_feature_detected!("fma") {
        eprintln!("no AVX with FMA here: nothing to compare");
        return;
    }
    let (x, y, g) = cloud(1003, 5);
    let k = VortexKernel {
        model: CoreModel::LambOseen,
        radius: 0.05,
    };
    let (d2, cut2) = k.far_parameters();
    let s = Sources {
        x: &x,
        y: &y,
        gamma: &g,
    };
    for (dd, cc) in [(0.0, 0.0), (0.0025, 0.0), (d2, cut2)] {
        for i in (0..x.len()).step_by(97) {
            // SAFETY: AVX and FMA detected above.
            let a = unsafe { simd::far_sum_avx(x[i], y[i], s, dd, cc) };
            let b = far_sum_reference(x[i], y[i], s, dd, cc);
            assert_eq!(
                (a.0.to_bits(), a.1.to_bits()),
                (b.0.to_bits(), b.1.to_bits())
            );
            assert_eq!(a.2.to_bits(), b.2.to_bits());
        }
        for i in (0..992).step_by(8) {
            let (tx, ty) = (&x[i..i + 8], &y[i..i + 8]);
            // SAFETY: FMA detected above.
            let a = unsafe { simd::far_sum_over_targets_fma(tx, ty, s, dd, cc) };
            let b = far_sum_over_targets_portable(tx, ty, s, dd, cc);
            assert!(same_bits(&a.0, &b.0) && same_bits(&a.1, &b.1) && same_bits(&a.2, &b.2));
        }
    }
    let n = x.len();
    let (mut u1, mut v1) = (vec![0.0; n], vec![0.0; n]);
    let (mut u2, mut v2) = (vec![0.0; n], vec![0.0; n]);
    // SAFETY: FMA detected above.
    unsafe { simd::pairs_of_rows_fma(&k, s, 500, &mut u1, &mut v1) };
    k.pairs_of_rows_with(s, 500, &mut u2, &mut v2, sym_row_portable);
    assert!(same_bits(&u1, &u2) && same_bits(&v1, &v2));
    // And the AVX-512 rows, where there are some, against both.
    if std::arch::is_x86_feature_detected!("avx512f") {
        let (mut u3, mut v3) = (vec![0.0; n], vec![0.0; n]);
        k.add_pairs_of_rows(s, 500, &mut u3, &mut v3);
        assert!(same_bits(&u1, &u3) && same_bits(&v1, &v3));
    }
    let (a, b) = split_after(s, 0);
    let (mut ua, mut va, mut ub, mut vb) = (
        vec![0.0; 1],
        vec![0.0; 1],
        vec![0.0; n - 1],
        vec![0.0; n - 1],
    );
    // SAFETY: FMA detected above.
    unsafe { simd::pairs_between_fma(&k, a, b, (&mut ua, &mut va), (&mut ub, &mut vb)) };
    let (mut ua2, mut va2, mut ub2, mut vb2) = (
        vec![0.0; 1],
        vec![0.0; 1],
        vec![0.0; n - 1],
        vec![0.0; n - 1],
    );
    k.pairs_between_with(
        a,
        b,
        (&mut ua2, &mut va2),
        (&mut ub2, &mut vb2),
        sym_row_portable,
    );
    assert!(same_bits(&ua, &ua2) && same_bits(&va, &va2));
    assert!(same_bits(&ub, &ub2) && same_bits(&vb, &vb2));
}

#[test]
fn point_vortex_law_and_cores() {
    // A clockwise unit vortex at the origin: at (0, 1) the flow goes +x
    // with speed 1/(2 pi).
    let k = VortexKernel::SINGULAR;
    let (u, v) = k.unit_velocity(0.0, 1.0, 0.0, 0.0);
    assert!((u - 1.0 / (2.0 * PI)).abs() < 1e-15 && v.abs() < 1e-15);
    let lo = VortexKernel {
        model: CoreModel::LambOseen,
        radius: 0.1,
    };
    // Far outside the core the Gaussian core is exactly singular ...
    assert_eq!(lo.weight(0.7 * 0.7), 1.0 / (0.7 * 0.7));
    // ... and near the centre it is solid-body rotation: w -> 1/delta^2.
    assert!((lo.weight(1e-12) - 100.0).abs() < 1e-6);
    let al = VortexKernel {
        model: CoreModel::Algebraic,
        radius: 0.1,
    };
    assert!((al.weight(1.0) - 1.0 / 1.01).abs() < 1e-15);
    assert_eq!(k.weight(0.0), 0.0);
}

/// A pair of vortices `a`, `b` at the Gaussian cut-off, placed where
/// `r^2` rounds to one side of `cut2` computed plainly and to the other
/// computed fused, and a vortex of no strength just by `a` (so that `a`'s
/// row has a near pair): every path (per target, symmetric pairs, over
/// targets, pairs between) gives at `a` the velocity of `b` once, the
/// point-vortex `1 / (2 pi r)` (it was counted twice, or not at all).
#[test]
fn a_pair_at_the_cut_off_is_counted_once() {
    let k = VortexKernel {
        model: CoreModel::LambOseen,
        radius: 0.05,
    };
    let (_, cut2) = k.far_parameters();
    let expected = |dx: f64, dy: f64| 1.0 / (2.0 * PI * dx.hypot(dy));
    let speed = |u: f64, v: f64| u.hypot(v);
    let mut checked = [0; 2];
    for i in 1..4000 {
        let dx = 0.3 * i as f64 / 4000.0;
        let dy0 = (cut2 - dx * dx).sqrt();
        for ulps in -4i64..=4 {
            let dy = f64::from_bits((dy0.to_bits() as i64 + ulps) as u64);
            let (plain, fused) = (dx * dx + dy * dy, dx.mul_add(dx, dy * dy));
            if (plain <= cut2) == (fused <= cut2) {
                continue;
            }
            checked[usize::from(fused <= cut2)] += 1;
            // a at the origin (exactly: the offsets are the pair's).
            let x = [0.0, dx, -0.03 * dx];
            let y = [0.0, dy, -0.03 * dy];
            let g = [1.0, 1.0, 0.0];
            let all = Sources {
                x: &x,
                y: &y,
                gamma: &g,
            };
            let others = Sources {
                x: &x[1..],
                y: &y[1..],
                gamma: &g[1..],
            };
            let want = expected(dx, dy);
            let (u, v) = k.velocity_at(0.0, 0.0, others);
            let ratios = [
                speed(u, v) / want,
                {
                    let (mut u, mut v) = (vec![0.0; 3], vec![0.0; 3]);
                    k.add_velocities(&x, &y, all, &mut u, &mut v);
                    speed(u[0], v[0]) / want
                },
                {
                    let (mut u, mut v) = (vec![0.0], vec![0.0]);
                    k.add_velocities_over_targets(&x[..1], &y[..1], others, &mut u, &mut v);
                    speed(u[0], v[0]) / want
                },
                {
                    let me = Sources {
                        x: &x[..1],
                        y: &y[..1],
                        gamma: &g[..1],
                    };
                    let (mut ua, mut va, mut ub, mut vb) =
                        (vec![0.0], vec![0.0], vec![0.0; 2], vec![0.0; 2]);
                    k.add_pairs_between(me, others, (&mut ua, &mut va), (&mut ub, &mut vb));
                    speed(ua[0], va[0]) / (2.0 * PI) / want
                },
            ];
            for (path, r) in [
                "per target",
                "self-induction",
                "over targets",
                "pairs between",
            ]
            .iter()
            .zip(ratios)
            {
                assert!((r - 1.0).abs() < 1e-12, "{path} at ({dx:e}, {dy:e}): {r}");
            }
        }
    }
    eprintln!(
        "offsets checked: plain inside, fused outside {}; the reverse {}",
        checked[0], checked[1]
    );
    assert!(checked[0] > 0 && checked[1] > 0, "{checked:?}");
}

#[test]
fn wide_core_weight_matches_the_library_expm1() {
    let k = VortexKernel {
        model: CoreModel::LambOseen,
        radius: 1.3,
    };
    let inv_d2 = 1.0 / (1.3 * 1.3);
    let cut2 = 36.0 * 1.3 * 1.3;
    let mut worst: f64 = 0.0;
    for i in 1..=20000 {
        let r2 = cut2 * (i as f64 / 20000.0).powi(3);
        let a = super::near::weight(r2, inv_d2, cut2);
        let b = k.weight(r2);
        worst = worst.max(((a - b) / b).abs());
    }
    println!("worst {worst:e}");
    assert!(worst < 4e-15, "worst relative difference {worst:e}");
}

/// The wide core's near pass gives the same bits on the dispatched path
/// (AVX-512 intrinsics where the processor has them) as in the portable
/// lanes, one way and both ways, with a remainder group of every length
/// (against the scalar loop: `vectorised_matches_scalar_for_every_core`).
#[test]
fn wide_core_near_pass_has_the_same_bits_on_every_path() {
    let delta = 1.3;
    let (inv_d2, cut2) = (1.0 / (delta * delta), 36.0 * delta * delta);
    for n in [1usize, 7, 8, 9, 61] {
        let (x, y, g) = cloud(n, 11);
        let s = Sources {
            x: &x,
            y: &y,
            gamma: &g,
        };
        for (tx, ty) in [(0.3, 0.1), (5.0, 0.2), (40.0, 0.0)] {
            let a = super::near::near_sum(tx, ty, s, inv_d2, cut2);
            let b = super::near::near_sum_lanes(tx, ty, s, inv_d2, cut2);
            assert_eq!(
                (a.0.to_bits(), a.1.to_bits()),
                (b.0.to_bits(), b.1.to_bits())
            );
            let me = (tx, ty, 0.7);
            let (mut o1, mut u1, mut v1) = ((0.0, 0.0), vec![0.1; n], vec![0.2; n]);
            let (mut o2, mut u2, mut v2) = ((0.0, 0.0), vec![0.1; n], vec![0.2; n]);
            super::near::near_row(
                me,
                s,
                inv_d2,
                cut2,
                (&mut o1.0, &mut o1.1),
                &mut u1,
                &mut v1,
            );
            super::near::near_row_lanes(
                me,
                s,
                inv_d2,
                cut2,
                (&mut o2.0, &mut o2.1),
                &mut u2,
                &mut v2,
            );
            assert!(
                same_bits(&[o1.0, o1.1], &[o2.0, o2.1])
                    && same_bits(&u1, &u2)
                    && same_bits(&v1, &v2)
            );
        }
    }
}

/// The few vortices' self-velocities, in two blocks, are the single
/// block's to round-off, and independent of the thread count.
#[test]
fn a_few_vortices_in_two_blocks_match_one() {
    let k = VortexKernel {
        model: CoreModel::LambOseen,
        radius: 1.3,
    };
    for n in [5, 31, 32, 100, 255] {
        let (x, y, g) = cloud(n, 11);
        let (mut u1, mut v1) = (vec![0.0; n], vec![0.0; n]);
        k.add_self_velocities(&x, &y, &g, &mut u1, &mut v1);
        let (mut u2, mut v2) = (vec![0.0; n], vec![0.0; n]);
        k.add_self_velocities_of_few(&x, &y, &g, &mut u2, &mut v2);
        let scale = u1.iter().chain(&v1).fold(0f64, |m, a| m.max(a.abs()));
        for i in 0..n {
            assert!((u1[i] - u2[i]).abs() <= 1e-14 * scale, "n {n} u {i}");
            assert!((v1[i] - v2[i]).abs() <= 1e-14 * scale, "n {n} v {i}");
        }
        let (mut u3, mut v3) = (vec![0.0; n], vec![0.0; n]);
        rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(|| k.add_self_velocities_of_few(&x, &y, &g, &mut u3, &mut v3));
        assert_eq!((u2, v2), (u3, v3), "n {n}");
    }
}
