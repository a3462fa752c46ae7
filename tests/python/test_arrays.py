"""The arrays have the shapes, names and units their docstrings give."""

import json
import re

import numpy as np
import pytest

import tether
from conftest import run_sandbox


def documented_columns(doc):
    """The names at the start of the docstring's indented column list, in order:
    '    lambda, lower, upper   the accumulated ...' gives lambda, lower, upper."""
    names = []
    for line in doc.splitlines():
        match = re.match(r"^    ([a-zA-Z_]\w*(?:, [a-zA-Z_]\w*)*)(?:\s{2,}|\s+\()", line)
        if match:
            names += match.group(1).split(", ")
    return names


def test_rows_have_the_documented_columns_and_types():
    world = tether.load("seed_rope_bridge")
    world.advance_iteration()
    rows = world.rows(as_frame=False)
    assert list(rows.keys()) == documented_columns(tether.World.rows.__doc__)
    for name, values in rows.items():
        assert values.shape == (11,), name
    for name in ("step", "substep", "iteration", "row"):
        assert rows[name].dtype == np.int64
    assert rows["clamped"].dtype == np.bool_
    assert rows["constraint"].dtype.kind == "U" and rows["phase"].dtype.kind == "U"
    assert rows["C"].dtype == np.float64


def test_rows_and_trace_are_a_data_frame_with_pandas():
    pandas = pytest.importorskip("pandas")
    world = tether.load("seed_rope_bridge")
    world.advance_iteration()
    frame = world.rows()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == list(world.rows(as_frame=False).keys())
    assert frame.loc[frame.constraint == "rod5", "lambda"].item() == 24.0
    trace = world.trace(steps=1)
    assert isinstance(trace, pandas.DataFrame) and len(trace) == 11 * 10 - 11  # the rest of step 1
    assert trace.iteration.min() == 2


# A 2D and a 3D scene whose bodies start with known values in SI units.
SCENE_2D = {
    "name": "units 2d", "dimension": 2, "gravity": [0, -10], "dt": 0.01,
    "bodies": [
        {"name": "pivot", "shape": {"type": "point"}, "position": [0, 0], "static": True},
        {"name": "plate", "shape": {"type": "box", "half_extents": [0.2, 0.1]}, "position": [1.5, -2],
         "orientation": 0.3, "mass": 2, "linear_velocity": [3, 4], "angular_velocity": 2},
    ],
    "constraints": [],
}
SCENE_3D = {
    "name": "units 3d", "dimension": 3, "gravity": [0, -10, 0], "dt": 0.01,
    "bodies": [
        {"name": "ball", "shape": {"type": "sphere", "radius": 0.5}, "position": [1, 2, 3],
         "orientation": [0.6, 0.8, 0, 0], "mass": 1, "linear_velocity": [0, 0, 5],
         "angular_velocity": [0, 1, 0]},
    ],
    "constraints": [],
}


@pytest.mark.parametrize("scene", [SCENE_2D, SCENE_3D], ids=["2d", "3d"])
def test_bodies_have_the_documented_shapes_and_si_units(tmp_path, scene):
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(scene))
    world = tether.load(path)
    bodies = world.bodies()
    assert list(bodies.keys()) == documented_columns(tether.World.bodies.__doc__)
    n, d = len(scene["bodies"]), scene["dimension"]
    assert list(bodies["name"]) == [b["name"] for b in scene["bodies"]]
    assert bodies["position"].shape == (n, d) and bodies["linear_velocity"].shape == (n, d)
    assert bodies["orientation"].shape == ((n,) if d == 2 else (n, 4))
    assert bodies["angular_velocity"].shape == ((n,) if d == 2 else (n, 3))
    moving = scene["bodies"][-1]
    # Metres, radians (or the quaternion w, x, y, z), metres and radians per second.
    assert np.array_equal(bodies["position"][-1], moving["position"])
    assert np.allclose(bodies["orientation"][-1], moving["orientation"])
    assert np.array_equal(bodies["linear_velocity"][-1], moving["linear_velocity"])
    assert np.array_equal(bodies["angular_velocity"][-1], moving["angular_velocity"])
    # One step of free fall: v = v0 + g dt (m/s).
    world.step()
    expected = np.array(moving["linear_velocity"], dtype=float) + np.array(scene["gravity"]) * scene["dt"]
    assert np.allclose(world.bodies()["linear_velocity"][-1], expected, rtol=0, atol=1e-12)
    assert world.time == pytest.approx(0.01)


def test_bodies_are_copies():
    world = tether.load("pendulum")
    before = world.bodies()
    position = before["position"].copy()
    world.step(10)
    assert np.array_equal(before["position"], position)
    assert not np.array_equal(world.bodies()["position"], position)


def test_comparison_has_the_documented_columns_and_the_command_lines_solvers():
    table = tether.compare("pendulum", solvers=["gauss-seidel", "xpbd"], steps=30, as_frame=False)
    assert list(table.keys()) == documented_columns(tether.compare.__doc__)
    assert list(table["solver"]) == ["gauss-seidel", "xpbd"]
    assert not table["diverged"].any()
    # The table `sandbox run --compare` prints has the same max |C| (to its 3 digits).
    printed = run_sandbox("run", "pendulum", "--steps", 30, "--compare", "gauss-seidel,xpbd").stdout
    for solver, max_error in zip(table["solver"], table["max_error"]):
        line = next(line for line in printed.splitlines() if line.startswith(f"| {solver} |"))
        assert float(line.split("|")[2]) == float(f"{max_error:.3g}")
    world = tether.load("pendulum", iterations=4)
    same = world.compare(solvers="gauss-seidel", steps=30, as_frame=False)
    assert same["max_error"][0] == tether.compare("pendulum", "gauss-seidel", steps=30, iterations=4,
                                                  as_frame=False)["max_error"][0]


def test_scenes_are_the_command_lines_list():
    listed = [line.split()[0] for line in run_sandbox("list").stdout.splitlines() if line.strip()]
    assert tether.scenes() == listed
    assert "seed_rope_bridge" in tether.scenes()


def test_settings_use_the_keyword_names_of_load():
    world = tether.load("pendulum", solver="jacobi", iterations=7, warm_start=False)
    settings = world.settings
    assert settings["solver"] == "jacobi" and settings["iterations"] == 7 and settings["warm_start"] is False
    again = tether.load("pendulum", **settings)
    assert again.settings == settings
    assert "pendulum" in repr(world) and "jacobi x7" in repr(world)
