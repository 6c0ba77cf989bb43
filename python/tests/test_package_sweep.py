"""Sweeps: the package's sweep, on local cores and on a Dask LocalCluster of 2 worker
processes, equals the command line's `drillsim sweep` CSV for the same grid, value for
value; a worker killed mid-sweep loses no run."""

import json
import os
import signal
import threading
import time

import pandas as pd
import pytest

import drillsim
from conftest import read_csv, run

distributed = pytest.importorskip("distributed")

BASE = {"duration": 20.0, "window": [10.0, 20.0]}
VARY = {"hookload": [400e3, 440e3], "regulator.enabled": [False, True], "topdrive.speed": "6:9:2"}
CLI_VARY = ["hookload=400e3,440e3", "regulator.enabled=false,true", "topdrive.speed=6:9:2"]


def cli_sweep(drillsim_bin, tmp_path, base, vary):
    sc = tmp_path / "base.json"
    sc.write_text(json.dumps(base))
    out = tmp_path / "sweep.csv"
    cmd = [drillsim_bin, "sweep", "--scenario", str(sc), "--out", str(out)]
    for v in vary:
        cmd += ["--vary", v]
    run(cmd)
    return read_csv(out)


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=":0")
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def assert_same(a: pd.DataFrame, b: pd.DataFrame):
    assert list(a.columns) == list(b.columns)
    pd.testing.assert_frame_equal(a.reset_index(drop=True), b.reset_index(drop=True),
                                  check_exact=True, check_dtype=True)


def test_local_sweep_equals_the_cli_sweep(drillsim_bin, tmp_path):
    cli = cli_sweep(drillsim_bin, tmp_path, BASE, CLI_VARY)
    df = drillsim.sweep(BASE, VARY)
    assert len(df) == 8 and df["error"].isna().all()
    assert_same(df, cli)
    # The grid is the command line's: last name fastest.
    assert list(df["topdrive.speed"]) == [6.0, 9.0] * 4
    assert df.attrs["units"]["avg_rop"] == "m/s" and df.attrs["units"]["hookload"] == "N"


def test_dask_sweep_equals_the_cli_sweep(drillsim_bin, tmp_path, client):
    cli = cli_sweep(drillsim_bin, tmp_path, BASE, CLI_VARY)
    df = drillsim.sweep(BASE, VARY, client=client)
    assert_same(df, cli)
    # And the runs differ from one another (the varied values reached the model).
    assert df["avg_rop"].nunique() == len(df)


def test_a_bad_value_names_the_field(drillsim_bin, tmp_path):
    with pytest.raises(ValueError, match=r"bit\.radius"):
        drillsim.sweep(BASE, {"bit.radius": [0.1111, -0.2]})
    with pytest.raises(ValueError, match="unknown name `bit.nonsense`"):
        drillsim.sweep(BASE, {"bit.nonsense": [1.0]})


def test_a_killed_worker_loses_no_run(tmp_path):
    base = {"duration": 120.0, "window": [100.0, 120.0]}
    vary = {"hookload": [400e3, 420e3, 440e3], "regulator.enabled": [False, True]}
    undisturbed = drillsim.sweep(base, vary)
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=":0")
    client = distributed.Client(cluster)
    try:
        pids = client.run(os.getpid)
        seen = {}

        def kill_one_mid_run():
            deadline = time.monotonic() + 120
            while time.monotonic() < deadline:
                busy = {w: keys for w, keys in client.processing().items() if keys}
                if busy:
                    worker, keys = sorted(busy.items())[0]
                    time.sleep(0.1)  # inside a run of about half a second
                    seen["keys"] = list(client.processing().get(worker, []))
                    os.kill(pids[worker], signal.SIGKILL)
                    seen["worker"] = worker
                    return
                time.sleep(0.02)

        killer = threading.Thread(target=kill_one_mid_run)
        killer.start()
        df = drillsim.sweep(base, vary, client=client, progress=False)
        killer.join()
        assert "worker" in seen, "no worker was killed"
        assert seen["keys"], "the killed worker was running nothing"
        # The killed process is gone; the nanny started a new one.
        client.wait_for_workers(2, timeout=60)
        assert pids[seen["worker"]] not in client.run(os.getpid).values()
        assert_same(df, undisturbed)
        assert df["error"].isna().all()
    finally:
        client.close()
        cluster.close()


def test_a_units_row_under_the_header_is_skipped(tmp_path):
    from drillsim._csv import read_csv_exact

    p = tmp_path / "with_units.csv"
    p.write_text("regulator.enabled,hookload,avg_rop\n,N,m/s\ntrue,4.2e5,0.1\nfalse,4.4e5,0.2\n")
    df = read_csv_exact(p)
    assert list(df["hookload"]) == [4.2e5, 4.4e5] and list(df["regulator.enabled"]) == [True, False]
    # A first row of data that merely starts with a Boolean is not taken for units.
    q = tmp_path / "plain.csv"
    q.write_text("regulator.enabled,hookload\ntrue,4.2e5\n")
    assert len(read_csv_exact(q)) == 1


def test_a_message_with_a_newline_stays_in_its_row():
    """The Dask path joins the points' CSVs record by record: a quoted warning that holds a
    newline (or a comma, or a quote) stays one cell of its own row, as CSV reads it."""
    from drillsim._sweep import join_point_csvs

    head = "hookload,warnings,error\n"
    texts = [
        head + '4e5,"first line\nsecond, with ""quotes""",\n',
        head + "4.4e5,,\n",
    ]
    df = pd.read_csv(__import__("io").StringIO(join_point_csvs(texts)))
    assert list(df["hookload"]) == [4e5, 4.4e5]
    assert df["warnings"][0] == 'first line\nsecond, with "quotes"'
    assert pd.isna(df["warnings"][1]) and df["error"].isna().all()
