// Every wrongly-shaped input of chapters 3–6 throws mr::dimension_mismatch (a
// std::invalid_argument) before any element is read, with the message naming the function,
// the argument and the shapes; IK's domain checks throw mr::invalid_value.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "modern_robotics/errors.hpp"
#include "modern_robotics/forward_kinematics.hpp"
#include "modern_robotics/inverse_kinematics.hpp"
#include "modern_robotics/rigid_body.hpp"
#include "modern_robotics/velocity_kinematics.hpp"

namespace {
const arma::mat m22(2, 2, arma::fill::eye);
const arma::mat m33(3, 3, arma::fill::eye);
const arma::mat m44(4, 4, arma::fill::eye);
const arma::mat m34(3, 4, arma::fill::zeros);
const arma::mat m43(4, 3, arma::fill::zeros);
const arma::mat m00;
const arma::vec v2(2, arma::fill::zeros);
const arma::vec v3(3, arma::fill::zeros);
const arma::vec v4(4, arma::fill::zeros);
const arma::vec v5(5, arma::fill::zeros);
const arma::vec v6(6, arma::fill::zeros);
const arma::vec v7(7, arma::fill::zeros);
const arma::vec v0;
const arma::mat S63(6, 3, arma::fill::zeros);
const arma::mat S53(5, 3, arma::fill::zeros);
}  // namespace

#define MR_REQUIRE_DIM(expr) REQUIRE_THROWS_AS((expr), mr::dimension_mismatch)

TEST_CASE("exception hierarchy", "[errors]") {
  STATIC_REQUIRE(std::is_base_of<std::invalid_argument, mr::dimension_mismatch>::value);
  STATIC_REQUIRE(std::is_base_of<std::invalid_argument, mr::invalid_value>::value);
  STATIC_REQUIRE(std::is_base_of<std::runtime_error, mr::singular_error>::value);
  REQUIRE_THROWS_AS(mr::RotInv(m22), std::invalid_argument);
}

TEST_CASE("Chapter 3: wrong shapes throw dimension_mismatch", "[errors][rigid_body]") {
  for (const arma::mat* bad : {&m22, &m44, &m34, &m43, &m00}) {
    MR_REQUIRE_DIM(mr::RotInv(*bad));
    MR_REQUIRE_DIM(mr::so3ToVec(*bad));
    MR_REQUIRE_DIM(mr::MatrixExp3(*bad));
    MR_REQUIRE_DIM(mr::MatrixLog3(*bad));
    MR_REQUIRE_DIM(mr::RpToTrans(*bad, v3));
    MR_REQUIRE_DIM(mr::ProjectToSO3(*bad));
    MR_REQUIRE_DIM(mr::DistanceToSO3(*bad));
    MR_REQUIRE_DIM(mr::TestIfSO3(*bad));
  }
  for (const arma::mat* bad : {&m22, &m33, &m34, &m43, &m00}) {
    MR_REQUIRE_DIM(mr::TransToRp(*bad));
    MR_REQUIRE_DIM(mr::TransInv(*bad));
    MR_REQUIRE_DIM(mr::se3ToVec(*bad));
    MR_REQUIRE_DIM(mr::Adjoint(*bad));
    MR_REQUIRE_DIM(mr::MatrixExp6(*bad));
    MR_REQUIRE_DIM(mr::MatrixLog6(*bad));
    MR_REQUIRE_DIM(mr::ProjectToSE3(*bad));
    MR_REQUIRE_DIM(mr::DistanceToSE3(*bad));
    MR_REQUIRE_DIM(mr::TestIfSE3(*bad));
  }
  for (const arma::vec* bad : {&v0, &v2, &v4, &v6}) {
    MR_REQUIRE_DIM(mr::VecToso3(*bad));
    MR_REQUIRE_DIM(mr::AxisAng3(*bad));
    MR_REQUIRE_DIM(mr::RpToTrans(m33, *bad));
    MR_REQUIRE_DIM(mr::ScrewToAxis(*bad, v3, 1.0));
    MR_REQUIRE_DIM(mr::ScrewToAxis(v3, *bad, 1.0));
  }
  for (const arma::vec* bad : {&v0, &v3, &v5, &v7}) {
    MR_REQUIRE_DIM(mr::VecTose3(*bad));
    MR_REQUIRE_DIM(mr::AxisAng6(*bad));
    MR_REQUIRE_DIM(mr::ad(*bad));
  }
}

TEST_CASE("Chapter 3: messages name the function, argument and shape", "[errors][rigid_body]") {
  REQUIRE_THROWS_WITH(mr::RotInv(m22), "RotInv: R is 2x2 but must be 3x3");
  REQUIRE_THROWS_WITH(mr::VecToso3(v2), "VecToso3: omg has 2 entries but must have 3");
  REQUIRE_THROWS_WITH(mr::MatrixLog6(m34), "MatrixLog6: T is 3x4 but must be 4x4");
  REQUIRE_THROWS_WITH(mr::AxisAng6(v5), "AxisAng6: expc6 has 5 entries but must have 6");
}

