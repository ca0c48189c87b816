"""The main job's scenarios by name and by file, parsed without an FMU (the variable names a
file is checked against given): every mistake in a file is named with the file, the key and the
nearest valid one."""

import json

import pytest

from screen_fmu.case import DEFAULT, DRIVE_MODELS
from screen_fmu.errors import ScreenFmuError
from screen_fmu.scenarios import scenario

SCREEN = ["m_n", "feed_ratio", "beta", "t_since", "preset"]
MOTOR = ["drive_model", "t_on", "t_off", "t_ramp", "M_k"]
VARIABLES = (SCREEN, MOTOR)


def from_file(tmp_path, given, name="case.json"):
    path = tmp_path / name
    path.write_text(given if isinstance(given, str) else json.dumps(given))
    return scenario(str(path), DEFAULT, VARIABLES), str(path)


def refusal(call):
    with pytest.raises(ScreenFmuError) as refused:
        call()
    return str(refused.value)


def test_a_file_sets_start_values_the_stop_and_the_fmu(tmp_path):
    given = {"screen": {"feed_ratio": 0.1}, "motor": {"drive_model": DRIVE_MODELS["kloss"]}, "stop": 2.5}
    case, _ = from_file(tmp_path, given)
    assert case.machine.feed == 0.1 and case.drive.model == "kloss" and case.stop == 2.5
    (tmp_path / "SuspendedScreen_8x4.fmu").write_bytes(b"")
    case, _ = from_file(tmp_path, {"fmu": str(tmp_path / "SuspendedScreen_8x4.fmu")})
    assert case.screen_path().name == "SuspendedScreen_8x4.fmu"


@pytest.mark.parametrize(
    ("given", "names"),
    [
        ({"screne": {}}, ["unknown key 'screne'", "did you mean 'screen'?", "valid: screen, motor, stop"]),
        ({"Stop": 3}, ["unknown key 'Stop'", "did you mean 'stop'?"]),
        ({"screen": {"feedratio": 0.1}}, ["screen: unknown variable 'feedratio'", "did you mean 'feed_ratio'?"]),
        ({"motor": {"t_of": 3}}, ["motor: unknown variable 't_of'", "did you mean 't_off'?"]),
        ({"motor": {"drive_model": 9}}, ["drive_model = 9 names no drive model"]),
        ({"stop": -1}, ["stop = -1 s", "greater than 0"]),
        ({"stop": "long"}, ["stop = 'long'", "not a number"]),
        ({"screen": [1, 2]}, ["'screen' must be an object"]),
        ([1, 2], ["a scenario is a JSON object"]),
    ],
)
def test_each_mistake_in_a_file_is_named_with_the_file(tmp_path, given, names):
    path = tmp_path / "case.json"
    path.write_text(json.dumps(given))
    text = refusal(lambda: scenario(str(path), DEFAULT, VARIABLES))
    assert text.startswith(str(path)) or "drive_model" in text, text
    for name in names:
        assert name in text, text


def test_malformed_json_names_its_file_and_place(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text('{"screen": {"feed_ratio": 0.1,}}')
    text = refusal(lambda: scenario(str(path), DEFAULT, VARIABLES))
    assert text.startswith(f"{path}: not valid JSON") and "line 1" in text, text


def test_a_missing_file_is_said_to_be_missing(tmp_path):
    text = refusal(lambda: scenario(str(tmp_path / "nowhere.json"), DEFAULT, VARIABLES))
    assert text == f"scenario file {tmp_path / 'nowhere.json'} does not exist"
    assert "unknown scenario" not in refusal(lambda: scenario("cases/run.json", DEFAULT, VARIABLES))


def test_names_a_misspelt_scenario_with_the_nearest_one():
    text = refusal(lambda: scenario("soft-strat", DEFAULT, VARIABLES))
    assert "unknown scenario 'soft-strat'" in text and "did you mean 'soft-start'?" in text
    assert "braked-stop" in text and "paper-<m_n>-<feed>" in text


@pytest.mark.parametrize("name", ["paper-11", "paper-11-0.25", "paper-x-y"])
def test_a_paper_case_that_is_not_one_lists_the_paper_cases(name):
    text = refusal(lambda: scenario(name, DEFAULT, VARIABLES))
    assert f"{name!r} is not one of the paper's cases" in text and "paper-20-0.4" in text


def test_named_scenarios_change_the_supply_and_the_paper_cases_the_machine():
    assert scenario("soft-start").supply.t_ramp == 4.0
    braked = scenario("braked-stop").supply
    assert (braked.t_dc, braked.U_dc) == (10.0, 40.0)
    paper = scenario("paper-20-0.3").machine
    assert (paper.m_n, paper.feed) == (20.0, 0.3)
