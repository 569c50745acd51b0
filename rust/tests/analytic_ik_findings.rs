//! The analytic IK solver (docs/SPEC.md §11.3) on the chains and targets fuzzing found it
//! wrong on (fuzz/regressions/): every returned joint value finite, the family detection
//! free of overflow and underflow, and the exact flag true only of a θ that meets the target.
//! The chains are the fuzzer's, column-major as it passed them.

// The chains' values are the fuzzer's doubles printed with 17 significant digits (each
// reads back to the same double), so some carry more digits than an f64 shows.
#![allow(clippy::excessive_precision)]

use modern_robotics::{
    adjoint, fkin_body, fkin_space, matrix_log3, so3_to_vec, AnalyticIkOptions, AnalyticIkQuery,
    AnalyticIkSolver, IkFamily, IkForm,
};
use nalgebra::{DMatrix, DVector, Matrix4, Vector3};

fn m4(c: &[f64; 16]) -> Matrix4<f64> {
    Matrix4::from_column_slice(c)
}

fn s6(c: &[f64; 36]) -> DMatrix<f64> {
    DMatrix::from_column_slice(6, 6, c)
}

const UNBOUNDED_LO: [f64; 6] = [f64::NEG_INFINITY; 6];
const UNBOUNDED_HI: [f64; 6] = [f64::INFINITY; 6];

fn solver(form: IkForm, m: &Matrix4<f64>, s: &DMatrix<f64>, tol: f64) -> AnalyticIkSolver {
    AnalyticIkSolver::new(
        form,
        m,
        s,
        &UNBOUNDED_LO,
        &UNBOUNDED_HI,
        AnalyticIkOptions {
            detection_tolerance: tol,
        },
    )
    .unwrap()
}

/// SPEC §11.3's chain scale `s = max(1, maxᵢ‖qᵢ‖, ‖p_M‖)` of the space chain, computed
/// here from its definition.
fn chain_scale(form: IkForm, m: &Matrix4<f64>, s: &DMatrix<f64>) -> f64 {
    let space: DMatrix<f64> = if form == IkForm::Body {
        DMatrix::from_column_slice(6, 6, (adjoint(m) * s).as_slice())
    } else {
        s.clone()
    };
    let mut scale = 1f64.max(Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]).norm());
    for c in 0..6 {
        let w = Vector3::new(space[(0, c)], space[(1, c)], space[(2, c)]);
        let v = Vector3::new(space[(3, c)], space[(4, c)], space[(5, c)]);
        let wn = w.norm();
        scale = scale.max((w / wn).cross(&(v / wn)).norm());
    }
    scale
}

/// The largest component of the pose error between FK(θ) and the target (position and
/// the entries of R_FK − R_T, which bound the rotation error to first order).
fn fk_error(
    form: IkForm,
    m: &Matrix4<f64>,
    s: &DMatrix<f64>,
    theta: &[f64],
    t: &Matrix4<f64>,
) -> f64 {
    let th = DVector::from_row_slice(theta);
    let f = if form == IkForm::Body {
        fkin_body(m, s, &th).unwrap()
    } else {
        fkin_space(m, s, &th).unwrap()
    };
    (f - t).amax()
}

