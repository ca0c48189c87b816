"""The suspended screen and its induction motor, co-simulated from Python.

    from screen_fmu import DEFAULT, open_pair

    with open_pair(DEFAULT) as pair:
        print(pair.summary(pair.run()))

`master` couples an FMU pair (`Slave`, `Cosimulation`, `run`); `case` says what is run (the
machine, the drive, the supply program, the communication steps) and `summary` what it gave;
`pair` runs a case through the packaged FMUs; `scenarios` are the main job's named cases and
`main_job` its command (`screen-fmu main`, one of the commands of `command_line`); `paths` finds
the FMUs; `studies` and `reproduction` are the project's studies and its
reproduction of the paper.
"""

from screen_fmu.case import DEFAULT, Case, Drive, Machine, Steps, Supply
from screen_fmu.pair import Pair, open_pair
from screen_fmu.summary import Summary

__all__ = ["DEFAULT", "Case", "Drive", "Machine", "Pair", "Steps", "Summary", "Supply", "open_pair"]
