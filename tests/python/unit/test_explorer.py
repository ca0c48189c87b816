"""The explorer's callbacks without a browser or an FMU: the page's fields read into a Case
(over the repository's modelDescriptions), and synthetic runs drawn into figures and the
summary table; the Dash app's answers to a malformed request."""

import math
import zipfile
from dataclasses import replace

import numpy as np
import pytest

from screen_fmu import master
from screen_fmu.case import DEFAULT, Drive, Supply
from screen_fmu.explorer import figures, inputs
from screen_fmu.explorer.app import Explorer, make_app
from screen_fmu.explorer.catalogue import Catalogue, Model, Variable
from screen_fmu.explorer.worker import Outcome
from screen_fmu.paths import ROOT
from screen_fmu.scenarios import scenario
from screen_fmu.summary import Summary

SCREEN = Model.read(ROOT / "modelDescription" / "SuspendedScreen.xml")
MOTOR = Model.read(ROOT / "crates" / "induction-motor-fmu" / "modelDescription" / "InductionMotor.xml")
CHOICES = inputs.initial_choices()


def texts(**given):
    """The page's texts as it starts, with `given` typed in."""
    start = {f.name: "" if f.initial is None else f"{f.initial:g}" for f in inputs.fields(SCREEN)}
    return start | given


def read(choices=CHOICES, model=SCREEN, **given):
    return inputs.read(texts(**given), choices, model, MOTOR)


def test_the_page_as_it_starts_is_the_default_case():
    assert read() == (DEFAULT, {})


def test_typed_values_go_where_the_case_has_them():
    case, messages = read(feed_ratio="0.3", m_n="20", t_dc="10", U_dc="40", stop="60")
    assert messages == {}
    assert case == replace(
        DEFAULT.with_screen({"m_n": 20.0, "feed_ratio": 0.3}), supply=Supply(t_dc=10.0, U_dc=40.0), stop=60.0
    )
    kloss, _ = read({**CHOICES, "drive": "kloss", "derivatives": False}, fine_step="", step="0.005")
    assert kloss.drive == Drive("kloss") and kloss.steps == type(DEFAULT.steps).fixed(0.005, derivatives=False)


def test_a_preset_is_the_main_jobs_scenario_of_it():
    case, _ = read({**CHOICES, "preset": "paper_fit"}, feed_ratio="0.1")
    assert case == scenario("paper_fit", DEFAULT.with_screen({"feed_ratio": 0.1}))


def test_values_out_of_bounds_or_not_numbers_have_messages_and_no_case():
    case, messages = read(t_ramp="-1", m_n="abc", feed_ratio="nan", stop="", step="0")
    assert case is None
    assert messages == {
        "t_ramp": "must be at least 0 s",  # the motor FMU's declared minimum
        "m_n": "'abc' is not a number",
        "feed_ratio": "nan is not a finite number",
        "stop": "required",
        "step": "must be above 0 s",
    }
    assert read({**CHOICES, "drive": "__import__('os')"})[1] == {"drive": "one of kloss, dq, double-cage"}
    assert read({**CHOICES, "preset": "../data"})[1] == {"preset": "one of paper_fit"}


def test_an_fmu_of_another_layout_has_its_feed_profile_among_the_machines_fields():
    shares = {f"feed_share{j}": Variable(f"feed_share{j}", "1", 1 / 3, 0.0, 1.0, "") for j in (1, 2, 3)}
    three = replace(SCREEN, variables={**SCREEN.variables, **shares}, columns=3)
    assert [f.name for f in inputs.groups(three)["machine"]] == ["m_n", "feed_ratio", *shares]
    case, messages = read(model=three, feed_share1="0.5", feed_share2="0.3", feed_share3="0.2")
    assert messages == {} and case.machine.parameters == {"feed_share1": 0.5, "feed_share2": 0.3, "feed_share3": 0.2}
    assert read(model=three, feed_share2="1.5")[1] == {"feed_share2": "must be at most 1"}
    # an empty share is the FMU's (1/3 here): 0.5 + 0.3 + 1/3
    assert read(model=three, feed_share1="0.5", feed_share2="0.3")[1] == {
        "feed_share3": "the shares sum to 1.13333: they must sum to 1"
    }
    four = [f"feed_share{j}" for j in range(1, 5)]  # the 4 x 4 FMU's profile, even by default
    assert [f.name for f in inputs.groups(SCREEN)["machine"]] == ["m_n", "feed_ratio", *four]
    assert read(feed_share1="0.4", feed_share2="0.1")[1] == {}


