"""Python and the command line give bit-identical final states."""

import pytest

import tether
from conftest import run_sandbox

CASES = [
    # scene, steps, settings (load()'s keywords) and the same as `sandbox run` options
    ("seed_rope_bridge", 240, {}, []),
    ("pendulum", 120, {"solver": "xpbd", "substeps": 4, "iterations": 1},
     ["--solver", "xpbd", "--substeps", "4", "--iterations", "1"]),
    ("crate_bridge", 60, {}, []),  # 2D contacts, XPBD with 4 substeps
    ("ninja_rope", 150, {}, []),  # a controller and its helper body
    ("twisting_bridge", 60, {"solver": "soft-step", "warm_start": False, "beta": 0.2},
     ["--solver", "soft-step", "--warm-start", "off", "--beta", "0.2"]),
]


@pytest.mark.parametrize("scene, steps, settings, options", CASES, ids=[c[0] for c in CASES])
def test_saved_state_is_the_command_lines_byte_for_byte(tmp_path, scene, steps, settings, options):
    cli_state = tmp_path / "cli.json"
    run_sandbox("run", scene, "--steps", steps, "--state-out", cli_state, *options)

    world = tether.load(scene, **settings)
    world.step(steps)
    python_state = tmp_path / "python.json"
    world.save(python_state)

    assert python_state.read_bytes() == cli_state.read_bytes()


def test_state_is_the_saved_file_as_a_dict(tmp_path):
    import json

    world = tether.load("hanging_chain")
    world.step(30)
    world.save(tmp_path / "state.json")
    assert world.state() == json.loads((tmp_path / "state.json").read_text())
    assert world.state()["steps"] == 30


def test_settings_changed_between_steps_match_a_run_with_them(tmp_path):
    # update_settings before the first step is the same as loading with the settings.
    cli_state = tmp_path / "cli.json"
    run_sandbox("run", "hanging_chain", "--steps", 50, "--iterations", 3, "--solver", "jacobi",
                "--state-out", cli_state)
    world = tether.load("hanging_chain")
    world.update_settings(iterations=3, solver="jacobi")
    world.step(50)
    world.save(tmp_path / "python.json")
    assert (tmp_path / "python.json").read_bytes() == cli_state.read_bytes()


def test_a_step_is_bit_identical_whatever_else_is_read(tmp_path):
    # Reading rows, bodies and the trace in between changes nothing in the motion.
    cli_state = tmp_path / "cli.json"
    run_sandbox("run", "seed_rope_bridge", "--steps", 20, "--state-out", cli_state)
    world = tether.load("seed_rope_bridge")
    for _ in range(10):
        world.step()
        world.rows()
        world.bodies()
    world.trace(steps=10)
    world.save(tmp_path / "python.json")
    assert (tmp_path / "python.json").read_bytes() == cli_state.read_bytes()
