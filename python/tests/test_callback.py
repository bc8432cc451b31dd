"""The callback, cancellation, Ctrl-C, and the GIL released while the C++ runs."""
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import feature_curves as fc
from conftest import cube_points


@pytest.fixture(scope="module")
def large_cube():
    """A cube of 96,000 points: a run of about a second on two cores."""
    return cube_points(cells=160)[0]


def test_progress_reaches_one_on_the_calling_thread(cube):
    seen, threads = [], set()

    def callback(advancement):
        seen.append(advancement)
        threads.add(threading.get_ident())

    net = fc.detect(cube[0], callback=callback)
    assert len(net) == 12
    assert seen, "the callback was never called"
    assert seen == sorted(seen) and seen[-1] == 1.0 and all(0 <= a <= 1 for a in seen)
    assert threads == {threading.get_ident()}


def test_a_callback_returning_false_stops_the_run(large_cube):
    seen = []

    def stop_at_a_third(advancement):
        seen.append(advancement)
        return advancement < 0.3

    net = fc.detect(large_cube, callback=stop_at_a_third, per_point=True)
    assert net.interrupted and net.statistics["interrupted"]
    assert len(net.polylines) == 0 and net.junctions.shape == (0, 3)
    assert net.point_results is None and "parameters" not in net.statistics
    # Called no more after it said False, well before the end.
    assert 0.3 <= seen[-1] < 0.9
    assert len(fc.detect(large_cube)) == 12


def test_true_and_none_go_on(cube):
    assert len(fc.detect(cube[0], callback=lambda a: True)) == 12
    assert len(fc.detect(cube[0], callback=lambda a: None)) == 12
    # Only False stops: a falsy value other than False goes on.
    assert len(fc.detect(cube[0], callback=lambda a: 0)) == 12


def test_keyboard_interrupt_from_the_callback_propagates(large_cube):
    calls = []

    def interrupt(advancement):
        calls.append(advancement)
        if advancement > 0.1:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        fc.detect(large_cube, callback=interrupt)
    assert calls[-1] > 0.1 and calls[-1] < 1.0
    # Called no more once it raised, and the module still works.
    assert len(fc.detect(cube_points()[0])) == 12


def test_other_exceptions_from_the_callback_propagate(cube):
    def fail(advancement):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        fc.detect(cube[0], callback=fail)


def test_the_phases_take_a_callback_too(large_cube):
    seen = []
    p = fc.resolve_detection_parameters(large_cube)
    c = fc.compute_principal_curvatures(large_cube, p, callback=lambda a: seen.append(a))
    assert seen[-1] == 1.0 and len(c) == len(large_cube)
    stopped = fc.compute_principal_curvatures(large_cube, p, callback=lambda a: a < 0.2)
    assert stopped.interrupted and len(stopped) == 0
    candidates = fc.select_feature_candidates(c, p)
    assert np.count_nonzero(candidates) > 0
    labels = fc.filter_feature_candidates(large_cube, c, candidates, p, callback=lambda a: False)
    assert labels.shape == (0,)


def test_the_gil_is_released_while_the_cpp_runs(large_cube):
    ticks = []
    running = threading.Event()
    done = threading.Event()

    def count():
        running.set()
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    running.wait()
    start = time.perf_counter()
    fc.detect(large_cube)
    end = time.perf_counter()
    done.set()
    counter.join()
    during = [t for t in ticks if start < t < end]
    # The other thread ran throughout: at least one tick per 200 ms of the
    # run (it ticks every millisecond when it gets the GIL).
    assert len(during) >= max(3, (end - start) / 0.2), (len(during), end - start)
    assert max(np.diff([start] + during + [end])) < 0.5


def test_ctrl_c_stops_the_run_with_keyboard_interrupt(tmp_path):
    """A real SIGINT to a process running detect(): KeyboardInterrupt, before the end."""
    script = tmp_path / "interrupted.py"
    script.write_text(textwrap.dedent("""
        import sys
        sys.path.insert(0, sys.argv[1])
        from conftest import cube_points
        import feature_curves as fc
        points = cube_points(cells=260)[0]  # 405,600 points: seconds
        seen = []
        def progress(a):
            if not seen:
                print("started", flush=True)
            seen.append(a)
        try:
            fc.detect(points, callback=progress)
            print("finished", flush=True)
        except KeyboardInterrupt:
            print("interrupted at", seen[-1], flush=True)
    """))
    process = subprocess.Popen([sys.executable, str(script), os.path.dirname(__file__)], stdout=subprocess.PIPE,
                               text=True)
    try:
        assert process.stdout.readline().strip() == "started"
        time.sleep(0.1)
        process.send_signal(signal.SIGINT)
        words = process.stdout.readline().split()
        assert words[:2] == ["interrupted", "at"], words
        assert float(words[2]) < 0.9  # stopped by the signal, not at the end
        assert process.wait(timeout=60) == 0
    finally:
        process.kill()
        process.wait()
