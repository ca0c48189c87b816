"""The paper reproduced through the FMUs (scripts/reproduce.py is its command).

Plan (`plan`), running on Dask with a cache (`cache`), the single cases a worker runs (`cosim`,
`cases`), one module per report section (`steady`, `transient`, `half_turn`, `figures`,
`conclusions`, `sensitivity`, `calibration`) and their assembly (`report`). A section is a module
with `plan(context)`, the cases it needs run, and `section(context)`, its Markdown lines; adding
one is its module and its line in `report.SECTIONS`.
"""
