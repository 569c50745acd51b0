//! Dense linear algebra of the inverse kinematics (crate-private): [`pinv`], the
//! Moore–Penrose pseudo-inverse with numpy's cut-off, and [`pinv_solve_qr`], the
//! allocation-free least-squares step used when the Jacobian is well conditioned.

use nalgebra::{DMatrix, Vector6};

/// numpy's default `rcond` for `numpy.linalg.pinv`: singular values `≤ 1e-15 · σ_max` are
/// treated as zero.
pub(crate) const PINV_RCOND: f64 = 1e-15;

/// The Moore–Penrose pseudo-inverse `A⁺` (n×m for an m×n `A`), computed as numpy's
/// `pinv(A)`: from the SVD `A = U Σ Vᵀ`, `A⁺ = V Σ⁺ Uᵀ`, where `Σ⁺` inverts the singular
/// values `σ > 1e-15 · σ_max` and zeroes the others.
///
/// The SVD is a one-sided Jacobi (Hestenes) SVD, accurate to a few ulps for the small
/// matrices used here (nalgebra's general SVD leaves reconstruction errors up to ~1e-10 on
/// 3×3 and 6×3 matrices). An empty `A` gives the empty n×m matrix; a matrix with a
/// non-finite entry gives an n×m matrix of NaN (numpy raises instead; NaN propagates here as
/// everywhere in the crate).
pub(crate) fn pinv(a: &DMatrix<f64>) -> DMatrix<f64> {
    let (m, n) = a.shape();
    if m == 0 || n == 0 {
        return DMatrix::zeros(n, m);
    }
    if !a.iter().all(|x| x.is_finite()) {
        return DMatrix::from_element(n, m, f64::NAN);
    }
    if m < n {
        // (Aᵀ)⁺ = (A⁺)ᵀ: orthogonalise the shorter dimension.
        return pinv(&a.transpose()).transpose();
    }
    // Scale to unit max-norm so no product below overflows or underflows: (A/c)⁺ = c A⁺.
    let scale = a.amax();
    if scale == 0.0 {
        return DMatrix::zeros(n, m);
    }
    let mut g = a / scale;
    let mut v = DMatrix::<f64>::identity(n, n);
    // One-sided Jacobi: rotate pairs of columns of G = A V until they are orthogonal; then
    // G = U Σ with σ_k = ‖g_k‖.
    for _sweep in 0..100 {
        let mut rotated = false;
        for p in 0..n - 1 {
            for q in p + 1..n {
                let alpha = g.column(p).norm_squared();
                let beta = g.column(q).norm_squared();
                let gamma = g.column(p).dot(&g.column(q));
                if gamma == 0.0 || gamma.abs() <= f64::EPSILON * (alpha * beta).sqrt() {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + zeta.hypot(1.0));
                let c = 1.0 / t.hypot(1.0);
                let s = c * t;
                for mat in [&mut g, &mut v] {
                    for i in 0..mat.nrows() {
                        let (xp, xq) = (mat[(i, p)], mat[(i, q)]);
                        mat[(i, p)] = c * xp - s * xq;
                        mat[(i, q)] = s * xp + c * xq;
                    }
                }
            }
        }
        if !rotated {
            break;
        }
    }
    let sigma: Vec<f64> = (0..n).map(|k| g.column(k).norm()).collect();
    let smax = sigma.iter().copied().fold(0.0_f64, f64::max);
    let cutoff = PINV_RCOND * smax;
    // A⁺ = Σ_k v_k u_kᵀ / σ_k = Σ_k v_k g_kᵀ / σ_k² over the kept singular values.
    let mut out = DMatrix::zeros(n, m);
    for (k, &sk) in sigma.iter().enumerate() {
        if sk > cutoff {
            out.ger(1.0 / (sk * sk * scale), &v.column(k), &g.column(k), 1.0);
        }
    }
    out
}

