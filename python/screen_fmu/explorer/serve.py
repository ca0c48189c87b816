"""The explorer's command: serves the page on 127.0.0.1 (or --host) and a port (--port, default
8765; 0: a free one), prints its address and serves until interrupted; or, with --screenshot,
makes the README's screenshot instead.

`add_arguments(parser)` puts the options on a parser, `run(args)` runs with them, and
`main(argv, prog)` is both, for a command line of subcommands or alone.
"""

import argparse
import sys
import time
from pathlib import Path

PORT = 8765  # the default port, away from the common ones (0: one the system picks)


def add_arguments(parser):
    """The command's options on `parser` (an argparse parser or subparser)."""
    parser.set_defaults(prog=parser.prog)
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
        print(f"{args.prog}: {e}", file=sys.stderr)
        sys.exit(2)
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


def main(argv=None, prog="python -m screen_fmu.explorer"):
    parser = argparse.ArgumentParser(
        prog=prog, description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    run(add_arguments(parser).parse_args(argv))
