"""The reproduction's logic on synthetic cases and results, without an FMU: its plan (the
reduced set), its keys and tasks, the cache's keys and reads, and the verdicts on the paper's
conclusions from typed results."""

import pickle
from dataclasses import replace
from types import SimpleNamespace

import pytest

from screen_fmu.reproduction import cache, cases, half_turn, steady, steady_verdicts, transient, transient_verdicts
from screen_fmu.reproduction.cases import STEADY_FINE, SteadyResult, TransientResult
from screen_fmu.reproduction.plan import Findings, Spec, half_turn_spec, key, merged, steady_spec, transient_spec
from screen_fmu.summary import Steady

REDUCED = SimpleNamespace(reduced=True)


def test_the_reduced_plan_is_two_steady_cases_one_transient_and_one_half_turn():
    assert steady.plan(REDUCED) == [steady_spec(11.0, 0.001, stop=12.0), steady_spec(11.0, 0.4, stop=12.0)]
    assert transient.plan(REDUCED) == [transient_spec(11.0, 0.4, 15.0)]
    assert half_turn.plan(REDUCED) == [half_turn_spec(11.0, 0.4, True)]
    assert half_turn.plan(REDUCED)[0].part("params")["M_r"] > 0, "the increased resistance"
    assert STEADY_FINE == (10.0, 10.5, 11.0, 11.5)


def test_a_key_is_the_case_whatever_the_order_of_its_parts():
    a = steady_spec(11.0, 0.4, mod={"params": {"beta": 0.2, "psi": 0.1}})
    b = steady_spec(11.0, 0.4, mod={"params": {"psi": 0.1, "beta": 0.2}, "scale": {}})
    assert key(a) == key(b) and a.text() == b.text() and hash(a) == hash(b)
    assert key(a) != key(steady_spec(11.0, 0.3, mod=a.mod()))
    assert (
        a.text()
        == '{"feed": 0.4, "kind": "steady", "m_n": 11.0, "params": [["beta", 0.2], ["psi", 0.1]], "stop": 20.0}'
    )
    # a modification merged keeps the spec's own values
    assert merged({"params": {"M_r": 1.0}}, {"params": {"M_r": 2.0, "mu": 0.5}}) == {"params": {"mu": 0.5, "M_r": 1.0}}
    moved = half_turn_spec(11.0, 0.4, True).merged({"params": {"M_r": 0.0, "beta": 0.2}})
    assert moved.part("params") == {"M_r": half_turn_spec(11.0, 0.4, True).part("params")["M_r"], "beta": 0.2}


def test_transients_of_one_start_up_are_one_task():
    early, late = transient_spec(11.0, 0.4, 14.25), transient_spec(11.0, 0.4, 15.75, trace=True)
    other = transient_spec(20.0, 0.4, 15.0)
    specs = [early, steady_spec(11.0, 0.4), late, other, steady_spec(11.0, 0.001)]
    tasks = cases.tasks(specs)
    assert tasks[0] == [early, late], "switch-off time and trace apart, one start-up"
    assert [len(t) for t in tasks] == [2, 1, 1, 1]
    assert cases.start_up(early) == cases.start_up(late) != cases.start_up(other)


def test_the_cache_is_keyed_by_case_fmus_and_results_form(tmp_path, monkeypatch):
    runner = cache.Runner(None, None, "sha-a", tmp_path, use_cache=True)
    spec = steady_spec(11.0, 0.4)
    path = runner._path(spec)
    assert path == runner._path(steady_spec(11.0, 0.4, mod={"drive": {}}))
    assert path != runner._path(steady_spec(11.0, 0.4, trace=True)), "another case"
    assert path != cache.Runner(None, None, "sha-b", tmp_path, True)._path(spec), "another FMU"
    monkeypatch.setattr(cache, "RESULTS_FORM", "older")
    assert path != runner._path(spec), "another form of the results"


def test_a_cached_result_is_read_back_and_not_run(tmp_path):
    runner = cache.Runner(None, None, "sha", tmp_path, use_cache=True)
    spec = transient_spec(11.0, 0.4, 15.0)
    result = TransientResult(2.6e-3, 2.7e-3, 8e-3, 7e-3, 2e-3, 9e-3, 5e-3, 1e-3, 30.0)
    with open(runner._path(spec), "wb") as f:
        pickle.dump(result, f)
    assert runner.run([spec, spec], "cases")[key(spec)] == result
    assert (runner.cached, runner.ran) == (1, 0)


