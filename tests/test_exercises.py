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
