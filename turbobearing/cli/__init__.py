"""The ``turbobearing`` command: one module per sub-command, each with ``register(subparsers)``.

User mistakes (TurbobearingError) end as one line on stderr and exit code 2, never a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from turbobearing.errors import TurbobearingError

# Sub-command modules under turbobearing.cli (a module may register several commands), in --help order.
COMMANDS = ["modes", "journal", "database", "bearing", "simulate", "report", "cosim", "study"]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="turbobearing", description=__import__("turbobearing").__doc__)
    parser.add_argument("--version", action="version", version=f"%(prog)s {__import__('turbobearing').__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"turbobearing.cli.{name}").register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except TurbobearingError as exc:
        print(f"turbobearing: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into head & co.: not an error of ours
        sys.stderr.close()
        return 0
    except KeyboardInterrupt:
        print("turbobearing: interrupted", file=sys.stderr)
        return 130
