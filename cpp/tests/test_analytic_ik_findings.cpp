// mr::AnalyticIkSolver (docs/SPEC.md §11.3) on the chains and targets fuzzing found it wrong
// on (fuzz/regressions/), on both backends: every returned joint value finite, the family
// detection free of overflow and underflow, and the exact flag true only of a θ that meets
// the target. The chains are the fuzzer's, column-major as it passed them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "modern_robotics/analytic_ik.hpp"
#include "modern_robotics/modern_robotics.hpp"

namespace {

const double kInf = std::numeric_limits<double>::infinity();

const double kNAN1_M[16] = {
    0.18054007669439787, 0.12733457491763031, -0.97529030895304569, 0.0, -0.30293271340263711,
    0.9505806179060915, 0.06803131640494002, 0.0, 0.93575480327791882, 0.28316496056507373,
    0.21019170595074299, 0.0, 0.26552392840173689, -0.018352215196346167, 1.4161238804018568,
    1.0};
const double kNAN1_B[36] = {
    -0.99999999999999989, -1.3877787807814457e-17, 1.3877787807814457e-16,
    -7.2930877651284674e-18, 0.45209999999999972, -3.2742905609062234e-17,
    1.3877787807814457e-17, 1.0, 8.6736173798840355e-17, 0.45209999999999995,
    -1.4763183999703042e-16, 0.48909999999999987, 6.9388939039072284e-17, 0.95535452446813052,
    0.29546189699904146, 0.019393696846703001, -0.14451041382223123, 0.46726389791736245,
    -0.99999999999999989, -1.3877787807814457e-17, 1.3877787807814457e-16,
    6.5847000426859894e-18, -1.1102230246251565e-16, -4.1199682554449168e-17,
    1.3877787807814457e-17, 1.0, 8.6736173798840355e-17, 0.0, -1.4763183999703042e-16,
    0.056000000000000272, -0.99999999999999989, -1.3877787807814457e-17, 1.3877787807814457e-16,
    6.5847000426859894e-18, -1.1102230246251565e-16, -4.1199682554449168e-17};
const double kNAN1_T[16] = {
    0.34290983329697816, 0.92367809612530094, 0.17097257372624905, 0.0, -0.86191167588979201,
    0.38175216364530201, -0.33372675726854828, 0.0, -0.37352524572388462, -0.032925070849883178,
    0.92703550661042189, 0.0, -4.8209493388791549e+243, 7.02304122678075e+243,
    2.4506965403694093e+241, 1.0};
const double kNAN2_M[16] = {
    0.18054007669439787, 0.12733457491763031, -0.97529030895304569, 0.0, -0.30293271340263711,
    0.9505806179060915, 0.06803131640494002, 0.0, 0.93575480327791882, 0.28316496056507373,
    0.21019170595074299, 0.0, 0.45053060172138398, 0.048864373507303605, 1.300732715097741, 1.0};
const double kNAN2_S[36] = {
    -0.18054007669439776, -0.12733457491763028, 0.97529030895304569, 0.025466914983526059,
    -0.084872530786531841, -0.0063667287458815149, -0.30293271340263711, 0.9505806179060915,
    0.06803131640494002, -0.56893154680974578, -0.18043745709974465, -0.012165393761166432,
    -0.30293271340263711, 0.9505806179060915, 0.06803131640494002, -0.67003398975860862,
    -0.25174481905361762, 0.53399717925253909, -0.18054007669439776, -0.12733457491763028,
    0.97529030895304569, 0.21328519729316112, -0.67423251388830863, -0.048546144916944332,
    -0.30293271340263711, 0.9505806179060915, 0.06803131640494002, -1.1582666161310409,
    -0.40203148386674759, 0.45988361150126328, -0.18054007669439776, -0.12733457491763028,
    0.97529030895304569, 0.21328519729316112, -0.67423251388830863, -0.048546144916944332};
const double kNAN2_T[16] = {
    0.013822833064824888, 0.60276470723338393, 0.79779924605123231, 0.0, -0.75207185342596394,
    -0.51953183564468797, 0.40555468069805112, 0.0, 0.65893615515503379, -0.60560827228953484,
    0.44614096871279141, 0.0, -5.7401901156250145e+206, 8.3621687343776392e+206,
    2.9179862862229437e+204, 1.0};
const double kUNDER_M[16] = {
    0.54030230586813977, 0.0, -0.8414709848078965, 0.0, 0.0, 1.0, 0.0, 0.0, 0.8414709848078965,
    0.0, 0.54030230586813977, 0.0, 0.0, 0.0, -1.5165533800673591e-301, 1.0};
const double kUNDER_B[36] = {
    -0.8414709848078965, 0.0, 0.54030230586813977, 0.0, 0.0, -0.0, 0.0, 1.0, 0.0,
    -8.1939728822271618e-302, 0.0, -1.2761356662393374e-301, 0.0, 1.0, 0.0,
    -8.1939728822271618e-302, 0.0, -1.2761356662393374e-301, 0.0, 1.0, 0.0,
    -8.1939728822271618e-302, 0.0, -1.2761356662393374e-301, 0.8414709848078965, 0.0,
    -0.54030230586813977, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0};
const double kEXACT_M[16] = {
    0.15582873480018625, -0.13442350610135745, 0.97859477130117112, 0.0, 0.97859477130117123,
    0.15582873480018622, -0.13442350610135745, 0.0, -0.13442350610135745, 0.97859477130117112,
    0.15582873480018622, 0.0, 5.6485172861644948, 2.699585911471944, -15.535603197636439, 1.0};
const double kEXACT_B[36] = {
    0.34211038099548108, -0.24835541178679271, 0.90624513079131142, -3.3117510582304535,
    -9.125197746384746, -1.2505533137968465, -0.49671085473933219, 1.8124900658636689,
    0.6842207888756634, 0.17732977303780206, -5.8787327490897736, 15.701402976051973,
    -0.24835542736966609, 0.90624503293183445, 0.3421103944378317, -1.2583947915800611,
    -1.9614668792768248, 4.2823616708568872, -0.24835542736966609, 0.90624503293183445,
    0.3421103944378317, -2.6054544696790236, -0.98356738400876509, 0.71402185368778959,
    -0.3421103944378317, 0.2483554273696662, -0.90624503293183434, 2.6054544696790236,
    0.98356738400876154, -0.71402185368778892, -0.24835542736966609, 0.90624503293183445,
    0.3421103944378317, 4.4408920985006262e-16, 8.8817841970012523e-16, 0.0};
const double kEXACT_T[16] = {
    -0.71387221776529297, 0.1410579630916714, -0.68592208577307956, 0.0, 0.32757343047894449,
    0.93299443713503705, -0.14905377526024682, 0.0, 0.61893626840500982, -0.33109519978928231,
    -0.71224564886658093, 0.0, 2.6334975234054618, 1.6590725782421227, -3.8918037203750071, 1.0};

arma::mat mat(const double* c, arma::uword rows, arma::uword cols) {
  return arma::mat(c, rows, cols);
}

mr::AnalyticIkSolver make(mr::IkForm form, const arma::mat& M, const arma::mat& S, double tol) {
  arma::vec lo(6), hi(6);
  lo.fill(-kInf);
  hi.fill(kInf);
  mr::AnalyticIkOptions o;
  o.detection_tolerance = tol;
  return mr::AnalyticIkSolver(form, M, S, lo, hi, o);
}

// SPEC §11.3's chain scale s = max(1, maxᵢ‖qᵢ‖, ‖p_M‖) of the space chain, from its
// definition.
double chain_scale(mr::IkForm form, const arma::mat& M, const arma::mat& B) {
  const arma::mat S = form == mr::IkForm::Body ? arma::mat(mr::Adjoint(M) * B) : B;
  double s = std::max(1.0, std::sqrt(M(0, 3) * M(0, 3) + M(1, 3) * M(1, 3) + M(2, 3) * M(2, 3)));
  for (arma::uword c = 0; c < 6; ++c) {
    const double wn = std::sqrt(S(0, c) * S(0, c) + S(1, c) * S(1, c) + S(2, c) * S(2, c));
    double w[3], v[3];
    for (int k = 0; k < 3; ++k) w[k] = S(k, c) / wn, v[k] = S(k + 3, c) / wn;
    const double q[3] = {w[1] * v[2] - w[2] * v[1], w[2] * v[0] - w[0] * v[2],
                         w[0] * v[1] - w[1] * v[0]};
    s = std::max(s, std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]));
  }
  return s;
}