/// Below this ratio `|r_kk| / |r_11|` of the pivoted QR's diagonal, [`pinv_solve_qr`]
/// declines and the caller uses the SVD pseudo-inverse.
const QR_RCOND: f64 = 1e-3;

/// 2^-600 and 2^600: the band of the largest squared column norm of `J` in which
/// [`pinv_solve_qr`] factorises `J` unscaled.
const TWO_M600: f64 = 2.409919865102884e-181;
const TWO_P600: f64 = 4.149515568880993e180;

/// `a` divided by the power of two that is at most `max|a_i|` (and more than half of it),
/// which is returned; `None`, `a` unchanged, if an entry is not finite or all are 0. Exact:
/// times the reciprocal, or divided by the power itself when the reciprocal overflows
/// (a subnormal power).
#[cold]
#[inline(never)]
fn scale_to_unit(a: &mut [f64]) -> Option<f64> {
    let mut amax = 0.0f64;
    for e in a.iter() {
        if !e.is_finite() {
            return None;
        }
        amax = amax.max(e.abs());
    }
    if amax == 0.0 {
        return None;
    }
    let c = if amax >= f64::MIN_POSITIVE {
        f64::from_bits(amax.to_bits() & 0x7ff0_0000_0000_0000)
    } else {
        f64::from_bits(1u64 << (63 - amax.to_bits().leading_zeros()))
    };
    divide_by_pow2(a, c);
    Some(c)
}

/// `a / c` for a power of two `c`, exactly (times `1/c`, or divided when `1/c` overflows).
fn divide_by_pow2(a: &mut [f64], c: f64) {
    let inv = 1.0 / c;
    for e in a.iter_mut() {
        *e = if inv.is_finite() { *e * inv } else { *e / c };
    }
}

