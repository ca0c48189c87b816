"""The README's Python example, exactly as it stands there: it opens the pair, runs the default
case and prints its summary, the main job's figures."""

import re

from screen_fmu.paths import ROOT


def test_the_readmes_example_runs_and_prints_the_default_summary(fmu_path, motor_path, capsys):
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)
    assert len(blocks) == 1, "one Python example"
    assert len(blocks[0].strip().splitlines()) <= 5, "a five-line example"
    exec(compile(blocks[0], "README.md", "exec"), {})
    printed = capsys.readouterr().out
    for start in ("steady (13 s to 15 s): A_x = ", "start-up maxima: x = ", "coasting maxima: x = ", "coasting time: "):
        assert start in printed, printed
    assert "peak motor moment" in printed and "peak stator current" in printed, printed
