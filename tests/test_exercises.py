"""Tests for graphics_transforms.exercises: checkers that name the mistake."""

import numpy as np
import pytest

from graphics_transforms import compose, rotate_x, rotate_y, rotate_z, translate
from graphics_transforms.exercises import (
    Feedback,
    check_array,
    check_bool,
    check_quaternion,
    common_matrix_mistakes,
)


def test_feedback_truthiness_and_text():
    ok, bad = Feedback(True, "Correct"), Feedback(False, "this is the transpose")
    assert ok and not bad
    assert repr(ok) == "✓ Correct"
    assert repr(bad) == "✗ this is the transpose"
    assert str(bad) == repr(bad)


def test_feedback_html_boxes():
    ok_html = Feedback(True, "Correct")._repr_html_()
    bad_html = Feedback(False, "a < b & c")._repr_html_()
    assert "✓" in ok_html and "gt-feedback-ok" in ok_html
    assert "✗" in bad_html and "gt-feedback-wrong" in bad_html
    assert "a &lt; b &amp; c" in bad_html  # escaped
    assert "color: inherit" in bad_html  # text readable in dark and light themes
    assert ok_html != bad_html


def test_correct_answer():
    fb = check_array(rotate_z(0.3), rotate_z(0.3))
    assert fb.ok and repr(fb) == "✓ Correct"


def test_wrong_shape_is_reported_first():
    fb = check_array(np.eye(3), np.eye(4))
    assert not fb
    assert fb.message == "expected a 4x4 matrix, got shape (3, 3)"
    assert "vector of length 3" in check_array([1, 2], [1, 2, 3]).message


def test_nan_is_reported():
    fb = check_array([1, np.nan, 3], [1, 2, 3])
    assert not fb and "NaN" in fb.message


def test_none_and_non_numeric():
    assert "returned None" in check_array(None, np.eye(3)).message
    assert "of numbers" in check_array("eye", np.eye(3)).message


def test_transpose_is_diagnosed():
    fb = check_array(rotate_x(0.4).T, rotate_x(0.4))
    assert not fb and "transpose: did you use row vectors" in fb.message


def test_negation_is_diagnosed():
    fb = check_array([-1, -2, -3], [1, 2, 3])
    assert not fb and "negative" in fb.message


def test_plain_wrong_answer_says_by_how_much():
    fb = check_array([1, 2, 3.5], [1, 2, 3])
    assert not fb and fb.message == "not quite: answer differs from the expected value by up to 0.5"


def test_caller_mistakes_are_tried_in_order():
    fb = check_array([0, 0, 0], [1, 1, 1], mistakes={"first": [9, 9, 9], "forgot w": [0, 0, 0]})
    assert not fb and fb.message == "forgot w"


def test_degrees_as_radians():
    mistakes = common_matrix_mistakes(rotate_z, np.radians(30))
    fb = check_array(rotate_z(30), rotate_z(np.radians(30)), mistakes=mistakes)
    assert not fb and "degrees passed as radians" in fb.message


def test_radians_as_degrees():
    mistakes = common_matrix_mistakes(rotate_y, 1.0)
    fb = check_array(rotate_y(np.radians(1.0)), rotate_y(1.0), mistakes=mistakes)
    assert not fb and "radians treated as degrees" in fb.message


def test_reversed_composition_of_matrices():
    A, B = rotate_x(0.5), translate(1, 2, 3)
    fb = check_array(compose(B, A), compose(A, B), mistakes=common_matrix_mistakes(compose, A, B))
    assert not fb and "reverse order" in fb.message and "EQ 6" in fb.message


def test_reversed_composition_with_a_reversed_builder():
    def zyx(a, b, c):
        return compose(rotate_z(c), rotate_y(b), rotate_x(a))

    def xyz(a, b, c):
        return compose(rotate_x(a), rotate_y(b), rotate_z(c))

    mistakes = common_matrix_mistakes(zyx, 0.1, 0.2, 0.3, reversed_build=xyz)
    fb = check_array(xyz(0.1, 0.2, 0.3), zyx(0.1, 0.2, 0.3), mistakes=mistakes)
    assert not fb and "reverse order" in fb.message


def test_common_mistakes_contents():
    m = common_matrix_mistakes(rotate_z, 0.3)
    assert len(m) == 4  # transpose, deg-as-rad, rad-as-deg, sign
    np.testing.assert_allclose(list(m.values())[0], rotate_z(0.3).T)
    assert not any("reverse" in k for k in m)


def test_mistake_equal_to_the_answer_is_not_a_diagnosis():
    # rotate_z(0) transposed is itself: a correct answer must still be correct,
    # and a wrong one must not be called "the transpose".
    assert check_array(np.eye(4), rotate_z(0.0), mistakes=common_matrix_mistakes(rotate_z, 0.0))
    fb = check_array(2 * np.eye(3), np.eye(3))
    assert not fb and "transpose" not in fb.message


