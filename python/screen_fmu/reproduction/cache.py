"""Running the cases on Dask, each at most once, cached on disk by case and the FMUs' hashes."""

import hashlib
import os
import pickle
import shutil
import sys
import tempfile
from pathlib import Path

from screen_fmu.errors import ScreenFmuError
from screen_fmu.reproduction import cases
from screen_fmu.reproduction.plan import key

# The package, which the scheduler and the workers of a cluster import as installed there.
PACKAGE = Path(__file__).resolve().parent.parent
# The form of the cases' results, part of their cache key: a change of what a kind returns (the
# transients' steady amplitudes A_x, A_y: 2; the results as dataclasses of `cases`: 3) leaves the
# older entries unread.
RESULTS_FORM = "3"
# The order the cases are submitted in, by kind.
ORDER = {"transient": 0, "half_turn": 1, "half_turn_trial": 2, "steady": 3}


class Runner:
    """Runs specs on a Dask client, each at most once, cached on disk by case and FMU hashes."""

    def __init__(self, client, fmu_ref, fmu_sha, cache_dir, use_cache):
        self.client, self.fmu_ref, self.fmu_sha = client, fmu_ref, fmu_sha
        self.cache_dir, self.use_cache = cache_dir, use_cache
        self.results = {}
        self.ran = 0
        self.cached = 0
        self._defaults = None

    def defaults(self):
        """The FMUs' start values (screen, motor) the cases' factors apply to: read here from
        local FMUs, or by a worker of a remote cluster from the FMUs it was given."""
        if self._defaults is None:
            if all(isinstance(f, str | os.PathLike) for f in self.fmu_ref):
                self._defaults = cases.defaults(*self.fmu_ref)
            else:
                self._defaults = self.client.submit(cases.defaults, *self.fmu_ref, pure=False).result()
        return self._defaults

    def _path(self, spec):
        text = RESULTS_FORM + self.fmu_sha + spec.text()
        return self.cache_dir / (hashlib.sha256(text.encode()).hexdigest()[:24] + ".pkl")

    def run(self, specs, desc):
        from distributed import as_completed
        from tqdm import tqdm

        todo = []
        seen = set()
        for s in specs:
            k = key(s)
            if k in self.results or k in seen:
                continue
            seen.add(k)
            path = self._path(k)
            if self.use_cache and path.exists():
                with open(path, "rb") as f:
                    self.results[k] = pickle.load(f)
                self.cached += 1
            else:
                todo.append(s)
        if not todo:
            return self.results
        todo.sort(key=lambda s: ORDER.get(s.kind, len(ORDER)))
        with tqdm(total=len(todo), desc=desc, unit="case", file=sys.stderr, disable=not todo) as bar:
            defaults = self.defaults()
            groups = cases.tasks(todo)
            futures = {}
            for group in groups:
                tasks = [cases.task_of(s, defaults) for s in group]
                futures[self.client.submit(cases.run_tasks, tasks, self.fmu_ref, pure=False)] = group
            for fut in as_completed(futures):
                for s, result in zip(futures[fut], fut.result()):
                    k = key(s)
                    self.results[k] = result
                    self.ran += 1
                    self.cache_dir.mkdir(parents=True, exist_ok=True)
                    with open(self._path(k), "wb") as f:
                        pickle.dump(result, f)
                    bar.update(1)
        return self.results


def private_copies(fmu, motor_fmu):
    """Copies of the FMUs in a temporary folder (they may be rebuilt while the cases run), and
    their sha256."""
    tmp = Path(tempfile.mkdtemp(prefix="reproduce-"))
    copies = (tmp / "SuspendedScreen.fmu", tmp / "InductionMotor.fmu")
    for source, copy in zip((fmu, motor_fmu), copies):
        shutil.copy(source, copy)
    return tmp, copies, tuple(hashlib.sha256(f.read_bytes()).hexdigest() for f in copies)


def make_client(scheduler, workers, fmu_copies):
    """A Dask client (of the scheduler at `scheduler`, or of a local cluster of `workers`
    processes), the local cluster (or None) and the FMUs as the workers get them."""
    from distributed import Client, LocalCluster

    if scheduler:
        client = Client(scheduler)
        try:
            check_cluster(client, scheduler)
        except ScreenFmuError:
            client.close()
            raise
        fmu_ref = tuple(client.scatter([f.read_bytes() for f in fmu_copies], broadcast=True))
        return client, None, fmu_ref
    cluster = LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=40
    )
    return Client(cluster), cluster, tuple(str(f) for f in fmu_copies)


def sources_hash():
    """The sha256 of the Python sources of the package screen_fmu as this process would import
    it (None: not installed). Defined inside a function, it is sent to a cluster's processes
    by value, so that they run it without importing screen_fmu."""

    def installed():
        import hashlib
        import importlib.util
        from pathlib import Path

        spec = importlib.util.find_spec("screen_fmu")
        if spec is None or not spec.submodule_search_locations:
            return None
        package = Path(next(iter(spec.submodule_search_locations)))
        digest = hashlib.sha256()
        for module in sorted(package.rglob("*.py")):
            digest.update(str(module.relative_to(package)).encode() + b"\0" + module.read_bytes())
        return digest.hexdigest()

    return installed


def check_cluster(client, scheduler):
    """A ScreenFmuError unless the scheduler and every worker import the same screen_fmu as
    this process (its sources and the data it reads installed there, e.g. from the wheel)."""
    ours = sources_hash()()
    theirs = {"the scheduler": client.run_on_scheduler(sources_hash())} | client.run(sources_hash())
    other = sorted(where for where, found in theirs.items() if found != ours)
    if other:
        raise ScreenFmuError(
            f"the Dask cluster at {scheduler} imports another screen_fmu than this one, or none, on "
            f"{', '.join(other)}: install this one there, the same wheel as here (scripts/build-wheel; pip install "
            "'screen_fmu-<version>-<tags>.whl[reproduction]') or this checkout's editable install"
        )
