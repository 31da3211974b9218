# SPDX-License-Identifier: GPL-3.0-or-later
"""Ctrl-C during an advance (issue 25, item 7): KeyboardInterrupt within
about 0.1 s, with or without Python observers, the simulation left
consistent and bitwise on the uninterrupted run's course; a request that
came too late for its advance does not stop the next one; a program's own
SIGINT handler, its wakeup fd (asyncio's) and advances on other threads are
left alone.

Each case runs in a child process that sends itself SIGINT: a Ctrl-C that
is ignored shows as a timeout of that child, not as a hung test run."""
import os

import pytest

import children

# Under valgrind everything is some 50 times slower.
LATENCY_BOUND = float(os.environ.get("GRANULARGAS_TEST_LATENCY", "0.1"))
TIMEOUT = float(os.environ.get("GRANULARGAS_TEST_TIMEOUT", "60"))


PRELUDE = """
import os, signal, threading, time
import numpy as np
import granulargas as gg
from granulargas import _interrupt

# Ctrl-C as an interactive Python has it, whatever this test was started
# from: a shell's background job inherits SIGINT ignored, and then a process
# neither raises KeyboardInterrupt nor lets the binding handle it.
signal.signal(signal.SIGINT, signal.default_int_handler)

def sigint_after(delay, sent, wait=True):
    # `delay` after the main thread's advance is under way (its Ctrl-C
    # handling entered; `wait`): under valgrind, getting there can take
    # longer than any fixed delay, and a Ctrl-C before the advance is not
    # these tests' case.
    def send():
        t0 = time.monotonic()
        while wait and not _interrupt._running and time.monotonic() - t0 < 600:
            time.sleep(0.001)
        time.sleep(delay)
        sent["t"] = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)
    threading.Thread(target=send, daemon=True).start()

def same_future(sim, make, span):
    t = sim.time
    sim.advance_until(t + span)
    ref = make()
    ref.advance_until(t + span)
    assert (sim.positions() == ref.positions()).all()
    assert (sim.velocities() == ref.velocities()).all()
    assert sim.stats() == ref.stats()
"""


def run_child(code):
    return children.run_child(code, timeout=TIMEOUT, prelude=PRELUDE)


@pytest.mark.parametrize("observer", ["none", "collisions", "samples"])
def test_ctrl_c_raises_keyboard_interrupt_promptly_and_leaves_the_sim_usable(observer):
    out = run_child(f"""
        make = lambda: gg.Sim(n_particles=1024, mass=2.0, seed=3)
        sim = make()
        seen, ids = [0], []
        if "{observer}" == "collisions":
            ids.append(sim.observe_collisions(lambda ev: seen.__setitem__(0, seen[0] + len(ev)), batch_size=1))
        elif "{observer}" == "samples":
            ids.append(sim.observe_samples(lambda s: seen.__setitem__(0, seen[0] + 1), interval=0.002))
        sent = {{}}
        sigint_after(0.3, sent)
        try:
            sim.advance_time(1e6)
            raise SystemExit("the advance was not interrupted")
        except KeyboardInterrupt:
            latency = time.monotonic() - sent["t"]
        assert sim.validate() < 1e-9
        assert 0 < sim.time < 1e6
        if "{observer}" != "none":
            assert seen[0] > 0
            for oid in ids:
                sim.remove_observer(oid)
        same_future(sim, make, 0.1)
        print(f"latency {{latency:.6f}}")
    """)
    latency = float(out.split()[-1])
    print(f"Ctrl-C to KeyboardInterrupt ({observer}): {latency * 1e3:.3f} ms")
    assert latency < LATENCY_BOUND


def test_a_ctrl_c_after_the_last_event_does_not_stop_the_next_advance():
    out = run_child("""
        sim = gg.Sim(n_particles=16, area_fraction=0.01, seed=1)
        target = sim.stats().events + 3
        def at_the_last_event(ev):
            if sim.stats().events == target:
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.05)   # the stop request comes after the last event
        sim.observe_collisions(at_the_last_event, batch_size=1)
        sim.observe_kicks(at_the_last_event, batch_size=1)
        try:
            sim.advance_events(3)
            raise SystemExit("the Ctrl-C was lost")
        except KeyboardInterrupt:
            pass
        assert sim.stats().events == target
        t = sim.time
        assert sim.advance_time(0.01) is True
        assert sim.time == t + 0.01
        print("ok")
    """)
    assert out.strip() == "ok"


def test_the_programs_own_sigint_handler_is_left_alone():
    out = run_child("""
        calls = []
        signal.signal(signal.SIGINT, lambda *a: calls.append(time.monotonic()))
        handler = signal.getsignal(signal.SIGINT)
        sim = gg.Sim(n_particles=256, seed=2)
        sent = {}
        sigint_after(0.05, sent, wait=False)   # no handling of ours to wait for
        t0 = time.monotonic()
        # Until the handler has run (0.05 s here; seconds under valgrind),
        # then a little longer, in short advances.
        while (not calls or time.monotonic() - calls[0] < 0.2) and time.monotonic() - t0 < 60:
            assert sim.advance_time(0.01) is True
        assert signal.getsignal(signal.SIGINT) is handler
        assert len(calls) == 1, calls
        print("ok")
    """)
    assert out.strip() == "ok"


def test_the_wakeup_fd_is_restored_and_sees_the_signal():
    out = run_child("""
        r, w = os.pipe()
        os.set_blocking(w, False)
        signal.set_wakeup_fd(w)
        sim = gg.Sim(n_particles=512, seed=2)
        sent = {}
        sigint_after(0.1, sent)
        try:
            sim.advance_time(1e6)
        except KeyboardInterrupt:
            pass
        assert signal.set_wakeup_fd(-1) == w
        assert os.read(r, 16) == bytes([signal.SIGINT])
        print("ok")
    """)
    assert out.strip() == "ok"


def test_asyncio_signal_handling_still_works_around_an_advance():
    out = run_child("""
        import asyncio
        async def main():
            loop = asyncio.get_running_loop()
            got = asyncio.Event()
            loop.add_signal_handler(signal.SIGUSR1, got.set)
            handler = signal.getsignal(signal.SIGINT)
            sim = gg.Sim(n_particles=256, seed=2)
            threading.Timer(0.05, os.kill, (os.getpid(), signal.SIGUSR1)).start()
            t0 = time.monotonic()
            while time.monotonic() - t0 < 0.3:
                sim.advance_time(0.01)
            await asyncio.wait_for(got.wait(), 5)
            assert signal.getsignal(signal.SIGINT) is handler
            print("ok")
        asyncio.run(main())
    """)
    assert out.strip() == "ok"


def test_an_advance_on_another_thread_runs_and_is_stoppable():
    out = run_child("""
        sim = gg.Sim(n_particles=256, seed=2)
        box = {}
        t = threading.Thread(target=lambda: box.setdefault("r", sim.advance_time(1e6)))
        t.start()
        time.sleep(0.1)
        sim.request_stop()
        t.join(10)
        assert box["r"] is False and sim.validate() < 1e-9
        t = threading.Thread(target=lambda: box.setdefault("again", sim.advance_time(0.01)))
        t.start()
        t.join(10)
        assert box["again"] is True
        print("ok")
    """)
    assert out.strip() == "ok"
