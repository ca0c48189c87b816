"""A user's mistakes through the Python API, each with its call and the text its one-line
`ScreenFmuError` must name (the field as given, the value, what is allowed), and the summaries
of runs cut short: what each says it did not measure. The command line prints the same texts.

Values the FMU itself refuses carry the FMU's logged reason; the rest are refused before an FMU
is instantiated (a case that cannot run, a misspelt name, a file)."""

import json
import os
import subprocess
import sys
from dataclasses import replace

import pytest

from screen_fmu import DEFAULT, Case, Drive, Steps, Supply, libcosim, open_pair
from screen_fmu.errors import ScreenFmuError
from screen_fmu.scenarios import scenario


def run(case):
    with open_pair(case) as pair:
        return pair.summary(pair.run())


def scenario_file(tmp_path, given):
    path = tmp_path / "case.json"
    path.write_text(given if isinstance(given, str) else json.dumps(given))
    return str(path)


# (what the user did, the call, the texts its error must name)
MISTAKES = [
    # Outside the declared range: refused before the FMU sees it, with the range.
    ("--feed 2", lambda _: run(DEFAULT.with_screen({"feed_ratio": 2.0})), ["feed_ratio = 2", "[0, 1]"]),
    ("--feed 0", lambda _: run(DEFAULT.with_screen({"feed_ratio": 0.0})), ["feed_ratio = 0", "(0, 1]"]),
    ("--unbalance -1", lambda _: run(DEFAULT.with_screen({"m_n": -1.0})), ["m_n = -1", "[0, inf]"]),
    ("--t-off -5", lambda _: run(replace(DEFAULT, supply=Supply(t_off=-5.0))), ["InductionMotor", "t_off = -5"]),
    ("--step 0", lambda _: Steps.fixed(0.0), ["step = 0.0 s", "greater than 0"]),
    ("--step -0.01", lambda _: Steps.fixed(-0.01), ["step = -0.01 s", "greater than 0"]),
    ("--stop 0", lambda _: Case(stop=0.0), ["stop = 0.0 s", "greater than 0"]),
    ("--stop -1", lambda _: Case(stop=-1.0), ["stop = -1.0 s"]),
    ("--stop 1e9", lambda _: Case(stop=1e9), ["stop = 1e+09 s", "1e+11 communication points", "GiB", "stop ≤"]),
    ('Drive("foo")', lambda _: Drive("foo"), ["'foo'", "kloss, dq, double-cage"]),
    (
        "an unknown screen parameter",
        lambda _: run(DEFAULT.with_screen({"feedratio": 0.1})),
        ["SuspendedScreen has no variable 'feedratio'", "did you mean 'feed_ratio'?"],
    ),
    (
        "an unknown motor parameter",
        lambda _: run(DEFAULT.with_motor({"M_kk": 50.0})),
        ["InductionMotor has no variable 'M_kk'", "did you mean 'M_k'?"],
    ),
    (
        "an output set as a start value",
        lambda _: run(DEFAULT.with_screen({"A_x": 0.1})),
        ["A_x is an output of the FMU"],
    ),
    (
        "a misspelt variable in a scenario file",
        lambda tmp: scenario(scenario_file(tmp, {"screen": {"feedratio": 0.1}})),
        ["case.json: screen: unknown variable 'feedratio'", "did you mean 'feed_ratio'?"],
    ),
    (
        "a misspelt key in a scenario file",
        lambda tmp: scenario(scenario_file(tmp, {"scren": {"feed_ratio": 0.1}})),
        ["case.json: unknown key 'scren'", "did you mean 'screen'?"],
    ),
    (
        "a missing scenario file",
        lambda tmp: scenario(str(tmp / "missing.json")),
        ["scenario file", "missing.json does not exist"],
    ),
    (
        "a malformed scenario file",
        lambda tmp: scenario(scenario_file(tmp, '{"stop": 3,')),
        ["case.json: not valid JSON", "line 1"],
    ),
    (
        "a layout's FMU not built",
        lambda _: run(replace(DEFAULT, fmu="SuspendedScreen_16x8")),
        ["'SuspendedScreen_16x8'", "SuspendedScreen_16x8.fmu does not exist"],
    ),
    (
        "libcosim with --feed 2",
        lambda _: libcosim.run(1_000_000, 1.0, {"feed_ratio": 2.0}, {"drive_model": 2}),
        ["feed_ratio = 2", "[0, 1]"],
    ),
    ("libcosim with --stop -1", lambda _: libcosim.run(1_000_000, -1.0), ["stop = -1.0 s"]),
]


