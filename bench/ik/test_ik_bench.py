"""Checks of the IK benchmark's bookkeeping (no timing): the rounds cover every query once, and
the per-round statistics are what they claim to be.

    python -m pytest -q bench/ik/test_ik_bench.py      (make ik-bench-selftest)
"""
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import driver  # noqa: E402
import report  # noqa: E402


@pytest.mark.parametrize("count,rounds", [(10000, 100), (500, 10), (7, 3), (5, 5), (101, 10)])
def test_chunks_cover_every_query_once_in_order(count, rounds):
    plan = driver.chunks(count, rounds)
    assert len(plan) == rounds
    covered = [q for first, size in plan for q in range(first, first + size)]
    assert covered == list(range(count))
    sizes = [size for _, size in plan]
    assert max(sizes) - min(sizes) <= 1 and min(sizes) >= 1


@pytest.mark.parametrize("count,expected", [(10000, 100), (1000, 10), (500, 10), (5, 5),
                                            (100000, 200)])
def test_default_rounds(count, expected):
    assert driver.default_rounds(count) == expected


def test_round_stats_are_per_round_ratios_on_the_same_chunk():
    # Three rounds of two queries. rust: 1, 2, 3 µs per query; kdl: 10, 5, 30 µs per query.
    rounds = [{"count": 2, "cpu_ns": {"rust": 2000, "kdl": 20000},
               "wall_ns": {"rust": 2200, "kdl": 22000}},
              {"count": 2, "cpu_ns": {"rust": 4000, "kdl": 10000},
               "wall_ns": {"rust": 4400, "kdl": 11000}},
              {"count": 2, "cpu_ns": {"rust": 6000, "kdl": 60000},
               "wall_ns": {"rust": 6600, "kdl": 66000}}]
    times, ratios = report.round_stats({"rounds": rounds}, ["rust", "kdl"])
    # Per-round ratios 0.1, 0.4, 0.1: median 0.1, inclusive quartiles 0.1 and 0.25. The ratio
    # of the medians (2 / 10 = 0.2), of the totals (12 / 90) or of rounds paired in any other
    # order (sorted: 0.2, 0.2, 0.1) would differ.
    r = ratios["rust/kdl"]
    assert r["median"] == pytest.approx(0.1)
    assert (r["q1"], r["q3"]) == (pytest.approx(0.1), pytest.approx(0.25))
    assert r["rounds"] == 3
    assert set(ratios) == {"rust/kdl"}  # only pairs whose both contestants ran
    assert times["rust"]["round_us"]["median"] == pytest.approx(2.0)
    assert times["rust"]["round_us"]["mean"] == pytest.approx(2.0)
    assert times["kdl"]["round_us"]["mean"] == pytest.approx(90000 / 6 / 1e3)
    assert times["kdl"]["round_wall_us"]["median"] == pytest.approx(11.0)


def test_spread_standard_error_from_quartiles():
    xs = [1.0, 2.0, 3.0, 4.0, 5.0]  # inclusive quartiles 2 and 4: IQR/median = 2/3
    s = report.spread(xs)
    assert s["iqr_rel"] == pytest.approx(2 / 3)
    sigma = (2 / 3) / 1.349
    assert s["se_rel"] == pytest.approx(1.2533 * sigma / 5 ** 0.5)
    # Rounds that would make the standard error 3 %: ceil((1.2533 · 0.49419 / 0.03)²) = 427.
    assert s["rounds_for_10pct"] == 427
