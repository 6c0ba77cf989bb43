"""`drillsim simulate --format arrow` (README, "Using it"): the Arrow IPC
file, read by pyarrow's own implementation of the format (C++, not the crate that wrote
it), holds the CSV's columns in its order and every number the CSV's shortest
round-trip digits stand for, bit for bit, with the units sidecar's units as metadata."""

import csv
import json
import math
import struct
import subprocess

import pyarrow.ipc as ipc


def _bits(x):
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def test_the_arrow_file_holds_the_csv_numbers_bit_for_bit(drillsim_bin, tmp_path):
    # A DR run whose wear flats grow (a column that changes every row), with more rows
    # than one record batch holds (8 Ki): 2 s at 2e-4 s is 10,001 rows.
    args = ["--duration", "2", "--output-interval", "2e-4",
            "--set", "bit.wear_coefficient=1e-15"]
    for fmt, out in [("csv", tmp_path / "c"), ("arrow", tmp_path / "a")]:
        subprocess.run([drillsim_bin, "simulate", "--format", fmt, "--out", str(out), *args],
                       check=True, capture_output=True)
    rows = list(csv.reader(open(tmp_path / "c" / "timeseries.csv")))
    reader = ipc.open_file(str(tmp_path / "a" / "timeseries.arrow"))
    assert reader.num_record_batches == 2
    table = reader.read_all()
    header = rows[0]
    assert table.schema.names == header
    assert table.num_rows == len(rows) - 1 == 10001
    units = json.load(open(tmp_path / "a" / "timeseries.units.json"))
    for j, name in enumerate(header):
        field = table.schema.field(name)
        assert str(field.type) == "double" and not field.nullable
        assert field.metadata[b"unit"].decode() == units[name]
        column = table.column(name).to_pylist()
        for i, row in enumerate(rows[1:]):
            x, y = float(row[j]), column[i]
            same = (math.isnan(x) and math.isnan(y)) or _bits(x) == _bits(y)
            assert same, f"{name} at row {i}: csv {row[j]}, arrow {y!r}"
    # The summaries are the same run's.
    a = json.load(open(tmp_path / "a" / "summary.json"))
    c = json.load(open(tmp_path / "c" / "summary.json"))
    a.pop("wall_seconds"), c.pop("wall_seconds")
    assert a == c


def test_a_folder_holds_one_runs_series_and_output_file_needs_csv(drillsim_bin, tmp_path):
    out = str(tmp_path / "o")
    run = lambda *a: subprocess.run([drillsim_bin, "simulate", "--duration", "1", "--out", out, *a],
                                    capture_output=True, text=True)
    assert run().returncode == 0
    assert run("--format", "arrow").returncode == 0
    assert (tmp_path / "o" / "timeseries.arrow").is_file()
    assert not (tmp_path / "o" / "timeseries.csv").exists()
    assert run("--format", "csv").returncode == 0
    assert not (tmp_path / "o" / "timeseries.arrow").exists()
    p = run("--format", "arrow", "--output-file", str(tmp_path / "x.csv"))
    assert p.returncode != 0 and "--output-file" in p.stderr and "--format csv" in p.stderr


def test_a_failed_run_leaves_the_other_formats_series_in_place(drillsim_bin, tmp_path):
    # The other format's file goes only once the new run's own files are in.
    out = tmp_path / "o"
    assert subprocess.run([drillsim_bin, "simulate", "--duration", "1", "--out", str(out)],
                          capture_output=True).returncode == 0
    before = (out / "timeseries.csv").read_bytes()
    (out / "profiles.csv").mkdir()  # makes the next run's staging fail after its steps
    scenario = tmp_path / "p.json"
    scenario.write_text(json.dumps({"duration": 1, "profiles": [0.5],
                                    "parameters": {"string.elements": 10}}))
    p = subprocess.run([drillsim_bin, "simulate", "--scenario", str(scenario), "--out", str(out),
                        "--format", "arrow"], capture_output=True, text=True)
    assert p.returncode != 0 and "profiles.csv" in p.stderr
    assert (out / "timeseries.csv").read_bytes() == before
    assert not (out / "timeseries.arrow").exists()
