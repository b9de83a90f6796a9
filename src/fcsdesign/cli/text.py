"""Text helpers of the command line."""

from __future__ import annotations


def one_line(message: str) -> str:
    """A message on one line (a YAML parser's or a script's multi-line text joined)."""
    return " ".join(part.strip() for part in message.splitlines() if part.strip())
