"""Stepping from Python one iteration, substep or phase at a time ends where step() does,
and what rows() and trace() show inside a step is the command line's --trace file."""

import csv
import math

import numpy as np
import pytest

import tether
from conftest import run_sandbox

# Scenes whose steps have several substeps, contacts, relax iterations (soft step).
SCENES = [("seed_rope_bridge", {}), ("crate_bridge", {}), ("springs", {"solver": "soft-step"}),
          ("newtons_cradle", {})]


def assert_same_world(a, b):
    assert a.state() == b.state()
    for name, values in a.bodies().items():
        assert np.array_equal(values, b.bodies()[name]), name


@pytest.mark.parametrize("scene, settings", SCENES, ids=[s[0] for s in SCENES])
@pytest.mark.parametrize("advance", ["advance_iteration", "advance_substep", "advance_phase"])
def test_small_advances_end_bit_identical_to_step(scene, settings, advance):
    steps = 3
    whole = tether.load(scene, **settings)
    whole.step(steps)
    small = tether.load(scene, **settings)
    calls = 0
    while small.step_count < steps:
        getattr(small, advance)()
        calls += 1
    # A step starts by finding its contacts in a scene that has them.
    first = "find_contacts" if scene in ("crate_bridge", "newtons_cradle") else "integrate_velocities"
    assert small.phase == first and small.iteration == 0
    assert calls >= steps * small.settings["substeps"]
    assert_same_world(small, whole)


def test_step_finishes_the_step_under_way():
    world = tether.load("seed_rope_bridge")
    world.advance_iteration()
    assert world.step_count == 0 and world.phase == "solve" and world.iteration == 1
    world.step()
    assert world.step_count == 1 and world.phase == "integrate_velocities"
    reference = tether.load("seed_rope_bridge")
    reference.step()
    assert_same_world(world, reference)


def read_trace_csv(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


INTEGER_COLUMNS = {"step", "substep", "iteration", "row"}
TEXT_COLUMNS = {"constraint", "phase"}


def same_value(column, ours, text):
    """A value of ours against the CSV's text of it: exactly (the file holds each double's
    shortest round-trip text)."""
    if column in TEXT_COLUMNS:
        return str(ours) == text
    if column in INTEGER_COLUMNS:
        return int(ours) == int(text)
    if column == "clamped":
        return bool(ours) == (text == "1")
    value = float(text)
    return (math.isnan(value) and math.isnan(ours)) or float(ours) == value


def assert_lines_equal(arrays, lines):
    assert len(lines) > 0
    assert len(arrays["C"]) == len(lines)
    for column in lines[0].keys():
        for i, line in enumerate(lines):
            assert same_value(column, arrays[column][i], line[column]), (column, i, arrays[column][i], line[column])


@pytest.fixture(scope="module")
def bridge_trace(tmp_path_factory):
    """The command line's trace of the first two steps of the tutorial's bridge."""
    path = tmp_path_factory.mktemp("trace") / "bridge.csv"
    run_sandbox("run", "seed_rope_bridge", "--steps", 2, "--trace", path)
    return read_trace_csv(path)


def test_trace_columns_are_the_command_lines(bridge_trace):
    world = tether.load("seed_rope_bridge")
    arrays = world.trace(steps=2, as_frame=False)
    assert list(arrays.keys()) == list(bridge_trace[0].keys())
    assert_lines_equal(arrays, bridge_trace)


def test_rows_after_each_iteration_are_that_iterations_trace_lines(bridge_trace):
    world = tether.load("seed_rope_bridge")
    for step in (1, 2):
        for iteration in range(1, 11):
            world.advance_iteration()
            assert world.iteration == iteration
            expected = [line for line in bridge_trace
                        if int(line["step"]) == step and int(line["iteration"]) == iteration]
            assert_lines_equal(world.rows(as_frame=False), expected)
        world.step()  # to the end of the step: rows() still shows its last iteration
        expected = [line for line in bridge_trace if int(line["step"]) == step and int(line["iteration"]) == 10]
        assert_lines_equal(world.rows(as_frame=False), expected)


def test_rows_before_the_first_iteration_are_the_built_rows():
    # The tutorial's bridge at step 1 (README walkthrough): C = -10 for every rod,
    # b = beta C / h = -120, m_eff = 1 / (5 + 5) = 0.1 (0.2 beside a static end).
    world = tether.load("seed_rope_bridge")
    assert len(world.rows(as_frame=False)["C"]) == 0  # nothing built yet
    world.advance_phase()  # integrate velocities
    world.advance_phase()  # build rows
    assert world.phase == "warm_start"
    rows = world.rows(as_frame=False)
    assert list(rows["constraint"]) == [f"rod{k}" for k in range(1, 12)]
    assert np.all(rows["iteration"] == 0) and np.all(rows["step"] == 1)
    # rod11 (link10 at x = 700 to the end at 740) is 10 too long instead.
    assert np.array_equal(rows["C"], [-10.0] * 10 + [10.0])
    dt = world.settings["dt"]
    assert np.allclose(rows["bias"], world.settings["beta"] * rows["C"] / dt)
    assert np.allclose(rows["bias"], [-120.0] * 10 + [120.0])
    assert np.allclose(rows["effective_mass"], [0.2] + [0.1] * 9 + [0.2])
    assert np.all(np.isnan(rows["delta_lambda"]))
    world.advance_iteration()
    rows = world.rows(as_frame=False)
    assert np.allclose(rows["delta_lambda"][:10], 24.0) and np.allclose(rows["lambda"][:10], 24.0)


def test_trace_keeps_only_the_constraints_asked_for():
    world = tether.load("seed_rope_bridge")
    trace = world.trace(steps=1, constraints=["rod1", "rod5"], as_frame=False)
    assert set(trace["constraint"]) == {"rod1", "rod5"}
    assert len(trace["C"]) == 2 * 10
    with pytest.raises(ValueError, match="constraints: the scene has no constraint named 'rod99'"):
        world.trace(steps=1, constraints="rod99")


def test_a_diverging_step_raises_with_the_command_lines_message(tmp_path):
    import json

    # x += h v overflows to infinity in the first step.
    scene = {"name": "overflow", "dimension": 2, "gravity": [0, 0], "dt": 1e10, "bodies": [
        {"name": "bullet", "shape": {"type": "circle", "radius": 1}, "mass": 1, "position": [0, 0],
         "linear_velocity": [1e300, 0]}], "constraints": []}
    path = tmp_path / "overflow.json"
    path.write_text(json.dumps(scene))
    cli = run_sandbox("run", path, "--steps", 3, check=False)
    assert cli.returncode == 3
    world = tether.load(path)
    with pytest.raises(tether.DivergedError) as raised:
        world.step(3)
    assert "sandbox: error: " + str(raised.value) + "\n" == cli.stderr
    assert world.step_count == 1
