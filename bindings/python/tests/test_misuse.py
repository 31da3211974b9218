# SPDX-License-Identifier: GPL-3.0-or-later
"""What a careless or hostile caller can do to the Python binding, and what
it must get instead of a crash or a silently different number (issue 25,
items 4, 8, 9; issue 26, item 13): close() racing another thread, copies and
pickles, strict arguments naming themselves, exceptions that are also the
standard ones, messages naming the function called, the Sim freed without
the cyclic garbage collector.

A case that crashed the interpreter runs in a child process, so that a
crash fails that test instead of the whole run."""
import copy
import gc
import pickle
import threading
import time
import weakref

import numpy as np
import pytest

import granulargas as gg
import children
from children import run_child


# ---- item 4: close() racing another thread --------------------------------------------

def test_close_while_another_thread_calls_in_a_loop_is_a_clean_error():
    out = run_child("""
        import threading, time
        import granulargas as gg
        for k in range(40):
            sim = gg.Sim(n_particles=128, seed=k + 1)
            seen = []
            def hammer():
                try:
                    while True:
                        sim.stats()
                        sim.positions()
                        sim.advance_time(0.002)
                except gg.GranularGasError as e:
                    seen.append(e)
            t = threading.Thread(target=hammer)
            t.start()
            time.sleep(0.002 * (k % 5))
            sim.close()
            t.join()
            e = seen[0]
            assert isinstance(e, gg.ClosedError) and isinstance(e, ValueError), repr(e)
            assert "closed" in str(e), e
        print("ok")
    """)
    assert out.strip() == "ok"


def test_close_waits_for_an_advance_on_another_thread():
    out = run_child("""
        import threading, time
        import granulargas as gg
        sim = gg.Sim(n_particles=256, seed=2)
        result, started = {}, threading.Event()
        # close() comes once the advance runs (its first collision), not
        # after a fixed delay, which valgrind's slower start can outlast.
        sim.observe_collisions(lambda ev: started.set(), batch_size=1)
        runner = threading.Thread(target=lambda: result.setdefault("ran", sim.advance_time(1e6)))
        runner.start()
        assert started.wait(600)
        closer = threading.Thread(target=sim.close)
        closer.start()
        closer.join(0.3)
        assert closer.is_alive(), "close() returned while the advance ran"
        sim.request_stop()          # the documented way to end it sooner
        runner.join(10)
        closer.join(10)
        assert not runner.is_alive() and not closer.is_alive()
        assert result["ran"] is False, result
        try:
            sim.stats()
        except gg.ClosedError as e:
            print("closed:", e)
    """)
    assert out.startswith("closed:") and "closed" in out


def test_close_from_inside_an_observer_is_refused(sim):
    def close_me(ev):
        sim.close()
    sim.observe_collisions(close_me, batch_size=1)
    with pytest.raises(gg.InCallbackError) as e:
        sim.advance_time(1.0)
    assert isinstance(e.value, RuntimeError) and "close" in str(e.value)
    assert sim.validate() < 1e-9


@pytest.fixture
def sim():
    with gg.Sim(n_particles=128, seed=4) as s:
        yield s


# ---- item 4: copies and pickles are real copies ---------------------------------------

def test_copies_and_pickles_are_independent_with_the_same_future():
    out = run_child("""
        import copy, pickle
        import numpy as np
        import granulargas as gg
        sim = gg.Sim(n_particles=128, seed=5)
        sim.advance_time(0.2)
        twins = [copy.copy(sim), copy.deepcopy(sim), pickle.loads(pickle.dumps(sim))]
        ref = gg.Sim.from_checkpoint(sim.checkpoint())
        ref.advance_time(0.3)
        for twin in twins:
            assert twin is not sim and twin.handle != sim.handle
            assert twin.stats() == sim.stats()
            twin.advance_time(0.3)
            assert (twin.positions() == ref.positions()).all()
            assert (twin.velocities() == ref.velocities()).all()
            twin.close()
        sim.advance_time(0.3)       # the original outlives its closed copies
        assert (sim.positions() == ref.positions()).all()
        print("ok")
    """)
    assert out.strip() == "ok"


def test_a_pickled_sim_runs_in_another_process():
    import multiprocessing
    sim = gg.Sim(n_particles=64, seed=9)
    sim.advance_time(0.1)
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(1) as pool:
        theirs = pool.apply_async(_advance_and_checkpoint, (sim, 0.2)).get(timeout=children.TIMEOUT)
    sim.advance_time(0.2)
    assert theirs == sim.checkpoint()


def _advance_and_checkpoint(sim, span):
    sim.advance_time(span)
    return sim.checkpoint()


def test_measurements_refuse_copies_clearly(sim):
    m = sim.measure(gg.Kind.ENERGY)
    for make in (copy.copy, copy.deepcopy, pickle.dumps):
        with pytest.raises(TypeError, match="Measure"):
            make(m)
    m.close()


def test_config_copies_are_independent():
    c = gg.Config(mass=2.0)
    d = copy.copy(c)
    d.mass = 3.0
    assert c.mass == 2.0
    e = pickle.loads(pickle.dumps(c))
    assert e == c and e is not c