// fuzz/regressions/diff/IKinAnalytic-nan-joint-values: a PUMA-like body chain (scale ~1.4)
// and a finite rigid target 8.5e243 away (FK at θ₂ = −8.6e259 of a joint with a tiny
// pitch). The squares of the target's lengths overflow: the branches came back with NaN
// joints. An overflowing branch is dropped.
#[test]
fn a_target_beyond_the_double_range_of_its_squares_gives_no_nan_puma_like() {
    let m = m4(&[
        0.18054007669439787,
        0.12733457491763031,
        -0.97529030895304569,
        0.0,
        -0.30293271340263711,
        0.9505806179060915,
        0.06803131640494002,
        0.0,
        0.93575480327791882,
        0.28316496056507373,
        0.21019170595074299,
        0.0,
        0.26552392840173689,
        -0.018352215196346167,
        1.4161238804018568,
        1.0,
    ]);
    let b = s6(&[
        -0.99999999999999989,
        -1.3877787807814457e-17,
        1.3877787807814457e-16,
        -7.2930877651284674e-18,
        0.45209999999999972,
        -3.2742905609062234e-17,
        1.3877787807814457e-17,
        1.0,
        8.6736173798840355e-17,
        0.45209999999999995,
        -1.4763183999703042e-16,
        0.48909999999999987,
        6.9388939039072284e-17,
        0.95535452446813052,
        0.29546189699904146,
        0.019393696846703001,
        -0.14451041382223123,
        0.46726389791736245,
        -0.99999999999999989,
        -1.3877787807814457e-17,
        1.3877787807814457e-16,
        6.5847000426859894e-18,
        -1.1102230246251565e-16,
        -4.1199682554449168e-17,
        1.3877787807814457e-17,
        1.0,
        8.6736173798840355e-17,
        0.0,
        -1.4763183999703042e-16,
        0.056000000000000272,
        -0.99999999999999989,
        -1.3877787807814457e-17,
        1.3877787807814457e-16,
        6.5847000426859894e-18,
        -1.1102230246251565e-16,
        -4.1199682554449168e-17,
    ]);
    let t = m4(&[
        0.34290983329697816,
        0.92367809612530094,
        0.17097257372624905,
        0.0,
        -0.86191167588979201,
        0.38175216364530201,
        -0.33372675726854828,
        0.0,
        -0.37352524572388462,
        -0.032925070849883178,
        0.92703550661042189,
        0.0,
        -4.8209493388791549e+243,
        7.02304122678075e+243,
        2.4506965403694093e+241,
        1.0,
    ]);
    let ik = solver(IkForm::Body, &m, &b, 1e-6);
    assert_eq!(ik.family(), IkFamily::SphericalWristTwoIntersecting);
    let reference = [-4.5625, -0.71042857403791815, 5.0625, -4.5625, 0.0, 0.6];
    for query in [
        AnalyticIkQuery::default(),
        AnalyticIkQuery {
            reference: Some(&reference),
            within_limits_only: false,
        },
    ] {
        let sols = ik.solve(&t, &query).unwrap();
        for s in &sols {
            assert!(s.theta.iter().all(|x| x.is_finite()), "{:?}", s.theta);
            assert!(
                !s.exact,
                "a target 1e243 away is not reached: {:?}",
                s.theta
            );
        }
    }
}

// fuzz/regressions/diff/IKinAnalytic-nan-joint-values-2: the same on a KUKA-like space
// chain (spherical_wrist_two_parallel), target 1e207 away.
#[test]
fn a_target_beyond_the_double_range_of_its_squares_gives_no_nan_kuka_like() {
    let m = m4(&[
        0.18054007669439787,
        0.12733457491763031,
        -0.97529030895304569,
        0.0,
        -0.30293271340263711,
        0.9505806179060915,
        0.06803131640494002,
        0.0,
        0.93575480327791882,
        0.28316496056507373,
        0.21019170595074299,
        0.0,
        0.45053060172138398,
        0.048864373507303605,
        1.300732715097741,
        1.0,
    ]);
    let s = s6(&[
        -0.18054007669439776,
        -0.12733457491763028,
        0.97529030895304569,
        0.025466914983526059,
        -0.084872530786531841,
        -0.0063667287458815149,
        -0.30293271340263711,
        0.9505806179060915,
        0.06803131640494002,
        -0.56893154680974578,
        -0.18043745709974465,
        -0.012165393761166432,
        -0.30293271340263711,
        0.9505806179060915,
        0.06803131640494002,
        -0.67003398975860862,
        -0.25174481905361762,
        0.53399717925253909,
        -0.18054007669439776,
        -0.12733457491763028,
        0.97529030895304569,
        0.21328519729316112,
        -0.67423251388830863,
        -0.048546144916944332,
        -0.30293271340263711,
        0.9505806179060915,
        0.06803131640494002,
        -1.1582666161310409,
        -0.40203148386674759,
        0.45988361150126328,
        -0.18054007669439776,
        -0.12733457491763028,
        0.97529030895304569,
        0.21328519729316112,
        -0.67423251388830863,
        -0.048546144916944332,
    ]);
    let t = m4(&[
        0.013822833064824888,
        0.60276470723338393,
        0.79779924605123231,
        0.0,
        -0.75207185342596394,
        -0.51953183564468797,
        0.40555468069805112,
        0.0,
        0.65893615515503379,
        -0.60560827228953484,
        0.44614096871279141,
        0.0,
        -5.7401901156250145e+206,
        8.3621687343776392e+206,
        2.9179862862229437e+204,
        1.0,
    ]);
    let ik = solver(IkForm::Space, &m, &s, 1e-6);
    assert_eq!(ik.family(), IkFamily::SphericalWristTwoParallel);
    let sols = ik.solve(&t, &AnalyticIkQuery::default()).unwrap();
    for s in &sols {
        assert!(s.theta.iter().all(|x| x.is_finite()), "{:?}", s.theta);
        assert!(!s.exact);
    }
}

