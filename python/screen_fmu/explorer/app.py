"""The explorer's page (Dash) and what it does on the server (`Explorer`): the inputs of a case
grouped as the Case is, a run in a worker process polled for its progress, cancelled on request,
the last KEEP runs of each page kept on the server and shown overlaid.

The callbacks are thin: each hands the page's values to an `Explorer` method, which only looks
names up among what the server found at start (the FMUs, the fields, the presets) and parses
numbers, and answers with what the page shows."""

import collections
import re
import tempfile
import threading
import uuid
from pathlib import Path

import flask
from dash import ALL, Dash, Input, Output, State, ctx, dcc, html, no_update

from screen_fmu import main_job, master
from screen_fmu.case import DRIVE_MODELS
from screen_fmu.errors import ScreenFmuError
from screen_fmu.explorer import figures, inputs
from screen_fmu.explorer.worker import Job
from screen_fmu.presets import codes

KEEP = 4  # the runs a page keeps, the latest last
PAGES = 32  # the pages the server remembers, the least recently seen forgotten first
PAGE_ID = re.compile(r"[0-9a-f]{32}")
DRIVES = {"kloss": "Kloss law", "dq": "dq, single cage", "double-cage": "dq, double cage"}
FIELD, MESSAGE = "field", "message"


class Page:
    """One open page: its runs [(number, Outcome)], its current job and the screen FMU it runs,
    its runs' count so far, its status line, and what its last runs show (made once)."""

    def __init__(self):
        self.runs, self.job, self.job_model, self.count, self.lock = [], None, None, 0, threading.RLock()
        self.status, self.shown = "", None
        self.models = {}  # the screen FMU (catalogue.Model) of each run by number


class Explorer:
    """The server's side of the page over the `catalogue.Catalogue` found at start."""

    def __init__(self, catalogue):
        self.catalogue = catalogue
        self.pages = collections.OrderedDict()
        self.lock = threading.Lock()

    def page(self, page_id):
        if not isinstance(page_id, str) or not PAGE_ID.fullmatch(page_id):
            raise ScreenFmuError("this page is not one the server made: reload it")
        with self.lock:
            page = self.pages.pop(page_id, None) or Page()
            self.pages[page_id] = page
            while len(self.pages) > PAGES:
                self.pages.popitem(last=False)
        return page

    def messages(self, fmu, texts, choices):
        """The message of each field by name ("" where it is fine)."""
        model = self.catalogue.screen(fmu)
        _, messages = inputs.read(texts, choices, model, self.catalogue.motor)
        return messages

    def start(self, page_id, fmu, texts, choices):
        """Starts the page's case in a worker process; the page's status line."""
        page, model = self.page(page_id), self.catalogue.screen(fmu)
        with page.lock:
            if page.job is not None:
                return "a run is going on: one at a time (cancel it first)", False
            case, messages = inputs.read(texts, choices, model, self.catalogue.motor)
            if messages:
                return "not run: " + "; ".join(f"{name}: {text}" for name, text in messages.items()), False
            page.job_model, page.status = model, "starting ..."
            page.job = Job(case, model.path, self.catalogue.motor.path, model.column_outputs(), self.concluder(page))
        return page.status, True

    def cancel(self, page_id):
        job = self.page(page_id).job
        if job is not None:
            job.stop()

    def poll(self, page_id):
        """The page's status line, the number of its latest run (0: none yet) and whether a run
        goes on. A page may miss an answer (it drops one overtaken by its next poll), so the
        answer is the page's state, the same until something changes."""
        page = self.page(page_id)
        with page.lock:
            job = page.job
            if job is not None and job.state == "running":
                page.status = f"running: simulated {job.simulated:.1f} s of at most {job.case.stop:g} s"
            elif job is not None:
                self.conclude(page, job)
            return page.status, page.count, page.job is not None

    def concluder(self, page):
        """What a job of `page` does as it ends: it concludes there (and the poll finds it done)."""
        return lambda job: self.conclude(page, job)

    @staticmethod
    def conclude(page, job):
        """Keeps what the page's job `job` gave once it has ended, and makes what it shows."""
        with page.lock:
            if page.job is not job:
                return
            page.job, page.status = None, Explorer.ended(page, job)
            if job.state == "done":
                page.shown = (page.count, made(page.runs))

    @staticmethod
    def ended(page, job):
        """Keeps what a job that has ended gave; its status line."""
        if job.state == "cancelled":
            return f"cancelled at t = {job.simulated:.2f} s; nothing kept"
        if job.state == "error":
            return f"the run failed at t = {job.simulated:.2f} s: {job.message}"
        page.count += 1
        page.runs = [*page.runs, (page.count, job.outcome)][-KEEP:]
        page.models = {n: page.models.get(n, page.job_model) for n, _ in page.runs}
        o = job.outcome
        return (
            f"run #{page.count}: simulated {float(o.column('t')[-1]):.2f} s in {job.elapsed:.2f} s "
            f"(the co-simulation loop {o.wall:.2f} s)"
        )

    def shown(self, page_id):
        """The overview, the run-up, the latest summary as the main job prints it and the table
        of the page's runs (made once for each latest run)."""
        page = self.page(page_id)
        with page.lock:
            if page.shown is None or page.shown[0] != page.count:
                page.shown = (page.count, made(page.runs))
            return page.shown[1]

    def columns(self, page_id, number, fmu_window):
        """The columns' figure of run `number` of the page over the window (from, to) texts."""
        page = self.page(page_id)
        runs = dict(page.runs)
        if number not in runs:
            return figures.empty("no run yet")
        o = runs[number]
        window = list(figures.default_window(o))
        for k, text in enumerate(fmu_window):
            try:
                window[k] = float(text)
            except (TypeError, ValueError):
                pass
        if window[1] <= window[0]:
            return figures.empty("no window: give its start before its end")
        return figures.columns(number, o, page.models[number], window)

    def csv(self, page_id, number):
        """The record of run `number` as the main job writes it (`main_job.write_csv`)."""
        runs = dict(self.page(page_id).runs)
        if number not in runs:
            return None
        o = runs[number]
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / "run.csv"
            main_job.write_csv(master.Record(o.names, o.rows.tolist()), path)
            return {"content": path.read_text(), "filename": f"screen-fmu-run{number}.csv"}