# --- quaternions ---------------------------------------------------------------

Q = np.array([np.cos(0.25), np.sin(0.25), 0, 0])  # 0.5 rad about x


def test_quaternion_exact_and_negated():
    assert repr(check_quaternion(Q, Q)) == "✓ Correct"
    fb = check_quaternion(-Q, Q)
    assert fb.ok and "q and -q are the same rotation" in fb.message


def test_quaternion_not_unit():
    fb = check_quaternion(3 * Q, Q)
    assert not fb and "unit length" in fb.message and "EQ 23" in fb.message


def test_quaternion_conjugate():
    fb = check_quaternion(Q * [1, -1, -1, -1], Q)
    assert not fb and "inverse" in fb.message


def test_quaternion_scalar_last():
    fb = check_quaternion(np.roll(Q, -1), Q)
    assert not fb and "scalar-last" in fb.message


def test_quaternion_caller_mistake_and_shape():
    fb = check_quaternion([0, 0, 1, 0], Q, mistakes={"wrong axis: y instead of x": [0, 0, 1, 0]})
    assert not fb and fb.message == "wrong axis: y instead of x"
    assert check_quaternion([1, 0, 0], Q).message == "expected a vector of length 4, got shape (3,)"


# --- booleans ------------------------------------------------------------------

def test_check_bool():
    assert check_bool(True, True, "EQ 6 multiplies right to left").message == (
        "Correct: EQ 6 multiplies right to left"
    )
    fb = check_bool(False, True, "matrices do not commute")
    assert not fb and "the answer is True" in fb.message and "do not commute" in fb.message
    assert check_bool(np.bool_(True), True)


@pytest.mark.parametrize("answer", ["yes", None, 1])
def test_check_bool_refuses_non_booleans(answer):
    fb = check_bool(answer, True)
    assert not fb and fb.message.startswith("expected True or False")


def test_check_rotation_names_each_slip():
    from graphics_transforms import rotate_x, rotate_y
    from graphics_transforms.exercises import (
        DEG_AS_RAD_MSG, ROTATION_SIGN_MSG, check_rotation,
    )

    a = np.radians(-90)
    assert check_rotation(rotate_y(a), rotate_y, a)
    assert check_rotation(rotate_y(-a), rotate_y, a).message == ROTATION_SIGN_MSG
    assert check_rotation(rotate_y(a).T, rotate_y, a).message == ROTATION_SIGN_MSG
    assert check_rotation(rotate_y(-90), rotate_y, a).message == DEG_AS_RAD_MSG
    assert "about world x, not about world y" in check_rotation(rotate_x(a), rotate_y, a).message
    assert "shape (3, 3)" in check_rotation(np.eye(3), rotate_y, a, name="M_ex").message
    assert "no M_ex yet" in check_rotation(None, rotate_y, a, name="M_ex").message


# --- notebook 00's checkers (exercises.start_here) ------------------------------

def test_start_here_checkers_name_each_slip():
    from graphics_transforms.exercises import start_here as ex00

    right = rotate_y(np.radians(-90))
    assert ex00.check_ex1_matrix(right) and ex00.check_ex1_wing(right[:3, 0])
    assert "wrong way" in ex00.check_ex1_matrix(rotate_y(np.radians(90))).message
    assert "degrees passed as radians" in ex00.check_ex1_matrix(rotate_y(-90)).message
    assert "about world x" in ex00.check_ex1_matrix(rotate_x(np.radians(-90))).message
    assert "first row" in ex00.check_ex1_wing(right[0, :3]).message
    assert "the nose (+z)" in ex00.check_ex1_wing(right[:3, 2]).message
    assert "the fin (+y)" in ex00.check_ex1_wing(right[:3, 1]).message
    assert "drop the fourth entry" in ex00.check_ex1_wing([0, 0, 1, 0]).message
    for garbage in (None, "wing", [1, 2], np.eye(3)):
        fb = ex00.check_ex1_wing(garbage)
        assert not fb and fb.message.startswith(("no wing_ex", "expected")), fb.message


# --- notebook 01's checkers (exercises.spaces) ----------------------------------

