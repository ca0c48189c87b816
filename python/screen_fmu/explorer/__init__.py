"""The explorer: a local web page that co-simulates the screen with its drive (`python -m
screen_fmu.explorer`, the command `serve`). It serves on 127.0.0.1 (another address only
through an explicit --host) every asset from the installed packages, so it works with no
network; the FMU is chosen by name among those found at start (the package's and those under
--fmu-dir).

The modules: `serve` (the command: its options, the server), `catalogue` (the FMUs and what
their modelDescriptions say), `inputs` (the page's fields to a Case), `worker` (a run in its own
process), `figures` (plotly figures and the summary table), `app` (the Dash page and its
callbacks), `browser` (a headless Chromium on the page: the screenshot and the tests). This
module imports none of them, so that the worker processes import only what runs the pair.
"""


def main(argv=None):
    """The command `python -m screen_fmu.explorer` (serve.main)."""
    from screen_fmu.explorer import serve

    serve.main(argv)
