use super::*;

fn direct(z: Complex64, src: &[(Complex64, f64)]) -> Complex64 {
    src.iter().map(|&(zj, g)| g / (z - zj)).sum()
}

fn sources(c: Complex64, r: f64) -> Vec<(Complex64, f64)> {
    (0..7)
        .map(|j| {
            let t = j as f64;
            let w = Complex64::from_polar(0.9 * r * (0.3 + 0.1 * t), 1.7 * t);
            (c + w, 0.5 - 0.13 * t)
        })
        .collect()
}

fn multipole(src: &[(Complex64, f64)], c: Complex64, r: f64, p: usize) -> Vec<Complex64> {
    let mut a = vec![Complex64::new(0.0, 0.0); p];
    let x: Vec<f64> = src.iter().map(|s| s.0.re).collect();
    let y: Vec<f64> = src.iter().map(|s| s.0.im).collect();
    let g: Vec<f64> = src.iter().map(|s| s.1).collect();
    p2m(&x, &y, &g, c, r, &mut a);
    a
}

/// Every translation against the direct sum, at a separation where
/// 30 terms reach rounding.
#[test]
fn translations_reproduce_the_direct_field() {
    let p = 30;
    let t = Tables::new(p);
    let mut s = Scratch::new(p);
    let (cs, rs) = (Complex64::new(0.3, -0.2), 1.0);
    let src = sources(cs, rs);
    let a = multipole(&src, cs, rs, p);
    let z = Complex64::new(9.0, 4.0);
    let exact = direct(z, &src);
    let rel = |f: Complex64| (f - exact).norm() / exact.norm();
    assert!(rel(m2p(&a, rs, 1.0 / (z - cs))) < 1e-13);
    // M2M to a parent twice as large.
    let (cp, rp) = (Complex64::new(1.0, 0.4), 2.2);
    let mut parent = vec![Complex64::new(0.0, 0.0); p];
    m2m(&t, &mut s, &a, rs / rp, (cs - cp) / rp, &mut parent);
    assert!(rel(m2p(&parent, rp, 1.0 / (z - cp))) < 1e-13);
    // M2L to a box about z, then L2L to a smaller box, then L2P.
    let (ct, rt) = (Complex64::new(8.5, 3.6), 1.0);
    let mut b = vec![Complex64::new(0.0, 0.0); p];
    m2l(&t, &mut s, &a, 1.0 / (ct - cs), rs, rt, &mut b);
    let local = |b: &[Complex64], c: Complex64, r: f64| {
        let (mut u, mut v) = ([0.0], [0.0]);
        l2p(b, &[z.re], &[z.im], c, r, &mut u, &mut v);
        // back from the velocity to f: u - i v = (i / 2 pi) f
        Complex64::new(u[0], -v[0]) * 2.0 * std::f64::consts::PI / Complex64::i()
    };
    assert!(rel(local(&b, ct, rt)) < 1e-13);
    let (cc, rc) = (Complex64::new(8.8, 3.8), 0.5);
    let mut bc = vec![Complex64::new(0.0, 0.0); p];
    l2l(&t, &mut s, &b, rc / rt, (cc - ct) / rt, &mut bc);
    assert!(rel(local(&bc, cc, rc)) < 1e-13);
}

/// `f` with the dispatch forced to `path` on this thread.
fn on_path<T>(path: Path, f: impl FnOnce() -> T) -> T {
    FORCED.with(|c| c.set(path));
    let out = f();
    FORCED.with(|c| c.set(Path::Fastest));
    out
}

fn portable<T>(f: impl FnOnce() -> T) -> T {
    on_path(Path::Portable, f)
}

fn same(a: &[Complex64], b: &[Complex64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| x.re.to_bits() == y.re.to_bits() && x.im.to_bits() == y.im.to_bits())
}

#[test]
fn four_point_evaluations_at_once_give_the_bits_of_one_at_a_time() {
    let p = 24;
    let expansion = |seed: f64| -> Vec<Complex64> {
        (0..p)
            .map(|k| Complex64::new((seed + k as f64).sin(), (seed * 1.7 - k as f64).cos()))
            .collect()
    };
    let a: Vec<Vec<Complex64>> = (0..4).map(|q| expansion(q as f64)).collect();
    let nodes: [(&[Complex64], f64, Complex64); 4] = std::array::from_fn(|q| {
        let d = Complex64::new(30.0 + 7.0 * q as f64, -4.0 + 3.0 * q as f64);
        (a[q].as_slice(), 5.0 + q as f64, 1.0 / d)
    });
    let one_by_one = nodes.map(|(a, r, inv)| m2p(a, r, inv));
    assert!(same(
        &one_by_one,
        &portable(|| nodes.map(|(a, r, inv)| m2p(a, r, inv)))
    ));
    assert!(same(&m2p4(nodes), &one_by_one));
    assert!(same(&portable(|| m2p4(nodes)), &one_by_one));
}