// fuzz/regressions/robot_diff/analytic-seeds-overflowing-chain: a chain with entries
// ~1e235 whose joint 2 has a pitch far above τ·s. The crate's chain scale was a plain
// √Σx², ∞ for these points, so τ·s = ∞ let the pitch (and every "meeting") through; C++
// (a scale-safe norm) refused it. Both refuse it now.
#[test]
fn the_detection_scale_does_not_overflow_to_let_a_pitch_through() {
    // The UR5 of Modern Robotics Example 4.5, joint 2 replaced by ω = y, v = (1e235, 1e235, 0):
    // its axis point is (0, 0, −1e235) and its pitch 1e235.
    let (w1, w2, l1, l2, h1, h2) = (0.109, 0.082, 0.425, 0.392, 0.089, 0.095);
    let m = Matrix4::new(
        -1.0,
        0.0,
        0.0,
        l1 + l2,
        0.0,
        0.0,
        1.0,
        w1 + w2,
        0.0,
        1.0,
        0.0,
        h1 - h2,
        0.0,
        0.0,
        0.0,
        1.0,
    );
    #[rustfmt::skip]
    let s = DMatrix::from_column_slice(6, 6, &[
        0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 1e235, 1e235, 0.0,
        0.0, 1.0, 0.0, -h1, 0.0, l1,
        0.0, 1.0, 0.0, -h1, 0.0, l1 + l2,
        0.0, 0.0, -1.0, -w1, l1 + l2, 0.0,
        0.0, 1.0, 0.0, h2 - h1, 0.0, l1 + l2,
    ]);
    let e = AnalyticIkSolver::new(
        IkForm::Space,
        &m,
        &s,
        &UNBOUNDED_LO,
        &UNBOUNDED_HI,
        AnalyticIkOptions::default(),
    )
    .unwrap_err();
    assert_eq!(e.category(), "invalid_argument");
    assert!(e.message().contains("joint 2 has pitch"), "{}", e.message());
}

