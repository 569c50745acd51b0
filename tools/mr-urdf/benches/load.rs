//! Loading a URDF: parse, build the tree, convert to Modern Robotics form (the Panda with
//! its hand and fingers, and the UR5), and generated serial chains of 4 000 and 40 000
//! joints, whose load times are linear in the document (docs/SPEC.md §8 rule 11: 40 000
//! joints take at most 10× the time of 4 000).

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

/// A serial chain of `n` revolute joints with an inertia on every link, the joints listed
/// in reverse order.
fn serial_chain(n: usize) -> String {
    let mut s = String::with_capacity(400 * n + 100);
    s.push_str("<robot name=\"long\">\n");
    for i in 0..=n {
        s.push_str(&format!(
            "<link name=\"l{i}\"><inertial><origin xyz=\"0 0 0.05\"/><mass value=\"1\"/>\
             <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>\
             </inertial></link>\n"
        ));
    }
    for i in (0..n).rev() {
        s.push_str(&format!(
            "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{i}\"/><child link=\"l{}\"/>\
             <origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/>\
             <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
            i + 1
        ));
    }
    s.push_str("</robot>\n");
    s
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
    let mut group = c.benchmark_group("Robot::from_urdf serial chain");
    group.sample_size(10);
    for n in [4_000, 40_000] {
        let doc = serial_chain(n);
        group.bench_function(format!("{n} joints"), |b| {
            b.iter(|| Robot::from_urdf(black_box(&doc), None, None).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, load);
criterion_main!(benches);
