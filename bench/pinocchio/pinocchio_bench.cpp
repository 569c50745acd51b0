// Pinocchio on the Modern Robotics robots: the "pinocchio" column of make bench.
//
// The Pinocchio model is built from the very MR parameters our libraries use (M, Slist,
// Mlist, Glist of fixtures/robots/*.json, copied into build/bench/states.json):
//   - joint i is a revolute joint about the local z axis of a joint frame J_i whose origin
//     lies on the screw axis S_i = [w_i; v_i] (at the point q_i = w_i x v_i closest to the
//     space origin) and whose z axis is w_i; its placement in the parent joint's frame is
//     J_{i-1}^{-1} J_i (J_0 = identity), so Pinocchio's q_i = 0 is MR's home position and
//     its rotation about the joint's z is MR's e^{[S_i] theta_i};
//   - link i's spatial inertia is G_i (Glist, at the centre-of-mass frame M_{0,i} =
//     M_{0,1}...M_{i-1,i}, Eq. 8.32), moved into J_i: mass G_i[3,3], centre of mass at the
//     origin of J_i^{-1} M_{0,i}, rotational inertia R I_b R^T with R its rotation;
//   - the end-effector is an operational frame on the last joint at J_n^{-1} M;
//   - gravity is the robot's g (model.gravity.linear), which rnea includes exactly as MR's
//     InverseDynamics does (V-dot_0 = (0, -g)).
// Pinocchio's q and v are MR's theta and theta-dot joint by joint (q = 0 at MR's home), so
// its joint-space derivatives are MR's too, entry for entry: computeRNEADerivatives
// (data.dtau_dq, data.dtau_dv; it also fills data.M = dtau/da, upper triangle) vs
// InverseDynamicsDerivatives, computeABADerivatives (data.ddq_dq, data.ddq_dv, data.Minv)
// vs ForwardDynamicsDerivatives, checked against the 34-digit values of the states file.
// Before any timing, every state of states.json is run through Pinocchio and compared with
// the Python reference's outputs: rnea vs InverseDynamics, crba (symmetrised) vs
// MassMatrix, aba vs ForwardDynamics, forwardKinematics + updateFramePlacement vs
// FKinSpace, computeJointJacobians vs JacobianSpace, exp6/log6 vs MatrixExp6/MatrixLog6,
// all to 1e-9 (relative above 1). Any failure ends the run with exit status 1.
//
// With --worker, the same calls are served to the interleaved driver (bench/driver.py) over
// the line protocol of bench/common/worker.hpp as contestant "pinocchio" ("pinocchio.local"
// and "pinocchio.world" for crba and aba, which take a convention: the driver keeps the
// faster of the two in each round).
//
// Usage: pinocchio_bench [--check-only | --worker] [google-benchmark flags]
//        (states from $MR_BENCH_STATES, default build/bench/states.json)
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/spatial.hpp>

#include "states.hpp"
#include "worker.hpp"