// The largest entry of FK(θ) − T (position, and the rotation entries that bound the
// rotation error to first order).
double fk_error(mr::IkForm form, const arma::mat& M, const arma::mat& S,
                const std::array<double, 6>& theta, const arma::mat& T) {
  const arma::vec th(theta.data(), 6);
  const arma::mat F = form == mr::IkForm::Body ? mr::FKinBody(M, S, th) : mr::FKinSpace(M, S, th);
  return arma::abs(F - T).max();
}

bool finite(const mr::AnalyticIkSolution& s) {
  for (double x : s.theta)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

// fuzz/regressions/diff/IKinAnalytic-nan-joint-values: a PUMA-like body chain (scale ~1.4)
// and a finite rigid target 8.5e243 away. The squares of the target's lengths overflow: the
// branches came back with NaN joints (both backends). An overflowing branch is dropped.
TEST_CASE("analytic IK findings: a target beyond the range of its squares gives no NaN (PUMA-like)",
          "[analytic_ik]") {
  const arma::mat M = mat(kNAN1_M, 4, 4), B = mat(kNAN1_B, 6, 6), T = mat(kNAN1_T, 4, 4);
  const mr::AnalyticIkSolver ik = make(mr::IkForm::Body, M, B, 1e-6);
  CHECK(ik.family() == mr::IkFamily::SphericalWristTwoIntersecting);
  mr::AnalyticIkQuery with_ref;
  with_ref.reference = arma::vec{-4.5625, -0.71042857403791815, 5.0625, -4.5625, 0.0, 0.6};
  for (const mr::AnalyticIkQuery& q : {mr::AnalyticIkQuery(), with_ref}) {
    for (const auto& s : ik.solve(T, q)) {
      CHECK(finite(s));
      CHECK_FALSE(s.exact);
    }
  }
}

// fuzz/regressions/diff/IKinAnalytic-nan-joint-values-2: the same on a KUKA-like space chain
// (spherical_wrist_two_parallel), target 1e207 away.
TEST_CASE("analytic IK findings: a target beyond the range of its squares gives no NaN (KUKA-like)",
          "[analytic_ik]") {
  const arma::mat M = mat(kNAN2_M, 4, 4), S = mat(kNAN2_S, 6, 6), T = mat(kNAN2_T, 4, 4);
  const mr::AnalyticIkSolver ik = make(mr::IkForm::Space, M, S, 1e-6);
  CHECK(ik.family() == mr::IkFamily::SphericalWristTwoParallel);
  for (const auto& s : ik.solve(T)) {
    CHECK(finite(s));
    CHECK_FALSE(s.exact);
  }
}

// fuzz/regressions/robot_diff/analytic-seeds-overflowing-chain: a chain with entries ~1e235
// whose joint 2 has a pitch far above τ·s. The crate's chain scale was a plain √Σx², ∞ for
// these points, so τ·s = ∞ let the pitch through; the C++ library (norm3) refused it. Both
// refuse it now.
TEST_CASE("analytic IK findings: the detection scale does not overflow to let a pitch through",
          "[analytic_ik]") {
  const double W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095;
  const arma::mat M = {{-1, 0, 0, L1 + L2}, {0, 0, 1, W1 + W2}, {0, 1, 0, H1 - H2}, {0, 0, 0, 1}};
  // The UR5, joint 2 replaced by ω = y, v = (1e235, 1e235, 0): axis point (0, 0, −1e235),
  // pitch 1e235.
  const arma::mat S = arma::mat{{0, 0, 1, 0, 0, 0},
                                {0, 1, 0, 1e235, 1e235, 0},
                                {0, 1, 0, -H1, 0, L1},
                                {0, 1, 0, -H1, 0, L1 + L2},
                                {0, 0, -1, -W1, L1 + L2, 0},
                                {0, 1, 0, H2 - H1, 0, L1 + L2}}
                          .t();
  arma::vec lo(6), hi(6);
  lo.fill(-kInf);
  hi.fill(kInf);
  try {
    mr::AnalyticIkSolver ik(mr::IkForm::Space, M, S, lo, hi);
    FAIL("accepted a joint of pitch 1e235");
  } catch (const mr::invalid_value& e) {
    CHECK(std::string(e.what()).find("joint 2 has pitch") != std::string::npos);
  }
}

// fuzz/regressions/diff/IKinAnalytic-family-0-vs-2: a chain of length ~1e-301 with a
// subnormal detection tolerance τ = 1.09e-311. Axes 4 and 5 are ~1e-301 apart, far more
// than τ·s, but the crate's plain √Σx² of that distance underflowed to 0 (a spherical
// wrist); the chain is the three-parallel family (2, 3, 4 one line, 5–6 meeting).
TEST_CASE("analytic IK findings: the detection distances do not underflow to a meeting",
          "[analytic_ik]") {
  const arma::mat M = mat(kUNDER_M, 4, 4), B = mat(kUNDER_B, 6, 6);
  const mr::AnalyticIkSolver ik = make(mr::IkForm::Body, M, B, 1.0864618449742194e-311);
  CHECK(ik.family() == mr::IkFamily::ThreeParallelTwoIntersecting);
}

// fuzz/regressions/diff/IKinAnalytic-cabi-exact-flag-misses-target: a UR-like body chain
// whose joint 1 has ‖ω‖ = 1 + 8e-8 and a pitch of −2.4e-8 (within τ·s: the chain fits its
// family only within τ, every solution is evaluated and refined). Wrapping then moved θ₁ by
// a whole turn toward the reference, which for a joint of nonzero pitch is a translation by
// 2π·pitch along its axis: four solutions flagged exact missed the target by 1.2e-7 =
// 7·(1e-9·s) (both backends). The exact flag is now the returned θ's.
TEST_CASE("analytic IK findings: the exact flag holds for the wrapped joint values",
          "[analytic_ik]") {
  const arma::mat M = mat(kEXACT_M, 4, 4), B = mat(kEXACT_B, 6, 6), T = mat(kEXACT_T, 4, 4);
  const mr::AnalyticIkSolver ik = make(mr::IkForm::Body, M, B, 1e-6);
  CHECK(ik.family() == mr::IkFamily::ThreeParallelTwoIntersecting);
  const double s = chain_scale(mr::IkForm::Body, M, B);
  mr::AnalyticIkQuery with_ref;
  with_ref.reference = arma::vec(6, arma::fill::value(-2.4375));
  int exact = 0;
  for (const mr::AnalyticIkQuery& q : {mr::AnalyticIkQuery(), with_ref}) {
    const auto sols = ik.solve(T, q);
    CHECK(sols.size() == 8);
    for (const auto& x : sols) {
      if (!x.exact) continue;
      ++exact;
      INFO("flagged exact: " << x.theta[0] << " " << x.theta[1] << " " << x.theta[2] << " "
                             << x.theta[3] << " " << x.theta[4] << " " << x.theta[5]);
      CHECK(fk_error(mr::IkForm::Body, M, B, x.theta, T) <= 1e-9 * s);
    }
  }
  // A reachable target (the fuzzer's FK of six angles): without a reference no turn moves a
  // joint and all eight are exact.
  CHECK(exact >= 8);
}

// fuzz/regressions/diff/IKinAnalytic-exact-flag-target-off-so3: a spherical-wrist chain
// that fits its family exactly, and a target whose R is off SO(3) by ‖RᵀR − I‖_F = 8.5e-8
// (the rigidity test admits 1e-6). The branches were exact by construction and returned
// unrefined, 2.8e-8 off in the error's rotation part, yet flagged exact (both backends). A
// target off SO(3) beyond rounding is now evaluated (and refined) like any other: a solution
// flagged exact has every component of SPEC §9's error (the rotation log(R_Tᵀ R_FK), the
// position difference) within 1e-9·s.
TEST_CASE("analytic IK findings: a target off SO(3) is not exact by construction",
          "[analytic_ik]") {
  const double m[16] = {-1.9586554600412991e-11, 4.6898155430979853e-12, -1, 0, 1, -5.3102848643357576e-12, -1.9586554600437897e-11, 0, -5.3102848644276126e-12, -1, -4.6897045206915121e-12, 0, 0.0097999999953655749, -9.8441555727129484e-14, -0.087200000000055802, 1};
  const double s[36] = {-1.0127380200115618e-24, -2.0682310711021444e-13, -1, 3.2419522039526115e-14, -1.5874668463590131e-25, 0, 1, -5.1034617572204801e-12, -4.8966386501092101e-12, 1.4060037141140836e-12, 0.27549999999999214, -2.4229326997960002e-14, -1, 4.8966386501102659e-12, 4.8966386501092529e-12, 6.585978984395742e-13, 0.13450000000000784, -6.0237229945436357e-14, -9.7932773002205318e-12, -4.1364621417146196e-13, -1, 9.5463302999578631e-14, 0.0097999999982945011, -4.0537328991097531e-15, 1, -5.1034617572245304e-12, -1.4689915950327675e-11, 9.0101617323803567e-13, 0.17655000000008816, -2.7579861333290231e-14, 1.9586554600437981e-11, 2.0682310701126794e-13, 1, -8.0406580795735372e-14, -0.0097999999970735229, 2.0268664496800506e-15};
  const double t[16] = {-0.92582439951417095, 0.37165635748006076, 0.068707592075971685, 0, -0.03735768723500784, 0.090912602317552688, -0.99515792814221293, 0, -0.37610315668533822, -0.92390824797947546, -0.070284943091921251, 0, -0.23138487786324186, 0.029244545237894579, -0.20838626830330112, 1};
  const arma::mat M = mat(m, 4, 4), S = mat(s, 6, 6), T = mat(t, 4, 4);
  const mr::AnalyticIkSolver ik = make(mr::IkForm::Space, M, S, 1e-6);
  const double scale = chain_scale(mr::IkForm::Space, M, S);
  const auto sols = ik.solve(T);
  CHECK_FALSE(sols.empty());
  const arma::mat Rt = T.submat(0, 0, 2, 2);
  for (const auto& x : sols) {
    if (!x.exact) continue;
    const arma::mat F = mr::FKinSpace(M, S, arma::vec(x.theta.data(), 6));
    const arma::mat Rf = F.submat(0, 0, 2, 2);
    const double w = arma::abs(mr::so3ToVec(mr::MatrixLog3(Rt.t() * Rf))).max();
    const double p = arma::abs(F.submat(0, 3, 2, 3) - T.submat(0, 3, 2, 3)).max();
    INFO("flagged exact: error " << std::max(w, p));
    CHECK(std::max(w, p) <= 1e-9 * scale);
  }
}

// fuzz/regressions/diff/IKinAnalytic-cpp-exact-flag-misses-target-8.7e-7: a tilted
// PUMA-like space chain (family spherical_wrist_two_intersecting, s = 14.8) whose joint 2
// has ‖ω‖ = 1 + 9.5e-8 and a pitch of 3e-8 (within τ·s: the chain fits its family only
// within τ, so every branch is evaluated and refined), and a reachable target with
// θ₂ ≈ π − 5e-8. Two refined branches land just below −π/‖ω‖ and are wrapped into (−π, π]
// by a whole turn, which for a pitched joint moves the tip by 2π·pitch = 1.9e-7. C++
// counted a turn only when it wrapped into the limits, so it kept the flag of the θ before
// the wrap: two solutions flagged exact missed the target by 1.8e-7 = 12·(1e-9·s). Every
// turn counts now (the crate's rule).
TEST_CASE("analytic IK findings: a wrap into (-pi, pi] of a pitched joint re-evaluates the flag",
          "[analytic_ik]") {
  const double m[16] = {0.18054007669439787, 0.30293271340263711, -0.93575480327791882, 0, -0.12733457491763028, 0.9505806179060915, 0.28316496056507373, 0, 0.97529030895304569, 0.068031316404939993, 0.21019170595074299, 0, -9.0905094076058983, 1.0758302490256701, -7.7393310201892858, 1};
  const double s[36] = {-0.18054007669439776, -0.30293271340263711, 0.93575480327791882, 0.015146635670131857, -0.19617180689358749, -0.060584549276406247, -0.12733457491763028, 0.95058071790609144, 0.28316496056507373, 5.1337007354177508, 0.29841851086768162, 1.3067533062887333, 0.98336968781883283, -0.074680117040167859, 0.16555040681906491, -0.24431404387479105, -5.2715665154191003, -0.92678829517650674, -0.18054007669439776, -0.30293271340263711, 0.93575480327791882, -1.3377832228296898, 9.9037472583586332, 2.9480431567275014, -0.12733457491763028, 0.9505806179060915, 0.28316496056507373, 12.233168816608782, 3.8784949591719449, -7.5189980406758323, -0.18054007669439776, -0.30293271340263711, 0.93575480327791882, -1.3377832228296898, 9.9037472583586332, 2.9480431567275014};
  // FK of θ = (1.6617131005117733, 3.1415926063848043, 1.8893586214778968,
  // −1.9027737287358366, −1.6505688014479438, −1.3012785696626137).
  const double t[16] = {-0.44900994643958198, -0.19362421659237872, 0.87229566704604933, 0, 0.89300095081504016, -0.063755395587148059, 0.44551605063898841, 0, -0.030649140962828975, 0.9790019980993474, 0.20153341627563073, 0, -4.4403749174580973, 11.00326735260921, -8.7222167954382641, 1};
  const arma::mat M = mat(m, 4, 4), S = mat(s, 6, 6), T = mat(t, 4, 4);
  const mr::AnalyticIkSolver ik = make(mr::IkForm::Space, M, S, 1e-6);
  CHECK(ik.family() == mr::IkFamily::SphericalWristTwoIntersecting);
  const double scale = chain_scale(mr::IkForm::Space, M, S);
  const auto sols = ik.solve(T);
  CHECK(sols.size() == 8);
  int exact = 0;
  for (const auto& x : sols) {
    if (!x.exact) continue;
    ++exact;
    INFO("flagged exact: " << x.theta[0] << " " << x.theta[1] << " " << x.theta[2] << " "
                           << x.theta[3] << " " << x.theta[4] << " " << x.theta[5]);
    CHECK(fk_error(mr::IkForm::Space, M, S, x.theta, T) <= 1e-9 * scale);
  }
  // The target is the FK of six angles: at least that branch is exact after refinement.
  CHECK(exact >= 1);
}
