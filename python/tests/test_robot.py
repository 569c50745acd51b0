"""Robot: URDF import through the package, checked against Pinocchio's numbers
(fixtures/urdf/RobotFromURDF.json) and the committed Panda JSON (fixtures/robots/panda.json,
checked against Pinocchio to 1e-12); the properties feed the package's and the reference's
dynamics functions unchanged; model(); JSON and pickle round trips; every bad input raises
the package's exception, OSError or TypeError; the guide's (docs/guide.md) Robot + IkSolver example runs."""

from __future__ import annotations

import ast
import copy
import inspect
import json
import os
import pathlib
import pickle
import re

import modern_robotics as ref
import numpy as np
import pytest

import modern_robotics_rs as mr
from common import FIXTURES, ROOT, _leaves

URDF_DIR = os.path.join(FIXTURES, "robots", "urdf")
UR5 = os.path.join(URDF_DIR, "ur5_robot.urdf")
PANDA = os.path.join(URDF_DIR, "panda.urdf")
RNG = np.random.default_rng(8112026)


def urdf_cases(errors=False):
    with open(os.path.join(FIXTURES, "urdf", "RobotFromURDF.json"), encoding="utf-8") as f:
        doc = json.load(f)
    return [c for c in doc["cases"] if ("expected_error" in c) == errors]


def case_for(file_name, tip):
    for c in urdf_cases():
        if c["comment"].startswith(file_name + ":") and c["input"]["tip"] == tip:
            return c
    raise LookupError(file_name, tip)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def check_against_case(robot, case, tol=1e-9):
    exp = {k: np.array(_leaves(v), dtype=float) for k, v in case["expected"].items()}
    assert robot.dof == int(exp["n"])
    for key in ("M", "Slist", "Blist", "lower", "upper", "velocity", "effort"):
        got = getattr(robot, key)
        assert got.shape == exp[key].shape, key
        np.testing.assert_allclose(got, exp[key], atol=tol, rtol=tol, err_msg=key)


@pytest.mark.parametrize("file_name,tip", [("ur5_robot.urdf", "tool0"),
                                           ("panda.urdf", "panda_hand_tcp"),
                                           ("continuous.urdf", None)])
def test_import_matches_pinocchio(file_name, tip):
    robot = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, file_name), tip=tip)
    check_against_case(robot, case_for(file_name, tip))


def test_every_fixture_robot_from_text():
    for c in urdf_cases():
        i = c["input"]
        robot = mr.Robot.from_urdf(i["urdf"], base=i["base"], tip=i["tip"],
                                   inertia=i.get("inertia", "strict"))
        check_against_case(robot, c)


def test_panda_matches_the_committed_json():
    with open(os.path.join(FIXTURES, "robots", "panda.json"), encoding="utf-8") as f:
        want = json.load(f)
    robot = mr.Robot.from_urdf_file(pathlib.Path(PANDA), tip="panda_hand")
    for key in ("M", "Slist", "Mlist", "Glist", "g"):
        np.testing.assert_allclose(getattr(robot, key), np.array(want[key]), atol=1e-9,
                                   rtol=1e-9, err_msg=key)


def test_ur5_matches_the_capstone_json():
    # fixtures/robots/ur5.json: the Modern Robotics capstone's UR5 parameters, written
    # independently of the URDF; the chain base_link -> tool0 is the same robot.
    with open(os.path.join(FIXTURES, "robots", "ur5.json"), encoding="utf-8") as f:
        want = json.load(f)
    robot = mr.Robot.from_urdf_file(UR5, base="base_link", tip="tool0")
    for key in ("M", "Slist", "Mlist", "Glist", "g"):
        np.testing.assert_allclose(getattr(robot, key), np.array(want[key]), atol=1e-9,
                                   rtol=1e-9, err_msg=key)


