"""``kidl-sumo sweep`` and ``kidl-sumo whatif`` (being written)."""
from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``sweep`` and ``whatif`` subcommands (placeholder)."""
