"""Bad scenes raise tether.SceneError with the command line's message, the field named;
bad settings raise ValueError or TypeError naming the keyword."""

import pytest

import tether
from conftest import BAD_SCENES, run_sandbox

BAD_SCENE_FILES = sorted(BAD_SCENES.glob("*.json"))


def command_line_message(*arguments, status=1):
    """The command line's one-line message; status 1 for a bad scene, 2 for a bad option."""
    result = run_sandbox(*arguments, check=False)
    assert result.returncode == status, result.stderr
    prefix = "sandbox: error: "
    assert result.stderr.startswith(prefix) and result.stderr.count("\n") == 1, result.stderr
    return result.stderr[len(prefix):].rstrip("\n")


@pytest.mark.parametrize("path", BAD_SCENE_FILES, ids=[p.stem for p in BAD_SCENE_FILES])
def test_a_bad_scene_raises_scene_error_with_the_command_lines_message(path):
    expected = command_line_message("run", path, "--steps", 1)
    with pytest.raises(tether.SceneError) as raised:
        tether.load(path)
    error = raised.value
    assert isinstance(error, ValueError)
    assert str(error) == expected
    assert error.file == str(path)
    if error.field is not None:
        assert f": {error.field}: " in str(error)


def test_the_field_is_named():
    with pytest.raises(tether.SceneError) as raised:
        tether.load(BAD_SCENES / "negative_mass.json")
    assert raised.value.field == "bodies[1].mass"
    assert "expected a positive number" in str(raised.value)


def test_a_missing_file_or_scene_raises_scene_error():
    for scene in ("no/such/scene.json", "seed_rope_brige"):
        expected = command_line_message("run", scene)
        with pytest.raises(tether.SceneError) as raised:
            tether.load(scene)
        assert str(raised.value) == expected
        assert raised.value.field is None
    assert "did you mean 'seed_rope_bridge'?" in expected


@pytest.mark.parametrize("settings, option, message", [
    ({"iterations": -1}, ["--iterations", "-1"], "iterations: expected a whole number from 1 to 10000"),
    ({"beta": 2.0}, ["--beta", "2"], "beta: expected a number from 0 to 1, got 2"),
    ({"solver": "simplex"}, ["--solver", "simplex"], "solver: unknown solver 'simplex'"),
    ({"dt": 0.0}, ["--dt", "0"], "dt: expected a positive number of seconds, got 0"),
    ({"damping_ratio": -1.0}, ["--damping-ratio", "-1"], "damping_ratio: expected a number from 0 to"),
])
def test_a_bad_setting_raises_value_error_naming_the_keyword(settings, option, message):
    cli = command_line_message("run", "pendulum", "--steps", 1, *option, status=2)
    with pytest.raises(ValueError) as raised:
        tether.load("pendulum", **settings)
    assert not isinstance(raised.value, tether.SceneError)
    assert str(raised.value).startswith(message)
    # The command line's message, with the option spelt as the keyword.
    keyword = next(iter(settings))
    assert str(raised.value) == cli.replace("--" + keyword.replace("_", "-"), keyword, 1)


def test_words_are_checked_as_on_the_command_line():
    with pytest.raises(ValueError, match="order: expected forward, reverse, shuffled or colour, got 'backwards'"):
        tether.load("pendulum", order="backwards")
    with pytest.raises(ValueError, match="stabilisation: expected auto, baumgarte, none, position or split"):
        tether.load("pendulum", stabilisation="soft")


def test_wrong_types_and_unknown_keywords_raise_type_error():
    with pytest.raises(TypeError, match=r"iterations: expected an int, got float \(2.5\)"):
        tether.load("pendulum", iterations=2.5)
    with pytest.raises(TypeError, match="warm_start: expected True or False"):
        tether.load("pendulum", warm_start="off")
    with pytest.raises(TypeError, match="unexpected keyword argument 'iteration'"):
        tether.load("pendulum", iteration=3)
    with pytest.raises(ValueError, match="n: expected a number of steps >= 0"):
        tether.load("pendulum").step(-1)


def test_save_to_an_unwritable_path_raises_os_error(tmp_path):
    world = tether.load("pendulum")
    with pytest.raises(OSError, match="no_such_folder"):
        world.save(tmp_path / "no_such_folder" / "state.json")
    assert not (tmp_path / "no_such_folder").exists()