/// The blocked Hankel product against the plain double loop (each
/// output summed over `k` in order, fused), for orders that leave
/// partial vectors and more than four vectors.
#[test]
fn blocked_hankel_product_is_bit_identical_to_the_plain_loop() {
    for p in [4, 9, 24, 33, 64] {
        let t = Tables::new(p);
        let ar: Vec<f64> = (0..p)
            .map(|k| (0.37 * k as f64).sin() * 0.8f64.powi(k as i32))
            .collect();
        let ai: Vec<f64> = (0..p)
            .map(|k| (0.11 * k as f64).cos() * 0.7f64.powi(k as i32))
            .collect();
        let mut s = Scratch::new(p);
        hankel(&t.hankel, t.stride, p, &ar, &ai, &mut s.br, &mut s.bi);
        for l in 0..p {
            let (mut br, mut bi) = (0.0f64, 0.0f64);
            for k in 0..p {
                let c = t.hankel[k * t.stride + l];
                br = c.mul_add(ar[k], br);
                bi = c.mul_add(ai[k], bi);
            }
            assert_eq!(s.br[l].to_bits(), br.to_bits(), "p {p}, l {l}");
            assert_eq!(s.bi[l].to_bits(), bi.to_bits(), "p {p}, l {l}");
        }
    }
}

/// Every expansion operation gives the same bits through each copy:
/// the fastest here, AVX with FMA, and the portable code.
#[test]
fn dispatched_and_portable_expansions_give_the_same_bits() {
    for p in [7usize, 24, 33] {
        let t = Tables::new(p);
        let (cs, rs) = (Complex64::new(0.3, -0.2), 1.0);
        let src: Vec<(Complex64, f64)> = (0..37)
            .map(|j| {
                let w = Complex64::from_polar(0.9 * rs * (j as f64 / 37.0), 2.3 * j as f64);
                (cs + w, 0.5 - 0.01 * j as f64)
            })
            .collect();
        let (cp, rp) = (Complex64::new(1.0, 0.4), 2.2);
        let (ct, rt) = (Complex64::new(8.5, 3.6), 1.0);
        let (cc, rc) = (Complex64::new(8.8, 3.8), 0.5);
        let z: Vec<Complex64> = (0..13)
            .map(|j| cc + Complex64::from_polar(0.4, j as f64))
            .collect();
        let run = || {
            let mut s = Scratch::new(p);
            let a = multipole(&src, cs, rs, p);
            let mut parent = vec![Complex64::new(0.0, 0.0); p];
            m2m(&t, &mut s, &a, rs / rp, (cs - cp) / rp, &mut parent);
            let mut b = vec![Complex64::new(0.0, 0.0); p];
            m2l(&t, &mut s, &parent, 1.0 / (ct - cp), rp, rt, &mut b);
            let mut bc = vec![Complex64::new(0.0, 0.0); p];
            l2l(&t, &mut s, &b, rc / rt, (cc - ct) / rt, &mut bc);
            let (x, y): (Vec<f64>, Vec<f64>) = z.iter().map(|w| (w.re, w.im)).unzip();
            let (mut u, mut v) = (vec![0.0; z.len()], vec![0.0; z.len()]);
            l2p(&bc, &x, &y, cc, rc, &mut u, &mut v);
            let far: Vec<Complex64> = z.iter().map(|w| m2p(&a, rs, 1.0 / (*w - cs))).collect();
            let uv: Vec<Complex64> = u
                .iter()
                .zip(&v)
                .map(|(a, b)| Complex64::new(*a, *b))
                .collect();
            [a, parent, b, bc, uv, far]
        };
        let plain = portable(run);
        for path in [Path::Fastest, Path::AvxFma] {
            let fast = on_path(path, run);
            for (k, (f, q)) in fast.iter().zip(&plain).enumerate() {
                assert!(same(f, q), "order {p}, stage {k}, {path:?}");
            }
        }
    }
}