def test_spaces_exercise_checkers_hold_the_notebooks_data():
    import graphics_transforms as gt
    from graphics_transforms.exercises import spaces as ex01

    u, v, w = gt.camera_frame(ex01.EX1_EYE, ex01.EX1_COI)
    assert ex01.check_ex1((u, v, w))
    assert "columns of your array" in ex01.check_ex1(np.column_stack([u, v, w])).message
    assert "row vectors" not in ex01.check_ex1(np.column_stack([u, v, w])).message
    assert "points down" in ex01.check_ex1((u, -v, w)).message
    c = ex01.CAMERA
    V = gt.view_matrix(c["eye"], c["coi"])
    P = gt.perspective_matrix(c["fov"], c["size"][0] / c["size"][1], c["near"], c["far"])
    clip = P @ np.append(gt.transform_points(V, ex01.EX2_POINT), 1.0)
    ndc = clip[:3] / clip[3]
    pixel = np.array([(ndc[0] + 1) / 2 * c["size"][0], (1 - ndc[1]) / 2 * c["size"][1]])
    assert ex01.check_ex2_ndc(ndc) and ex01.check_ex2_pixel(pixel)
    assert "no perspective divide" in ex01.check_ex2_ndc(clip[:3]).message
    assert "divided by z" in ex01.check_ex2_ndc(clip[:3] / clip[2]).message
    assert "NDC is a 3-vector" in ex01.check_ex2_ndc(np.append(ndc, 1.0)).message
    assert "eye-space" in ex01.check_ex2_ndc(gt.transform_points(V, ex01.EX2_POINT)).message
    assert "upwards" in ex01.check_ex2_pixel([pixel[0], c["size"][1] - pixel[1]]).message
    M = gt.translate(1, 0, -2) @ gt.rotate_y(np.radians(40)) @ gt.scale(1, 1, 2)
    d = np.linalg.inv(M)[:3, :3] @ ex01.EX3_DIRECTION
    assert ex01.check_ex3(d / np.linalg.norm(d))
    assert "not unit length" in ex01.check_ex3(d).message
    for garbage in (None, "u v w", [1, 2]):
        for check in (ex01.check_ex1, ex01.check_ex2_ndc, ex01.check_ex2_pixel, ex01.check_ex3):
            assert not check(garbage)


# --- notebook 02's checkers (exercises.homogeneous) -----------------------------

