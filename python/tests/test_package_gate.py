"""Issue 25 on the Python face: the library's limits and checks hold here as on the command
line (each of these ran, aborted the interpreter or raised PanicException on ff27dc1)."""

import os
import re
import signal
import threading

import pytest

import drillsim


def test_runs_past_the_size_limits_are_refused_before_anything_is_allocated():
    for kwargs in ({"duration": 1e9}, {"duration": 60, "output_interval": 1e-9}):
        with pytest.raises(ValueError, match="allow_large=True"):
            drillsim.simulate(**kwargs)
    with pytest.raises(ValueError, match="sweep points"):
        drillsim.sweep(vary={"hookload": "300e3:400e3:100000", "topdrive.speed": "1:5:1000000"})
    with pytest.raises(ValueError, match="allow_large=True"):
        drillsim.sweep(vary={"hookload": "300e3:400e3:200", "topdrive.speed": "1:5:100"})
    # allow_large is the way past: a run over the row limit starts (and is checked by its
    # length, not refused).
    df = drillsim.simulate(duration=0.02, output_interval=1e-5, allow_large=True)
    assert len(df) == 2001


def test_inputs_outside_their_ranges_are_refused():
    with pytest.raises(ValueError, match=r"inputs\.hookload.*-1e9.*\[0, 1e8\] N"):
        drillsim.summary(hookload=-1e9)
    with pytest.raises(ValueError, match=r"topdrive\.speed.*1000"):
        drillsim.summary(**{"topdrive.speed": [[0, 8], [1, 1000]]})
    with pytest.raises(ValueError, match=r"\[-100, 100\] rad/s"):
        drillsim.stability(hookload=[420e3], speed_rpm=[5000, 6000])


def test_scenario_files_are_regular_capped_and_without_duplicate_keys(tmp_path):
    with pytest.raises(ValueError, match="not a regular file"):
        drillsim.simulate("/dev/zero")
    fifo = tmp_path / "fifo.json"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match="not a regular file"):
        drillsim.simulate(fifo)
    dup = tmp_path / "dup.json"
    dup.write_text('{"duration": 1, "duration": 2}')
    with pytest.raises(ValueError, match="duplicate key `duration`"):
        drillsim.summary(dup)
    layer = '{"thickness": 1, "epsilon": 1e8, "epsilon": 2e8, "sigma": 1e8, "mu": 0.5}'
    with pytest.raises(ValueError, match="duplicate key `epsilon`"):
        drillsim.summary(formation='{"layers": [' + layer + "]}")


def test_degenerate_stability_maps_raise_value_errors_not_panics():
    with pytest.raises(ValueError, match="too slow"):
        drillsim.stability(hookload=[400e3], speed_rpm=[1e-20, 2e-20])
    with pytest.raises(ValueError, match="too slow"):
        drillsim.stability(hookload=[400e3], speed_rpm=[1e-150])
    with pytest.raises(ValueError, match=r"\[2, 600\]"):
        drillsim.stability(hookload=[400e3], speed_rpm=[100], intervals=601)
    with pytest.raises(ValueError, match="estimated CPU time"):
        drillsim.stability(**{"string.elements": 50})


def test_an_internal_failure_is_an_exception_not_a_panic_exception():
    assert issubclass(drillsim.InternalError, Exception)
    with pytest.raises(drillsim.InternalError, match="a deliberate panic"):
        drillsim._native._panic_for_tests()


def test_ctrl_c_interrupts_a_long_run():
    # 1e8 internal steps (about 20 s): a SIGINT half a second in must end it with
    # KeyboardInterrupt; without the polls the run went on to the end and returned.
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            drillsim.summary(duration=1e5, output_interval=10)
    finally:
        timer.cancel()


def test_ctrl_c_interrupts_a_regime_map_inside_a_point():
    # One point whose transient alone is 1e6 s (hours of CPU): only a stop polled inside
    # the point can end it; polled between points only, the map would run on for hours.
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            drillsim.regime_map(wob=[100e3], rpm=[60], models=["bm"], settle=(1e6, 400, 800),
                                linear=False, allow_large=True)
    finally:
        timer.cancel()


@pytest.mark.parametrize(
    "survey, field",
    [
        ([[0, 0, 0]], "well.survey"),
        ([[0, 0, 0], [0, 0.1, 0], [3000, 0.2, 0]], "well.survey[1][0]"),
        ([[0, 0, 0], [3000, 4.0, 0]], "well.survey[1][1]"),
        ([[0, 0, 0], [100, 0.1, 0]], "well.survey"),
    ],
)
def test_a_bad_survey_is_refused_by_field(survey, field):
    with pytest.raises(ValueError, match=re.escape(field)):
        drillsim.simulate(duration=1, **{"string.elements": 10, "well.survey": survey})


def test_a_nan_anywhere_in_a_document_is_refused_by_its_field():
    with pytest.raises(ValueError, match=re.escape("parameters.well.survey[1][1]")):
        drillsim.simulate(duration=1, **{"string.elements": 3, "well.survey": [[0, 0, 0], [5000, float("nan"), 0]]})
    with pytest.raises(ValueError, match=re.escape("profiles[0]")):
        drillsim.simulate(duration=1, profiles=[float("inf")], **{"string.elements": 3})