def test_properties_have_the_textbook_shapes():
    r = mr.Robot.from_urdf_file(UR5, tip="tool0")
    n = r.dof
    assert (r.name, r.base, r.tip, n) == ("ur5", "world", "tool0", 6)
    assert r.joints == ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                        "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
    assert r.types == ["revolute"] * 6
    shapes = {"M": (4, 4), "Slist": (6, n), "Blist": (6, n), "Mlist": (n + 1, 4, 4),
              "Glist": (n, 6, 6), "g": (3,), "lower": (n,), "upper": (n,), "velocity": (n,),
              "effort": (n,)}
    for key, shape in shapes.items():
        a = getattr(r, key)
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == shape, key
    np.testing.assert_array_equal(r.g, [0.0, 0.0, -9.81])
    # Blist = [Ad_{M^-1}] Slist (Eq. 4.16), by the reference's Adjoint and TransInv.
    np.testing.assert_allclose(r.Blist, ref.Adjoint(ref.TransInv(r.M)) @ r.Slist, atol=1e-12)
    # Each property is a copy: changing it leaves the robot as it was.
    m = r.M
    m[0, 0] = 99.0
    assert r.M[0, 0] != 99.0
    with pytest.raises(AttributeError):
        r.M = np.eye(4)
    assert repr(r) == 'Robot(name="ur5", base="world", tip="tool0", dof=6)'


def test_continuous_joints_are_unbounded():
    r = mr.Robot.from_urdf_file(os.path.join(URDF_DIR, "continuous.urdf"))
    assert r.types == ["continuous", "revolute", "revolute", "continuous"]
    cont = np.array([t == "continuous" for t in r.types])
    assert np.all(np.isneginf(r.lower[cont])) and np.all(np.isposinf(r.upper[cont]))
    assert np.all(np.isfinite(r.lower[~cont])) and np.all(np.isfinite(r.upper[~cont]))


def in_limits(robot, count):
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    return RNG.uniform(lo, hi, (count, robot.dof))


@pytest.mark.parametrize("path,tip", [(UR5, "tool0"), (PANDA, "panda_hand_tcp")])
def test_properties_feed_the_dynamics_functions(path, tip):
    r = mr.Robot.from_urdf_file(path, tip=tip)
    model = r.model()
    assert isinstance(model, mr.Model) and model.dof == r.dof
    ftip = np.array([0.1, -0.2, 0.3, 1.0, -2.0, 3.0])
    for q in in_limits(r, 4):
        dq, ddq = RNG.uniform(-1, 1, r.dof), RNG.uniform(-1, 1, r.dof)
        # FK: Model, space form and body form agree.
        t = mr.FKinSpace(r.M, r.Slist, q)
        np.testing.assert_allclose(model.fkin_space(q), t, atol=1e-12)
        np.testing.assert_allclose(mr.FKinBody(r.M, r.Blist, q), t, atol=1e-12)
        # The reference takes the properties as they are, and gives the package's numbers.
        np.testing.assert_allclose(t, ref.FKinSpace(r.M, r.Slist, q), atol=1e-12)
        tau = mr.InverseDynamics(q, dq, ddq, r.g, ftip, r.Mlist, r.Glist, r.Slist)
        np.testing.assert_allclose(
            tau, ref.InverseDynamics(q, dq, ddq, r.g, ftip, r.Mlist, r.Glist, r.Slist),
            atol=1e-9, rtol=1e-9)
        np.testing.assert_allclose(model.inverse_dynamics(q, dq, ddq, r.g, ftip), tau,
                                   atol=1e-9, rtol=1e-9)
        np.testing.assert_allclose(
            mr.MassMatrix(q, r.Mlist, r.Glist, r.Slist),
            ref.MassMatrix(q, r.Mlist, r.Glist, r.Slist), atol=1e-9, rtol=1e-9)


