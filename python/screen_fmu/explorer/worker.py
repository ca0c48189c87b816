"""A case run in a process of its own (`Job`): the pair through `open_pair` and `Pair.run`, its
progress in simulated seconds in shared memory, a cancel flag it checks as it goes, and its
`Outcome` (the record, the summary, the columns' samples) or the message of what stopped it,
received by a thread of the server. The processes fork from a server process that imported the
package once (multiprocessing's forkserver), so a run starts in milliseconds and no thread of
the web server is ever forked (where there is no forkserver, Windows, each starts afresh)."""

import contextlib
import io
import multiprocessing
import threading
import time
from dataclasses import dataclass

import numpy as np

from screen_fmu.errors import ScreenFmuError
from screen_fmu.pair import open_pair, run_up_end

# Where there is no forkserver (Windows), each run's process starts afresh (spawn).
FORKSERVER = "forkserver" in multiprocessing.get_all_start_methods()
CONTEXT = multiprocessing.get_context("forkserver" if FORKSERVER else "spawn")
if FORKSERVER:
    CONTEXT.set_forkserver_preload(["screen_fmu.explorer.worker"])
CHECK_EVERY = 0.05  # s simulated between two looks at the cancel flag


class Cancelled(Exception):
    """The page cancelled the run."""


@dataclass
class Outcome:
    """What a finished run gave: the record's names and rows, the summary (`Pair.summary`),
    the case as run (its switch-off resolved), the screen's and the motor's parameters, the
    run-up's end, the loop's wall time, and the columns' outputs sampled at every
    communication point (`samples`, their names `sampled`, from t = 0)."""

    names: list
    rows: np.ndarray
    summary: object
    case: object
    screen: dict
    motor: dict
    run_up_end: float
    wall: float
    sampled: list
    samples: np.ndarray

    def column(self, name):
        return self.rows[:, self.names.index(name)]

    def sample(self, name):
        return self.samples[:, 1 + self.sampled.index(name)]


def simulate(case, screen_fmu, motor_fmu, sampled, progress, cancel, connection):
    """Runs the pair of `case` (in the worker process) and sends ("done", Outcome),
    ("cancelled", t) or ("error", message, t) through `connection`."""
    log = io.StringIO()
    try:
        with contextlib.redirect_stdout(log), open_pair(case, screen_fmu, motor_fmu) as pair:
            port = pair.screen.port(sampled)
            samples = [[0.0, *port.get()]]
            looked = [0.0]

            def step(t):
                progress.value = t
                samples.append([t, *port.get()])
                if t - looked[0] >= CHECK_EVERY:
                    looked[0] = t
                    if cancel.value:
                        raise Cancelled

            record = pair.run(step)
            outcome = Outcome(
                list(record.names),
                record.array(),
                pair.summary(record),
                pair.case,
                dict(pair.screen_parameters),
                dict(pair.motor_parameters),
                run_up_end(record, pair.motor_parameters),
                pair.wall,
                list(sampled),
                np.array(samples),
            )
        connection.send(("done", outcome))
    except Cancelled:
        connection.send(("cancelled", progress.value))
    except ScreenFmuError as e:  # a value the FMU refused: its text carries the FMU's reason
        connection.send(("error", str(e), progress.value))
    except Exception as e:  # anything else: what the FMUs logged last, and the exception
        logged = [line for line in log.getvalue().splitlines() if line.strip()]
        connection.send(("error", "; ".join([*logged[-3:], f"{type(e).__name__}: {e}"]), progress.value))
    finally:
        connection.close()


class Job:
    """One run in its own process; `state` is "running", "done", "cancelled" or "error", and
    `on_end(job)` is called (in a thread of the server) once it is no longer running."""

    def __init__(self, case, screen_fmu, motor_fmu, sampled=(), on_end=None):
        self.case, self.started, self.on_end = case, time.perf_counter(), on_end
        self.progress, self.cancel = CONTEXT.RawValue("d", 0.0), CONTEXT.RawValue("b", 0)
        receiving, sending = CONTEXT.Pipe(duplex=False)
        self.process = CONTEXT.Process(
            target=simulate,
            args=(case, str(screen_fmu), str(motor_fmu), list(sampled), self.progress, self.cancel, sending),
            daemon=True,
        )
        self.state, self.outcome, self.message, self.elapsed = "running", None, "", None
        self.process.start()
        sending.close()
        self.finished = threading.Event()
        threading.Thread(target=self._receive, args=(receiving,), daemon=True).start()

    def _receive(self, connection):
        try:
            answer = connection.recv()
        except EOFError:  # the process died without a word (killed, or crashed in an FMU)
            answer = ("error", f"the run's process ended with exit code {self.process.exitcode}", self.progress.value)
        except Exception as e:  # what it sent cannot be read here
            answer = ("error", f"the run's answer could not be read: {type(e).__name__}: {e}", self.progress.value)
        self.process.join()
        self.elapsed = time.perf_counter() - self.started
        if answer[0] == "done":
            self.outcome = answer[1]
        else:
            self.message = answer[1] if answer[0] == "error" else ""
        self.state = answer[0]
        self.finished.set()
        if self.on_end is not None:
            self.on_end(self)

    @property
    def simulated(self):
        return self.progress.value

    def stop(self, grace=2.0):
        """Asks the run to stop; kills its process if it has not within `grace` seconds."""
        self.cancel.value = 1
        if not self.finished.wait(grace):
            self.process.kill()
            self.finished.wait(grace)


def warm_in_background():
    """Starts the forkserver (it imports the package once), in a thread so that the page is
    served meanwhile, so that the first run starts fast."""

    def start():
        process = CONTEXT.Process(target=int)
        process.start()
        process.join()

    if FORKSERVER:
        threading.Thread(target=start, daemon=True).start()
