"""The screen FMU's independent parameters and its preset: J_cn follows the unbalance, `preset`
sets the rows of data/presets.csv, and the feed's offset d0 rocks the body in start-up (the
section "What sets the start-up maxima" of docs/paper-reproduction.md)."""

import pytest

from screen_fmu import presets
from screen_fmu.reproduction import cases, maxima_cases
from screen_fmu.slave import Slave, start_values


def read(path, start, names):
    slave = Slave(path, "screen", start)
    try:
        return dict(zip(names, slave.get(slave.refs(names))))
    finally:
        slave.close()


def test_j_cn_follows_the_unbalance_and_the_rotor(fmu_path):
    for m_n in (11.0, 20.0):
        for j_rotor in (0.09, 0.2):
            v = read(fmu_path, {"m_n": m_n, "J_rotor": j_rotor}, ["J_cn", "e"])
            assert v["J_cn"] == pytest.approx(j_rotor + 0.3 * m_n * v["e"] ** 2, rel=1e-12)


def test_the_presets_codes_are_their_places_in_the_file():
    # The screen FMU's `preset` counts from 1 in data/presets.csv's order (src/presets.rs: NAMES).
    assert presets.codes() == {"paper_fit": 1}


def test_preset_sets_its_rows_and_zero_the_defaults(fmu_path):
    rows = presets.mod_of("paper_fit")["params"]
    assert rows, "paper_fit has no screen rows"
    fitted = read(fmu_path, {"preset": presets.codes()["paper_fit"]}, list(rows))
    restored = read(fmu_path, {"d0": 0.1, "preset": 0}, list(rows))
    for name, value in rows.items():
        assert fitted[name] == pytest.approx(value, rel=1e-12), name
        assert restored[name] == pytest.approx(start_values(fmu_path)[name], rel=1e-12), name
        assert fitted[name] != restored[name], name


def test_the_feed_off_the_mass_centre_rocks_the_body(fmu_path, motor_path):
    """With 30 % feed at 11 kg, the feed 0.3 m towards the feed end raises alpha's start-up
    maximum by more than half (the section's table: +85 %); without feed d0 changes nothing."""
    alpha = {}
    for feed in (0.001, 0.3):
        for d0 in (0.0, 0.3):
            case = maxima_cases.spec(11.0, feed, 0, {"params": {"d0": d0}})
            alpha[(feed, d0)] = cases.run_task(case, (fmu_path, motor_path)).alpha_start_up
    assert alpha[(0.3, 0.3)] > 1.5 * alpha[(0.3, 0.0)]
    assert alpha[(0.001, 0.3)] == pytest.approx(alpha[(0.001, 0.0)], rel=0.02)