def _ry_by_hand(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def test_composition_names_every_wrong_order():
    import itertools

    import graphics_transforms as gt
    from graphics_transforms.exercises import homogeneous as ex02

    S, R, T = gt.scale(2, 1, 1), gt.rotate_y(np.radians(30)), gt.translate(1, 0, -2)
    named = {}
    for perm in itertools.permutations("TRS"):
        M = {"T": T, "R": R, "S": S}
        fb = ex02.check_ex1(M[perm[0]] @ M[perm[1]] @ M[perm[2]])
        named["·".join(perm)] = fb
    assert named["T·R·S"]
    for order, fb in named.items():
        if order != "T·R·S":
            assert not fb and order in fb.message, (order, fb.message)
    assert "T·S·R or S·T·R" not in named["T·S·R"].message  # the message names one order only
    assert "row vectors" in ex02.check_ex1((T @ R @ S).T).message
    assert "missing" in ex02.check_ex1(R @ S).message


def test_rotation_builder_names_each_slip_and_hidden_angles_catch_tuning():
    import graphics_transforms as gt
    from graphics_transforms.exercises import homogeneous as ex02

    assert ex02.check_ex2(_ry_by_hand) and ex02.check_ex2(_ry_by_hand, hidden=True)
    assert not set(ex02.EX2_ANGLES) & set(ex02.EX2_HIDDEN_ANGLES)
    cases = {
        "wrong corners": lambda t: _ry_by_hand(-t),
        "EQ 12": gt.rotate_x,
        "EQ 14": gt.rotate_z,
        "already in radians": lambda t: _ry_by_hand(np.radians(t)),
        "cos and sin are swapped": lambda t: _ry_by_hand(np.pi / 2 - t),
        "a 3x3": lambda t: _ry_by_hand(t)[:3, :3],
        "raised ZeroDivisionError": lambda t: 1 / 0,
        "returned None": lambda t: None,
        "not answered yet": lambda t: (_ for _ in ()).throw(NotImplementedError()),
    }
    for words, func in cases.items():
        fb = ex02.check_ex2(func)
        assert not fb and words in fb.message, (words, fb.message)
    assert "expected a function" in ex02.check_ex2(np.eye(4)).message
    tuned = {t: _ry_by_hand(t) for t in ex02.EX2_ANGLES}
    assert ex02.check_ex2(lambda t: tuned.get(t, np.eye(4)))              # fools the visible check
    assert not ex02.check_ex2(lambda t: tuned.get(t, np.eye(4)), hidden=True)  # not the hidden one


def test_pivot_rotation_names_each_slip():
    import graphics_transforms as gt
    from graphics_transforms.exercises import homogeneous as ex02

    p = np.array(ex02.EX3["pivot"])
    R = gt.rotate_y(np.radians(90))
    assert ex02.check_ex3(gt.translate(p) @ R @ gt.translate(-p))
    cases = {
        "swapped": gt.translate(-p) @ R @ gt.translate(p),
        "about the world origin": R,
        "move back T(p) is missing": R @ gt.translate(-p),
        "move to the origin T(-p) is missing": gt.translate(p) @ R,
        "degrees": gt.translate(p) @ gt.rotate_y(90) @ gt.translate(-p),
        "wrong way": gt.translate(p) @ gt.rotate_y(np.radians(-90)) @ gt.translate(-p),
    }
    for words, M in cases.items():
        fb = ex02.check_ex3(M)
        assert not fb and words in fb.message, (words, fb.message)
    assert "4x4" in ex02.check_ex3(np.eye(3)).message


def test_pose_rigid_checkers_and_hidden_rigid_cases():
    import graphics_transforms as gt
    from graphics_transforms.exercises import homogeneous as ex02

    e = ex02.EX4
    right = gt.frame_from_direction(np.subtract(e["target"], e["position"]), e["up_hint"],
                                    e["position"])
    rows = right.copy()
    rows[:3, :3] = right[:3, :3].T
    assert ex02.check_ex4(right) and "rows, not columns" in ex02.check_ex4(rows).message
    assert ex02.check_ex5a(False) and not ex02.check_ex5a(True) and not ex02.check_ex5a("no")
    assert ex02.check_ex5b(gt.is_rigid_motion) and ex02.check_ex5b(gt.is_rigid_motion, hidden=True)
    def tuned(M):  # answers from a lookup of the visible cases, True for anything else
        for desc, V, rigid in ex02.RIGID_CASES:
            if np.array_equal(M, V):
                return rigid
        return True

    assert ex02.check_ex5b(tuned) and not ex02.check_ex5b(tuned, hidden=True)
    assert len(ex02.HIDDEN_RIGID_CASES) >= 6
    for desc, M, rigid in ex02.HIDDEN_RIGID_CASES:
        assert bool(gt.is_rigid_motion(M)) == rigid, desc
    assert "not answered yet" in ex02.check_ex5b(
        lambda M: (_ for _ in ()).throw(NotImplementedError())).message
    assert "expected a function" in ex02.check_ex5b(None).message


JUNK = [None, "abc", "1.5", 10**400, 1j * np.eye(4), np.ones((4, 4), bool), [[1, 2], [3]],
        {"a": 1}, len, np.full((4, 4), np.nan), np.full((4, 4), np.inf), np.eye(3),
        np.array([None] * 16).reshape(4, 4), 1e308 * np.ones((4, 4)), np.zeros(3),
        1e308 * np.ones(3), np.full(3, np.nan), True, 1e308 * np.ones((3, 3))]
BAD_FUNCTIONS = [lambda t: "x", lambda t: np.full((4, 4), np.nan), lambda: 1, lambda a, b: 1,
                 lambda t: 1j * np.eye(4), lambda t: [[1, 2], [3]], lambda t: 10**400,
                 lambda t: np.eye(4) * 1e308, lambda M: np.array([True, False]), lambda M: 1]


def _notebook_checkers():
    """Every checker a grade cell of a committed notebook calls (``exNN.check_...(``)."""
    import importlib
    import json
    import re
    from pathlib import Path

    found = {}
    for nb in sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb")):
        cells = json.loads(nb.read_text())["cells"]
        code = ["".join(c["source"]) for c in cells if c["cell_type"] == "code"]
        aliases = dict(re.findall(r"from graphics_transforms\.exercises import (\w+) as (\w+)",
                                  "\n".join(code)))
        aliases = {alias: mod for mod, alias in aliases.items()}
        for c in cells:
            if not c.get("metadata", {}).get("nbgrader", {}).get("grade"):
                continue
            for alias, name in re.findall(r"\b(\w+)\.(check\w*)\(", "".join(c["source"])):
                if alias in aliases:
                    mod = importlib.import_module(f"graphics_transforms.exercises.{aliases[alias]}")
                    f = getattr(mod, name)
                    found[f"{mod.__name__[30:]}.{name}"] = f
    assert len(found) >= 20, sorted(found)  # all six notebooks' grade cells
    return sorted(found.items())


@pytest.mark.parametrize("name, check", _notebook_checkers(), ids=[n for n, _ in _notebook_checkers()])
def test_notebook_checkers_answer_garbage_with_a_message_never_an_exception_or_warning(name, check):
    import warnings

    import inspect

    n = sum(p.default is p.empty and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
            for p in inspect.signature(check).parameters.values())
    for junk in JUNK + BAD_FUNCTIONS:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a warning would reach stderr: nbgrader scores 0
            fb = check(*[junk] * n)  # every answer of the exercise is junk
        assert isinstance(fb, Feedback) and not fb.ok, (name, junk, fb)
        assert len(fb.message) > 15, fb  # says what was expected and what arrived