def made(runs):
    """What runs show: the overview, the run-up, the latest summary as the main job prints it
    and the table."""
    return figures.overview(runs), figures.run_up(runs), str(runs[-1][1].summary), figures.table(runs)


def field_row(field, models):
    """A field: its label, its input (empty: the FMU's start value, shown as the placeholder),
    its unit and bounds, and its message."""
    v = inputs.declared(field, models)
    low, high, above = inputs.bounds(field, models)
    unit = inputs.unit(field, models)
    limits = " ".join(
        part
        for part in (
            f"{'>' if above else '≥'} {low:g}" if low is not None else "",
            f"≤ {high:g}" if high is not None else "",
        )
        if part
    )
    placeholder = f"{v.start:g} (the FMU's)" if v is not None and v.start is not None else ""
    value = "" if field.initial is None else f"{field.initial:g}"
    return html.Div(
        [
            html.Label(field.label, style={"width": "44%"}, title=v.description if v else ""),
            dcc.Input(
                id={"role": FIELD, "name": field.name},
                className=f"field-{field.name}",
                type="text",
                value=value,
                placeholder=placeholder,
                debounce=False,
                style={"width": "30%"},
            ),
            html.Span(f" {unit} {limits}".rstrip(), style={"fontSize": "11px", "color": "#555", "width": "26%"}),
            html.Div(id={"role": MESSAGE, "name": field.name}, className=f"message-{field.name}", style=MESSAGE_STYLE),
        ],
        style={"display": "flex", "flexWrap": "wrap", "alignItems": "center", "margin": "3px 0"},
    )


MESSAGE_STYLE = {"width": "100%", "color": "#b00020", "fontSize": "12px"}
GROUP_STYLE = {"border": "1px solid #ddd", "borderRadius": "4px", "padding": "4px 8px", "margin": "6px 0"}


def group(title, children):
    return html.Fieldset(
        [html.Legend(title, style={"fontSize": "13px", "fontWeight": "bold"}), *children], style=GROUP_STYLE
    )


def machine_rows(model, motor):
    models = {"screen": model, "motor": motor}
    return [field_row(f, models) for f in inputs.groups(model)["machine"]]