# ---- item 8 and issue 26 item 13: strict arguments -------------------------------------

def _bad_sim(**fields):
    return lambda: gg.Sim(**fields)


CASES = [
    # (what, call, exception, word the message must contain)
    ("seed=-1", _bad_sim(seed=-1), ValueError, "seed"),
    ("seed=2**64", _bad_sim(seed=2 ** 64), ValueError, "seed"),
    ("rotation_policy=1.9", _bad_sim(rotation_policy=1.9), TypeError, "rotation_policy"),
    ("rotation_policy=7", _bad_sim(rotation_policy=7), ValueError, "rotation_policy"),
    ("n_particles=2**70", _bad_sim(n_particles=2 ** 70), ValueError, "n_particles"),
    ("n_particles=2**64+64", _bad_sim(n_particles=2 ** 64 + 64), ValueError, "n_particles"),
    ("n_particles=64.0", _bad_sim(n_particles=64.0), TypeError, "n_particles"),
    ("n_particles=True", _bad_sim(n_particles=True), TypeError, "n_particles"),
    ("mass='2'", _bad_sim(mass="2"), TypeError, "mass"),
    ("mass=None", _bad_sim(mass=None), TypeError, "mass"),
    ("restitution=1+0j", _bad_sim(restitution=1 + 0j), TypeError, "restitution"),
    ("drive=1e300", _bad_sim(drive=1e300), TypeError, "drive"),
]


def _on(sim, method, *args, **kw):
    return lambda: getattr(sim, method)(*args, **kw)


def sim_cases(sim):
    n = sim.n_particles
    return [
        ("advance_collisions(2.9)", _on(sim, "advance_collisions", 2.9), TypeError, "count"),
        ("advance_collisions(2**64+3)", _on(sim, "advance_collisions", 2 ** 64 + 3), ValueError, "count"),
        ("advance_events(-2**63-1)", _on(sim, "advance_events", -2 ** 63 - 1), ValueError, "count"),
        ("advance_time('1')", _on(sim, "advance_time", "1"), TypeError, "duration"),
        ("advance_until(None)", _on(sim, "advance_until", None), TypeError, "t_end"),
        ("advance_time(10**400)", _on(sim, "advance_time", 10 ** 400), ValueError, "duration"),
        ("batch_size=2.5", _on(sim, "observe_collisions", print, batch_size=2.5), TypeError, "batch_size"),
        ("batch_size=2**64+1", _on(sim, "observe_kicks", print, batch_size=2 ** 64 + 1), ValueError,
         "batch_size"),
        ("interval='0.1'", _on(sim, "observe_samples", print, interval="0.1"), TypeError, "interval"),
        ("particles=[0.7, 1.2]", _on(sim, "measure", gg.Kind.TRACERS, particles=[0.7, 1.2]), TypeError,
         "particles"),
        ("particles=[[0, 1]]", _on(sim, "measure", gg.Kind.TRACERS, particles=[[0, 1]]), ValueError,
         "particles"),
        ("particles=[2**64]", _on(sim, "measure", gg.Kind.TRACERS, particles=[2 ** 64]), ValueError,
         "particles"),
        ("blocks=2**64+16", _on(sim, "measure", gg.Kind.ENERGY, blocks=2 ** 64 + 16), ValueError, "blocks"),
        ("particle_count=2**64+3", _on(sim, "measure", gg.Kind.TRACERS, particle_count=2 ** 64 + 3),
         ValueError, "particle_count"),
        ("bins=3.5", _on(sim, "measure", gg.Kind.VELOCITY, bins=3.5), TypeError, "bins"),
        ("frame=1.5", _on(sim, "velocities", 1.5), TypeError, "frame"),
        ("set_velocities((2, N))", _on(sim, "set_velocities", np.zeros((2, n))), ValueError, "shape"),
        ("set_velocities(strings)", _on(sim, "set_velocities", np.array(["a"] * 2 * n)), TypeError,
         "velocities"),
        ("set_positions((N, 3))", _on(sim, "set_positions", np.zeros((n, 3))), ValueError, "shape"),
        ("disks(0.5, 2)", _on(sim, "disks", 0.5, 2), TypeError, "first"),
        ("disks(0, 2**64)", _on(sim, "disks", 0, 2 ** 64), ValueError, "count"),
        ("remove_observer(1.0)", _on(sim, "remove_observer", 1.0), TypeError, "observer_id"),
        ("save('a\\0b')", _on(sim, "save", "a\0b"), ValueError, "NUL"),
        ("save(3)", _on(sim, "save", 3), TypeError, "path"),
        ("set_collision_model(restitution='0.5')", _on(sim, "set_collision_model", restitution="0.5"),
         TypeError, "restitution"),
    ]


@pytest.mark.parametrize("what,call,kind,word", CASES, ids=[c[0] for c in CASES])
def test_a_bad_configuration_value_is_refused_by_name(what, call, kind, word):
    with pytest.raises(kind) as e:
        call()
    assert isinstance(e.value, gg.GranularGasError)
    assert word in str(e.value), str(e.value)