// fuzz/regressions/diff/IKinAnalytic-family-0-vs-2: a chain of length ~1e-301 with a
// subnormal detection tolerance τ = 1.09e-311. Axes 4 and 5 are ~1e-301 apart, far more
// than τ·s, but the plain √Σx² of that distance underflowed to 0, so the crate found a
// spherical wrist; the chain is the three-parallel family (2, 3, 4 one line, 5–6 meeting),
// as C++ detected it.
#[test]
fn the_detection_distances_do_not_underflow_to_a_meeting() {
    let m = m4(&[
        0.54030230586813977,
        0.0,
        -0.8414709848078965,
        0.0,
        0.0,
        1.0,
        0.0,
        0.0,
        0.8414709848078965,
        0.0,
        0.54030230586813977,
        0.0,
        0.0,
        0.0,
        -1.5165533800673591e-301,
        1.0,
    ]);
    let b = s6(&[
        -0.8414709848078965,
        0.0,
        0.54030230586813977,
        0.0,
        0.0,
        -0.0,
        0.0,
        1.0,
        0.0,
        -8.1939728822271618e-302,
        0.0,
        -1.2761356662393374e-301,
        0.0,
        1.0,
        0.0,
        -8.1939728822271618e-302,
        0.0,
        -1.2761356662393374e-301,
        0.0,
        1.0,
        0.0,
        -8.1939728822271618e-302,
        0.0,
        -1.2761356662393374e-301,
        0.8414709848078965,
        0.0,
        -0.54030230586813977,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ]);
    let ik = solver(IkForm::Body, &m, &b, 1.0864618449742194e-311);
    assert_eq!(ik.family(), IkFamily::ThreeParallelTwoIntersecting);
}

// fuzz/regressions/diff/IKinAnalytic-cabi-exact-flag-misses-target: a UR-like body chain
// whose joint 1 has ‖ω‖ = 1 + 8e-8 and a pitch of −2.4e-8 (within τ·s, so the chain fits
// its family only within τ and every solution is evaluated and refined). Wrapping then
// moved θ₁ by a whole turn toward the reference: for a joint of nonzero pitch a turn is a
// translation by 2π·pitch along the axis (1.5e-7 here), so four solutions flagged exact
// missed the target by 1.2e-7 = 7·(1e-9·s). The exact flag is now the returned θ's.
#[test]
fn the_exact_flag_holds_for_the_wrapped_joint_values() {
    let m = m4(&[
        0.15582873480018625,
        -0.13442350610135745,
        0.97859477130117112,
        0.0,
        0.97859477130117123,
        0.15582873480018622,
        -0.13442350610135745,
        0.0,
        -0.13442350610135745,
        0.97859477130117112,
        0.15582873480018622,
        0.0,
        5.6485172861644948,
        2.699585911471944,
        -15.535603197636439,
        1.0,
    ]);
    let b = s6(&[
        0.34211038099548108,
        -0.24835541178679271,
        0.90624513079131142,
        -3.3117510582304535,
        -9.125197746384746,
        -1.2505533137968465,
        -0.49671085473933219,
        1.8124900658636689,
        0.6842207888756634,
        0.17732977303780206,
        -5.8787327490897736,
        15.701402976051973,
        -0.24835542736966609,
        0.90624503293183445,
        0.3421103944378317,
        -1.2583947915800611,
        -1.9614668792768248,
        4.2823616708568872,
        -0.24835542736966609,
        0.90624503293183445,
        0.3421103944378317,
        -2.6054544696790236,
        -0.98356738400876509,
        0.71402185368778959,
        -0.3421103944378317,
        0.2483554273696662,
        -0.90624503293183434,
        2.6054544696790236,
        0.98356738400876154,
        -0.71402185368778892,
        -0.24835542736966609,
        0.90624503293183445,
        0.3421103944378317,
        4.4408920985006262e-16,
        8.8817841970012523e-16,
        0.0,
    ]);
    let t = m4(&[
        -0.71387221776529297,
        0.1410579630916714,
        -0.68592208577307956,
        0.0,
        0.32757343047894449,
        0.93299443713503705,
        -0.14905377526024682,
        0.0,
        0.61893626840500982,
        -0.33109519978928231,
        -0.71224564886658093,
        0.0,
        2.6334975234054618,
        1.6590725782421227,
        -3.8918037203750071,
        1.0,
    ]);
    let ik = solver(IkForm::Body, &m, &b, 1e-6);
    assert_eq!(ik.family(), IkFamily::ThreeParallelTwoIntersecting);
    let scale = chain_scale(IkForm::Body, &m, &b);
    let reference = [-2.4375; 6];
    let mut exact = 0;
    for query in [
        AnalyticIkQuery::default(),
        AnalyticIkQuery {
            reference: Some(&reference),
            within_limits_only: false,
        },
    ] {
        let sols = ik.solve(&t, &query).unwrap();
        assert_eq!(sols.len(), 8);
        for s in sols.iter().filter(|s| s.exact) {
            exact += 1;
            let e = fk_error(IkForm::Body, &m, &b, &s.theta, &t);
            assert!(
                e <= 1e-9 * scale,
                "flagged exact, FK error {e:e} (s = {scale}): {:?}",
                s.theta
            );
        }
    }
    // The target is reachable (the fuzzer's FK of six angles): without a reference no turn
    // moves a joint and all eight are exact.
    assert!(exact >= 8);
}