def inputs_panel(catalogue, fmu):
    model, motor = catalogue.screen(fmu), catalogue.motor
    models = {"screen": model, "motor": motor}
    rows = inputs.groups(model)
    preset = dcc.Dropdown(
        id="preset",
        options=[{"label": "none: the FMU's parameters", "value": inputs.NO_PRESET}]
        + [{"label": f"{name} (with the Kloss law and its drive constants)", "value": name} for name in codes()],
        value=inputs.NO_PRESET,
        clearable=False,
    )
    return [
        group(
            "machine",
            [
                html.Div("preset", style={"fontSize": "12px"}),
                preset,
                html.Div(machine_rows(model, motor), id="machine-fields"),
            ],
        ),
        group(
            "drive",
            [
                dcc.RadioItems(
                    id="drive",
                    options=[{"label": DRIVES[k], "value": k} for k in DRIVE_MODELS],
                    value=inputs.initial_choices()["drive"],
                    inline=True,
                )
            ],
        ),
        group("supply program", [field_row(f, models) for f in rows["supply"]]),
        group(
            "communication steps and stop",
            [field_row(f, models) for f in rows["steps and stop"]]
            + [
                dcc.Checklist(
                    id="derivatives",
                    options=[{"label": " inputs extrapolated with output derivatives", "value": "on"}],
                    value=["on"],
                )
            ],
        ),
    ]


BUTTON = {"margin": "4px 6px 4px 0", "padding": "6px 14px"}


def layout(catalogue):
    """The page, made anew for each visit (its own id)."""
    first = next(iter(catalogue.screens))
    return html.Div(
        [
            dcc.Store(id="page", data=uuid.uuid4().hex),
            dcc.Store(id="latest"),
            dcc.Interval(id="poll", interval=250, disabled=True),
            dcc.Download(id="download"),
            html.Div(
                [
                    html.H3("screen-fmu explorer: the suspended screen and its drive", style={"margin": "4px 0"}),
                    html.Div("FMU", style={"fontSize": "12px"}),
                    dcc.Dropdown(id="fmu", options=list(catalogue.screens), value=first, clearable=False),
                    html.Div(inputs_panel(catalogue, first), id="inputs"),
                    html.Button("Run", id="run", style=BUTTON),
                    html.Button("Cancel", id="cancel", disabled=True, style=BUTTON),
                    html.Button("CSV of the latest run", id="csv", style=BUTTON),
                    html.Div(id="status", style={"fontSize": "13px", "margin": "6px 0", "minHeight": "2em"}),
                ],
                style={
                    "width": "380px",
                    "flex": "none",
                    "padding": "8px",
                    "fontFamily": "sans-serif",
                    "fontSize": "13px",
                },
            ),
            html.Div(
                [
                    html.Pre(id="summary-text", style={"fontSize": "12px", "background": "#f6f6f6", "padding": "6px"}),
                    html.Table(id="summary-table", style={"fontSize": "12px", "borderCollapse": "collapse"}),
                    dcc.Graph(id="overview", figure=figures.empty("no run yet")),
                    dcc.Graph(id="run-up", figure=figures.empty("no run yet")),
                    html.Div(
                        [
                            html.Span("columns of run "),
                            dcc.Dropdown(id="columns-run", options=[], style={"width": "90px"}, clearable=False),
                            html.Span(" over t from "),
                            dcc.Input(
                                id="window-from", type="text", placeholder="t_off - 0.3", style={"width": "80px"}
                            ),
                            html.Span(" to "),
                            dcc.Input(id="window-to", type="text", placeholder="t_off", style={"width": "80px"}),
                            html.Span(" s"),
                        ],
                        style={"display": "flex", "alignItems": "center", "gap": "4px", "fontSize": "13px"},
                    ),
                    dcc.Graph(id="columns", figure=figures.empty("no run yet")),
                ],
                style={"flex": "1", "minWidth": "0", "padding": "8px", "fontFamily": "sans-serif"},
            ),
        ],
        style={"display": "flex"},
    )


def table_rows(rows):
    cell = {"border": "1px solid #ccc", "padding": "2px 6px", "textAlign": "right"}
    if not rows:
        return []
    head = html.Tr([html.Th(text, style=cell) for text in rows[0]])
    return [head] + [html.Tr([html.Td(text, style=cell) for text in row]) for row in rows[1:]]


def texts_of(states):
    """The fields' texts by name from a pattern-matching State's entries."""
    return {s["id"]["name"]: s.get("value") for s in states if isinstance(s.get("id"), dict)}


def choices_of(drive, preset, derivatives):
    return {"drive": drive, "preset": preset, "derivatives": bool(derivatives)}


