"""fcsdesign.sweep: a design over conditions and uncertainty samples as an xarray.Dataset.

The numbers themselves are the batched evaluation's (held to the scalar path by
tests/unit/design/test_batch.py); here: the Dataset's layout, reproducibility with a seed,
identical results in this process, in worker processes and on a 2-worker dask LocalCluster,
points that cannot be evaluated kept with their reason, the summaries, and the netCDF/CSV
round trip. Design: controllers/yaw_damper.py on the B-747 cruise (Heffley & Jewell, NASA
CR-2144), gains fixed to the tuned k_r = 0.9219, tau_w = 2.118 s; controllers/
pitch_attitude.py over every shipped aircraft file.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from fcsdesign.errors import FcsError
from fcsdesign.sweep import (
    level_map,
    pass_map,
    read_netcdf,
    summarize,
    sweep,
    table,
    write_csv,
    write_netcdf,
)

ROOT = Path(__file__).resolve().parents[3]
YAW = str(ROOT / "controllers" / "yaw_damper.py")
PITCH = str(ROOT / "controllers" / "pitch_attitude.py")
DATA = ROOT / "aircraft_data"
YAW_GAINS = {"k_r": 0.9219084297671045, "tau_w": 2.118427885676545}
PITCH_GAINS = {"k_p": -1.499238917072617, "k_i": -0.2250000000002781,
               "k_q": -0.6388274195733624}


@pytest.fixture(scope="module")
def mc():
    """40 Monte Carlo points of the yaw damper, 3 tasks (chunk 16)."""
    return sweep(YAW, monte_carlo=40, seed=1, gains=YAW_GAINS, chunk=16)


def assert_identical(a: xr.Dataset, b: xr.Dataset) -> None:
    a, b = a.copy(), b.copy()
    a.attrs.pop("seconds", None)
    b.attrs.pop("seconds", None)
    xr.testing.assert_identical(a, b)


def test_dataset_layout(mc):
    assert dict(mc.sizes) == {"point": 1, "sample": 40, "pole": 6}
    for v in ("gain_margin@delta_r_cmd.value", "phase_margin@r_meas.margin",
              "MIL-F-8785C_dutch_roll_damping.level", "margins.delta_r_cmd.disk_alpha",
              "margins.r_meas.delay_margin", "modes.dutch_roll.zeta", "pole_real", "verdict",
              "reason", "passed", "airframe_level"):
        assert v in mc, v
    assert mc["condition"].values.tolist() == ["cruise_40kft_M08"]
    assert "delta_Cn_beta" in mc.coords and mc["delta_Cn_beta"].dims == ("sample",)
    # uniform +-10 % on Cn_beta (the default uncertainty file)
    assert float(np.abs(mc["delta_Cn_beta"]).max()) <= 0.10
    assert mc.attrs["seed"] == 1 and mc.attrs["points"] == 40
    # required values of MIL-F-9490D (6 dB, 45 deg) and Table VI (Level 1) are the limits
    assert np.all(mc["gain_margin@delta_r_cmd.limit"] == 6.0)
    assert np.all(mc["phase_margin@delta_r_cmd.limit"] == 45.0)
    zeta = mc["modes.dutch_roll.zeta"].values
    assert np.all((zeta > 0.05) & (zeta < 0.5))
    # the bare B-747's Dutch roll (zeta 0.035) is Level 3 (Table VI, Class III)
    assert float(mc["airframe_level"][0]) == 3.0


def test_seed_reproducibility(mc):
    again = sweep(YAW, monte_carlo=40, seed=1, gains=YAW_GAINS, chunk=40)
    assert_identical(mc, again)  # chunking does not change the results
    other = sweep(YAW, monte_carlo=40, seed=2, gains=YAW_GAINS, chunk=40)
    assert not np.array_equal(other["delta_Cn_beta"], mc["delta_Cn_beta"])


def test_worker_processes_give_identical_results(mc):
    assert_identical(mc, sweep(YAW, monte_carlo=40, seed=1, gains=YAW_GAINS, chunk=16,
                               workers=2))


@pytest.mark.parametrize("processes", [
    pytest.param(False, id="threads"),
    pytest.param(True, id="processes", marks=pytest.mark.slow)])  # ~12 s to start here
def test_dask_local_cluster_gives_identical_results(mc, processes):
    """A 2-worker dask.distributed LocalCluster runs the same tasks (worker threads in this
    process, quick; worker processes, as on a real cluster, marked slow)."""
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=processes,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        ds = sweep(YAW, monte_carlo=40, seed=1, gains=YAW_GAINS, chunk=16, scheduler=client)
    assert_identical(mc, ds)


def test_summaries(mc):
    s = summarize(mc)
    assert s.points == 40 and s.passed + s.failed + s.errors == 40 and s.errors == 0
    d = s.to_dict()
    assert set(d) >= {"design", "points", "passed", "failed", "errors", "worst", "seconds"}
    rows = {r.name: r for r in s.rows}
    gm = rows["gain_margin@delta_r_cmd"]
    assert gm.worst.value == pytest.approx(float(mc["gain_margin@delta_r_cmd.value"].min()))
    assert gm.worst.point["condition"] == "cruise_40kft_M08" and "delta_Cn_r" in gm.worst.point
    dr = rows["MIL-F-8785C_dutch_roll_damping"]
    assert dr.pass_fraction == pytest.approx(
        float(mc["MIL-F-8785C_dutch_roll_damping.passed"].mean()))
    lm = level_map(mc)
    assert lm.attrs["kind"] == "design" and float(lm[0]) == float(mc["level"].max())
    assert 0.0 <= float(pass_map(mc)[0]) <= 1.0
    assert "pass" in str(s)


def test_points_that_cannot_be_evaluated_keep_their_reason(tmp_path):
    """A non-physical uncertainty sample (Ixz^2 > Ix Iz) is reported with its reason, never
    NaN silently, never dropped."""
    unc = tmp_path / "bad.yaml"
    unc.write_text("format: fcsdesign-uncertainty/1\nname: bad Ixz\ndistribution: uniform\n"
                   "parameters:\n  Ixz: {absolute: 6.0e+7}\n")
    ds = sweep(YAW, monte_carlo=12, seed=0, uncertainty=unc, gains=YAW_GAINS, chunk=5)
    bad = ~ds["evaluated"].values[0]
    assert bad.any() and not bad.all()
    assert all("non-physical" in r for r in ds["reason"].values[0][bad])
    assert np.isnan(ds["gain_margin@delta_r_cmd.value"].values[0][bad]).all()
    s = summarize(ds)
    assert s.errors == int(bad.sum()) == sum(n for _, n, _ in s.reasons)
    # the sample index in the reason is the sweep's (not the chunk's)
    i = int(np.flatnonzero(bad)[-1])
    assert ds["reason"].values[0][i].startswith(f"uncertainty sample {i}:")
    assert s.exit_code == 1


def test_conditions_of_several_files_and_export(tmp_path):
    ds = sweep(PITCH, aircraft=sorted(DATA.glob("*.yaml")), gains=PITCH_GAINS)
    assert ds.sizes["point"] == 4 and "sample" not in ds.dims
    assert set(ds["aircraft"].values) == {"Boeing 737 (JSBSim '737' model)",
                                          "Boeing 747 (cruise, 40 000 ft, M 0.8)",
                                          "Cessna 172P (JSBSim 'c172p' model)",
                                          "Navion (sea level, 176 ft/s)"}
    assert "overshoot@theta.value" in ds  # ResponseSpec rows, through the scalar fallback
    nc = write_netcdf(ds, tmp_path / "sweep.nc")
    back = read_netcdf(nc)
    assert_identical(ds, back)
    with pytest.raises(FcsError, match="file exists"):
        write_netcdf(ds, nc)
    csv = write_csv(ds, tmp_path / "sweep.csv")
    import pandas as pd

    df = pd.read_csv(csv)
    assert len(df) == 4 and "pole_real[0]" in df.columns
    assert np.allclose(df["margins.delta_e_cmd.gm_db"], ds["margins.delta_e_cmd.gm_db"].values)
    assert len(table(ds)) == 4
    # level map of an autopilot: the bare airframe's Levels (it has no Level rows)
    lm = level_map(ds)
    assert lm.attrs["kind"] == "airframe" and np.isfinite(lm.values).all()


def test_gains_file_missing_a_condition_is_a_reason(tmp_path):
    g = tmp_path / "g.yaml"
    g.write_text("format: fcsdesign-gains/1\ndesign: pitch_attitude\nentries:\n"
                 "- aircraft: Boeing 747 (cruise, 40 000 ft, M 0.8)\n"
                 "  conditions: [cruise_40kft_M08]\n"
                 f"  gains: {{k_p: {PITCH_GAINS['k_p']}, k_i: {PITCH_GAINS['k_i']}, "
                 f"k_q: {PITCH_GAINS['k_q']}}}\nschedules: []\n")
    ds = sweep(PITCH, aircraft=[DATA / "b747_cruise.yaml", DATA / "navion.yaml"], gains=g)
    r = ds["reason"].values
    assert r[0] == "" and r[1].startswith("gains:") and "Navion" in r[1]
    assert math.isnan(float(ds["margins.delta_e_cmd.gm_db"][1]))
