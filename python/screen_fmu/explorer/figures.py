"""The explorer's figures of its last runs (`worker.Outcome`s, each with its number), overlaid
one colour a run: the main job's panels (`main_plot.PANELS`: speed, amplitudes per revolution,
running maxima) with the latest run's phases shaded, the run-up with its end marked, the feed
columns' normal motion against the sieve's over a window, and the summary table, the figures of
`summary.Summary` as the main job prints them, one column a run."""

import numpy as np
import plotly.graph_objects as go
from plotly.colors import qualitative
from plotly.subplots import make_subplots

from screen_fmu import main_plot
from screen_fmu.pair import RUN_UP

COLOURS = qualitative.Plotly
DASHES = ("solid", "dash", "dot")
POINTS = 1500  # the overview's samples per curve at most (its curves are smooth or steps)
# The summary's rows: Summary.flat()'s names, their labels, units and the main job's formats.
ROWS = [
    ("A_x", "steady A_x", "m", ".5f"),
    ("A_y", "steady A_y", "m", ".5f"),
    ("omega", "steady omega", "rad/s", ".2f"),
    ("k_p", "throw number k_p", "", ".2f"),
    ("v_transport", "transport velocity", "m/s", ".3f"),
    *[
        (f"{q}_{phase}", f"{phase.replace('_', '-')} maximum {q}", u, ".5f")
        for phase in ("start_up", "coasting")
        for q, u in (("x", "m"), ("y", "m"), ("alpha", "rad"))
    ],
    ("coasting_time", "coasting time", "s", ".2f"),
    ("M_peak", "peak motor moment", "N.m", ".1f"),
    ("I_peak", "peak stator current", "A", ".1f"),
]


def colour(number):
    return COLOURS[(number - 1) % len(COLOURS)]


def label(number, outcome):
    """A run's name in the figures and the table: its number and what sets it apart."""
    p, c = outcome.screen, outcome.case
    return f"#{number}: m_n {p['m_n']:g} kg, feed {p['feed_ratio']:g}, {c.drive.model}, off at {c.t_off:g} s"


def thin(t, n=POINTS):
    """Indices of at most about `n` points of the times `t`, evenly over the run, the last kept."""
    if len(t) <= n:
        return np.arange(len(t))
    return np.unique(np.append(np.searchsorted(t, np.linspace(t[0], t[-1], n)), len(t) - 1))


def layout(fig, title, height):
    fig.update_layout(
        title={"text": title, "x": 0.01, "font": {"size": 14}},
        height=height,
        margin={"l": 70, "r": 20, "t": 50, "b": 40},
        legend={"orientation": "h", "y": -0.06, "font": {"size": 11}},
        template="plotly_white",
        uirevision="keep",
    )
    return fig


def overview(runs):
    """The main job's panels over whole runs `runs` ([(number, Outcome)], the latest last)."""
    fig = make_subplots(rows=len(main_plot.PANELS), cols=1, shared_xaxes=True, vertical_spacing=0.03)
    for number, o in runs:
        t = o.column("t")
        keep = thin(t)
        for row, (curves, _) in enumerate(main_plot.PANELS, start=1):
            for (name, legend), dash in zip(curves, DASHES):
                hover = f"#{number} {legend}: %{{y:.5g}} at %{{x:.2f}} s"
                run_trace(fig, number, o, (t[keep], o.column(name)[keep]), row, hover, dash)
    for row, (curves, axis) in enumerate(main_plot.PANELS, start=1):
        lines = ", ".join(f"{legend} {dash}" for (_, legend), dash in zip(curves, DASHES)) if len(curves) > 1 else ""
        fig.update_yaxes(title_text=axis + (f"<br><sub>{lines}</sub>" if lines else ""), row=row, col=1)
    if runs:
        shade(fig, runs[-1][1])
    fig.update_xaxes(title_text="t [s]", row=len(main_plot.PANELS), col=1)
    return layout(fig, "speed, amplitudes per revolution, running maxima (the latest run's phases shaded)", 820)


def run_trace(fig, number, o, xy, row, hover, dash="solid"):
    """A curve `xy` of run `number` in its colour on row `row`, in the legend once (row 1)."""
    fig.add_trace(
        go.Scatter(
            x=xy[0],
            y=xy[1],
            mode="lines",
            line={"color": colour(number), "dash": dash, "width": 1.1},
            name=label(number, o),
            legendgroup=str(number),
            showlegend=row == 1,
            hovertemplate=hover + "<extra></extra>",
        ),
        row=row,
        col=1,
    )


def shade(fig, o):
    """The phases of run `o` as the main job shades them: start-up, steady state, coasting
    (named where there is room)."""
    t = o.column("t")
    window = main_plot.run_up_window(o.motor, o.case.steps, o.run_up_end)
    for (a, b), fill, name in (
        ((t[0], window[1]), "orange", "start-up"),
        ((window[1], o.case.t_off), "green", "steady state"),
        ((o.case.t_off, t[-1]), "blue", "switch-off, coasting"),
    ):
        if b > a:
            named = {"annotation_text": name, "annotation_position": "top left", "annotation_font_size": 10}
            roomy = b - a > 0.1 * (t[-1] - t[0])
            fig.add_vrect(
                x0=a, x1=b, fillcolor=fill, opacity=0.07, line_width=0, row=1, col=1, **(named if roomy else {})
            )


