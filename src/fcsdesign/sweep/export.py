"""Export of a sweep Dataset: netCDF, CSV and a flat table, written atomically
(:func:`fcsdesign.files.atomic_write`), never over an existing file unless asked.

netCDF is written by xarray's ``scipy`` engine (netCDF-3, no netCDF4 library needed; strings
as character arrays, booleans as bytes marked so that xarray reads them back as booleans);
:func:`read_netcdf` reads it back. The CSV holds one line per point and sample (the table of
:func:`table`): the coordinates, then every variable, the closed-loop eigenvalues as columns
``pole_real[k]``/``pole_imag[k]``.
"""

from __future__ import annotations

import os
from pathlib import Path

import xarray as xr

from fcsdesign.errors import FcsError
from fcsdesign.files import atomic_write


def _target(path: str | os.PathLike, overwrite: bool) -> Path:
    p = Path(path)
    if p.exists() and not overwrite:
        raise FcsError(f"{p}: file exists; expected a new path (or overwrite=True / --force)")
    return p


def write_netcdf(ds: xr.Dataset, path: str | os.PathLike, overwrite: bool = False) -> Path:
    """``ds`` as a netCDF-3 file (see the module docstring)."""
    p = _target(path, overwrite)
    data = ds.to_netcdf(path=None, engine="scipy")
    return atomic_write(p, bytes(data))


def read_netcdf(path: str | os.PathLike) -> xr.Dataset:
    """A sweep Dataset written by :func:`write_netcdf` (loaded into memory)."""
    p = Path(path)
    if not p.is_file():
        raise FcsError(f"{p}: no such file; expected a sweep netCDF file (fcsdesign sweep --out)")
    with xr.open_dataset(p, engine="scipy") as ds:
        return ds.load()


def table(ds: xr.Dataset):
    """One row per point (and sample): the coordinates and every variable (a pandas
    DataFrame; the eigenvalues spread over ``pole_real[k]``/``pole_imag[k]`` columns)."""
    flat = ds.drop_vars([v for v in ds.data_vars if "pole" in ds[v].dims])
    df = flat.to_dataframe()
    if "pole" in ds.dims:
        for name in ("pole_real", "pole_imag"):
            wide = ds[name].to_dataframe()[name].unstack("pole")
            wide.columns = [f"{name}[{k}]" for k in wide.columns]
            df = df.join(wide)
    return df


def write_csv(ds: xr.Dataset, path: str | os.PathLike, overwrite: bool = False) -> Path:
    """:func:`table` as CSV."""
    p = _target(path, overwrite)
    return atomic_write(p, table(ds).to_csv())


__all__ = ["read_netcdf", "table", "write_csv", "write_netcdf"]
