"""`python -m screen_fmu COMMAND ...`: the command line screen-fmu (`screen_fmu.command_line`)."""

from screen_fmu.command_line import main

main()