RUN_UP_ROWS = (("x", "x - x0 [mm]"), ("y", "y - y0 [mm]"), ("alpha", "alpha - alpha0 [mrad]"))


def run_up(runs):
    """x, y and alpha from rest over each run's run-up window (`main_plot.run_up_window`), the
    instant it reaches RUN_UP of the synchronous speed dashed: the passage through the
    suspension's resonances."""
    fig = make_subplots(rows=3, cols=1, shared_xaxes=True, vertical_spacing=0.04)
    for number, o in runs:
        t = o.column("t")
        a, b = main_plot.run_up_window(o.motor, o.case.steps, o.run_up_end)
        sel = (t >= a) & (t <= b + 1e-9)
        for row, (name, axis) in enumerate(RUN_UP_ROWS, start=1):
            q = o.column(name)
            hover = f"#{number} {axis}: %{{y:.4g}} at %{{x:.3f}} s"
            run_trace(fig, number, o, (t[sel], 1e3 * (q[sel] - q[0])), row, hover)
            if np.isfinite(o.run_up_end):
                fig.add_vline(
                    x=o.run_up_end, line={"color": colour(number), "dash": "dash", "width": 1}, row=row, col=1
                )
            fig.update_yaxes(title_text=axis, row=row, col=1)
    fig.update_xaxes(title_text="t [s]", row=3, col=1)
    title = f"run-up: the deviation from rest to {100 * RUN_UP:g} % of the synchronous speed (dashed), every point"
    return layout(fig, title, 560)


def default_window(o, length=0.3):
    """The steady window the columns' figure starts with: the `length` s before the switch-off."""
    end = min(o.case.t_off, float(o.column("t")[-1]))
    return max(0.0, end - length), end


def columns(number, o, model, window):
    """The normal displacements of the feed elements of each column (layer i from the sieve up)
    against the sieve's under it, each from its rest state, and the feed's load on the sieve,
    over `window` (s) of run `o` (the paper's Figs. 6–15), at the run's communication points."""
    t = o.samples[:, 0]
    sel = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)
    rows = model.columns + 1
    fig = make_subplots(rows=rows, cols=1, shared_xaxes=True, vertical_spacing=0.02)
    for j in range(1, model.columns + 1):
        for i in range(1, model.layers + 1):
            trace(fig, t, o, model.element(i, j), sel, j, COLOURS[(i - 1) % len(COLOURS)], f"layer {i}", j == 1)
        trace(fig, t, o, f"y_sieve{j}", sel, j, "black", "sieve under the column", j == 1, "dash")
        fig.update_yaxes(title_text=f"column {j} [mm]", row=j, col=1)
    if "F_sieve" in o.sampled:
        fig.add_trace(
            go.Scatter(
                x=t[sel],
                y=o.sample("F_sieve")[sel],
                mode="lines+markers",
                marker={"size": 3},
                line={"color": "firebrick", "width": 1},
                name="feed's load on the sieve F_sieve",
                showlegend=True,
            ),
            row=rows,
            col=1,
        )
        fig.update_yaxes(title_text="F_sieve [N]", row=rows, col=1)
    fig.update_xaxes(title_text="t [s]", row=rows, col=1)
    title = (
        f"run #{number}, {window[0]:g} s to {window[1]:g} s: the feed columns' normal motion against the "
        f"sieve's, from rest ({int(sel.sum())} communication points)"
    )
    return layout(fig, title, 160 * rows + 120)


def trace(fig, t, o, name, sel, row, line_colour, legend, shown, dash="solid"):
    if name not in o.sampled:
        return
    q = o.sample(name)
    fig.add_trace(
        go.Scatter(
            x=t[sel],
            y=1e3 * (q[sel] - q[0]),
            mode="lines+markers",
            marker={"size": 3},
            line={"color": line_colour, "width": 1, "dash": dash},
            name=legend,
            legendgroup=legend,
            showlegend=shown,
        ),
        row=row,
        col=1,
    )


def empty(text):
    """A figure with nothing but `text` (before the first run)."""
    fig = go.Figure()
    fig.add_annotation(text=text, showarrow=False, font={"size": 14, "color": "grey"})
    fig.update_xaxes(visible=False)
    fig.update_yaxes(visible=False)
    return layout(fig, "", 200)


def table(runs):
    """The summary of each run side by side: [header, *rows], each a list of strings, formatted
    as the main job prints them."""
    header = ["", "unit", *(label(number, o) for number, o in runs)]
    body = []
    for key, name, unit, fmt in ROWS:
        cells = []
        for _, o in runs:
            value = o.summary.flat().get(key)
            cells.append("—" if value is None else format(value, fmt))
        body.append([name, unit, *cells])
    body.append(["loop's wall time", "s", *(f"{o.wall:.2f}" for _, o in runs)])
    return [header, *body]