def test_lock_holds_a_side_branch():
    text = read(PANDA)
    free = mr.Robot.from_urdf(text, tip="panda_hand_tcp")
    zero = mr.Robot.from_urdf(text, tip="panda_hand_tcp", lock={"panda_finger_joint1": 0.0})
    assert zero == free
    opened = mr.Robot.from_urdf(text, tip="panda_hand_tcp",
                                lock={"panda_finger_joint1": np.float32(0.04)})
    # The chain is the same; the fingers' mass moved within the last body.
    np.testing.assert_array_equal(opened.M, free.M)
    np.testing.assert_array_equal(opened.Slist, free.Slist)
    np.testing.assert_allclose(opened.Glist[-1][3:, 3:], free.Glist[-1][3:, 3:], atol=1e-12)
    assert not np.allclose(opened.Mlist[-2], free.Mlist[-2], atol=1e-6)
    with pytest.raises(mr.InvalidArgument, match="no_such_joint"):
        mr.Robot.from_urdf(text, lock={"no_such_joint": 0.1}, tip="panda_hand_tcp")
    with pytest.raises(TypeError):
        mr.Robot.from_urdf(text, lock=[("panda_finger_joint1", 0.0)])
    with pytest.raises(TypeError):
        mr.Robot.from_urdf(text, lock={1: 0.0})
    with pytest.raises(TypeError):
        mr.Robot.from_urdf(text, lock={"panda_finger_joint1": "open"})


def test_json_and_pickle_round_trips():
    r = mr.Robot.from_urdf_file(PANDA, tip="panda_hand_tcp")
    text = r.to_json()
    doc = json.loads(text)
    assert set(doc) == {"name", "base", "tip", "n", "joints", "types", "M", "Slist", "Blist",
                        "Mlist", "Glist", "lower", "upper", "velocity", "effort", "g"}
    back = mr.Robot.from_json(text)
    assert back == r and back.to_json() == text
    for key in ("M", "Slist", "Blist", "Mlist", "Glist", "lower", "upper"):
        np.testing.assert_array_equal(getattr(back, key), getattr(r, key))
    assert pickle.loads(pickle.dumps(r)) == r
    assert copy.deepcopy(r) == r
    assert r != mr.Robot.from_urdf_file(UR5, tip="tool0")
    # Shapes that disagree with n, and text that is not robot JSON.
    doc["Slist"] = doc["Slist"][:5]
    with pytest.raises(mr.InvalidArgument, match="RobotFromJSON"):
        mr.Robot.from_json(json.dumps(doc))
    with pytest.raises(mr.InvalidArgument):
        mr.Robot.from_json("{not json")
    with pytest.raises(mr.InvalidArgument):
        mr.Robot.from_json(read(os.path.join(FIXTURES, "robots", "panda.json")))
    with pytest.raises(TypeError):
        mr.Robot.from_json(None)


def test_every_malformed_fixture_is_invalid_argument():
    cases = urdf_cases(errors=True)
    assert cases
    for c in cases:
        i = c["input"]
        with pytest.raises(mr.InvalidArgument, match="RobotFromURDF"):
            mr.Robot.from_urdf(i["urdf"], base=i["base"], tip=i["tip"],
                               inertia=i.get("inertia", "strict"))


def test_bad_inputs(tmp_path):
    text = read(UR5)
    for bad in ("<robot", "not xml at all", "<notrobot/>", "<robot name='x'></robot>"):
        with pytest.raises(mr.InvalidArgument):
            mr.Robot.from_urdf(bad)
    with pytest.raises(mr.InvalidArgument, match="nope"):
        mr.Robot.from_urdf(text, tip="nope")
    with pytest.raises(mr.InvalidArgument, match="leaves"):
        mr.Robot.from_urdf(text)  # three leaves: the tip must be named
    with pytest.raises(mr.InvalidArgument):
        mr.Robot.from_urdf(text, base="tool0", tip="world")  # the tip is not below the base
    for bad in (None, text.encode(), 42, ["<robot/>"]):
        with pytest.raises(TypeError):
            mr.Robot.from_urdf(bad)
    with pytest.raises(TypeError, match="decode"):
        mr.Robot.from_urdf(text.encode())
    with pytest.raises(TypeError):
        mr.Robot.from_urdf(text, tip=5)
    with pytest.raises(TypeError):
        mr.Robot.from_urdf(text, base=b"world")
    with pytest.raises(TypeError):
        mr.Robot()
    # Files: what open() raises, with the file name.
    missing = tmp_path / "missing.urdf"
    with pytest.raises(FileNotFoundError) as e:
        mr.Robot.from_urdf_file(missing)
    assert e.value.filename == str(missing)
    # A directory is not a regular file: refused before it is opened (SPEC §8 rule 11).
    with pytest.raises(mr.InvalidArgument, match="is not a regular file"):
        mr.Robot.from_urdf_file(str(tmp_path))
    latin1 = tmp_path / "latin1.urdf"
    latin1.write_bytes("<robot name='r\xe9'><link name='a'/></robot>".encode("latin-1"))
    with pytest.raises(mr.InvalidArgument, match="UTF-8"):
        mr.Robot.from_urdf_file(latin1)
    with pytest.raises(TypeError):
        mr.Robot.from_urdf_file(None)
    with pytest.raises(TypeError):
        mr.Robot.from_urdf_file(3.5)
    copy_ = tmp_path / "ur5 copy.urdf"
    copy_.write_text(text, encoding="utf-8")
    assert mr.Robot.from_urdf_file(copy_, tip="tool0") == mr.Robot.from_urdf(text, tip="tool0")