def steady_result(a_x, a_y, v=0.1):
    window = Steady(a_x, a_y, -104.0, v, 3.1)
    return SteadyResult(**vars(window), windows=(window, replace(window, v_transport=v + 0.01)), d1=0.1, d2=0.2)


@pytest.mark.parametrize(("fed", "lowers"), [(0.97, True), (1.02, False)])
def test_conclusion_5_holds_when_the_feed_lowers_the_steady_amplitudes(fed, lowers):
    found = Findings(steady={(11.0, 0.001): steady_result(3e-3, 3e-3), (11.0, 0.4): steady_result(fed * 3e-3, 3e-3)})
    verdict = steady_verdicts.verdicts(found)[5]
    assert verdict.checks["feed lowers the steady amplitudes"] is lowers
    assert verdict.checks["lowered more at throw 3.2 than at 5.4"] is None, "one unbalance decides nothing there"
    assert verdict.verdict == ("yes" if lowers else "no")
    assert "throw 3.2 (11 kg): 40 % feed lowers A_x by" in verdict.text


def ensemble(start_up, coasting, time=30.0):
    def spread(v):
        return {"mean": v, "std": 0.0, "min": v, "max": v, "n": 1}

    out = {f"{q}_start_up": spread(start_up) for q in ("x", "y", "alpha")}
    out |= {f"{q}_coasting": spread(coasting) for q in ("x", "y", "alpha")}
    return out | {"coasting_time": spread(time), "trace": None}


@pytest.mark.parametrize(("coasting", "higher"), [(2.0, True), (0.5, False)])
def test_conclusion_1_holds_when_coasting_exceeds_the_start_up(coasting, higher):
    found = Findings(transient={(11.0, 0.4): ensemble(1.0, coasting)})
    verdict = transient_verdicts.verdicts(found)[1]
    assert verdict.checks["coasting above start-up in most pairs"] is higher
    assert verdict.text.startswith(f"coasting maximum above the start-up maximum in {3 if higher else 0} of 3")
    undecided = transient_verdicts.verdicts(found)[2]
    assert undecided.checks["fed coasting y_max below unfed"] is None and undecided.verdict == "not run"


def test_the_stroke_kind_of_a_steady_case():
    single = replace(steady_result(3e-3, 3e-3), d1=0.1, d2=0.12)
    double = replace(single, d1=0.4, d2=0.1)
    irregular = replace(single, d1=0.8, d2=0.9)
    kinds = [steady.stroke_kind(s) for s in (single, double, irregular)]
    assert kinds == ["single-stroke", "double-stroke", "irregular"]


DEFAULTS = ({"mu": 0.4, "J_rotor": 0.09, "beta": 0.26}, {"M_k": 50.0, "s_k": 0.2, "sense": -1})


def test_a_spec_is_a_case_on_the_reproductions_step_program():
    move = {"scale": {"mu": 1.0002}, "drive": {"t_on": 0.002}, "drive_scale": {"M_k": 0.7}, "params": {"d0": 0.3}}
    task = cases.task_of(transient_spec(11.0, 0.4, 15.25, mod=move, trace=True), DEFAULTS)
    c = task.case
    assert (task.kind, task.trace) == ("transient", True)
    assert (c.supply.t_on, c.supply.t_off, c.stop) == (0.002, 15.25, 15.25 + cases.COASTING)
    assert c.drive.model == "kloss" and c.drive.parameters == {"M_k": 50.0 * 0.7}
    assert c.machine.parameters == {"d0": 0.3, "mu": 0.4 * 1.0002}
    assert (c.machine.m_n, c.machine.feed) == (11.0, 0.4)
    assert not c.steps.fine_run_up, "the reproduction keeps its fine windows only"
    steady_case = cases.task_of(steady_spec(20.0, 0.1), DEFAULTS).case
    assert steady_case.steps.fine_from == STEADY_FINE and steady_case.stop == 20.0
    assert steady_case.supply.t_off == steady_case.stop, "switched off at the stop"
    trial = cases.task_of(Spec.of("half_turn_trial", 11.0, 0.001, moment=8.5), DEFAULTS)
    assert (trial.moment, trial.case.stop, trial.look) == (8.5, cases.HALF_TURN_TIME, cases.STEPS.step)