def test_bad_call_arguments_are_refused_by_name(sim):
    before = sim.checkpoint()
    for what, call, kind, word in sim_cases(sim):
        with pytest.raises(kind) as e:
            call()
        assert isinstance(e.value, gg.GranularGasError), what
        assert word in str(e.value), f"{what}: {e.value}"
    assert sim.checkpoint() == before  # nothing ran, nothing changed


def test_an_embedded_nul_never_reaches_the_file_system(tmp_path):
    with gg.Sim(n_particles=32) as s:
        target = tmp_path / "a"
        with pytest.raises(ValueError, match="NUL"):
            s.save(str(target) + "\0b")
        assert not target.exists()
        s.save(target)
    with pytest.raises(ValueError, match="NUL"):
        gg.Sim.load(str(target) + "\0junk")


def test_the_numbers_that_were_wrapped_now_run_what_was_asked(sim):
    c0 = sim.stats().collisions
    sim.advance_collisions(np.int64(3))
    assert sim.stats().collisions == c0 + 3
    sim.observe_collisions(lambda ev: None, batch_size=np.int32(8))
    assert gg.Config(seed=2 ** 64 - 1).seed == 2 ** 64 - 1
    assert gg.Config(rotation_policy="resample").rotation_policy is gg.RotationPolicy.RESAMPLE


def test_errors_are_also_the_standard_exceptions(sim):
    with pytest.raises(ValueError):
        gg.Sim(restitution=1.5)
    with pytest.raises(ValueError):
        gg.Sim.from_checkpoint(b"not a checkpoint")
    m = sim.measure(gg.Kind.ENERGY)
    with pytest.raises(LookupError):
        m.scalar("nonsense")
    with pytest.raises(LookupError):
        m["nonsense"]
    with pytest.raises(OSError):
        gg.Sim.load("/nonexistent/checkpoint")
    expected = {gg.Status.ERR_OUT_OF_MEMORY: MemoryError, gg.Status.ERR_IO: OSError,
                gg.Status.ERR_NOT_FOUND: LookupError, gg.Status.ERR_OUT_OF_RANGE: ValueError,
                gg.Status.ERR_NOT_FINITE: ValueError, gg.Status.ERR_ARRAY_LENGTH: ValueError,
                gg.Status.ERR_BUSY: RuntimeError, gg.Status.ERR_IN_CALLBACK: RuntimeError,
                gg.Status.ERR_COLLAPSE: RuntimeError, gg.Status.ERR_CHECKPOINT: ValueError}
    for status in gg.Status:
        if status in (gg.Status.OK, gg.Status.STOPPED):
            continue
        e = gg.error_for(status, "m")
        assert isinstance(e, gg.GranularGasError) and e.status == status and e.message == "m"
        assert isinstance(e, expected.get(status, Exception)), status
        assert pickle.loads(pickle.dumps(e)).status == status
    with pytest.raises(AttributeError):
        gg.Config().nonsense = 1
    with pytest.raises(TypeError):
        gg.Sim(nonsense=1)


# ---- item 9: messages name the function called ----------------------------------------

def test_positions_reports_its_own_function_when_busy():
    with gg.Sim(n_particles=256, seed=1) as s:
        def advance():
            # The main thread's polling below can hold the handle just when
            # this advance starts (likely under valgrind): then try again.
            while True:
                try:
                    return s.advance_time(1e6)
                except gg.BusyError:
                    time.sleep(0.001)
        t = threading.Thread(target=advance)
        t.start()
        try:
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline:   # until the advance holds the handle
                try:
                    s.time
                except gg.BusyError:
                    break
            with pytest.raises(gg.BusyError) as e:
                s.positions()
            assert "gg_sim_get_positions" in str(e.value) and "get_stats" not in str(e.value)
            with pytest.raises(gg.BusyError) as e:
                s.velocities()
            assert "gg_sim_get_velocities" in str(e.value)
        finally:
            s.request_stop()
            t.join()


def test_advance_time_reports_advance_time(sim):
    def again(ev):
        sim.advance_time(1.0)
    sim.observe_collisions(again, batch_size=1)
    with pytest.raises(gg.InCallbackError) as e:
        sim.advance_time(1.0)
    assert "gg_sim_advance_time" in str(e.value) and "advance_until" not in str(e.value)


# ---- reference cycles -----------------------------------------------------------------

def test_del_frees_a_sim_with_observers_without_the_garbage_collector():
    gc.collect()
    gc.disable()
    try:
        s = gg.Sim(n_particles=64, seed=1)
        s.observe_collisions(lambda ev: None)
        s.observe_samples(lambda smp: None, interval=0.1)
        m = s.measure(gg.Kind.ENERGY)
        s.advance_time(0.35)
        alive = weakref.ref(s)
        del s
        assert alive() is None, gc.get_referrers(alive())
        assert m.get("energy").size == 4        # the measurement keeps its results
        m.close()
    finally:
        gc.enable()