def python_blocks(section):
    with open(os.path.join(ROOT, "docs", "guide.md"), encoding="utf-8") as f:
        readme = f.read()
    start = readme.index(section)
    end = readme.index("\n### ", start + len(section))
    return re.findall(r"```python\n(.*?)```", readme[start:end], re.S)


def test_guide_robot_example_runs(monkeypatch):
    blocks = [b for b in python_blocks("### From Python") if "Robot.from_urdf_file" in b]
    assert len(blocks) == 1
    monkeypatch.chdir(ROOT)
    scope: dict = {}
    exec(compile(blocks[0], "docs/guide.md", "exec"), scope)  # noqa: S102 -- the guide's own code
    assert scope["success"] and scope["robot"].dof == 6
    np.testing.assert_allclose(mr.FKinSpace(scope["robot"].M, scope["robot"].Slist,
                                            scope["theta"]), scope["T"], atol=1e-5)


def stub_class(name):
    with open(os.path.join(os.path.dirname(mr.__file__), "__init__.pyi"), encoding="utf-8") as f:
        tree = ast.parse(f.read())
    return {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}[name]


@pytest.mark.parametrize("cls", ["Robot", "IkSolver", "IkReport", "AnalyticIkSolver"])
def test_stubs_describe_the_classes(cls):
    node = stub_class(cls)
    members = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
    public = {m for m in dir(getattr(mr, cls)) if not m.startswith("_")}
    assert public == members - {"__init__", "__eq__"}
    for n in node.body:
        if isinstance(n, ast.FunctionDef) and not n.name.startswith("_"):
            assert ast.get_docstring(n) or any(
                isinstance(d, ast.Name) and d.id == "overload" for d in n.decorator_list), n.name


def test_stub_signatures_of_the_ik_entry_points():
    with open(os.path.join(os.path.dirname(mr.__file__), "__init__.pyi"), encoding="utf-8") as f:
        tree = ast.parse(f.read())
    defs = [n for n in tree.body if isinstance(n, ast.FunctionDef)]
    for name in mr.BEYOND_REFERENCE:
        impl = [n for n in defs if n.name == name][-1]
        params = list(inspect.signature(getattr(mr, name)).parameters)
        stub = [a.arg for a in impl.args.args + impl.args.kwonlyargs]
        assert stub == params[:len(stub)], name
        assert ast.get_docstring(impl), name
    init = [n for n in stub_class("IkSolver").body
            if isinstance(n, ast.FunctionDef) and n.name == "__init__"][0]
    stub = [a.arg for a in init.args.args[1:] + init.args.kwonlyargs]
    assert stub == list(inspect.signature(mr.IkSolver).parameters)


ANTENNA_INERTIAL = ('<inertial><mass value="0.001"/><inertia ixx="-3.53e-8" ixy="0" ixz="0" '
                    'iyy="3.50e-8" iyz="0" izz="9.09e-8"/></inertial>')
LIMIT = '<limit lower="-1" upper="1" effort="1" velocity="1"/>'


def antenna_robot(on_base, on_arm):
    """TIAGo's base_antenna_left_link inertia on a link fixed to the base or to the arm."""
    return f"""<robot name="r">
  <link name="base"/>
  <link name="antenna">{on_base}</link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="arm_antenna">{on_arm}</link>
  <joint name="fa" type="fixed"><parent link="base"/><child link="antenna"/></joint>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>{LIMIT}</joint>
  <joint name="fb" type="fixed"><parent link="arm"/><child link="arm_antenna"/></joint>
</robot>"""


