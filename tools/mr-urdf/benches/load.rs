//! Loading a URDF: parse, build the tree, convert to Modern Robotics form (the Panda with
//! its hand and fingers, and the UR5).

use criterion::{criterion_group, criterion_main, Criterion};
use modern_robotics::Robot;
use std::hint::black_box;

fn urdf(name: &str) -> String {
    let path = format!(
        "{}/../../fixtures/robots/urdf/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {path}: {e}"))
}

fn load(c: &mut Criterion) {
    let panda = urdf("panda.urdf");
    let ur5 = urdf("ur5_robot.urdf");
    c.bench_function("Robot::from_urdf panda (to panda_hand_tcp)", |b| {
        b.iter(|| Robot::from_urdf(black_box(&panda), None, Some("panda_hand_tcp")).unwrap())
    });
    c.bench_function("Robot::from_urdf ur5 (to tool0)", |b| {
        b.iter(|| Robot::from_urdf(black_box(&ur5), None, Some("tool0")).unwrap())
    });
}

criterion_group!(benches, load);
criterion_main!(benches);
