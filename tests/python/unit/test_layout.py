"""The feed's layout read from variable names: the 4 × 4's names, a larger layout's with a
separator, and a trace that has the elements but not the layers' positions."""

import pytest

from screen_fmu.errors import ScreenFmuError
from screen_fmu.layout import Layout
from screen_fmu.master import screen_outputs


def names(columns, layers):
    layout = Layout(columns, layers)
    return ["x", "y", "omega", *layout.elements(), *layout.sieve(), *layout.layer_positions(), *layout.feed_shares()]


def test_the_four_by_four_keeps_its_names():
    layout = Layout.of(names(4, 4))
    assert layout == Layout(4, 4)
    assert layout.elements()[:5] == ["y_11", "y_12", "y_13", "y_14", "y_21"]
    assert layout.elements()[-1] == "y_44"
    assert layout.sieve() == ["y_sieve1", "y_sieve2", "y_sieve3", "y_sieve4"]
    assert layout.layer_positions() == ["x_layer1", "x_layer2", "x_layer3", "x_layer4"]


@pytest.mark.parametrize(("columns", "layers"), [(1, 1), (8, 4), (9, 9), (12, 3), (16, 8)])
def test_any_layout_is_read_back_from_its_names(columns, layers):
    layout = Layout.of(names(columns, layers))
    assert (layout.columns, layout.layers) == (columns, layers)
    assert len(set(layout.elements())) == columns * layers
    separated = columns > 9 or layers > 9
    assert layout.element(1, 1) == ("y_1_1" if separated else "y_11")
    assert layout.feed_shares()[-1] == f"feed_share{columns}"


def test_a_trace_without_the_layers_positions_counts_the_elements_of_column_one():
    layout = Layout(12, 3)
    assert Layout.of(["t", "phi", *layout.elements(), *layout.sieve()]) == layout
    assert Layout.of(["t", *Layout(4, 4).elements(), *Layout(4, 4).sieve()]) == Layout(4, 4)


def test_the_master_records_the_layers_of_the_layout():
    recorded = screen_outputs(names(8, 2) + ["A_x", "x_max"])
    assert recorded == ["x", "y", "omega", "x_layer1", "x_layer2", "A_x", "x_max"]
    assert screen_outputs(["omega"]) == ["omega"], "a held speed has no layers"


def test_a_record_has_the_layers_only_and_names_without_a_layout_are_refused():
    assert Layout.of(["t", "x", "x_layer1", "x_layer2"]) == Layout(0, 2)
    with pytest.raises(ScreenFmuError):
        Layout.of(["M", "omega", "I_s"])
