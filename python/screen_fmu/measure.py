"""The measurements of docs/model.md ("Measurements") on a sampled record, for runs that do not
measure themselves (the FMUs' own running measures are their outputs), and the throw number."""

import numpy as np

from screen_fmu.layout import Layout


def amplitude_per_revolution(t, phi, v):
    """Median over complete vibrator revolutions of half the peak-to-peak of v, after
    subtracting the straight line through its values at each revolution's start and end."""
    amplitudes = amplitudes_per_revolution(t, phi, v)
    return float(np.median(amplitudes)) if amplitudes else float("nan")


def amplitudes_per_revolution(t, phi, v):
    """Half the peak-to-peak of v over each complete revolution, chord-detrended, in time order."""
    rev = np.floor(phi / (2 * np.pi))
    starts = np.nonzero(np.diff(rev))[0] + 1
    amplitudes = []
    for a, b in zip(starts[:-1], starts[1:]):
        tt, vv = t[a : b + 1], v[a : b + 1]
        line = vv[0] + (vv[-1] - vv[0]) * (tt - tt[0]) / (tt[-1] - tt[0])
        d = vv - line
        amplitudes.append(0.5 * (d.max() - d.min()))
    return amplitudes


def steady(record, window):
    """A_x, A_y, omega and the transport velocity over the last `window` seconds of a record."""
    t = record.column("t")
    sel = t >= t[-1] - window - 1e-12
    phi = record.column("phi")[sel]
    a_x = amplitude_per_revolution(t[sel], phi, record.column("x")[sel])
    a_y = amplitude_per_revolution(t[sel], phi, record.column("y")[sel])
    omega = float(np.mean(record.column("omega")[sel]))
    layers = [record.column(name)[sel] for name in Layout.of(record.names).layer_positions()]
    span = t[sel][-1] - t[sel][0]
    v = float(np.mean([(x[-1] - x[0]) / span for x in layers]))
    return {"A_x": a_x, "A_y": a_y, "omega": omega, "v_transport": v}


def throw_number(a_y, omega, parameters):
    """The throw number k_p = A_y·omega² / (g·cos beta) of docs/model.md, with the screen's g and
    beta from `parameters` (its start values by name)."""
    return float(a_y * omega**2 / (parameters["g"] * np.cos(parameters["beta"])))
