"""The explorer in a real browser: `screen-fmu serve` started on a free port in a
subprocess, driven through selenium in Debian's headless Chromium (/usr/bin/chromium and
/usr/bin/chromedriver, so Selenium Manager downloads nothing; every host but 127.0.0.1
unresolvable, so the page must do with what the server serves). It runs cases from the page
and holds what the page shows against the Python API's answer for the same case."""

import re
import subprocess
import sys
import time
import urllib.error
import urllib.request
from dataclasses import replace
from pathlib import Path

import pytest

from screen_fmu import DEFAULT, Supply, open_pair
from screen_fmu.explorer.browser import Page, chromium

START_BOUND = 10.0  # s from the command to an interactive page, a bound for a loaded machine (measured: ~1-2 s)


@pytest.fixture(scope="module")
def server(fmu_path, motor_path, driver):
    """The explorer's address, the instant its command started (the browser already up) and its
    process."""
    started = time.perf_counter()
    process = subprocess.Popen(
        [Path(sys.executable).parent / "screen-fmu", "serve", "--port", "0"], stdout=subprocess.PIPE, text=True
    )
    line = process.stdout.readline()
    found = re.search(r"http://127\.0\.0\.1:[0-9]+/", line)
    assert found, f"the explorer printed {line!r}"
    yield found.group(0), started, process
    process.terminate()
    process.wait(10)


@pytest.fixture(scope="module")
def downloads(tmp_path_factory):
    return tmp_path_factory.mktemp("downloads")


@pytest.fixture(scope="module")
def driver(tmp_path_factory, downloads):
    browser = chromium(tmp_path_factory.mktemp("profile"), downloads=downloads)
    browser.get("about:blank")  # the browser's own first navigation, before the server starts
    yield browser
    browser.quit()


@pytest.fixture
def page(server, driver):
    """The explorer's page, loaded afresh (a page of its own on the server)."""
    return Page(driver, server[0], timeout=120)


def api_summary(case):
    with open_pair(case) as pair:
        return str(pair.summary(pair.run()))


def test_the_page_is_interactive_soon_and_loads_from_the_server_only(server, driver):
    url, started, _ = server
    page = Page(driver, url)
    elapsed = time.perf_counter() - started
    print(f"the command to an interactive page: {elapsed:.2f} s")
    assert elapsed < START_BOUND
    page.wait(lambda: any("plotly" in name for name in page.resources()))  # the figures' library, loaded late
    loaded = page.resources()
    assert loaded and all(name.startswith(url) for name in loaded), loaded


def test_a_run_shows_the_python_apis_summary_of_the_same_case(page):
    page.set("feed_ratio", "0.3")
    status = page.run()
    print(f"a run of feed 0.3 from the click to its figures: {page.seconds():.2f} s ({status})")
    assert status.startswith("run #1: simulated"), status
    assert page.summary() == api_summary(DEFAULT.with_screen({"feed_ratio": 0.3}))
    assert page.traces("overview")[0].startswith("#1: m_n 11 kg, feed 0.3, double-cage")
    assert len(page.traces("run-up")) == 3
    page.wait(lambda: "layer 1" in page.traces("columns"))
    columns = page.traces("columns")
    assert columns.count("sieve under the column") == 4 and "feed's load on the sieve F_sieve" in columns
    assert page.title("columns").startswith("run #1, 14.7 s to 15 s: ")  # the 0.3 s before the switch-off
    page.type("#window-from", "12")
    page.type("#window-to", "12.5")
    page.wait(lambda: page.title("columns").startswith("run #1, 12 s to 12.5 s: "))
    assert "(51 communication points)" in page.title("columns")  # every 10 ms in the steady state


def test_a_value_out_of_bounds_has_its_message_and_nothing_runs(page):
    page.set("t_ramp", "-1")
    page.wait(lambda: page.message("t_ramp") == "must be at least 0 s")
    page.set("m_n", "eleven")
    page.wait(lambda: page.message("m_n") == "'eleven' is not a number")
    page.click("run")
    page.wait(lambda: page.status().startswith("not run:"))
    assert page.status() == "not run: m_n: 'eleven' is not a number; t_ramp: must be at least 0 s"
    assert page.summary() == ""