def synthetic(feed, t_off=15.0, stop=30.0):
    """A run of `master.run`'s columns made up: the vibrator runs up in 2 s, holds -100 rad/s,
    coasts from t_off and reverses at `stop`; the feed's columns move with the sieve."""
    layers = [f"x_layer{i}" for i in range(1, 5)]
    names = ["t", "M", *master.BODY_OUTPUTS, *layers, *master.SCREEN_MEASURES, "drive_M_peak", "drive_I_s_peak"]
    t = np.concatenate([np.arange(0, 2, 1e-3), np.arange(2, stop + 1e-9, 1e-2)])
    omega = -100 * np.clip(t / 2, 0, 1) * np.where(t > t_off, (stop - t) / (stop - t_off), 1) + 1e-3 * (t >= stop)
    values = {"t": t, "omega": omega, "phi": np.cumsum(omega) * 1e-2, "y": 1e-3 * np.sin(t * 50) - 0.1}
    values |= {"A_x": 0.004 + 0 * t, "A_y": (0.003 + feed / 100) + 0 * t, "omega_mean": -100 + 0 * t}
    values |= {"v_transport_mean": 0.2 + 0 * t, "drive_M_peak": 60 + 0 * t, "drive_I_s_peak": 30 + 0 * t}
    for q in ("x", "y", "alpha"):
        values |= {f"{q}_max": 0.01 * np.minimum(t, 3), f"{q}_max_since": 0.002 * (t > t_off)}
    rows = np.array([values.get(n, np.sin(t + k)) for k, n in enumerate(names)]).T
    record = master.Record(names, rows.tolist())
    parameters = {n: v.start for n, v in SCREEN.variables.items() if v.start is not None} | {"feed_ratio": feed}
    case = DEFAULT.resolved({"t_off": t_off})
    sampled = SCREEN.column_outputs()
    samples = np.column_stack([t, *(1e-3 * np.sin(50 * t + k) for k, _ in enumerate(sampled))])
    motor = {"t_on": 0.0, "f": 50.0, "p": 3}
    return Outcome(
        names,
        record.array(),
        Summary.of(record, t_off, parameters),
        case,
        parameters,
        motor,
        1.5,
        0.4,
        sampled,
        samples,
    )


RUNS = [(1, synthetic(0.2)), (2, synthetic(0.4))]


def test_the_figures_overlay_every_run_with_the_main_jobs_panels():
    overview = figures.overview(RUNS)
    per_run = sum(len(curves) for curves, _ in figures.main_plot.PANELS)
    assert len(overview.data) == 2 * per_run
    assert {d.name for d in overview.data} == {figures.label(n, o) for n, o in RUNS}
    assert all(len(d.x) <= figures.POINTS + 1 for d in overview.data)
    assert len(overview.layout.shapes) == 3  # the latest run's phases
    assert [a.text for a in overview.layout.annotations] == ["steady state", "switch-off, coasting"]  # start-up: 5 %
    run_up = figures.run_up(RUNS)
    assert len(run_up.data) == 2 * 3 and len(run_up.layout.shapes) == 2 * 3  # x, y, alpha; the run-up's end
    t = RUNS[0][1].column("t")
    assert max(run_up.data[0].x) <= 1.5 and min(run_up.data[0].x) == 0.0 and len(run_up.data[0].x) == np.sum(t <= 1.5)


def test_the_columns_figure_shows_each_column_over_its_window():
    number, o = RUNS[1]
    window = figures.default_window(o)
    assert window == (14.7, 15.0)
    fig = figures.columns(number, o, SCREEN, window)
    assert len(fig.data) == SCREEN.columns * (SCREEN.layers + 1) + 1  # the layers, the sieve; F_sieve
    assert all(14.7 - 1e-9 <= x <= 15.0 + 1e-9 for d in fig.data for x in d.x)
    first = fig.data[0]  # layer 1 of column 1 from its rest state, in mm
    sel = (o.samples[:, 0] >= 14.7 - 1e-9) & (o.samples[:, 0] <= 15 + 1e-9)
    q = o.sample(SCREEN.element(1, 1))
    np.testing.assert_allclose(first.y, 1e3 * (q[sel] - q[0]))