def test_inertia_option(tmp_path):
    # Moving with the base: never weighed, loads by default.
    assert mr.Robot.from_urdf(antenna_robot(ANTENNA_INERTIAL, ""), tip="arm").dof == 1
    doc = antenna_robot("", ANTENNA_INERTIAL)
    with pytest.raises(mr.InvalidArgument, match='<link name="arm_antenna"> .*positive semi-definite'):
        mr.Robot.from_urdf(doc, tip="arm_antenna")
    with pytest.raises(mr.InvalidArgument):
        mr.Robot.from_urdf(doc, tip="arm_antenna", inertia="strict")
    r = mr.Robot.from_urdf(doc, tip="arm_antenna", inertia="as_is")
    np.testing.assert_allclose(np.diag(r.Glist[0])[:3], [0.1 - 3.53e-8, 0.1 + 3.50e-8, 0.1 + 9.09e-8],
                               rtol=0, atol=1e-15)
    path = tmp_path / "antenna.urdf"
    path.write_text(doc, encoding="utf-8")
    assert mr.Robot.from_urdf_file(path, tip="arm_antenna", inertia="as_is") == r
    with pytest.raises(mr.InvalidArgument):
        mr.Robot.from_urdf_file(path, tip="arm_antenna")
    for bad in ("AS_IS", "asis", "", "strict "):
        with pytest.raises(mr.InvalidArgument, match="inertia"):
            mr.Robot.from_urdf(doc, tip="arm_antenna", inertia=bad)
        with pytest.raises(ValueError):
            mr.Robot.from_urdf_file(path, tip="arm_antenna", inertia=bad)
    with pytest.raises(TypeError):
        mr.Robot.from_urdf(doc, inertia=1)


def test_locked_values_within_limits():
    doc = f"""<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="s"/>
  <joint name="j" type="revolute">
    <parent link="a"/> <child link="b"/>
    {LIMIT}
  </joint>
  <joint name="js" type="revolute">
    <parent link="a"/> <child link="s"/>
    {LIMIT}
  </joint>
</robot>"""
    assert mr.Robot.from_urdf(doc, tip="b", lock={"js": 1.0}).dof == 1
    with pytest.raises(mr.InvalidArgument) as e:
        mr.Robot.from_urdf(doc, tip="b", lock={"js": 1e160})
    assert str(e.value) == ('RobotFromURDF: <joint name="js"> (line 9): the locked value 1e+160 '
                            'is outside its limits [-1, 1]')
    with pytest.raises(mr.InvalidArgument, match="not finite"):
        mr.Robot.from_urdf(doc, tip="b", lock={"js": float("nan")})


def test_a_robot_that_overflows_is_invalid_argument():
    doc = f"""<robot name="r">
  <link name="a"/> <link name="b"/> <link name="c"/>
  <joint name="f" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 0 1.7e308"/></joint>
  <joint name="j" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0 0 1.7e308"/>{LIMIT}</joint>
</robot>"""
    with pytest.raises(mr.InvalidArgument) as e:
        mr.Robot.from_urdf(doc)
    assert str(e.value) == ("RobotFromURDF: the robot is not finite (an origin, a mass or an "
                            "inertia too large to represent)")


def test_files_that_are_not_regular_never_block(tmp_path):
    fifo = tmp_path / "pipe.urdf"
    os.mkfifo(fifo)
    for path in (fifo, "/dev/zero", tmp_path):
        with pytest.raises(mr.InvalidArgument, match="is not a regular file"):
            mr.Robot.from_urdf_file(path)
    big = tmp_path / "big.urdf"
    with open(big, "wb") as f:
        f.truncate(8 << 30)
    with pytest.raises(mr.InvalidArgument) as e:
        mr.Robot.from_urdf_file(big)
    assert str(e.value) == (f"RobotFromURDF: {big} is 8589934592 bytes, more than the limit of "
                            "67108864 (64 MiB)")
    with pytest.raises(FileNotFoundError):
        mr.Robot.from_urdf_file(tmp_path / "missing.urdf")