TEST_CASE("Chapters 4-5: wrong shapes throw dimension_mismatch", "[errors][kinematics]") {
  REQUIRE_THROWS_WITH(mr::FKinSpace(m44, S63, v2),
                      "FKinSpace: thetalist has 2 entries but Slist has 3 columns");
  REQUIRE_THROWS_WITH(mr::FKinBody(m44, S63, v4),
                      "FKinBody: thetalist has 4 entries but Blist has 3 columns");
  REQUIRE_THROWS_WITH(
      mr::FKinSpace(m44, S53, v3),
      "FKinSpace: Slist has 5 rows but must have 6 (one screw axis per column), it is 5x3");
  REQUIRE_THROWS_WITH(mr::FKinSpace(m33, S63, v3), "FKinSpace: M is 3x3 but must be 4x4");
  MR_REQUIRE_DIM(mr::FKinBody(m33, S63, v3));
  MR_REQUIRE_DIM(mr::FKinBody(m44, S53, v3));
  MR_REQUIRE_DIM(mr::FKinSpace(m44, m00, v0));  // 0x0 is not 6x0
  REQUIRE_THROWS_WITH(mr::JacobianSpace(S63, v2),
                      "JacobianSpace: thetalist has 2 entries but Slist has 3 columns");
  REQUIRE_THROWS_WITH(
      mr::JacobianBody(S53, v3),
      "JacobianBody: Blist has 5 rows but must have 6 (one screw axis per column), it is 5x3");
  MR_REQUIRE_DIM(mr::JacobianBody(S63, v4));
  MR_REQUIRE_DIM(mr::JacobianSpace(S53, v3));
  MR_REQUIRE_DIM(mr::JacobianSpace(arma::mat(6, 0), v3));
}

TEST_CASE("Chapter 6: shapes first, then eomg/ev domains", "[errors][kinematics]") {
  for (auto ik : {&mr::IKinBody, &mr::IKinSpace}) {
    MR_REQUIRE_DIM(ik(S53, m44, m44, v3, 0.01, 0.001));
    MR_REQUIRE_DIM(ik(S63, m33, m44, v3, 0.01, 0.001));
    MR_REQUIRE_DIM(ik(S63, m44, m34, v3, 0.01, 0.001));
    MR_REQUIRE_DIM(ik(S63, m44, m44, v2, 0.01, 0.001));
    // A shape error wins over a domain error.
    MR_REQUIRE_DIM(ik(S63, m44, m44, v2, -1.0, 0.001));
    REQUIRE_THROWS_AS(ik(S63, m44, m44, v3, -0.01, 0.001), mr::invalid_value);
    REQUIRE_THROWS_AS(ik(S63, m44, m44, v3, 0.01, -0.001), mr::invalid_value);
    REQUIRE_THROWS_AS(ik(S63, m44, m44, v3, arma::datum::nan, 0.001), mr::invalid_value);
    REQUIRE_THROWS_AS(ik(S63, m44, m44, v3, 0.01, arma::datum::nan), mr::invalid_value);
    REQUIRE_NOTHROW(ik(S63, m44, m44, v3, 0.0, 0.0));
  }
  REQUIRE_THROWS_WITH(mr::IKinSpace(S63, m44, m44, v2, 0.01, 0.001),
                      "IKinSpace: thetalist0 has 2 entries but Slist has 3 columns");
  REQUIRE_THROWS_WITH(mr::IKinBody(S63, m44, m44, v3, -1.0, 0.001),
                      "IKinBody: eomg must be >= 0, got eomg = -1");
}

TEST_CASE("NaN and infinity propagate without crashing", "[errors][rigid_body][kinematics]") {
  const double nan = arma::datum::nan;
  const double inf = arma::datum::inf;
  arma::mat R = m33;
  R(0, 1) = nan;
  REQUIRE_NOTHROW(mr::MatrixLog3(R));
  REQUIRE_NOTHROW(mr::ProjectToSO3(R));
  REQUIRE(mr::ProjectToSO3(R).has_nan());
  // Non-finite input propagates (SPEC §6 rule 6): NaN, not the reference's 1e9 for det ≤ 0.
  REQUIRE(std::isnan(mr::DistanceToSO3(R)));
  REQUIRE_FALSE(mr::TestIfSO3(R));
  REQUIRE(mr::MatrixLog3(R).has_nan());
  REQUIRE(arma::find_finite(mr::MatrixLog3(R)).is_empty());
  arma::mat T = m44;
  T(1, 3) = inf;
  REQUIRE_NOTHROW(mr::MatrixLog6(T));
  REQUIRE_NOTHROW(mr::ProjectToSE3(T));
  REQUIRE_NOTHROW(mr::MatrixExp6(mr::VecTose3(arma::vec{nan, 0, 0, 1, 2, 3})));
  REQUIRE(mr::Normalize(arma::vec{nan, 1, 2}).has_nan());
  REQUIRE(mr::Normalize(arma::vec{nan, 0, 0}).has_nan());
  REQUIRE(std::isnan(mr::AxisAng3(arma::vec{nan, 0, 0}).second));
  REQUIRE(std::isnan(mr::AxisAng6(arma::vec{0, 0, 0, nan, 0, 0}).second));
  // Frobenius norm with a NaN entry (Armadillo's norm(·, "fro") returns 0 here).
  arma::mat Rn = m33;
  Rn(2, 0) = nan;
  Rn(0, 2) = 0.0;
  const double d = mr::DistanceToSO3(Rn);
  REQUIRE((std::isnan(d) || d == 1e9));
  REQUIRE_NOTHROW(mr::FKinSpace(m44, S63, arma::vec{nan, inf, 0}));
  REQUIRE_NOTHROW(mr::JacobianBody(S63, arma::vec{nan, inf, 0}));
}
