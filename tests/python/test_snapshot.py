"""A snapshot array is the PNG `sandbox snapshot` writes of the same moment, pixel for
pixel (the PNG decoded by Pillow, not by the code under test)."""

import numpy as np
import pytest
from PIL import Image

import tether
from conftest import run_sandbox


def png_rgb(path):
    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"))


def test_a_frame_between_steps_is_the_command_lines_png(tmp_path):
    png = tmp_path / "pendulum.png"
    run_sandbox("snapshot", "pendulum", "--step", 30, "--size", "320x180", "--overlay", "--out", png)
    world = tether.load("pendulum")
    world.step(30)
    frame = world.snapshot(size=(320, 180), overlay=True)
    assert frame.shape == (180, 320, 3) and frame.dtype == np.uint8
    assert np.array_equal(frame, png_rgb(png))


def test_a_frame_inside_a_step_with_the_solver_panel_is_the_command_lines_png(tmp_path):
    png = tmp_path / "bridge.png"
    run_sandbox("snapshot", "seed_rope_bridge", "--step", 1, "--iteration", 3, "--overlay", "solver",
                "--highlight", "rod5", "--size", "640x400", "--colour-by", "lambda", "--out", png)
    world = tether.load("seed_rope_bridge")
    for _ in range(3):
        world.advance_iteration()
    frame = world.snapshot(size=(640, 400), overlay="solver", highlight="rod5", colour_by="lambda")
    assert np.array_equal(frame, png_rgb(png))


def test_bad_frame_options_raise_value_error():
    world = tether.load("pendulum")
    with pytest.raises(ValueError, match="highlight: the scene has no constraint named 'rod9'"):
        world.snapshot(size=(64, 64), highlight="rod9")
    with pytest.raises(ValueError, match="colour_by: expected type, error or lambda"):
        world.snapshot(size=(64, 64), colour_by="mass")
    with pytest.raises(ValueError, match="size: expected WIDTHxHEIGHT"):
        world.snapshot(size=(8, 8))
