"""The paper reproduction's generator on its reduced set (two steady cases, one transient, one
half-turn, through the FMU on a local Dask cluster), checked against the paper's numbers."""

from screen_fmu import paper
from screen_fmu.reproduction import command

# The coasting time is chaotic (docs/model.md): over the full run's ensemble of switch-off times
# (docs/paper-reproduction.md, Table 1) it scatters by a few seconds; a single run is checked
# against the paper within this relative band.
COASTING_BAND = 0.2


def test_reduced_reproduction(fmu_path, tmp_path):
    found = command.main(
        [
            "--reduced",
            "--no-cache",
            "--workers",
            "2",
            "--fmu",
            fmu_path,
            "--cache",
            str(tmp_path / "cache"),
            "--doc",
            str(tmp_path / "paper-reproduction.md"),
        ]
    )
    text = (tmp_path / "paper-reproduction.md").read_text()
    assert text.startswith("# The paper reproduced through the FMU")
    assert "screen-fmu reproduce --reduced" in text

    # steady amplitudes within 7 % of the paper (two significant digits)
    assert set(found.steady) == {(11.0, 0.001), (11.0, 0.4)}
    for case, s in found.steady.items():
        ax, ay = paper.value(*case, "A_x"), paper.value(*case, "A_y")
        assert abs(s.A_x / ax - 1) < 0.07, (case, s.A_x, ax)
        assert abs(s.A_y / ay - 1) < 0.07, (case, s.A_y, ay)

    # the first half-turn with the increased resistance within 3 % of Table 3
    m = found.half_turn[(11.0, 0.4, True)]
    assert abs(m / paper.value(11.0, 0.4, "M_half_turn") - 1) < 0.03, m

    # the coasting time of the one transient, within the band of its scatter
    transient = found.transient[(11.0, 0.4)]
    t = transient["coasting_time"]["mean"]
    assert abs(t / paper.value(11.0, 0.4, "t_coast") - 1) < COASTING_BAND, t

    # its start-up maxima (the screen's own, read at the switch-off) within 7 % of Table 1 in x
    # and y; in alpha the model stays far below the paper (docs/paper-reproduction.md)
    for q in ("x", "y"):
        start_up = paper.value(11.0, 0.4, f"{q}_start")
        assert abs(transient[f"{q}_start_up"]["mean"] / start_up - 1) < 0.07, (q, transient[f"{q}_start_up"])

    # the ordering statements of conclusions 1, 4 and 5 that this set can decide; conclusion 2
    # needs transients with and without feed (the full run decides it)
    c = found.conclusions
    assert c[1].checks["coasting above start-up in most pairs"] is True
    assert c[2].checks["fed coasting y_max below unfed"] is None
    assert c[4].checks["half-turn moment independent of the feed (within 0.05 N·m)"] is True
    assert c[5].checks["feed lowers the steady amplitudes"] is True
