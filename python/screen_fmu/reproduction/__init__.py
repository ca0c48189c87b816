"""The paper reproduced through the FMUs (`screen-fmu reproduce` is its command).

`plan` names the cases (`plan.Spec`: the paper's case and its modification) and holds the
context the sections share; `cache` runs them on Dask, each at most once, cached by case and FMU
hashes, as `cases.Task`s that carry a `case.Case` each; `cases` (on `cosim`) is what a worker
runs, one function per kind of case (`cases.KINDS`), each giving a dataclass of results. Each section of the report
is a module with `plan(context)`, the cases it needs run up front, and `section(context)`, its
Markdown lines: `steady`, `transient`, `half_turn`, `figures`, `conclusions` (with
`transient_verdicts` and `steady_verdicts`), `sensitivity`, `calibration`; then, each run and
timed on its own, `maxima` (with `maxima_cases`, `maxima_findings`, `maxima_tables`), `preset`
(the preset paper_fit of data/presets.csv, which `fit` fits: `screen-fmu fit-preset`) and
`rejudge`. `report` lists them in order and writes the header. Adding a section is its module
and its line in `report.NAMES` or `report.LATER` (and, for a new kind of case, its function in
`cases.KINDS`).
"""
