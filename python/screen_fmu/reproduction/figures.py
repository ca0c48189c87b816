"""The report's figures: the vibrator speed through start-up, steady state and coasting (as the
paper's Figs. 4 and 5), and the steady state of the feed's columns (as its Figs. 6–15), from the
traces the steady and transient sections' cases keep."""

import numpy as np

from screen_fmu import paper, plotting
from screen_fmu.layout import Layout
from screen_fmu.reproduction.plan import COLUMN_FEEDS, SPEED_FEEDS, T_OFF


def plan(ctx):
    return []


def section(ctx):
    """Draws the figures into ctx.fig_dir and links them; records their names in ctx.found.figures."""
    made = figures(ctx.found, ctx.fig_dir)
    ctx.found.figures = made
    L = []
    if made:
        L += ["## Figures", ""]
        for name in made:
            if name.startswith("speed"):
                L.append(
                    f"Vibrator speed through start-up, steady state and coasting, 0 % and 40 % feed (as the paper's "
                    f"Figs. 4 and 5), switch-off at {T_OFF:g} s: ![{name}](figures/{name})"
                )
            else:
                L.append(
                    f"Steady state, the normal displacements of the feed elements of each column against the "
                    f"sieve's normal displacement under them, and the feed's load on the sieve (as the paper's "
                    f"Figs. 6–15): ![{name}](figures/{name})"
                )
            L.append("")
    return L


def figures(found, fig_dir):
    """Draws the figures the traces in `a` allow into `fig_dir`; their file names."""
    plt = plotting.pyplot()
    fig_dir.mkdir(parents=True, exist_ok=True)
    made = []
    for m in paper.UNBALANCES:
        traces = [(f, found.transient.get((m, f))) for f in SPEED_FEEDS]
        if all(t and t["trace"] for _, t in traces):
            made.append(speed_figure(plt, m, traces, fig_dir))
    for m in paper.UNBALANCES:
        for f in COLUMN_FEEDS:
            s = found.steady.get((m, f))
            if s and s.trace is not None:
                made.append(columns_figure(plt, m, f, s, fig_dir))
    return made


def speed_figure(plt, m, traces, fig_dir):
    """The vibrator speed of unbalance `m` for the feeds of `traces` into `fig_dir`; its file name."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), sharey=True)
    for ax, (f, t) in zip(axes, traces):
        ax.plot(t["trace"]["t"], -np.array(t["trace"]["omega"]), lw=0.7)
        ax.axvline(T_OFF, color="k", ls="--", lw=0.7)
        ax.set_title(f"feed {100 * f:.0f} % of m_o" if f > 0.01 else "no feed (0.1 % of m_o)")
        ax.set_xlabel("t [s]")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("vibrator speed −omega [rad/s]")
    fig.suptitle(
        f"m_n = {m:.0f} kg (throw {paper.THROW[m]}): start-up, steady state, supply off at {T_OFF:g} s, coasting"
    )
    fig.tight_layout()
    name = f"speed-{m:.0f}kg.png"
    fig.savefig(fig_dir / name, dpi=100)
    plt.close(fig)
    return name


def columns_figure(plt, m, f, s, fig_dir):
    """The feed's columns in the steady case `s` (unbalance `m`, feed `f`) into `fig_dir`; its file
    name."""
    tr = s.trace
    layout = Layout.of(tr)
    t = np.array(tr["t"])
    turns = abs(tr["phi"][-1] - tr["phi"][0]) / (2 * np.pi)
    fig, axes = plt.subplots(layout.columns + 1, 1, figsize=(10, 11), sharex=True)
    plot_columns(axes, layout, t, tr, s.trace_rest or {})
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.955), ncol=5, fontsize=8, frameon=False)
    axes[-1].plot(t, tr["F_sieve"], lw=0.8, color="C3")
    axes[-1].set_ylabel("F_sieve [N]")
    axes[-1].set_xlabel("t [s]")
    axes[-1].grid(alpha=0.3)
    fig.suptitle(
        f"m_n = {m:.0f} kg, feed {100 * f:.0f} % of m_o, steady state ({turns:.1f} vibrator revolutions "
        f"before 12 s): normal displacements of the feed elements\nof each column (layer i from the "
        f"sieve up) against the sieve's under them, each from its rest state; bottom: the feed's load "
        f"on the sieve",
        fontsize=9,
    )
    fig.tight_layout(rect=(0, 0, 1, 0.935))
    name = f"columns-{m:.0f}kg-feed{f:g}.png"
    fig.savefig(fig_dir / name, dpi=100)
    plt.close(fig)
    return name


def plot_columns(axes, layout, t, tr, rest):
    """One axis per column: its elements' normal displacements and the sieve's under it, from rest."""
    for j, sieve in enumerate(layout.sieve(), start=1):
        ax = axes[j - 1]
        ys = np.array(tr[sieve]) - rest.get(sieve, 0.0)
        for i in range(1, layout.layers + 1):
            name = layout.element(i, j)
            yi = np.array(tr[name]) - rest.get(name, 0.0)
            ax.plot(t, 1e3 * yi, lw=0.8, color=f"C{i - 1}", label=f"layer {i}: {layout.element(i, 'j')}")
        ax.plot(t, 1e3 * ys, lw=1.4, color="k", ls="--", label="sieve under the column: y_sieve_j")
        ax.set_ylabel(f"column j = {j}\n[mm]")
        ax.grid(alpha=0.3)