// fuzz/regressions/diff/IKinAnalytic-exact-flag-target-off-so3: a spherical-wrist chain that
// fits its family exactly, and a target whose R is off SO(3) by ‖RᵀR − I‖_F = 8.5e-8 (the
// rigidity test admits 1e-6). The branches were exact by construction (well separated on an
// exactly fitting chain) and returned unrefined, 2.8e-8 off in the error's rotation part, yet
// flagged exact. A target off SO(3) beyond rounding is now evaluated (and refined) like any
// other: a solution flagged exact has every component of SPEC §9's error (the rotation
// log(R_Tᵀ R_FK), the position difference) within 1e-9·s.
#[test]
fn a_target_off_so3_is_not_exact_by_construction() {
    let m = m4(&[
        -1.9586554600412991e-11,
        4.6898155430979853e-12,
        -1.0,
        0.0,
        1.0,
        -5.3102848643357576e-12,
        -1.9586554600437897e-11,
        0.0,
        -5.3102848644276126e-12,
        -1.0,
        -4.6897045206915121e-12,
        0.0,
        0.0097999999953655749,
        -9.8441555727129484e-14,
        -0.087200000000055802,
        1.0,
    ]);
    let s = s6(&[
        -1.0127380200115618e-24,
        -2.0682310711021444e-13,
        -1.0,
        3.2419522039526115e-14,
        -1.5874668463590131e-25,
        0.0,
        1.0,
        -5.1034617572204801e-12,
        -4.8966386501092101e-12,
        1.4060037141140836e-12,
        0.27549999999999214,
        -2.4229326997960002e-14,
        -1.0,
        4.8966386501102659e-12,
        4.8966386501092529e-12,
        6.585978984395742e-13,
        0.13450000000000784,
        -6.0237229945436357e-14,
        -9.7932773002205318e-12,
        -4.1364621417146196e-13,
        -1.0,
        9.5463302999578631e-14,
        0.0097999999982945011,
        -4.0537328991097531e-15,
        1.0,
        -5.1034617572245304e-12,
        -1.4689915950327675e-11,
        9.0101617323803567e-13,
        0.17655000000008816,
        -2.7579861333290231e-14,
        1.9586554600437981e-11,
        2.0682310701126794e-13,
        1.0,
        -8.0406580795735372e-14,
        -0.0097999999970735229,
        2.0268664496800506e-15,
    ]);
    let t = m4(&[
        -0.92582439951417095,
        0.37165635748006076,
        0.068707592075971685,
        0.0,
        -0.03735768723500784,
        0.090912602317552688,
        -0.99515792814221293,
        0.0,
        -0.37610315668533822,
        -0.92390824797947546,
        -0.070284943091921251,
        0.0,
        -0.23138487786324186,
        0.029244545237894579,
        -0.20838626830330112,
        1.0,
    ]);
    let ik = solver(IkForm::Space, &m, &s, 1e-6);
    let scale = chain_scale(IkForm::Space, &m, &s);
    let sols = ik.solve(&t, &AnalyticIkQuery::default()).unwrap();
    assert!(!sols.is_empty());
    let rt = t.fixed_view::<3, 3>(0, 0).into_owned();
    for x in sols.iter().filter(|x| x.exact) {
        let f = fkin_space(&m, &s, &DVector::from_row_slice(&x.theta)).unwrap();
        let rf = f.fixed_view::<3, 3>(0, 0).into_owned();
        let w = so3_to_vec(&matrix_log3(&(rt.transpose() * rf)));
        let p = (f - t).fixed_view::<3, 1>(0, 3).amax();
        let e = w.amax().max(p);
        assert!(
            e <= 1e-9 * scale,
            "flagged exact, error {e:e}: {:?}",
            x.theta
        );
    }
}