namespace {

using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using mrbench::Mat;

constexpr double kTol = 1e-9;

Matrix4d to_m4(const Mat& m) {
  Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = m(r, c);
  return out;
}

pinocchio::SE3 to_se3(const Mat& m) {
  const Matrix4d t = to_m4(m);
  return pinocchio::SE3(Matrix3d(t.topLeftCorner<3, 3>()), Vector3d(t.topRightCorner<3, 1>()));
}

VectorXd to_vec(const std::vector<double>& v) {
  VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out(static_cast<Eigen::Index>(i)) = v[i];
  return out;
}

// A rotation whose third column is the unit vector w.
Matrix3d frame_with_z(const Vector3d& w) {
  const Vector3d a = std::abs(w.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  const Vector3d x = (a - a.dot(w) * w).normalized();
  Matrix3d r;
  r.col(0) = x;
  r.col(1) = w.cross(x);
  r.col(2) = w;
  return r;
}

struct PinRobot {
  const mrbench::Robot* mr = nullptr;
  pinocchio::Model model;
  pinocchio::FrameIndex ee = 0;
  // States in Pinocchio's types, prepared once.
  std::vector<VectorXd> q, v, a, tau, q0;
  std::vector<pinocchio::Motion> twist;  // MatrixExp6 inputs as twists
  std::vector<pinocchio::SE3> T;         // MatrixLog6 inputs
};

PinRobot build(const mrbench::Robot& r) {
  PinRobot pr;
  pr.mr = &r;
  pinocchio::Model& model = pr.model;
  pinocchio::SE3 j_prev = pinocchio::SE3::Identity();
  Matrix4d m0i = Matrix4d::Identity();
  pinocchio::JointIndex parent = 0;
  pinocchio::FrameIndex joint_frame = 0;
  for (std::size_t i = 0; i < r.n; ++i) {
    m0i = m0i * to_m4(r.Mlist[i]);
    Vector3d w, v;
    for (int k = 0; k < 3; ++k) {
      w(k) = r.Slist(static_cast<std::size_t>(k), i);
      v(k) = r.Slist(static_cast<std::size_t>(k + 3), i);
    }
    if (std::abs(w.norm() - 1.0) > 1e-12 || std::abs(w.dot(v)) > 1e-12)
      throw std::runtime_error(r.name + ": screw axis " + std::to_string(i + 1) +
                               " is not a revolute axis (unit w, w.v = 0)");
    const pinocchio::SE3 ji(frame_with_z(w), w.cross(v));
    const pinocchio::JointIndex jid = model.addJoint(parent, pinocchio::JointModelRZ(), j_prev.actInv(ji),
                                                     "joint" + std::to_string(i + 1));
    const Mat& g = r.Glist[i];
    Matrix3d ib;
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) ib(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = g(a, b);
    const pinocchio::SE3 com = ji.actInv(pinocchio::SE3(Matrix3d(m0i.topLeftCorner<3, 3>()),
                                                        Vector3d(m0i.topRightCorner<3, 1>())));
    const Matrix3d ij = com.rotation() * ib * com.rotation().transpose();
    model.appendBodyToJoint(jid, pinocchio::Inertia(g(3, 3), com.translation(), ij), pinocchio::SE3::Identity());
    joint_frame = model.addJointFrame(jid);
    parent = jid;
    j_prev = ji;
  }
  const pinocchio::SE3 ee_home = to_se3(r.M);
  pr.ee = model.addFrame(pinocchio::Frame("ee", parent, joint_frame, j_prev.actInv(ee_home), pinocchio::OP_FRAME));
  model.gravity.linear(Vector3d(r.g[0], r.g[1], r.g[2]));

  for (std::size_t s = 0; s < r.count(); ++s) {
    pr.q.push_back(to_vec(r.thetalist[s]));
    pr.v.push_back(to_vec(r.dthetalist[s]));
    pr.a.push_back(to_vec(r.ddthetalist[s]));
    pr.tau.push_back(to_vec(r.taulist[s]));
    pr.q0.push_back(to_vec(r.thetalist0[s]));
    const Mat& x = r.se3mat[s];  // [[w], v; 0, 0]
    pr.twist.emplace_back(Vector3d(x(0, 3), x(1, 3), x(2, 3)), Vector3d(x(2, 1), x(0, 2), x(1, 0)));
    pr.T.push_back(to_se3(r.T[s]));
  }
  return pr;
}

// Every state through Pinocchio, compared with the Python reference. True if all agree.
bool check(PinRobot& pr) {
  const mrbench::Robot& r = *pr.mr;
  pinocchio::Data data(pr.model);
  const auto n = static_cast<Eigen::Index>(r.n);
  mrbench::Checker id{"rnea vs InverseDynamics", kTol}, mm{"crba vs MassMatrix", kTol},
      mmw{"crba(WORLD) vs MassMatrix", kTol}, fd{"aba vs ForwardDynamics", kTol},
      fdw{"aba(WORLD) vs ForwardDynamics", kTol}, fk{"forwardKinematics+updateFramePlacement vs FKinSpace", kTol},
      jac{"computeJointJacobians vs JacobianSpace", kTol}, ex{"exp6 vs MatrixExp6", kTol},
      lg{"log6 vs MatrixLog6", kTol}, idd{"computeRNEADerivatives vs InverseDynamicsDerivatives", kTol},
      fdd{"computeABADerivatives vs ForwardDynamicsDerivatives", kTol};
  for (std::size_t s = 0; s < r.count(); ++s) {
    const std::string at = r.name + " state " + std::to_string(s);
    pinocchio::rnea(pr.model, data, pr.q[s], pr.v[s], pr.a[s]);
    for (Eigen::Index i = 0; i < n; ++i) id(data.tau(i), r.id[s][static_cast<std::size_t>(i)], at);

    for (int conv = 0; conv < 2; ++conv) {
      pinocchio::crba(pr.model, data, pr.q[s], conv ? pinocchio::Convention::WORLD : pinocchio::Convention::LOCAL);
      MatrixXd m = data.M;
      m.triangularView<Eigen::StrictlyLower>() = m.transpose().triangularView<Eigen::StrictlyLower>();
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
          (conv ? mmw : mm)(m(i, j), r.mass[s](static_cast<std::size_t>(i), static_cast<std::size_t>(j)), at);

      pinocchio::aba(pr.model, data, pr.q[s], pr.v[s], pr.tau[s],
                     conv ? pinocchio::Convention::WORLD : pinocchio::Convention::LOCAL);
      for (Eigen::Index i = 0; i < n; ++i) (conv ? fdw : fd)(data.ddq(i), r.fd[s][static_cast<std::size_t>(i)], at);
    }

    pinocchio::forwardKinematics(pr.model, data, pr.q[s]);
    pinocchio::updateFramePlacement(pr.model, data, pr.ee);
    const Matrix4d t = data.oMf[pr.ee].toHomogeneousMatrix();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) fk(t(i, j), r.fk[s](static_cast<std::size_t>(i), static_cast<std::size_t>(j)), at);

    pinocchio::computeJointJacobians(pr.model, data, pr.q[s]);
    // data.J: world-frame joint Jacobian, rows [v; w]; MR's space Jacobian is [w; v].
    for (Eigen::Index i = 0; i < 6; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        jac(data.J((i + 3) % 6, j), r.jac[s](static_cast<std::size_t>(i), static_cast<std::size_t>(j)), at);

    auto cmp_mat = [&](mrbench::Checker& c, const MatrixXd& got, const Mat& want) {
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
          c(got(i, j), want(static_cast<std::size_t>(i), static_cast<std::size_t>(j)), at);
    };
    pinocchio::computeRNEADerivatives(pr.model, data, pr.q[s], pr.v[s], pr.a[s]);
    cmp_mat(idd, data.dtau_dq, r.idd_dtheta[s]);
    cmp_mat(idd, data.dtau_dv, r.idd_ddtheta[s]);
    pinocchio::computeABADerivatives(pr.model, data, pr.q[s], pr.v[s], pr.tau[s]);
    MatrixXd minv = data.Minv;  // symmetrised from the upper triangle, whatever the lower holds
    minv.triangularView<Eigen::StrictlyLower>() = minv.transpose().triangularView<Eigen::StrictlyLower>();
    cmp_mat(fdd, data.ddq_dq, r.fdd_dtheta[s]);
    cmp_mat(fdd, data.ddq_dv, r.fdd_ddtheta[s]);
    cmp_mat(fdd, minv, r.fdd_dtau[s]);

    const Matrix4d e = pinocchio::exp6(pr.twist[s]).toHomogeneousMatrix();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) ex(e(i, j), r.exp6[s](static_cast<std::size_t>(i), static_cast<std::size_t>(j)), at);

    const pinocchio::Motion l = pinocchio::log6(pr.T[s]);
    Matrix4d lm = Matrix4d::Zero();
    lm.topLeftCorner<3, 3>() = pinocchio::skew(l.angular());
    lm.topRightCorner<3, 1>() = l.linear();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) lg(lm(i, j), r.log6[s](static_cast<std::size_t>(i), static_cast<std::size_t>(j)), at);
  }
  bool ok = true;
  for (const mrbench::Checker* c : {&id, &mm, &mmw, &fd, &fdw, &fk, &jac, &ex, &lg, &idd, &fdd}) {
    std::printf("check %-6s %-52s worst %.2e over %zu states: %s\n", r.name.c_str(), c->what.c_str(), c->worst,
                r.count(), c->failures ? "FAIL" : "ok");
    if (c->failures) {
      std::printf("  %zu values off by more than %.0e; first: %s\n", c->failures, c->tol, c->first_failure.c_str());
      ok = false;
    }
  }
  return ok;
}

