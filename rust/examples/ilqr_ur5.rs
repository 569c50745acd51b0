//! iLQR (iterative LQR, Li & Todorov 2004) on the UR5 loaded from its URDF: move from the
//! home configuration to a goal configuration in one second with minimum torque, using
//! only the crate's dynamics and their analytic derivatives — `ForwardDynamics` for the
//! rollouts and `EulerStepDerivatives` for the linearisation `x⁺ ≈ A x + B u` of every
//! step. No finite differences.
//!
//! ```text
//! cargo run --release -p modern_robotics --example ilqr_ur5 [path/to/ur5_robot.urdf]
//! ```
//!
//! Prints the cost per iteration (the line search accepts only a decrease) and exits
//! non-zero unless the cost falls below 1 % of the first rollout's and the final state is
//! within 1e-2 rad (and rad/s) of the goal.

use modern_robotics::model::Model;
use modern_robotics::Robot;
use nalgebra::{DMatrix, DVector, Vector6};

/// Horizon (steps) and step (s).
const STEPS: usize = 100;
const DT: f64 = 0.01;
/// Weights: torque (running), final angle and rate errors (terminal).
const R: f64 = 1e-3;
const QF_ANGLE: f64 = 1e4;
const QF_RATE: f64 = 1e3;

struct Problem {
    model: Model,
    g: nalgebra::Vector3<f64>,
    n: usize,
    x0: DVector<f64>,
    goal: DVector<f64>,
}

impl Problem {
    /// One explicit Euler step of the forward dynamics.
    fn step(&mut self, x: &DVector<f64>, u: &DVector<f64>) -> DVector<f64> {
        let n = self.n;
        let mut qdd = vec![0.0; n];
        self.model
            .forward_dynamics_into(
                &x.as_slice()[..n],
                &x.as_slice()[n..],
                u.as_slice(),
                &self.g,
                &Vector6::zeros(),
                &mut qdd,
            )
            .expect("forward dynamics");
        let mut next = x.clone();
        for i in 0..n {
            next[i] += DT * x[n + i];
            next[n + i] += DT * qdd[i];
        }
        next
    }

    fn terminal_weight(&self, i: usize) -> f64 {
        if i < self.n {
            QF_ANGLE
        } else {
            QF_RATE
        }
    }

    /// The total cost of a rollout.
    fn cost(&self, xs: &[DVector<f64>], us: &[DVector<f64>]) -> f64 {
        let running: f64 = us.iter().map(|u| 0.5 * R * u.norm_squared()).sum();
        let e = &xs[STEPS] - &self.goal;
        let terminal: f64 = (0..2 * self.n)
            .map(|i| 0.5 * self.terminal_weight(i) * e[i] * e[i])
            .sum();
        running + terminal
    }