@pytest.mark.parametrize(("mistake", "call", "names"), MISTAKES, ids=[m[0] for m in MISTAKES])
def test_a_mistake_is_one_line_that_names_it(fmu_path, motor_path, tmp_path, mistake, call, names):
    with pytest.raises(ScreenFmuError) as refused:
        call(tmp_path)
    text = str(refused.value)
    assert "\n" not in text, text
    for name in names:
        assert name in text, f"{mistake}: {text}"


def test_a_refusal_in_the_run_is_not_hidden_by_the_close(fmu_path, motor_path):
    """A step the FMU refuses raises its reason; the pair is closed after without a second error."""
    with pytest.raises(ScreenFmuError) as refused, open_pair(DEFAULT) as pair:
        pair.screen.step(0.0, -1.0)
    assert str(refused.value).startswith("SuspendedScreen.fmu: ")
    assert pair.screen.failed


def test_an_error_of_the_caller_is_not_hidden_by_a_failing_close(fmu_path, motor_path):
    with pytest.raises(RuntimeError, match="the caller's own"), open_pair(DEFAULT) as pair:
        pair.motor.fmu.terminate()  # the close's fmi2Terminate then fails: an illegal call sequence
        raise RuntimeError("the caller's own")


def test_libcosims_refusal_leaves_the_process_alive(fmu_path, motor_path):
    """libcosim aborts the process when an FMU refuses a start value; the package refuses first."""
    code = "from screen_fmu import libcosim\ntry:\n    libcosim.run(10**6, 1.0, {'feed_ratio': 2.0})\n"
    code += "except ValueError as e:\n    print('refused:', e)\n"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=os.environ, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "refused: SuspendedScreen: feed_ratio = 2.0 must lie in [0, 1]" in done.stdout, done.stdout


# Runs cut short: (the case, texts the summary must hold, texts it must not)
CUT_SHORT = [
    (
        "--stop 0.7 (within the run-up, which runs at the fine step: to the stop, not beyond)",
        replace(DEFAULT, stop=0.7),
        ["the run stops at 0.7 s, before the switch-off at 15 s", "start-up maxima (to the stop at 0.7 s only"],
        [],
    ),
    (
        "--stop 3 (before the switch-off at 15 s)",
        replace(DEFAULT, stop=3.0),
        [
            "steady: not measured: the run stops at 3 s, before the switch-off at 15 s",
            "start-up maxima (to the stop at 3 s only, the supply still on): x = ",
            "coasting maxima: none: the run stops at 3 s, not after the switch-off at 15 s",
        ],
        ["coasting time", "13 s to 15 s"],
    ),
    (
        "--t-off 2 --stop 3 (still turning at the stop)",
        replace(DEFAULT, supply=Supply(t_off=2.0), stop=3.0),
        ["steady (0 s to 2 s; the window holds the run-up's end at", "coasting time: not at rest by the stop at 3 s"],
        ["coasting time: 1.00 s"],
    ),
    (
        "Supply(t_off=0) (never switched on)",
        replace(DEFAULT, supply=Supply(t_off=0.0), stop=1.0),
        ["steady: not measured: the vibrator had not started by 0 s", "start-up maxima: none"],
        ["-2 s", "Kloss"],
    ),
    (
        "--t-off 0.3 --stop 1 (off before a whole window)",
        replace(DEFAULT, supply=Supply(t_off=0.3), stop=1.0),
        [
            "steady: not measured: the supply is switched off at 0.3 s, before the first 2 s window ends",
            "coasting time: not at rest by the stop at 1 s, omega = ",
        ],
        ["A_x ="],
    ),
    (
        "switched on at 2 s, off at 2.2 s (before the run-up ends)",
        replace(DEFAULT.with_motor({"t_on": 2.0}), supply=Supply(t_on=2.0, t_off=2.2), stop=3.0),
        ["steady: not measured: the run-up (to 95 % of the synchronous speed)", "the switch-off at 2.2 s"],
        ["A_x ="],
    ),
    (
        "--motor kloss --t-off 2 --stop 3",
        replace(DEFAULT, drive=Drive("kloss"), supply=Supply(t_off=2.0), stop=3.0),
        ["peak stator current: none (the Kloss law has no current)"],
        [],
    ),
]


@pytest.mark.parametrize(("what", "case", "holds", "lacks"), CUT_SHORT, ids=[c[0] for c in CUT_SHORT])
def test_the_summary_of_a_cut_short_run_says_what_it_lacks(fmu_path, motor_path, what, case, holds, lacks):
    text = str(run(case))
    for part in holds:
        assert part in text, f"{what}:\n{text}"
    for part in lacks:
        assert part not in text, f"{what}:\n{text}"