// Cycles through the states: one call per iteration, a different state each time.
struct Cycle {
  std::size_t i = 0, count;
  explicit Cycle(std::size_t c) : count(c) {}
  std::size_t next() {
    const std::size_t s = i;
    if (++i == count) i = 0;
    return s;
  }
};

void register_all(std::vector<PinRobot>& robots) {
  for (PinRobot& pr : robots) {
    const std::string p = pr.mr->name + "/";
    PinRobot* r = &pr;
    benchmark::RegisterBenchmark((p + "MatrixExp6").c_str(), [r](benchmark::State& st) {
      Cycle c(r->twist.size());
      for (auto _ : st) {
        pinocchio::SE3 m = pinocchio::exp6(r->twist[c.next()]);
        benchmark::DoNotOptimize(m);
      }
    });
    benchmark::RegisterBenchmark((p + "MatrixLog6").c_str(), [r](benchmark::State& st) {
      Cycle c(r->T.size());
      for (auto _ : st) {
        pinocchio::Motion m = pinocchio::log6(r->T[c.next()]);
        benchmark::DoNotOptimize(m);
      }
    });
    benchmark::RegisterBenchmark((p + "FKinSpace").c_str(), [r](benchmark::State& st) {
      pinocchio::Data data(r->model);
      Cycle c(r->q.size());
      for (auto _ : st) {
        pinocchio::forwardKinematics(r->model, data, r->q[c.next()]);
        benchmark::DoNotOptimize(pinocchio::updateFramePlacement(r->model, data, r->ee));
        benchmark::ClobberMemory();
      }
    });
    benchmark::RegisterBenchmark((p + "JacobianSpace").c_str(), [r](benchmark::State& st) {
      pinocchio::Data data(r->model);
      Cycle c(r->q.size());
      for (auto _ : st) {
        benchmark::DoNotOptimize(pinocchio::computeJointJacobians(r->model, data, r->q[c.next()]));
        benchmark::ClobberMemory();
      }
    });
    benchmark::RegisterBenchmark((p + "InverseDynamics").c_str(), [r](benchmark::State& st) {
      pinocchio::Data data(r->model);
      Cycle c(r->q.size());
      for (auto _ : st) {
        const std::size_t s = c.next();
        benchmark::DoNotOptimize(pinocchio::rnea(r->model, data, r->q[s], r->v[s], r->a[s]));
        benchmark::ClobberMemory();
      }
    });
    for (int conv = 0; conv < 2; ++conv) {
      const pinocchio::Convention cv = conv ? pinocchio::Convention::WORLD : pinocchio::Convention::LOCAL;
      const std::string tag = conv ? ":world" : ":local";
      benchmark::RegisterBenchmark((p + "MassMatrix" + tag).c_str(), [r, cv](benchmark::State& st) {
        pinocchio::Data data(r->model);
        Cycle c(r->q.size());
        for (auto _ : st) {
          benchmark::DoNotOptimize(pinocchio::crba(r->model, data, r->q[c.next()], cv));
          benchmark::ClobberMemory();
        }
      });
      benchmark::RegisterBenchmark((p + "ForwardDynamics" + tag).c_str(), [r, cv](benchmark::State& st) {
        pinocchio::Data data(r->model);
        Cycle c(r->q.size());
        for (auto _ : st) {
          const std::size_t s = c.next();
          benchmark::DoNotOptimize(pinocchio::aba(r->model, data, r->q[s], r->v[s], r->tau[s], cv));
          benchmark::ClobberMemory();
        }
      });
    }
  }
}

