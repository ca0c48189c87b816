"""The InductionMotor FMU through fmpy: its packaging passes fmpy's checks; at a held speed the
single-cage dq model settles on the static curve of its own equivalent circuit (computed here from
the FMU's start values, independently of the Rust code); the Kloss model is docs/model.md's
characteristic; the single cage's breakdown moment is the data sheet's; the double cage (the
default) meets the data sheet."""

import math

import pytest

from fmus import built, check_package
from kloss import kloss
from screen_fmu import master
from screen_fmu.case import DRIVE_MODELS
from screen_fmu.slave import Held, Slave, start_values

# The default machine (4A112MA6, crates/drives/README.md) as the FMU's start values give it.
MACHINE = start_values(built("InductionMotor"))
R_S, R_R, L_LS, L_LR, L_M = (MACHINE[n] for n in ("R_s", "R_r", "L_ls", "L_lr", "L_m"))
P, U, F = MACHINE["p"], MACHINE["U"], MACHINE["f"]
# Its data sheet.
OMEGA_N = -955 * math.pi / 30  # rated speed, negative sense
M_N = 3000.0 / abs(OMEGA_N)  # P_n/omega_n, N·m
I_N = 3000.0 / (math.sqrt(3) * U * 0.81 * 0.76)  # P_n/(√3·U·eta_n·cos phi_n), A
BREAKDOWN_DATA_SHEET = 2.2 * M_N  # M_max/M_n · M_n, N·m
OMEGA_S = -2 * math.pi * F / P  # negative sense
SINGLE, DOUBLE, KLOSS = ({"drive_model": DRIVE_MODELS[m]} for m in ("dq", "double-cage", "kloss"))
# The double cage's start values (crates/drives/README.md, "Double cage"): R_s, L_ls, L_m, then
# (R, L) of the outer and the inner cage.
DOUBLE_STATOR = tuple(MACHINE[f"double_{n}"] for n in ("R_s", "L_ls", "L_m"))
DOUBLE_CAGES = tuple((MACHINE[f"double_R_r{k}"], MACHINE[f"double_L_lr{k}"]) for k in (1, 2))


def static_moment(s):
    """M(s) of the equivalent circuit by its Thevenin form, signed by the (negative) sense."""
    w = 2 * math.pi * F
    z_m, z_s = 1j * w * L_M, R_S + 1j * w * L_LS
    v_th = U / math.sqrt(3) * z_m / (z_s + z_m)
    z_th = z_s * z_m / (z_s + z_m)
    return -3 * P * abs(v_th) ** 2 * R_R * s / (w * abs(s * (z_th + 1j * w * L_LR) + R_R) ** 2)


def double_cage_moment(s):
    """|M(s)| of the double cage's equivalent circuit: both cages in parallel behind L_m."""
    w = 2 * math.pi * F
    r_s, l_ls, l_m = DOUBLE_STATOR
    y_r = sum(s / (r + 1j * s * w * ell) for r, ell in DOUBLE_CAGES)
    z_p = 1 / (1 / (1j * w * l_m) + y_r)
    e = U / math.sqrt(3) * z_p / (r_s + 1j * w * l_ls + z_p)
    return 3 * P * abs(e) ** 2 * y_r.real / w


def held(motor_path, omega, seconds, start=None, h=1e-3, outputs=("M",)):
    """The outputs after `seconds` at a constant speed (the supply on from t = 0, never off);
    M alone unless `outputs` names more."""
    motor = Slave(motor_path, "held", {"t_off": 1e6, **(start or {})})
    try:
        record = master.run(Held(omega), motor, seconds, h)
    finally:
        motor.close()
    values = [float(record.column(f"drive_{name}")[-1]) for name in outputs]
    return values[0] if len(values) == 1 else values


def test_fmpy_finds_no_problems_and_the_package_is_complete(motor_path):
    check_package(motor_path, "InductionMotor")


@pytest.mark.parametrize("s", [0.02, 0.05, 0.2, 0.5, 1.0])
def test_dq_at_a_held_speed_settles_on_its_static_curve(motor_path, s):
    # The slowest electrical mode decays at about 5 1/s at standstill: 2 s settle it.
    m = held(motor_path, OMEGA_S * (1 - s), 2.0, SINGLE)
    assert abs(m - static_moment(s)) <= 0.02 * abs(static_moment(s)), (s, m, static_moment(s))


@pytest.mark.parametrize("s", [0.02, 0.05, 0.2, 0.4, 1.0])
def test_the_double_cage_at_a_held_speed_settles_on_its_static_curve(motor_path, s):
    m = held(motor_path, OMEGA_S * (1 - s), 3.0, DOUBLE)
    assert abs(-m - double_cage_moment(s)) <= 0.02 * double_cage_moment(s), (s, m, double_cage_moment(s))


@pytest.mark.parametrize("model", [SINGLE, DOUBLE])
def test_no_moment_at_synchronous_speed(motor_path, model):
    assert abs(held(motor_path, OMEGA_S, 1.0, model)) < 1e-3 * BREAKDOWN_DATA_SHEET


def test_the_breakdown_moment_is_the_data_sheets(motor_path):
    curve = [abs(static_moment(k / 1000)) for k in range(1, 1000)]
    s_k = (curve.index(max(curve)) + 1) / 1000
    m_k = abs(held(motor_path, OMEGA_S * (1 - s_k), 1.0, SINGLE))
    assert abs(m_k / BREAKDOWN_DATA_SHEET - 1) <= 0.10, (s_k, m_k, BREAKDOWN_DATA_SHEET)


@pytest.mark.parametrize("omega", [0.0, -50.0, -78.54, -100.0, -104.72])
def test_the_kloss_model_is_model_mds_characteristic(motor_path, omega):
    expected = kloss(motor_path)(omega)
    assert held(motor_path, omega, 0.01, KLOSS) == pytest.approx(expected, rel=1e-12, abs=1e-12)


def test_the_double_cage_is_the_default_and_meets_the_data_sheet(motor_path):
    assert MACHINE["drive_model"] == DOUBLE["drive_model"]
    # Rated point: moment, current and power factor P_el/(3·V·I_s) at 955 rpm.
    m, i_s, p_el = held(motor_path, OMEGA_N, 2.0, outputs=("M", "I_s", "P_el"))
    assert abs(-m / M_N - 1) <= 0.10, m
    assert abs(i_s / I_N - 1) <= 0.10, i_s
    assert abs(p_el / (3 * U / math.sqrt(3) * i_s) / 0.76 - 1) <= 0.10, p_el
    # Locked rotor: the slowest mode decays at a few 1/s, 3 s settle it.
    m_start, i_start = held(motor_path, 0.0, 3.0, outputs=("M", "I_s"))
    assert abs(-m_start / (2.0 * M_N) - 1) <= 0.10, m_start
    # Its starting current is short of the data sheet's (crates/drives/README.md, "Double cage"), above
    # the single cage's.
    i_single = held(motor_path, 0.0, 3.0, SINGLE, outputs=("M", "I_s"))[1]
    assert i_single < i_start < 6.0 * I_N, (i_single, i_start)
    # Breakdown where this circuit (computed here) has its largest moment.
    curve = [double_cage_moment(k / 1000) for k in range(1, 1001)]
    s_k = (curve.index(max(curve)) + 1) / 1000
    m_k = -held(motor_path, OMEGA_S * (1 - s_k), 2.0)
    assert abs(m_k / BREAKDOWN_DATA_SHEET - 1) <= 0.10, (s_k, m_k)
    assert m_k == pytest.approx(max(curve), rel=0.02)
