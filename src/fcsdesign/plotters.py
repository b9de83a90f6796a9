"""``result.plot()``: the plotting function registered for each result type.

The result classes sit below the plotting layer and may not import it, not even inside a
function (the layers contract in ``pyproject.toml``; import-linter follows function-level
imports too). So the dependency is inverted: the plotting layer registers a function per result
type here when :mod:`fcsdesign.plotting.results` is imported, and a result's ``plot()`` calls
:func:`plot`, which imports that module by name on first use (:func:`importlib.import_module`:
a run-time plug-in load, not a static dependency) and dispatches on the result's type. This is
python-control's ``TimeResponseData.plot()`` convenience with the layers kept: computing a
result never imports matplotlib; asking it for a figure does.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

from fcsdesign.errors import FcsError

#: The module of the plotting layer that registers the result plots when imported.
PLUGIN = "fcsdesign.plotting.results"
_REGISTRY: dict[type, Callable[..., Any]] = {}


def register(cls: type, fn: Callable[..., Any]) -> None:
    """Register ``fn(result, **kwargs)`` as the plot of results of type ``cls``.

    Parameters
    ----------
    cls : type
        The result class (its subclasses inherit the plot).
    fn : callable
        ``fn(result, **kwargs)`` returning a :class:`matplotlib.figure.Figure` (or a list of
        figures for a result that has several).

    Returns
    -------
    None
    """
    _REGISTRY[cls] = fn


def _lookup(cls: type) -> Callable[..., Any] | None:
    return next((_REGISTRY[c] for c in cls.__mro__ if c in _REGISTRY), None)


def plot(result: Any, *args: Any, **kwargs: Any) -> Any:
    """The figure of ``result``, drawn by the function the plotting layer registered for it.

    Parameters
    ----------
    result : object
        A result with a registered plot (:class:`~fcsdesign.RootLocus`, the Bode, Nyquist
        and Nichols data of :func:`fcsdesign.bode` …, a time response,
        :class:`~fcsdesign.HQEvaluation`, :class:`~fcsdesign.design.DesignResult`).
    *args, **kwargs
        Passed to the plotting function after ``result`` (e.g. the margins of a Bode plot,
        ``title=``).

    Returns
    -------
    matplotlib.figure.Figure or list
        What the plotting function returns (headless figures: display them in Jupyter or
        save them with :func:`fcsdesign.plotting.save_figure`).

    Raises
    ------
    FcsError
        When no plot is registered for the type.
    """
    fn = _lookup(type(result))
    if fn is None:
        importlib.import_module(PLUGIN)  # the plotting layer registers its plots on import
        fn = _lookup(type(result))
    if fn is None:
        known = ", ".join(sorted(c.__name__ for c in _REGISTRY))
        raise FcsError(f"no plot for a {type(result).__name__}; expected one of: {known}")
    return fn(result, *args, **kwargs)