def refuse_malformed(callbacks):
    """A callback request whose body is not one of the page's `callbacks` (a JSON object naming
    the output of one, with lists of inputs and states) gets 400 before Dash reads it."""
    if flask.request.method != "POST" or not flask.request.path.endswith("/_dash-update-component"):
        return None
    body = flask.request.get_json(silent=True)
    well_formed = (
        isinstance(body, dict)
        and body.get("output") in callbacks
        and all(isinstance(body.get(k, []), list) for k in ("inputs", "state", "changedPropIds"))
    )
    return None if well_formed else ("not a callback request", 400, {"Content-Type": "text/plain"})


def make_app(catalogue):
    """The Dash app of the explorer over `catalogue`, its assets served from the package."""
    explorer = Explorer(catalogue)
    app = Dash(__name__, title="screen-fmu explorer", serve_locally=True, update_title=None)
    app.layout = lambda: layout(catalogue)
    app.explorer = explorer
    app.server.before_request(lambda: refuse_malformed(app.callback_map))
    app.server.register_error_handler(ScreenFmuError, lambda e: (str(e), 400, {"Content-Type": "text/plain"}))
    form_callbacks(app, explorer, catalogue)
    run_callback(app, explorer)
    result_callbacks(app, explorer)
    return app


def form_callbacks(app, explorer, catalogue):
    """The form's callbacks: the machine's fields of the chosen FMU, each field's message."""

    @app.callback(Output("machine-fields", "children"), Input("fmu", "value"), prevent_initial_call=True)
    def machine(fmu):
        return machine_rows(catalogue.screen(fmu), catalogue.motor)

    @app.callback(
        Output({"role": MESSAGE, "name": ALL}, "children"),
        Input({"role": FIELD, "name": ALL}, "value"),
        Input("drive", "value"),
        Input("preset", "value"),
        State("fmu", "value"),
    )
    def validate(_, drive, preset, fmu):
        texts = texts_of(ctx.inputs_list[0])
        messages = explorer.messages(fmu, texts, choices_of(drive, preset, True))
        return [messages.get(name, "") for name in texts]


def run_callback(app, explorer):
    """The callback of the run, cancel and poll events, and of what an ended run shows."""

    @app.callback(
        Output("status", "children"),
        Output("poll", "disabled"),
        Output("run", "disabled"),
        Output("cancel", "disabled"),
        Output("latest", "data"),
        Output("overview", "figure"),
        Output("run-up", "figure"),
        Output("summary-text", "children"),
        Output("summary-table", "children"),
        Output("columns-run", "options"),
        Output("columns-run", "value"),
        Input("run", "n_clicks"),
        Input("cancel", "n_clicks"),
        Input("poll", "n_intervals"),
        State("page", "data"),
        State("latest", "data"),
        State("fmu", "value"),
        State({"role": FIELD, "name": ALL}, "value"),
        State("drive", "value"),
        State("preset", "value"),
        State("derivatives", "value"),
        prevent_initial_call=True,
    )
    def control(_run, _cancel, _poll, page_id, latest, fmu, _texts, drive, preset, derivatives):
        """Starts a run, cancels it, or polls it; when it has ended, what it shows."""
        unchanged = (no_update,) * 7
        try:
            if ctx.triggered_id == "run":
                texts = texts_of(ctx.states_list[3])
                status, going = explorer.start(page_id, fmu, texts, choices_of(drive, preset, derivatives))
                return status, not going, going, not going, *unchanged
            if ctx.triggered_id == "cancel":
                explorer.cancel(page_id)
            status, number, going = explorer.poll(page_id)
        except ScreenFmuError as e:
            return str(e), True, False, True, *unchanged
        if going or number == (latest or 0):
            return status, not going, going, not going, *unchanged
        overview, run_up, text, rows = explorer.shown(page_id)
        numbers = [{"label": f"#{n}", "value": n} for n, _ in explorer.page(page_id).runs]
        return status, True, False, True, number, overview, run_up, text, table_rows(rows), numbers, number


def result_callbacks(app, explorer):
    """The callbacks of a shown run: its columns' figure over a window, its CSV download."""

    @app.callback(
        Output("columns", "figure"),
        Input("columns-run", "value"),
        Input("window-from", "value"),
        Input("window-to", "value"),
        State("page", "data"),
        prevent_initial_call=True,
    )
    def columns(number, start, end, page_id):
        return explorer.columns(page_id, number, (start, end))

    @app.callback(
        Output("download", "data"),
        Input("csv", "n_clicks"),
        State("page", "data"),
        State("latest", "data"),
        prevent_initial_call=True,
    )
    def download(_, page_id, number):
        return explorer.csv(page_id, number) or no_update
