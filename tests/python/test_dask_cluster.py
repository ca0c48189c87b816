"""The reduced reproduction on a real Dask cluster: a `dask scheduler` and two `dask worker`
processes started apart on 127.0.0.1 from the project's venv (screen_fmu installed there, as a
wheel would install it on a cluster), sent the cases by `--scheduler`; its report equals the
local cluster's below the header's wall times."""

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from screen_fmu.reproduction import command

DASK = str(Path(sys.executable).parent / "dask")
START = 60.0  # s, the bound on the cluster's start


def wait_for(ready, what):
    deadline = time.monotonic() + START
    while not ready():
        assert time.monotonic() < deadline, f"{what} not ready within {START:g} s"
        time.sleep(0.2)


@pytest.fixture
def scheduler(tmp_path):
    """The address of a scheduler with two single-thread workers, all stopped after the test."""
    from distributed import Client

    file = tmp_path / "scheduler.json"
    options = ["--no-dashboard"]
    start = [DASK, "scheduler", "--host", "127.0.0.1", "--port", "0", "--scheduler-file", str(file), *options]
    processes = [subprocess.Popen(start, cwd=tmp_path, stderr=subprocess.DEVNULL)]
    try:
        wait_for(file.exists, "the scheduler")
        worker = [DASK, "worker", "--scheduler-file", str(file), "--nthreads", "1", *options]
        processes += [subprocess.Popen(worker, cwd=tmp_path, stderr=subprocess.DEVNULL) for _ in range(2)]
        address = json.loads(file.read_text())["address"]
        with Client(address) as client:
            client.wait_for_workers(2, timeout=START)
        yield address
    finally:
        for p in reversed(processes):
            p.terminate()
        for p in processes:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()


def report(tmp_path, name, fmu_path, *options):
    doc = tmp_path / name / "paper-reproduction.md"
    common = ["--reduced", "--no-cache", "--fmu", fmu_path, "--cache", str(tmp_path / name / "cache")]
    command.main([*common, "--doc", str(doc), *options])
    header, _, body = doc.read_text().partition("Every number below comes from that run.")
    return header, body


def test_the_reduced_reproduction_on_a_cluster_equals_the_local_one(scheduler, fmu_path, tmp_path):
    header, remote = report(tmp_path, "remote", fmu_path, "--scheduler", scheduler)
    assert f"scheduler {scheduler}" in header
    _, local = report(tmp_path, "local", fmu_path, "--workers", "2")
    assert remote and remote == local