    fn rollout(&mut self, us: &[DVector<f64>]) -> Vec<DVector<f64>> {
        let mut xs = vec![self.x0.clone()];
        for u in us {
            let next = self.step(xs.last().unwrap(), u);
            xs.push(next);
        }
        xs
    }
}

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| {
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../fixtures/robots/urdf/ur5_robot.urdf"
        )
        .into()
    });
    let robot = Robot::from_urdf_file(&path, None, Some("tool0")).expect("load the UR5");
    let n = robot.dof();
    let mut p = Problem {
        model: robot.model().expect("model"),
        g: *robot.g(),
        n,
        x0: DVector::zeros(2 * n),
        goal: {
            let mut goal = DVector::zeros(2 * n);
            let q = [0.8, -1.0, 1.2, -0.5, 0.6, 0.3];
            for i in 0..n {
                goal[i] = q[i % q.len()];
            }
            goal
        },
    };
    println!(
        "iLQR on {} ({} joints, from {}): {} steps of {} s",
        robot.name(),
        n,
        path,
        STEPS,
        DT
    );
    // Start from holding the home configuration against gravity.
    let mut hold = vec![0.0; n];
    let zeros = vec![0.0; n];
    p.model
        .inverse_dynamics_into(&zeros, &zeros, &zeros, &p.g, &Vector6::zeros(), &mut hold)
        .expect("gravity torques");
    let mut us: Vec<DVector<f64>> = vec![DVector::from_vec(hold); STEPS];
    let mut xs = p.rollout(&us);
    let mut cost = p.cost(&xs, &us);
    let first = cost;
    println!("iteration  0: cost {cost:.6e}");
    let (mut a, mut b) = (DMatrix::zeros(2 * n, 2 * n), DMatrix::zeros(2 * n, n));
    let mut mu = 1e-6;
    for it in 1..=60 {
        // Backward pass: the local LQR of the linearised steps.
        let e = &xs[STEPS] - &p.goal;
        let mut vx = DVector::from_fn(2 * n, |i, _| p.terminal_weight(i) * e[i]);
        let mut vxx = DMatrix::from_fn(2 * n, 2 * n, |i, j| {
            if i == j {
                p.terminal_weight(i)
            } else {
                0.0
            }
        });
        let mut ks = vec![DVector::zeros(n); STEPS];
        let mut kk = vec![DMatrix::zeros(n, 2 * n); STEPS];
        let mut ok = true;
        for k in (0..STEPS).rev() {
            let x = &xs[k];
            p.model
                .euler_step_derivatives_into(
                    &x.as_slice()[..n],
                    &x.as_slice()[n..],
                    us[k].as_slice(),
                    &p.g,
                    &Vector6::zeros(),
                    DT,
                    &mut a,
                    &mut b,
                )
                .expect("derivatives");
            let qx = a.transpose() * &vx;
            let qu = &us[k] * R + b.transpose() * &vx;
            let qxx = a.transpose() * &vxx * &a;
            let quu = DMatrix::identity(n, n) * (R + mu) + b.transpose() * &vxx * &b;
            let qux = b.transpose() * &vxx * &a;
            let Some(chol) = quu.clone().cholesky() else {
                ok = false;
                break;
            };
            let kff = -chol.solve(&qu);
            let kfb = -chol.solve(&qux);
            vx = &qx
                + kfb.transpose() * &quu * &kff
                + kfb.transpose() * &qu
                + qux.transpose() * &kff;
            let v = &qxx
                + kfb.transpose() * &quu * &kfb
                + kfb.transpose() * &qux
                + qux.transpose() * &kfb;
            vxx = (&v + v.transpose()) * 0.5;
            ks[k] = kff;
            kk[k] = kfb;
        }
        if !ok {
            mu *= 10.0;
            continue;
        }
        // Forward pass with a backtracking line search.
        let mut accepted = false;
        let mut alpha = 1.0;
        for _ in 0..10 {
            let mut x = p.x0.clone();
            let mut new_us = Vec::with_capacity(STEPS);
            let mut new_xs = vec![x.clone()];
            for k in 0..STEPS {
                let u = &us[k] + &ks[k] * alpha + &kk[k] * (&x - &xs[k]);
                x = p.step(&x, &u);
                new_us.push(u);
                new_xs.push(x.clone());
            }
            let new_cost = p.cost(&new_xs, &new_us);
            if new_cost.is_finite() && new_cost < cost {
                let rel = (cost - new_cost) / cost;
                cost = new_cost;
                xs = new_xs;
                us = new_us;
                accepted = true;
                println!("iteration {it:2}: cost {cost:.6e} (step {alpha})");
                if rel < 1e-7 {
                    alpha = -1.0; // converged
                }
                break;
            }
            alpha *= 0.5;
        }
        if !accepted {
            mu *= 10.0;
            if mu > 1e6 {
                break;
            }
        } else {
            mu = (mu * 0.5).max(1e-9);
            if alpha < 0.0 {
                break;
            }
        }
    }
    let e = &xs[STEPS] - &p.goal;
    let peak = us.iter().map(|u| u.amax()).fold(0.0, f64::max);
    println!(
        "cost {first:.6e} -> {cost:.6e}; final error {:.3e} rad, {:.3e} rad/s; peak torque {peak:.2} N·m",
        e.rows(0, n).amax(),
        e.rows(n, n).amax()
    );
    if !(cost < 0.01 * first && e.amax() < 1e-2) {
        eprintln!("iLQR did not converge to the goal");
        std::process::exit(1);
    }
}
