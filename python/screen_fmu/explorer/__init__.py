"""The explorer: a local web page that co-simulates the screen with its drive (`screen-fmu serve`,
for now `python -m screen_fmu.explorer`). It serves on 127.0.0.1 (another address only through
an explicit --host) every asset from the installed packages, so it works with no network; the
FMU is chosen by name among those found at start (the package's and those under --fmu-dir).

`add_arguments(parser)` and `run(args)` are the command's two halves, for a command line with
subcommands; `main(argv)` is the command alone. The modules: `catalogue` (the FMUs and what
their modelDescriptions say), `inputs` (the page's fields to a Case), `worker` (a run in its own
process), `figures` (plotly figures and the summary table), `app` (the Dash page and its
callbacks), `browser` (a headless Chromium on the page: the screenshot and the tests).
"""

import argparse
import sys
import time
from pathlib import Path

PORT = 8765  # the default port, away from the common ones (0: one the system picks)


def add_arguments(parser):
    """The command's options on `parser` (an argparse parser or subparser)."""
    parser.add_argument(
        "--host", default="127.0.0.1", help="the address to serve on (default: 127.0.0.1, this machine only)"
    )
    parser.add_argument(
        "--port", type=int, default=PORT, help=f"the port (default {PORT}; 0: a free one the system picks)"
    )
    parser.add_argument(
        "--fmu-dir",
        type=Path,
        action="append",
        default=[],
        help="a folder of SuspendedScreen*.fmu to offer too (repeatable)",
    )
    parser.add_argument(
        "--screenshot",
        type=Path,
        help="instead of serving: run the default case and one with feed 0.4 in a headless Chromium and save "
        "the page as this PNG (docs/figures/explorer.png is made so)",
    )
    return parser


def run(args):
    """Serves the page until interrupted (or, with --screenshot, makes the screenshot)."""
    from screen_fmu.errors import ScreenFmuError

    try:
        if args.screenshot is not None:
            from screen_fmu.explorer import browser

            browser.screenshot(args.screenshot, args.fmu_dir)
            print(f"wrote {args.screenshot}")
            return
        server = serve(args.host, args.port, args.fmu_dir)
    except (ScreenFmuError, OSError) as e:
        sys.exit(f"screen-fmu serve: {e}")
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()


def serve(host, port, fmu_dirs=(), announce=True):
    """The page's server bound to host:port (not yet serving), its address printed."""
    clock = time.perf_counter()
    import logging

    from werkzeug.serving import make_server

    from screen_fmu.explorer import worker
    from screen_fmu.explorer.app import make_app
    from screen_fmu.explorer.catalogue import Catalogue

    catalogue = Catalogue.find(fmu_dirs)
    server = make_server(host, port, make_app(catalogue).server, threaded=True)
    logging.getLogger("werkzeug").setLevel(logging.WARNING)  # no line a request
    worker.warm_in_background()
    if announce:
        shown = f"[{host}]" if ":" in host else host
        print(
            f"screen-fmu explorer on http://{shown}:{server.server_port}/ "
            f"({len(catalogue.screens)} screen FMU(s): {', '.join(catalogue.screens)}; ready in "
            f"{time.perf_counter() - clock:.2f} s; Ctrl+C stops it)",
            flush=True,
        )
    return server


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python -m screen_fmu.explorer", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    run(add_arguments(parser).parse_args(argv))
