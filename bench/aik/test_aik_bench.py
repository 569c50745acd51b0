"""Checks of make bench-aik's bookkeeping (no timing): the report's FK check, θ* modulo a
turn, the count distribution and the ratio targets; IK-Geo's form of the chains; the driver's
passes.

    python -m pytest -q bench/aik/test_aik_bench.py      (make aik-bench-selftest)
"""
import os
import subprocess
import sys

import modern_robotics as mr
import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "ik"))  # driver (bench/ik/driver.py)
sys.path.insert(0, HERE)  # make_poses, aik_report

import make_poses  # noqa: E402
import aik_report as report  # noqa: E402
import driver  # noqa: E402  (bench/ik/driver.py)


@pytest.mark.parametrize("robot", [make_poses.ur5, make_poses.puma560])
def test_vectorised_fk_is_the_reference(robot):
    M, S, lo, hi = robot()
    rng = np.random.default_rng(1)
    th = lo + (hi - lo) * rng.random((20, 6))
    F = report.fk(M, S, th)
    for f, q in zip(F, th):
        assert np.allclose(f, mr.FKinSpace(M, S, q), atol=1e-12)


def test_puma560_is_the_dh_table():
    M, S, lo, hi = make_poses.puma560()
    q = np.array([0.3, -0.2, 0.5, 1.0, -0.7, 2.0])
    T = np.eye(4)
    for th, a, d, al in zip(q, make_poses.PUMA_DH["a"], make_poses.PUMA_DH["d"],
                            make_poses.PUMA_DH["alpha"]):
        T = T @ make_poses.dh(th, d, a, al)
    assert np.allclose(mr.FKinSpace(M, S, q), T, atol=1e-12)
    assert np.allclose(np.degrees(hi), [160, 225, 45, 170, 100, 266])


def test_errors_see_position_and_rotation():
    M, S, _, _ = make_poses.ur5()
    q = np.array([[0.1, 0.2, 0.3, 0.4, 0.5, 0.6]])
    T = report.fk(M, S, q)
    assert report.errors(T, T)[0] < 1e-14
    moved = T.copy()
    moved[0, :3, 3] += 1e-5 * T[0, :3, 0]  # along the target frame's x
    assert report.errors(moved, T)[0] == pytest.approx(1e-5, rel=1e-6)
    turned = T @ np.array([[1, 0, 0, 0], [0, np.cos(1e-4), -np.sin(1e-4), 0],
                           [0, np.sin(1e-4), np.cos(1e-4), 0], [0, 0, 0, 1]])
    assert report.errors(turned, T)[0] == pytest.approx(1e-4, rel=1e-6)
    flipped = T @ np.diag([1.0, -1.0, -1.0, 1.0])  # a half turn: far off
    assert report.errors(flipped, T)[0] > 3


def test_check_counts_theta_star_modulo_a_turn():
    M, S, lo, hi = make_poses.ur5()
    q = np.array([[0.1, 0.2, 0.3, 0.4, 0.5, 0.6], [-0.5, 0.4, -0.3, 0.2, 2.0, -3.0]])
    T = report.fk(M, S, q)
    wrong = q[1] + np.array([0, 0, 0.1, 0, 0, 0])
    sols = [np.array([q[0] + [-2 * np.pi, 0, 0, 0, 0, -2 * np.pi], wrong]),  # θ* a turn away
            np.empty((0, 6)), np.array([wrong])]
    st = report.check(sols, lo, hi, M, S, np.vstack([q, q[1:]]), np.concatenate([T, T[1:]]))
    assert st["count_distribution"] == {"0": 1, "1": 1, "2": 1}
    assert st["solutions"] == 3
    assert st["theta_star_found"] == pytest.approx(1 / 3)
    # The first solution meets pose 0; `wrong` (joint 3 off by 0.1) meets neither pose.
    assert st["verified"] == 1
    assert st["within_limits"] == 3
    assert report.distribution(st["count_distribution"]) == "2: 1 · 1: 1 · 0: 1"