/// fuzz/regressions/diff/IKinAnalytic-cpp-exact-flag-misses-target-8.7e-7: a tilted
/// PUMA-like space chain (family spherical_wrist_two_intersecting, s = 14.8) whose joint 2
/// has ‖ω‖ = 1 + 9.5e-8 and a pitch of 3e-8 (every branch evaluated and refined), and a
/// reachable target with θ₂ ≈ π − 5e-8. Two refined branches are wrapped into (−π, π] by a
/// whole turn of joint 2, which moves the tip by 2π·pitch = 1.9e-7: the exact flag is the
/// wrapped θ's (C++ kept the flag from before the wrap).
#[test]
fn a_wrap_into_the_principal_range_of_a_pitched_joint_re_evaluates_the_flag() {
    let m = m4(&[
        0.18054007669439787,
        0.3029327134026371,
        -0.9357548032779188,
        0.0,
        -0.12733457491763028,
        0.9505806179060915,
        0.28316496056507373,
        0.0,
        0.9752903089530457,
        0.06803131640493999,
        0.210191705950743,
        0.0,
        -9.090509407605898,
        1.0758302490256701,
        -7.739331020189286,
        1.0,
    ]);
    let s = s6(&[
        -0.18054007669439776,
        -0.3029327134026371,
        0.9357548032779188,
        0.015146635670131857,
        -0.19617180689358749,
        -0.06058454927640625,
        -0.12733457491763028,
        0.9505807179060914,
        0.28316496056507373,
        5.133700735417751,
        0.2984185108676816,
        1.3067533062887333,
        0.9833696878188328,
        -0.07468011704016786,
        0.1655504068190649,
        -0.24431404387479105,
        -5.2715665154191,
        -0.9267882951765067,
        -0.18054007669439776,
        -0.3029327134026371,
        0.9357548032779188,
        -1.3377832228296898,
        9.903747258358633,
        2.9480431567275014,
        -0.12733457491763028,
        0.9505806179060915,
        0.28316496056507373,
        12.233168816608782,
        3.878494959171945,
        -7.518998040675832,
        -0.18054007669439776,
        -0.3029327134026371,
        0.9357548032779188,
        -1.3377832228296898,
        9.903747258358633,
        2.9480431567275014,
    ]);
    // FK of θ = (1.6617131005117733, 3.1415926063848043, 1.8893586214778968,
    // −1.9027737287358366, −1.6505688014479438, −1.3012785696626137).
    let t = m4(&[
        -0.449009946439582,
        -0.19362421659237872,
        0.8722956670460493,
        0.0,
        0.8930009508150402,
        -0.06375539558714806,
        0.4455160506389884,
        0.0,
        -0.030649140962828975,
        0.9790019980993474,
        0.20153341627563073,
        0.0,
        -4.440374917458097,
        11.00326735260921,
        -8.722216795438264,
        1.0,
    ]);
    let ik = solver(IkForm::Space, &m, &s, 1e-6);
    assert_eq!(ik.family(), IkFamily::SphericalWristTwoIntersecting);
    let scale = chain_scale(IkForm::Space, &m, &s);
    let sols = ik.solve(&t, &AnalyticIkQuery::default()).unwrap();
    assert_eq!(sols.len(), 8);
    let mut exact = 0;
    for x in sols.iter().filter(|x| x.exact) {
        exact += 1;
        let e = fk_error(IkForm::Space, &m, &s, &x.theta, &t);
        assert!(
            e <= 1e-9 * scale,
            "flagged exact, FK error {e:e}: {:?}",
            x.theta
        );
    }
    // The target is the FK of six angles: at least that branch is exact after refinement.
    assert!(exact >= 1);
}
