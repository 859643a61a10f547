"""Tests of quatlesson.keyframes: each key's sign is chosen against the key before it."""

import pytest

from quatlesson import Quaternion, same_rotation
from quatlesson.animation import total_angle
from quatlesson.keyframes import keyframe_path, match_signs


def about_z(*degrees):
    return [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in degrees]


def stored_with_w_at_least_0(keys):
    # As a file of matrices gives them: from_matrix returns w >= 0.
    return [Quaternion.from_matrix(q.to_matrix()) for q in keys]


def dot(p, q):
    return float(p.to_array() @ q.to_array())


def test_each_sign_is_chosen_against_the_previous_key():
    keys = stored_with_w_at_least_0(about_z(0, 120, 240, 360))
    matched = match_signs(keys)
    assert all(same_rotation(a, b) for a, b in zip(keys, matched))
    assert all(dot(a, b) >= 0 for a, b in zip(matched, matched[1:]))
    assert total_angle(keyframe_path(matched, 10), degrees=True) == pytest.approx(360)


def test_the_signs_as_stored_or_against_the_first_key_go_the_long_way():
    keys = stored_with_w_at_least_0(about_z(0, 120, 240))
    against_first = [k if dot(keys[0], k) >= 0 else -k for k in keys]
    for chain in (keys, against_first):
        assert total_angle(keyframe_path(chain, 10), degrees=True) == pytest.approx(360)
    assert total_angle(keyframe_path(match_signs(keys), 10), degrees=True) == pytest.approx(240)


def test_keyframe_path_passes_through_every_key_once():
    keys = about_z(0, 50, 100)
    path = keyframe_path(keys, 5)
    assert len(path) == 11
    assert (
        path[0] == keys[0] and same_rotation(path[5], keys[1]) and same_rotation(path[10], keys[2])
    )


def test_bad_chains_are_refused():
    with pytest.raises(ValueError, match="at least 2 keys"):
        match_signs(about_z(0))
    with pytest.raises(TypeError, match="key 1"):
        match_signs([Quaternion(1.0), (1, 0, 0, 0)])
    with pytest.raises(ValueError, match="at least 1"):
        keyframe_path(about_z(0, 10), 0)
    with pytest.raises(TypeError, match="whole number"):
        keyframe_path(about_z(0, 10), 2.5)