def test_targets_are_judged_on_the_median_of_per_round_ratios():
    rounds = [{"count": 10, "cpu_ns": {"rust_aik": 10_000, "rust_ik": 200_000},
               "wall_ns": {"rust_aik": 1, "rust_ik": 1}},
              {"count": 10, "cpu_ns": {"rust_aik": 30_000, "rust_ik": 200_000},
               "wall_ns": {"rust_aik": 1, "rust_ik": 1}},
              {"count": 10, "cpu_ns": {"rust_aik": 10_000, "rust_ik": 50_000},
               "wall_ns": {"rust_aik": 1, "rust_ik": 1}}]
    _, ratios = report.round_stats({"rounds": rounds}, ["rust_aik", "rust_ik"], report.PAIRS)
    # Per-round ratios 0.05, 0.15, 0.2: median 0.15 (> 0.1: missed), though the ratio of
    # the rounds' median times (1 µs / 20 µs = 0.05) would meet it.
    assert set(ratios) == {"rust_aik/rust_ik"}
    assert ratios["rust_aik/rust_ik"]["median"] == pytest.approx(0.15)
    judged = {name: (t, met) for name, t, _, met in report.judge(ratios)}
    assert judged["rust_aik/rust_ik"] == (0.1, False)
    assert judged["cpp_aik/rust_aik"] == (1.15, None)  # not run
    assert judged["py_aik/rust_aik"] == (None, None)   # informative


@pytest.mark.parametrize("name", ["UR5", "PUMA560"])
def test_ikgeo_chain_meets_fkinspace(name, tmp_path):
    subprocess.run([sys.executable, os.path.join(HERE, "make_poses.py"), "--out-dir",
                    str(tmp_path), "--n", "5"], check=True, capture_output=True)
    lines = open(tmp_path / f"ikgeo_{name}.txt").read().splitlines()
    H = np.array(lines[1].split(), dtype=float).reshape(3, 6)
    P = np.array(lines[2].split(), dtype=float).reshape(3, 7)
    RM = np.array(lines[3].split(), dtype=float).reshape(3, 3)
    lo, hi, M, S, thetas, T = report.read_poses(str(tmp_path / f"targets_{name}.txt"))
    assert thetas.shape == (5, 6) and np.all((thetas >= lo) & (thetas <= hi))
    for q, t in zip(thetas, T):
        R, p = make_poses.ikgeo_fk(H, P, q)
        assert np.allclose(R, t[:3, :3] @ RM.T, atol=1e-12) and np.allclose(p, t[:3, 3])
    if lines[0] == "three_parallel_two_intersecting":
        assert np.allclose(P[:, 5], 0)  # joints 5 and 6 share their point
    else:
        assert np.allclose(P[:, 4:6], 0)  # the wrist centre


def test_driver_passes_average_and_keep_the_last_results(tmp_path):
    # A fake worker: every pass of a chunk costs 1000 ns a pose on the first pass, 500 after.
    # Three segments: the workers restart (and are pinned again) before rounds 2 and 3.
    worker = tmp_path / "worker.py"
    worker.write_text(
        "import sys\n"
        "print('ready', flush=True)\n"
        "seen = set()\n"
        "for line in sys.stdin:\n"
        "    w = line.split()\n"
        "    if w == ['quit']: break\n"
        "    if w == ['info']: print('info family=fake', flush=True); continue\n"
        "    if w == ['list']: print('contestants fake', flush=True); continue\n"
        "    first, count, out = int(w[2]), int(w[3]), w[4]\n"
        "    cost = 500 if (first, count) in seen else 1000\n"
        "    seen.add((first, count))\n"
        "    if out != '-':\n"
        "        with open(out, 'a') as f:\n"
        "            f.writelines(f'{k}\\n' for k in range(first, first + count))\n"
        "    print(f'ok {cost * count} {cost * count} {count}', flush=True)\n")
    (tmp_path / "targets_R.txt").write_text("6 6\n")
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, os.path.join(os.path.dirname(HERE), "ik", "driver.py"),
                        "--targets-dir", str(tmp_path), "--out-dir", str(out), "--robots", "R",
                        "--rounds", "3", "--segments", "3", "--passes", "4", "--warmup", "0",
                        "--seed", "1",
                        "--cpu", str(sorted(os.sched_getaffinity(0))[0]),
                        "--max-load", "1000", "--worker", f"fake={sys.executable} {worker}"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr + r.stdout
    import json
    doc = json.load(open(out / "rounds.json"))
    rec = doc["robots"]["R"]
    assert doc["method"]["passes"] == 4
    # (1000 + 3·500)/4 = 625 ns a pose, 2 poses a round.
    assert [rd["cpu_ns"]["fake"] for rd in rec["rounds"]] == [1250.0, 1250.0, 1250.0]
    assert open(out / "R.fake.txt").read().split() == [str(k) for k in range(6)]
    assert driver.chunks(6, 3) == [(0, 2), (2, 2), (4, 2)]
