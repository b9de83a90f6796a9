"""Writing files safely: the one atomic write of the package.

:func:`atomic_write` writes to a temporary file in the target's folder and moves it into
place with ``os.replace``, so a reader never sees a half-written file and a failure leaves the
old file intact. Whether an existing file may be replaced is the caller's rule (the report
writer's manifest, ``--force`` …).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any, BinaryIO

import yaml

from fcsdesign.errors import FcsError


def atomic_write(path: str | os.PathLike, data: bytes | str | Callable[[BinaryIO], None],
                 error: type[FcsError] = FcsError, mode: int = 0o644) -> Path:
    """Write ``data`` (bytes, text as UTF-8, or a function writing to the open binary file) to
    ``path`` atomically, creating its folder. An operating-system failure (a file where a
    folder is expected, no permission, disk full) becomes ``error`` naming the path."""
    p = Path(path)
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
        try:
            with os.fdopen(fd, "wb") as fh:
                if callable(data):
                    data(fh)
                else:
                    fh.write(data.encode("utf-8") if isinstance(data, str) else data)
            os.chmod(tmp, mode)
            os.replace(tmp, p)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
    except OSError as exc:
        raise error(f"{p}: cannot be written ({exc.strerror or exc}); expected a writable "
                    "file path in a folder") from None
    return p


#: The safe YAML loader: libyaml's parser when PyYAML was built with it (some 20x faster on
#: the gains files), else the pure-Python one; the same documents either way.
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(text: str | bytes) -> Any:
    """``yaml.safe_load`` with :data:`SAFE_LOADER` (errors are ``yaml.YAMLError``)."""
    return yaml.load(text, Loader=SAFE_LOADER)  # noqa: S506 (a safe loader)

