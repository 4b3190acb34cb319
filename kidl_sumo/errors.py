"""Errors the runtime reports to the user as one line (file + rule), exit code 2."""
from __future__ import annotations

from pathlib import Path


class UserInputError(Exception):
    """Bad input: a missing or malformed file, a vType naming a missing model, a bad option."""

    def __init__(self, path: str | Path | None, rule: str) -> None:
        self.path = None if path is None else str(path)
        self.rule = rule
        super().__init__(f"{path}: {rule}" if path is not None else rule)

    def __reduce__(self) -> tuple:
        """Pickle by (path, rule) and attributes, so errors cross process boundaries (sweep
        workers) intact; the default would call ``cls(message)`` and fail."""
        return (self.__class__, (self.path, self.rule), self.__dict__)


class SumoError(UserInputError):
    """SUMO refused to start or failed mid-run; the message carries SUMO's own text."""
