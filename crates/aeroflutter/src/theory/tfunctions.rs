//! Theodorsen's geometric functions of a flap's hinge (NACA Report 496).

/// Theodorsen's geometric functions `T_1 .. T_14` of the hinge `c` and the
/// elastic axis `a` (NACA Report 496), `t[i]` for `T_i` (`t[0]` unused).
pub fn t_functions(c: f64, a: f64) -> [f64; 15] {
    let s = (1.0 - c * c).sqrt();
    let f = c.acos();
    let mut t = [0.0; 15];
    t[1] = -(2.0 + c * c) / 3.0 * s + c * f;
    t[2] = c * (1.0 - c * c) - s * (1.0 + c * c) * f + c * f * f;
    t[3] = -(0.125 + c * c) * f * f + 0.25 * c * s * f * (7.0 + 2.0 * c * c)
        - 0.125 * (1.0 - c * c) * (5.0 * c * c + 4.0);
    t[4] = -f + c * s;
    t[5] = -(1.0 - c * c) - f * f + 2.0 * c * s * f;
    t[6] = t[2];
    t[7] = -(0.125 + c * c) * f + 0.125 * c * s * (7.0 + 2.0 * c * c);
    t[8] = -s * (2.0 * c * c + 1.0) / 3.0 + c * f;
    t[9] = 0.5 * (s * s * s / 3.0 + a * t[4]);
    t[10] = s + f;
    t[11] = f * (1.0 - 2.0 * c) + s * (2.0 - c);
    t[12] = s * (2.0 + c) - f * (2.0 * c + 1.0);
    t[13] = 0.5 * (-t[7] - (c - a) * t[1]);
    t[14] = 1.0 / 16.0 + 0.5 * a * c;
    t
}