// The interleaved driver's contestants: the same calls as register_all, one Data each.
std::vector<mrbench::Contestant> worker_contestants(std::vector<PinRobot>& robots) {
  std::vector<mrbench::Contestant> out;
  for (PinRobot& pr : robots) {
    const std::string p = pr.mr->name + "/";
    PinRobot* r = &pr;
    const std::size_t n = pr.q.size();
    auto data = [r] { return std::make_shared<pinocchio::Data>(r->model); };
    out.push_back(mrbench::looped(p + "MatrixExp6", "pinocchio", n, [r](std::size_t s) {
      pinocchio::SE3 m = pinocchio::exp6(r->twist[s]);
      benchmark::DoNotOptimize(m);
    }));
    out.push_back(mrbench::looped(p + "MatrixLog6", "pinocchio", n, [r](std::size_t s) {
      pinocchio::Motion m = pinocchio::log6(r->T[s]);
      benchmark::DoNotOptimize(m);
    }));
    out.push_back(mrbench::looped(p + "FKinSpace", "pinocchio", n, [r, d = data()](std::size_t s) {
      pinocchio::forwardKinematics(r->model, *d, r->q[s]);
      benchmark::DoNotOptimize(pinocchio::updateFramePlacement(r->model, *d, r->ee));
      benchmark::ClobberMemory();
    }));
    out.push_back(mrbench::looped(p + "JacobianSpace", "pinocchio", n, [r, d = data()](std::size_t s) {
      benchmark::DoNotOptimize(pinocchio::computeJointJacobians(r->model, *d, r->q[s]));
      benchmark::ClobberMemory();
    }));
    out.push_back(mrbench::looped(p + "InverseDynamics", "pinocchio", n, [r, d = data()](std::size_t s) {
      benchmark::DoNotOptimize(pinocchio::rnea(r->model, *d, r->q[s], r->v[s], r->a[s]));
      benchmark::ClobberMemory();
    }));
    // The derivatives: each call's results stay in its Data (dtau_dq, dtau_dv, M; ddq_dq,
    // ddq_dv, Minv), as Pinocchio's users read them.
    out.push_back(mrbench::looped(p + "InverseDynamicsDerivatives", "pinocchio", n, [r, d = data()](std::size_t s) {
      pinocchio::computeRNEADerivatives(r->model, *d, r->q[s], r->v[s], r->a[s]);
      benchmark::DoNotOptimize(d->dtau_dq.data());
      benchmark::ClobberMemory();
    }));
    out.push_back(mrbench::looped(p + "ForwardDynamicsDerivatives", "pinocchio", n, [r, d = data()](std::size_t s) {
      pinocchio::computeABADerivatives(r->model, *d, r->q[s], r->v[s], r->tau[s]);
      benchmark::DoNotOptimize(d->ddq_dq.data());
      benchmark::ClobberMemory();
    }));
    for (int conv = 0; conv < 2; ++conv) {
      const pinocchio::Convention cv = conv ? pinocchio::Convention::WORLD : pinocchio::Convention::LOCAL;
      const std::string name = conv ? "pinocchio.world" : "pinocchio.local";
      out.push_back(mrbench::looped(p + "MassMatrix", name, n, [r, cv, d = data()](std::size_t s) {
        benchmark::DoNotOptimize(pinocchio::crba(r->model, *d, r->q[s], cv));
        benchmark::ClobberMemory();
      }));
      out.push_back(mrbench::looped(p + "ForwardDynamics", name, n, [r, cv, d = data()](std::size_t s) {
        benchmark::DoNotOptimize(pinocchio::aba(r->model, *d, r->q[s], r->v[s], r->tau[s], cv));
        benchmark::ClobberMemory();
      }));
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bool check_only = false, worker = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--check-only") == 0)
      check_only = true;
    else if (std::strcmp(argv[i], "--worker") == 0)
      worker = true;
    else
      args.push_back(argv[i]);
  }
  std::vector<PinRobot> robots;
  try {
    const std::vector<mrbench::Robot> states = mrbench::load_states(mrbench::states_path());
    static std::vector<mrbench::Robot> keep;  // PinRobot points into it
    keep = states;
    for (const mrbench::Robot& r : keep) robots.push_back(build(r));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pinocchio_bench: %s\n", e.what());
    return 2;
  }
  bool ok = true;
  for (PinRobot& pr : robots) ok = check(pr) && ok;
  if (!ok) {
    std::fprintf(stderr, "pinocchio_bench: Pinocchio and the Modern Robotics reference disagree; not timing\n");
    if (worker) std::printf("fail Pinocchio disagrees with the Python reference; not timing\n");
    return 1;
  }
  std::printf("pinocchio_bench: Pinocchio %s agrees with the reference to %.0e on every state\n",
              PINOCCHIO_VERSION, kTol);
  if (check_only) return 0;
  if (worker) {
    std::fflush(stdout);
    std::vector<mrbench::Contestant> contestants = worker_contestants(robots);
    mrbench::serve(contestants, std::string("worker=pinocchio pinocchio=") + PINOCCHIO_VERSION);
    return 0;
  }
  register_all(robots);
  int bargc = static_cast<int>(args.size());
  benchmark::Initialize(&bargc, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
