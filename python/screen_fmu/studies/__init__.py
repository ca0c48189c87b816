"""The project's studies, each a module with its command's `main` (`screen-fmu COMMAND`,
`screen_fmu.command_line`): the communication step against the monolithic run (`communication_step`), the start-up
with the three drive models (`start_up`), the drives' static curves (`drive_curves`), the FMU's
speed through fmpy (`fmu_speed`), the integrators' work and precision (`work_precision`), the
convergence in the feed layout (`layout_convergence`) and the feed profile against the paper's
start-up table (`feed_profile`, whose data/feed_profile.csv the reproduction prints)."""