def test_two_runs_are_both_in_the_figures_and_the_table(page):
    status = page.run()
    job = float(re.match(r"run #1: simulated [0-9.]+ s in ([0-9.]+) s", status).group(1))
    print(f"the default case from the click to its figures: {page.seconds():.2f} s, the run's process {job:.2f} s")
    page.set("feed_ratio", "0.4")
    assert page.run().startswith("run #2")
    names = set(page.traces("overview"))
    assert {n.split(",")[0] for n in names} == {"#1: m_n 11 kg", "#2: m_n 11 kg"}
    assert any("feed 0.2" in n for n in names) and any("feed 0.4" in n for n in names)
    header = page.find("#summary-table tr").text
    assert "#1: m_n 11 kg, feed 0.2" in header and "#2: m_n 11 kg, feed 0.4" in header


def test_a_long_run_is_cancelled_and_the_server_takes_the_next(page):
    page.set("t_off", "900")  # some 6 s of loop: long enough to be cancelled on its way
    page.set("stop", "960")
    page.click("run")
    page.wait(lambda: float(re.match(r"running: simulated ([0-9.]+) s", page.status()).group(1)) > 1.0)
    page.click("cancel")
    page.wait(lambda: page.status().startswith("cancelled at t = "))
    assert float(re.match(r"cancelled at t = ([0-9.]+) s", page.status()).group(1)) < 900
    assert page.summary() == ""
    page.set("t_off", "")
    page.set("stop", "120")
    assert page.run().startswith("run #1: simulated 47.9")


def test_an_fmu_error_shows_its_message_and_the_server_goes_on(page):
    page.set("t_on", "5")
    page.set("t_off", "2")
    status = page.run()
    assert status.startswith("the run failed at t = 0.00 s: "), status
    assert "fmi2ExitInitializationMode" in status and "t_off = 2 must not precede t_on = 5" in status, status
    page.set("t_on", "")
    page.set("t_off", "")
    assert page.run().startswith("run #1")
    assert page.summary() == api_summary(replace(DEFAULT, supply=Supply()))


def test_the_record_downloads_as_the_main_jobs_csv_and_the_page_saves_a_screenshot(page, driver, downloads, tmp_path):
    page.run()
    page.click("csv")
    csv = downloads / "screen-fmu-run1.csv"
    page.wait(lambda: csv.is_file() and csv.read_text().endswith("\n"))
    with open_pair(DEFAULT) as pair:
        record = pair.run()
    lines = csv.read_text().splitlines()
    assert lines[0].split(",") == record.names and len(lines) == 1 + len(record.rows)
    assert [float(v) for v in lines[-1].split(",")] == pytest.approx(record.rows[-1], rel=1e-12, abs=1e-15)
    shot = tmp_path / "explorer.png"
    assert driver.save_screenshot(str(shot))
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and shot.stat().st_size > 50_000


def test_a_malformed_request_gets_an_error_response_not_a_traceback(server):
    url = server[0]
    malformed = (b"\x00 garbage {", b'{"output": "status.children", "inputs": 3}', b"[]")
    unknown = b'{"output": "nothing..children", "outputs": {"id": "nothing", "property": "children"}, "inputs": []}'
    for body in (*malformed, unknown):
        request = urllib.request.Request(
            url + "_dash-update-component", data=body, headers={"Content-Type": "application/json"}
        )
        with pytest.raises(urllib.error.HTTPError) as refused:
            urllib.request.urlopen(request, timeout=10)
        answer = refused.value.read()
        assert refused.value.code == 400 and b"Traceback" not in answer and b'File "' not in answer, answer
    with urllib.request.urlopen(url, timeout=10) as still:
        assert still.status == 200