/// `x = J⁺ V` for a 6×n `J` (the column-major slice `j`, 6n numbers) without the SVD, when
/// `J` has full rank and is well conditioned: Householder QR with column pivoting of the
/// tall one of `J` (n ≤ 6: the least-squares solution `x = P R⁻¹ Qᵀ V`) and `Jᵀ` (n > 6:
/// the minimum-norm solution `x = Q R⁻ᵀ Pᵀ V`). For such `J` the pseudo-inverse's cut-off
/// (σ ≤ 1e-15 σ_max) drops nothing, and `J⁺V` is exactly the least-squares /
/// minimum-norm solution, so both stable methods agree to rounding (times the condition
/// number, which the check below keeps under ~1e3: near-singular Jacobians, where rounding
/// differences would be amplified, take the SVD path).
///
/// Scaling: when the largest squared column norm of `J` lies outside [2^-600, 2^600], the
/// factorisation starts again on `J / c`, `c` the power of two with `c ≤ max|J_ij| < 2c`,
/// and returns `(J/c)⁺ V / c`. Scaling by a power of two is exact, so this is the unscaled
/// computation without its under- and overflows: unscaled, the squared column norms of a
/// tiny `J` (entries below ~1e-154) lose their digits to underflow (a well-conditioned 6×3
/// `J` of size 1e-160 was accepted with a step wrong in the fifth digit) and those of a huge
/// one (above ~1e154) overflow. Inside the band `J` is used as it is: what can underflow
/// there is below 2^-600 relative to the largest column and changes neither the decision
/// nor an accepted step, and the common case pays one comparison.
///
/// `work` holds at least 6n numbers, `x` n. Returns `false`, leaving `x` unspecified, when
/// n = 0, an entry is not finite, `J` = 0, or the pivoted diagonal says
/// `|r_kk| < 1e-3 |r_11|` (ill conditioned or rank deficient): then the caller falls back to
/// [`pinv`]. Accepting means `σ_min ≥ |r_kk| / 21.4` (pivoted QR, k ≤ 6) and
/// `σ_max ≤ √6 |r_11|`, so `σ_min > 1.9·10⁻⁵ σ_max`, far above the pseudo-inverse's cut-off
/// (rounding moves this by a few ε): the fast path never stands in for a `J⁺` that drops a
/// singular value, whether from duplicate or parallel axes or tiny columns. Allocates nothing.
pub(crate) fn pinv_solve_qr(j: &[f64], v: &Vector6<f64>, work: &mut [f64], x: &mut [f64]) -> bool {
    let n = j.len() / 6;
    if n == 0 || !v.iter().all(|e| e.is_finite()) {
        return false;
    }
    let wide = n > 6;
    let (m, k) = if wide { (n, 6) } else { (6, n) };
    let a = &mut work[..m * k];
    if wide {
        for i in 0..n {
            for c in 0..6 {
                a[i + m * c] = j[c + 6 * i];
            }
        }
    } else {
        a.copy_from_slice(j);
    }
    let mut perm = [0usize; 6];
    let mut tau = [0.0f64; 6];
    let mut diag = [0.0f64; 6];
    for (c, p) in perm.iter_mut().enumerate().take(k) {
        *p = c;
    }
    // The power of two J has been divided by (1: unscaled).
    let mut pow2 = 1.0;
    let mut step = 0;
    while step < k {
        // Pivot: the remaining column of largest norm below row `step`.
        let mut best = step;
        let mut best_norm = -1.0;
        for c in step..k {
            let col = &a[m * c + step..m * c + m];
            let nrm: f64 = col.iter().map(|e| e * e).sum();
            if !nrm.is_finite() {
                best_norm = f64::INFINITY;
                break;
            }
            if nrm > best_norm {
                best_norm = nrm;
                best = c;
            }
        }
        if step == 0 && pow2 == 1.0 && !(TWO_M600..=TWO_P600).contains(&best_norm) {
            // Too small or too large to square safely (or not finite): start again on J/c.
            match scale_to_unit(a) {
                Some(c) => pow2 = c,
                None => return false,
            }
            continue;
        }
        if !best_norm.is_finite() {
            return false;
        }
        if best != step {
            for i in 0..m {
                a.swap(i + m * step, i + m * best);
            }
            perm.swap(step, best);
        }
        // Householder reflector H = I − τ u uᵀ (u₀ = 1) with H a[step.., step] = β e₁.
        let alpha = best_norm.sqrt();
        let x0 = a[step + m * step];
        if alpha == 0.0 {
            return false;
        }
        let beta = if x0 >= 0.0 { -alpha } else { alpha };
        let t = (beta - x0) / beta;
        let scale = 1.0 / (x0 - beta);
        for i in step + 1..m {
            a[i + m * step] *= scale;
        }
        a[step + m * step] = beta;
        tau[step] = t;
        diag[step] = beta;
        for c in step + 1..k {
            let mut s = a[step + m * c];
            for i in step + 1..m {
                s += a[i + m * step] * a[i + m * c];
            }
            s *= t;
            a[step + m * c] -= s;
            for i in step + 1..m {
                a[i + m * c] -= s * a[i + m * step];
            }
        }
        step += 1;
    }
    if diag[k - 1].abs() < QR_RCOND * diag[0].abs() {
        return false;
    }
    // Apply u (stored below the diagonal of column `step`, u₀ = 1) as H to b[step..].
    let reflect = |a: &[f64], b: &mut [f64], step: usize| {
        let mut s = b[step];
        for i in step + 1..m {
            s += a[i + m * step] * b[i];
        }
        s *= tau[step];
        b[step] -= s;
        for i in step + 1..m {
            b[i] -= s * a[i + m * step];
        }
    };
    if wide {
        // Rᵀ y = Pᵀ V (forward substitution), then x = Q [y; 0].
        x.fill(0.0);
        for r in 0..6 {
            let mut s = v[perm[r]];
            for c in 0..r {
                s -= a[c + m * r] * x[c];
            }
            x[r] = s / diag[r];
        }
        for step in (0..6).rev() {
            reflect(a, x, step);
        }
    } else {
        // Qᵀ V, then R z = (Qᵀ V)[..k] (back substitution), x = P z.
        let mut b = [v[0], v[1], v[2], v[3], v[4], v[5]];
        for step in 0..k {
            reflect(a, &mut b, step);
        }
        let mut z = [0.0f64; 6];
        for r in (0..k).rev() {
            let mut s = b[r];
            for c in r + 1..k {
                s -= a[r + m * c] * z[c];
            }
            z[r] = s / diag[r];
        }
        for c in 0..k {
            x[perm[c]] = z[c];
        }
    }
    if pow2 != 1.0 {
        // x solved (J/c) x = V, i.e. x = c J⁺V.
        divide_by_pow2(x, pow2);
    }
    x.iter().all(|e| e.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    #[test]
    fn pinv_of_full_rank_tall_matrix_is_left_inverse() {
        // numpy.linalg.pinv([[1,2],[3,4],[5,6]]) =
        // [[-1.33333333, -0.33333333, 0.66666667], [1.08333333, 0.33333333, -0.41666667]]
        let a = DMatrix::from_row_slice(3, 2, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let p = pinv(&a);
        let expected = DMatrix::from_row_slice(
            2,
            3,
            &[
                -4.0 / 3.0,
                -1.0 / 3.0,
                2.0 / 3.0,
                13.0 / 12.0,
                1.0 / 3.0,
                -5.0 / 12.0,
            ],
        );
        assert!((p - expected).amax() < 1e-12);
    }

    #[test]
    #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
    fn pinv_matches_numpy_on_random_matrices() {
        // numpy 2.4.6: np.random.default_rng(7).normal(size=...) then np.linalg.pinv
        let a64 = DMatrix::from_row_slice(
            6,
            4,
            &[
                0.0012301533574825742,
                0.2987455375084699,
                -0.2741378553622176,
                -0.8905918387572742,
                -0.45467078517172255,
                -0.9916465549964624,
                0.060143602597438485,
                1.3402152455545335,
                -0.49220651855132963,
                -0.6204748998199404,
                0.4898420501851982,
                0.35688700816006075,
                0.10541424899789856,
                -0.9304680447082047,
                -0.02925182246327349,
                0.6953031944582878,
                -1.344214547285082,
                -0.45761576104021817,
                -1.901222739800844,
                -1.289537739784976,
                -1.8417350377917323,
                -0.23509113107468127,
                -1.2674464814437032,
                0.2712643588217015,
            ],
        );
        let a64_pinv = DMatrix::from_row_slice(
            4,
            6,
            &[
                -0.08755938574873755,
                0.0780456970612201,
                -0.7361692775353468,
                0.4383089046955208,
                0.08890664294917222,
                -0.4053520599545365,
                -0.11541695983269813,
                -0.18552600027751717,
                -0.5078283147641932,
                -0.48549855941290726,
                -0.4188038791562978,
                0.4593231175602358,
                0.18560901687620557,
                -0.1562522701120716,
                1.0508870576771505,
                -0.3443967580383374,
                -0.20850791509034736,
                -0.10968284738586234,
                -0.31372442088958613,
                0.2723325396959663,
                -0.6000173180869581,
                0.08456405328149516,
                -0.3256678457074446,
                0.3354481267281629,
            ],
        );
        // numpy 2.4.6: np.random.default_rng(7).normal(size=...) then np.linalg.pinv
        let a67 = DMatrix::from_row_slice(
            6,
            7,
            &[
                0.15675108662422516,
                -0.18693094462995438,
                -2.516759710820513,
                -0.5386928958466366,
                -0.048500945401071985,
                0.11330898600330756,
                -1.5301357655053935,
                -0.47775327603393064,
                -0.9785190780566395,
                -0.8088372394255993,
                1.0608986233860787,
                -0.8075346753318965,
                -0.0325217049455206,
                0.8843898673831739,
                -0.583600432743302,
                -0.11170194958415963,
                0.11046414324948059,
                0.06378177425506196,
                -1.2250558264176934,
                0.0761402303770081,
                1.3588234217415376,
                -1.5471446781284823,
                0.8593826880215982,
                0.11935402569658124,
                -0.6414703941072214,
                2.000416546342423,
                0.7622597120847118,
                -1.1992889021052233,
                0.07451622877146342,
                0.5766895836701853,
                -0.1887821253507493,
                0.682910267195206,
                -0.06651732014941557,
                0.6672475608343279,
                1.438522591656152,
                -0.6756622510056528,
                0.20313861038960904,
                -0.46330757653841514,
                0.12726841122583082,
                -1.18719452785014,
                -0.5793015965026732,
                -0.1961959728044967,
            ],
        );
        let a67_pinv = DMatrix::from_row_slice(
            7,
            6,
            &[
                0.08623799694065172,
                -0.2548740662085569,
                -0.24763404014587054,
                -0.3621622288362247,
                0.167632867143554,
                -0.21344216197826008,
                -0.03547662834337657,
                -0.4645219321488522,
                -0.3201256763944827,
                0.007768118842179753,
                0.6289849693336126,
                0.6438496689975497,
                -0.3294633474573517,
                -0.08320689025108875,
                -0.011152235215117844,
                -0.0047700550144587385,
                -0.2194955123133318,
                -0.00019734160418577722,
                -0.29384147977623315,
                0.4700549100497848,
                -0.9287655176872487,
                -0.02146527336993092,
                0.394961939624587,
                0.513650781297706,
                -0.04952261455436086,
                0.1707101974787411,
                -0.2571283148785316,
                0.15577103369346684,
                0.05771395452502154,
                -0.29413170764193497,
                0.18065711547722474,
                -0.04341193236339063,
                0.37463156456033325,
                0.11154193720387064,
                0.11192589722787082,
                -0.43283736275286117,
                0.019927607073516287,
                -0.0066140032405386595,
                0.39495283716717083,
                -0.01932474974596399,
                0.16876749441475067,
                -0.3037604834435492,
            ],
        );
        let a63 = DMatrix::from_row_slice(
            6,
            3,
            &[
                0.8987638721004078,
                1.145222007454132,
                2.0439858795545396,
                -1.323527792484255,
                -0.7946423659870495,
                -2.1181701584713046,
                0.6469034225734218,
                -1.9924197841744944,
                -1.3455163616010726,
                -0.46316986495236695,
                -0.09728692567008902,
                -0.560456790622456,
                1.2570149772868198,
                0.6894039005707556,
                1.9464188778575755,
                -0.32721342022219785,
                -0.3685758940999591,
                -0.695789314322157,
            ],
        );
        let a63_pinv = DMatrix::from_row_slice(
            3,
            6,
            &[
                0.042222000854789804,
                -0.15097106166678095,
                0.31083749985722864,
                -0.07083378501593161,
                0.14988618491087874,
                -0.020187329805138442,
                0.048036761442400405,
                0.04986586189122735,
                -0.34634225585065465,
                0.041900893413788484,
                -0.05619130605158088,
                -0.010948054000659572,
                0.09025876229719025,
                -0.10110519977555356,
                -0.03550475599342628,
                -0.028932891602143088,
                0.09369487885929782,
                -0.031135383805798025,
            ],
        );
        for (a, expected) in [(a64, a64_pinv), (a67, a67_pinv), (a63, a63_pinv)] {
            let p = pinv(&a);
            assert_eq!(p.shape(), expected.shape());
            assert!((&p - &expected).amax() < 1e-13, "{p} vs {expected}");
            // The Penrose conditions.
            assert!((&a * &p * &a - &a).amax() < 1e-13);
            assert!((&p * &a * &p - &p).amax() < 1e-13);
        }
    }

    #[test]
    fn pinv_of_rank_deficient_matrix() {
        // [[1,2],[2,4]] has rank 1: pinv = A / 25.
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        let p = pinv(&a);
        assert!((p - &a / 25.0).amax() < 1e-14);
    }

    fn diag2(a: f64, b: f64) -> DMatrix<f64> {
        DMatrix::from_diagonal(&DVector::from_vec(vec![a, b]))
    }

    #[test]
    fn pinv_cutoff_is_numpys() {
        // numpy.linalg.pinv(diag(1, 1e-10)) = diag(1, 1e10); pinv(diag(1, 1e-16)) = diag(1, 0);
        // the cut-off is 1e-15 * σ_max: diag(2, 2.02e-15) keeps 1/2.02e-15, diag(2, 1.98e-15)
        // drops it.
        let p = pinv(&diag2(1.0, 1e-10));
        assert!((p[(1, 1)] - 1e10).abs() < 1e-3 && (p[(0, 0)] - 1.0).abs() < 1e-15);
        let p = pinv(&diag2(1.0, 1e-16));
        assert_eq!(p[(1, 1)], 0.0);
        let p = pinv(&diag2(2.0, 2e-15 * 1.01));
        assert!((p[(1, 1)] - 4.95049505e14).abs() < 1e6);
        let p = pinv(&diag2(2.0, 2e-15 * 0.99));
        assert_eq!(p[(1, 1)], 0.0);
        assert_eq!(p[(0, 0)], 0.5);
    }

    #[test]
    fn pinv_of_wide_and_empty_and_nan() {
        let a = DMatrix::from_row_slice(1, 2, &[3.0, 4.0]);
        let p = pinv(&a);
        assert_eq!(p.shape(), (2, 1));
        assert!((p[(0, 0)] - 0.12).abs() < 1e-15 && (p[(1, 0)] - 0.16).abs() < 1e-15);
        assert_eq!(pinv(&DMatrix::zeros(6, 0)).shape(), (0, 6));
        let z = pinv(&DMatrix::zeros(6, 2));
        assert_eq!(z, DMatrix::zeros(2, 6));
        let mut b = DMatrix::from_element(6, 2, 1.0);
        b[(3, 1)] = f64::NAN;
        assert!(pinv(&b).iter().all(|x| x.is_nan()));
    }

    /// `x = J⁺V` by the QR path equals the SVD pseudo-inverse's on tall, square and wide
    /// Jacobians, and declines on rank-deficient and non-finite ones.
    #[test]
    fn pinv_solve_qr_matches_pinv() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for n in 1..=9 {
            for _ in 0..20 {
                let j = DMatrix::from_fn(6, n, |_, _| next());
                let v = Vector6::from_fn(|_, _| next());
                let mut work = vec![0.0; 6 * n];
                let mut x = vec![0.0; n];
                assert!(pinv_solve_qr(j.as_slice(), &v, &mut work, &mut x));
                let expected = pinv(&j) * v;
                let err = (DVector::from_column_slice(&x) - &expected).amax();
                assert!(err < 1e-12 * expected.amax().max(1.0), "n={n}: {err}");
            }
        }
        // Rank deficient (two equal columns), empty and non-finite: declined.
        let mut j = DMatrix::from_fn(6, 3, |i, c| {
            (i * 3 + c) as f64 * 0.1 + 1.0 / (1.0 + c as f64)
        });
        let col = j.column(0).into_owned();
        j.set_column(2, &col);
        let v = Vector6::repeat(1.0);
        let (mut work, mut x) = (vec![0.0; 18], vec![0.0; 3]);
        assert!(!pinv_solve_qr(j.as_slice(), &v, &mut work, &mut x));
        assert!(!pinv_solve_qr(&[], &v, &mut work, &mut x));
        j[(1, 1)] = f64::NAN;
        assert!(!pinv_solve_qr(j.as_slice(), &v, &mut work, &mut x));
        let j = DMatrix::<f64>::identity(6, 3);
        let v = Vector6::new(1.0, f64::INFINITY, 0.0, 0.0, 0.0, 0.0);
        assert!(!pinv_solve_qr(j.as_slice(), &v, &mut work, &mut x));
    }

    /// A well-conditioned 6×3 Jacobian (σ ratios 1 : 0.97 : 0.49) and a twist, shared by the
    /// tests below.
    fn j63() -> DMatrix<f64> {
        DMatrix::from_row_slice(
            6,
            3,
            &[
                0.9, -0.2, 0.3, 0.1, 0.8, -0.4, -0.3, 0.2, 0.7, 0.5, -0.6, 0.1, 0.2, 0.4, -0.9,
                -0.7, 0.3, 0.5,
            ],
        )
    }

    fn twist() -> Vector6<f64> {
        Vector6::new(0.3, -1.2, 0.5, 2.0, -0.7, 0.9)
    }

    fn solve_qr(j: &DMatrix<f64>, v: &Vector6<f64>) -> Option<DVector<f64>> {
        let n = j.ncols();
        let (mut work, mut x) = (vec![0.0; 6 * n], vec![0.0; n]);
        pinv_solve_qr(j.as_slice(), v, &mut work, &mut x).then(|| DVector::from_vec(x))
    }

    fn assert_rel(x: &DVector<f64>, expected: &[f64], tol: f64, what: &str) {
        let e = DVector::from_column_slice(expected);
        let err = (x - &e).amax() / e.amax();
        assert!(err < tol, "{what}: {x} vs {e}: relative error {err:e}");
    }

    /// A well-conditioned Jacobian far from unit size takes the QR path and gives J⁺V to
    /// rounding. Unscaled, the squared column norms of the 1e-160 one were subnormal (the
    /// step came out wrong in the fifth digit) and those of the 1e-300 and 1e200 ones 0 and
    /// ∞ (declined).
    #[test]
    #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
    fn pinv_solve_qr_scales_tiny_and_huge_jacobians() {
        // numpy 2.4.6, the pinv modern_robotics 1.1.1 calls:
        // np.linalg.pinv(J63 * s) @ V.
        let cases: [(f64, [f64; 3]); 4] = [
            (
                1.0,
                [
                    -0.11167157218071577,
                    -1.3407005508408074,
                    0.8093225391536243,
                ],
            ),
            (
                1e-160,
                [
                    -1.1167157218071603e159,
                    -1.3407005508408081e160,
                    8.0932253915362360e159,
                ],
            ),
            (
                1e-300,
                [
                    -1.1167157218071632e299,
                    -1.3407005508408082e300,
                    8.0932253915362357e299,
                ],
            ),
            (
                1e200,
                [
                    -1.1167157218071579e-201,
                    -1.3407005508408078e-200,
                    8.0932253915362441e-201,
                ],
            ),
        ];
        for (s, expected) in cases {
            let j = j63() * s;
            let x = solve_qr(&j, &twist()).unwrap_or_else(|| panic!("declined at scale {s:e}"));
            assert_rel(&x, &expected, 1e-14, &format!("scale {s:e}"));
        }
        // Wide (7 joints): the minimum-norm solution, at unit size and at 1e-160.
        let w = DMatrix::from_row_slice(
            6,
            7,
            &[
                -0.5, -0.4, 0.2, 0.8, -0.8, -0.2, 0.4, 0.4, 1.5, -0.6, 0.0, 0.6, -1.0, -0.4, -0.4,
                0.2, 1.3, -0.8, -0.2, 0.4, 1.0, 1.0, -0.6, 0.0, 1.1, -1.0, -0.4, 0.2, 0.2, 0.8,
                -0.8, -0.2, 0.9, 1.0, -0.6, -0.6, 0.0, 0.6, -1.0, -0.4, 0.7, 0.8,
            ],
        );
        // numpy 2.4.6: np.linalg.pinv(W * s) @ V.
        let wide: [(f64, [f64; 7]); 2] = [
            (
                1.0,
                [
                    1.1186977715717714,
                    -0.2461333503158516,
                    -0.3093145247851472,
                    -0.4409250188034598,
                    -1.278150616699129,
                    0.4533328797554184,
                    0.6091113706278084,
                ],
            ),
            (
                1e-160,
                [
                    1.1186977715717723e160,
                    -2.4613335031585164e159,
                    -3.0931452478514674e159,
                    -4.4092501880345959e159,
                    -1.2781506166991291e160,
                    4.5333287975541901e159,
                    6.0911137062780926e159,
                ],
            ),
        ];
        for (s, expected) in wide {
            let j = &w * s;
            let x = solve_qr(&j, &twist()).unwrap_or_else(|| panic!("wide declined at {s:e}"));
            assert_rel(&x, &expected, 1e-13, &format!("wide, scale {s:e}"));
        }
    }

    /// Whenever numpy's pseudo-inverse drops a singular value (σ ≤ 1e-15 σ_max) the QR path
    /// declines, and the SVD fallback gives numpy's step: duplicate columns (two joints on
    /// one screw), parallel ones (the same axis scaled, reversed), a column of subnormal and
    /// tiny entries beside unit ones (a near-zero screw), one 1e-16 times the others', and a
    /// wide Jacobian of rank 5 (seven joints without any ω_z).
    #[test]
    #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
    fn pinv_solve_qr_declines_rank_deficient_jacobians() {
        let base = j63();
        let with_col1 = |col: [f64; 6]| {
            let mut j = base.clone();
            j.set_column(1, &Vector6::from_column_slice(&col));
            j
        };
        let c0 = base.column(0).into_owned();
        let mut dup = base.clone();
        dup.set_column(2, &c0);
        let mut par = base.clone();
        par.set_column(2, &(&c0 * -2.5));
        let subnormal = with_col1([
            4.286431497749850e-312,
            0.0,
            0.0,
            0.0,
            0.0,
            -2.563716009921789e-69,
        ]);
        let denormal_only = with_col1([5e-324, 0.0, -5e-324, 0.0, 3e-320, 0.0]);
        let tiny = with_col1([1e-170, -2e-170, 0.0, 3e-170, 0.0, 1e-170]);
        let small = with_col1([1e-16, -2e-16, 0.0, 3e-16, 0.0, 1e-16]);
        // numpy 2.4.6: np.linalg.pinv(J) @ V for each J (its σ_min / σ_max: 4e-17, 4e-17,
        // 1.3e-17, 1.4e-17, 1.3e-17, 1.8e-16, all dropped).
        let cases: [(&str, DMatrix<f64>, [f64; 3]); 6] = [
            (
                "duplicate",
                dup,
                [-0.2502632133080647, -1.82354179827332, -0.2502632133080644],
            ),
            (
                "parallel",
                par,
                [-0.0690381278091214, -1.823541798273321, 0.1725953195228037],
            ),
            (
                "subnormal",
                subnormal,
                [0.5016331261194815, 0.0, 1.3429564850911393],
            ),
            (
                "denormal-only",
                denormal_only,
                [0.5016331261194816, 0.0, 1.3429564850911393],
            ),
            ("tiny", tiny, [0.5016331261194815, 0.0, 1.3429564850911384]),
            (
                "small",
                small,
                [
                    0.5016331261194815,
                    -2.908109032113945e-16,
                    1.3429564850911384,
                ],
            ),
        ];
        for (what, j, expected) in cases {
            assert!(
                solve_qr(&j, &twist()).is_none(),
                "{what}: the QR path accepted {j}"
            );
            let x = pinv(&j) * twist();
            let e = DVector::from_column_slice(&expected);
            assert!((&x - &e).amax() < 1e-13, "{what}: {x} vs {e}");
        }
        let mut w = DMatrix::from_fn(6, 7, |r, c| ((r * 7 + c * 3) % 11) as f64 / 5.0 - 1.0);
        w.row_mut(2).fill(0.0);
        assert!(solve_qr(&w, &twist()).is_none(), "rank-5 wide accepted");
    }
}
