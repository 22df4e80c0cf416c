"""``armposture urdf``: not implemented yet (placeholder registered by the CLI skeleton)."""

from __future__ import annotations

import argparse


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``urdf`` subcommand."""
    p = subparsers.add_parser("urdf", help="(not implemented yet)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Placeholder: report that the subcommand is not implemented."""
    print("armposture urdf: not implemented yet")
    return 1