def test_the_table_has_the_summarys_numbers_as_the_main_job_prints_them():
    rows = figures.table(RUNS)
    assert rows[0][2:] == [figures.label(n, o) for n, o in RUNS]
    by_name = {r[0]: r[2:] for r in rows[1:]}
    for number, o in RUNS:
        printed = str(o.summary)
        for name, cells in by_name.items():
            if cells[number - 1] == "—":  # what the run did not measure, the summary says why
                assert f"{name}: not " in printed, (name, printed)
            elif name != "loop's wall time":
                assert cells[number - 1] in printed, (name, cells, printed)
    assert by_name["steady A_y"] == [f"{0.003 + 0.002:.5f}", f"{0.003 + 0.004:.5f}"]
    assert by_name["peak motor moment"] == ["60.0", "60.0"]


def explorer():
    return Explorer(Catalogue({"SuspendedScreen": SCREEN}, MOTOR))


def test_the_server_refuses_a_run_with_messages_and_pages_it_did_not_make():
    e, page = explorer(), "0" * 32
    status, going = e.start(page, "SuspendedScreen", texts(t_ramp="-1"), CHOICES)
    assert (status, going) == ("not run: t_ramp: must be at least 0 s", False)
    assert e.page(page).job is None and e.poll(page) == ("", 0, False)
    with pytest.raises(ValueError, match="no screen FMU named"):
        e.start(page, "../../etc/passwd", texts(), CHOICES)
    with pytest.raises(ValueError, match="not one the server made"):
        e.page("../x")


def test_a_finished_run_is_kept_with_at_most_the_last_runs():
    e, page = explorer(), "1" * 32
    for k in range(6):
        job = type("Finished", (), {"state": "done", "outcome": synthetic(0.1 * k), "elapsed": 1.0})
        e.page(page).job, e.page(page).job_model = job, SCREEN
        status, number, going = e.poll(page)
        assert number == k + 1 and not going and status.startswith(f"run #{k + 1}: simulated 30.00 s")
        assert e.poll(page) == (status, number, False)  # the same answer until something changes
    assert [n for n, _ in e.page(page).runs] == [3, 4, 5, 6]
    overview, _, text, rows = e.shown(page)
    assert text == str(e.page(page).runs[-1][1].summary) and len(rows[0]) == 2 + 4
    csv = e.csv(page, 6)["content"].splitlines()
    assert csv[0].split(",") == RUNS[0][1].names and len(csv) == 1 + len(RUNS[0][1].rows)
    assert math.isclose(float(csv[-1].split(",")[0]), 30.0)


def test_a_malformed_request_gets_an_error_response_not_a_traceback():
    client = make_app(Catalogue({"SuspendedScreen": SCREEN}, MOTOR)).server.test_client()
    assert client.get("/").status_code == 200
    for body in (b"\x00garbage{", b'{"output": "status.children"}', b'{"output": "x.y", "inputs": []}'):
        answer = client.post("/_dash-update-component", data=body, content_type="application/json")
        assert answer.status_code == 400, answer.status_code
        assert b"Traceback" not in answer.data and b'File "' not in answer.data


def fake_fmu(path, xml):
    """An archive holding only a modelDescription: enough for the catalogue, which only reads it."""
    with zipfile.ZipFile(path, "w") as archive:
        archive.write(xml, "modelDescription.xml")
    return path


def test_the_catalogue_offers_the_screen_fmus_found_by_name_and_nothing_else(tmp_path):
    package, extra = tmp_path / "package", tmp_path / "extra"
    package.mkdir()
    extra.mkdir()
    fake_fmu(package / "SuspendedScreen.fmu", SCREEN.path)
    fake_fmu(package / "InductionMotor.fmu", MOTOR.path)
    fake_fmu(extra / "SuspendedScreen.fmu", SCREEN.path)
    fake_fmu(extra / "SuspendedScreen_4x4.fmu", SCREEN.path)
    (extra / "notes.txt").write_text("not an FMU")
    found = Catalogue.find([extra], package, package / "InductionMotor.fmu")
    assert list(found.screens) == ["SuspendedScreen", "SuspendedScreen (extra)", "SuspendedScreen_4x4"]
    assert (found.screen("SuspendedScreen_4x4").columns, found.screen("SuspendedScreen_4x4").layers) == (4, 4)
    assert found.motor.variables["t_ramp"].low == 0.0
    with pytest.raises(ValueError, match="no screen FMU named '../extra/SuspendedScreen.fmu'"):
        found.screen("../extra/SuspendedScreen.fmu")
    with pytest.raises(ValueError, match="not a folder"):
        Catalogue.find([tmp_path / "missing"], package, package / "InductionMotor.fmu")
    with pytest.raises(ValueError, match="no SuspendedScreen"):
        Catalogue.find([], extra, extra / "InductionMotor.fmu")
