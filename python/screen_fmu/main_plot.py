"""The main job's plot: what the FMUs measure, faithful at any communication step (the speed,
the amplitudes of each vibrator revolution, the running maxima of the deviations from rest)
over the whole run with its phases shaded, and the run-up itself: x, y and alpha at the fine
step's points from the switch-on to RUN_UP of the synchronous speed, the passage through the
suspension's resonances that sets the start-up maxima."""

import numpy as np

from screen_fmu import plotting
from screen_fmu.pair import RUN_UP

PANELS = [
    ([("omega", "omega")], "omega [rad/s]"),
    ([("A_x_rev", "x"), ("A_y_rev", "y")], "amplitude per revolution [m]"),
    ([("x_max", "|x - x0|"), ("y_max", "|y - y0|")], "largest deviation [m]"),
    ([("alpha_max", "|alpha - alpha0|")], "largest deviation [rad]"),
]


def run_up_window(motor, steps, end):
    """From the switch-on to the end of the run-up (`end`) or of the fine window, the later."""
    t_on = motor["t_on"]
    fine_end = t_on + (steps.fine_for if steps.fine_step is not None else 0.0)
    return t_on, max(fine_end, end) if np.isfinite(end) else fine_end


def run_up_panel(ax, record, window, end):
    """x, y and alpha from rest over the run-up window, the instant the run-up ends marked."""
    t = record.column("t")
    sel = (t >= window[0]) & (t <= window[1] + 1e-9)
    for name, unit, color in (("x", "mm", "k"), ("y", "mm", "tab:red"), ("alpha", "mrad", "tab:blue")):
        q = record.column(name)
        ax.plot(t[sel], 1e3 * (q[sel] - q[0]), lw=0.8, color=color, label=f"{name} - {name}0 [{unit}]")
    ax.axvline(end, color="tab:orange", ls="--", lw=1, label=f"{100 * RUN_UP:g} % of the synchronous speed")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("run-up: deviation from rest")
    ax.set_title(f"run-up: the fine window after the switch-on, every communication point ({len(t[sel])})", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)


def plot(record, t_off, motor, steps, end, title, path):
    """The whole run's panels, phases shaded, and the run-up's (`motor`: the motor's parameters
    by name, `steps`: the case's communication steps, `end`: the run-up's end,
    `pair.run_up_end`), written to `path`."""
    t = record.column("t")
    window = run_up_window(motor, steps, end)
    fig = plotting.pyplot().figure(figsize=(10, 12))
    grid = fig.add_gridspec(len(PANELS) + 1, 1, height_ratios=[1] * len(PANELS) + [1.4])
    axes = [fig.add_subplot(grid[0])]
    axes += [fig.add_subplot(grid[i], sharex=axes[0]) for i in range(1, len(PANELS))]
    phases = [
        ((t[0], window[1]), "tab:orange", "start-up"),
        ((window[1], t_off), "tab:green", "steady state"),
        ((t_off, t[-1]), "tab:blue", "switch-off, coasting"),
    ]
    for ax, (curves, label) in zip(axes, PANELS):
        for (name, legend), color in zip(curves, ("k", "tab:red")):
            ax.plot(t, record.column(name), lw=0.8, color=color, label=legend)
        ax.set_ylabel(label)
        for (a, b), color, phase in phases:
            ax.axvspan(a, b, color=color, alpha=0.12, label=phase if ax is axes[0] else None)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("t [s]")
    run_up_panel(fig.add_subplot(grid[len(PANELS)]), record, window, end)
    fig.suptitle(title)
    plotting.save(fig, path)
