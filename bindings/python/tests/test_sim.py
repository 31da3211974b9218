# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python binding drives a real simulation: energy balance, observers
seeing every collision in batches and reading the state, samples, detailed
records, exceptions raised from callbacks, measurements as arrays, detached
measurements, checkpoints, fits, errors with the library's messages."""
import numpy as np
import pytest

import granulargas as gg


@pytest.fixture
def sim():
    with gg.Sim(n_particles=256, seed=3) as s:
        yield s


def test_energy_balance_closes(sim):
    assert sim.advance_time(2.0) is True
    s = sim.stats()
    assert s.kicks == 1000
    miss = s.initial_kinetic_energy + s.energy_injected - s.energy_dissipated - s.kinetic_energy
    assert abs(miss) < 1e-12 * s.energy_injected
    assert sim.validate() < 1e-9
    p = sim.positions()
    assert p.shape == (256, 2) and (p >= 0).all() and (p < 1).all()
    v = sim.velocities(gg.Frame.COM)
    assert np.allclose(v.mean(axis=0), 0.0, atol=1e-15)
    assert sim.config().n_particles == 256


def test_config_fields_and_enums():
    c = gg.Config(mass=2.0, rotation_policy=gg.RotationPolicy.RESAMPLE, diameter=0.01)
    assert c.mass == 2.0 and c.rotation_policy is gg.RotationPolicy.RESAMPLE
    assert c.area_fraction == 0.0
    with pytest.raises(AttributeError):
        c.nonsense = 1
    with gg.Sim(c, n_particles=64) as s:
        got = s.config()
        assert got.diameter == 0.01 and got.area_fraction > 0


def test_keyed_rotation_draws_reach_the_library():
    """RotationDraws: the default stream, keyed read back and a different
    trajectory of the same seed, reproducible; another value refused by name."""
    assert gg.Config().rotation_draws is gg.RotationDraws.STREAM
    runs = []
    for draws in (gg.RotationDraws.STREAM, gg.RotationDraws.KEYED, gg.RotationDraws.KEYED):
        with gg.Sim(n_particles=256, restitution=0.5, seed=4, rotation_draws=draws) as s:
            assert s.config().rotation_draws == draws
            assert s.advance_time(1.0)
            runs.append(s.positions().copy())
    assert not np.array_equal(runs[0], runs[1]) and np.array_equal(runs[1], runs[2])
    with pytest.raises(gg.GranularGasError) as e:
        gg.Sim(rotation_draws=2)
    assert e.value.status == gg.Status.ERR_OUT_OF_RANGE and "rotation_draws" in e.value.message


def test_a_bad_configuration_raises_with_the_message():
    with pytest.raises(gg.GranularGasError) as e:
        gg.Sim(restitution=1.5)
    assert e.value.status == gg.Status.ERR_OUT_OF_RANGE
    assert "restitution" in e.value.message


def test_batched_and_single_observers_see_every_collision(sim):
    seen = {"batched": [], "single": 0}
    sim.observe_collisions(lambda ev: seen["batched"].append(ev), batch_size=64)

    def single(ev):
        assert len(ev) == 1
        assert sim.time == ev["time"][0]  # the state is the one just after the event
        xy, _ = sim.disks(int(ev["i"][0]), 1)
        assert xy.shape == (1, 2)
        seen["single"] += 1
    sim.observe_collisions(single, batch_size=1)
    sim.advance_time(0.5)
    events = np.concatenate(seen["batched"])
    assert events.dtype == gg.collision_dtype
    n = sim.stats().collisions
    assert len(events) == n == seen["single"] > 0
    assert (np.diff(events["time"]) >= 0).all()
    assert (events["normal_speed"] > 0).all()


def test_details_carry_the_basic_record(sim):
    basic, detail = [], []
    sim.observe_collisions(basic.append, batch_size=16)
    sim.observe_collision_details(detail.append, batch_size=7)
    sim.advance_collisions(500)
    b, d = np.concatenate(basic), np.concatenate(detail)
    assert len(b) == len(d) == 500
    assert d.dtype == gg.collision_detail_dtype
    assert (d["event"].tobytes() == b.tobytes())
    assert np.allclose(np.hypot(d["normal"][:, 0], d["normal"][:, 1]), 1.0)


def test_stop_and_removal(sim):
    count = [0]

    def kicks(ev):
        count[0] += len(ev)
        return gg.STOP if count[0] == 3 else None
    kid = sim.observe_kicks(kicks, batch_size=1)
    assert sim.advance_time(1.0) is False
    assert sim.stats().kicks == 3
    sim.remove_observer(kid)
    assert sim.advance_time(0.01) is True
    assert count[0] == 3
    with pytest.raises(gg.GranularGasError) as e:
        sim.remove_observer(kid)
    assert e.value.status == gg.Status.ERR_NOT_FOUND


def test_an_observer_removes_itself(sim):
    calls = []

    def once(ev):
        calls.append(len(ev))
        sim.remove_observer(oid)
    oid = sim.observe_collisions(once, batch_size=1)
    sim.advance_time(0.2)
    assert calls == [1]


def test_an_exception_in_a_callback_stops_the_run_and_is_reraised(sim):
    def bad(ev):
        raise ValueError("observer bug")
    sim.observe_collisions(bad, batch_size=1)
    with pytest.raises(ValueError, match="observer bug"):
        sim.advance_time(1.0)
    assert sim.stats().collisions == 1  # stopped right after the first delivery


def test_forbidden_calls_from_a_callback_raise_in_callback(sim):
    def advance(ev):
        sim.advance_time(1.0)
    sim.observe_collisions(advance, batch_size=1)
    with pytest.raises(gg.GranularGasError) as e:
        sim.advance_time(1.0)
    assert e.value.status == gg.Status.ERR_IN_CALLBACK


def test_samples_at_their_times_with_the_state(sim):
    times = []

    def sample(s):
        assert sim.time == s.time
        times.append((s.time, s.index))
    sim.observe_samples(sample, interval=0.25, start=0.5)
    sim.advance_time(1.0)
    assert times == [(0.5, 0), (0.75, 1), (1.0, 2)]
    with pytest.raises(gg.GranularGasError) as e:
        sim.observe_samples(sample, interval=0.0)
    assert e.value.status == gg.Status.ERR_OUT_OF_RANGE


def test_measurements_as_arrays():
    # Started 50 times hotter than its steady state, so that the energy
    # relaxes over the record and its time is a number the fit must find
    # (about 0.7 over seeds; from the default start it is noise).
    with gg.Sim(n_particles=256, seed=3, init_kT=0.05) as sim:
        _measurements_as_arrays(sim)


def _measurements_as_arrays(sim):
    energy = sim.measure(gg.Kind.ENERGY, interval=0.02)
    sim.advance_time(2.0)
    assert energy.get("energy").shape == (101,)
    assert 0.3 < energy["tau"] < 1.5
    assert "callback_seconds" in energy.names()
    with pytest.raises(gg.GranularGasError) as e:
        energy.scalar("nonsense")
    assert e.value.status == gg.Status.ERR_NOT_FOUND
    sim.close()
    assert energy.get("time").shape == (101,)  # results outlive the simulation
    energy.close()


def test_tracers_with_a_list_of_disks(sim):
    t = sim.measure(gg.Kind.TRACERS, particles=[1, 7, 200])
    sim.advance_time(0.2)
    assert t.get("x").size % 3 == 0 and t.get("x").size > 0
    with pytest.raises(gg.GranularGasError) as e:
        sim.measure(gg.Kind.TRACERS, particles=[1, 256])
    assert e.value.status == gg.Status.ERR_OUT_OF_RANGE
    with pytest.raises(AttributeError):
        sim.measure(gg.Kind.TRACERS, nonsense=1)


def test_a_detached_measurement_fed_the_events_agrees(sim):
    live = sim.measure(gg.Kind.DISSIPATED_ENERGY)
    events = []
    sim.observe_collisions(events.append, batch_size=64)
    sim.advance_collisions(3000)
    fed = gg.Measure.detached(sim.config(), gg.Kind.DISSIPATED_ENERGY)
    fed.feed_collisions(np.concatenate(events))
    assert fed.scalar("collisions") == live.scalar("collisions") == 3000
    assert (fed.get("counts") == live.get("counts")).all()
    with pytest.raises(gg.GranularGasError) as e:
        fed.feed_sample(0.0, np.full(4, 0.5), np.zeros(6))
    assert e.value.status == gg.Status.ERR_ARRAY_LENGTH
    with pytest.raises(gg.GranularGasError) as e:
        live.feed_collisions(np.zeros(0, gg.collision_dtype))
    assert e.value.status == gg.Status.ERR_INVALID_ARGUMENT


def test_lengths_are_checked(sim):
    for bad in (np.zeros(3), np.zeros((256, 3))):
        with pytest.raises(gg.GranularGasError) as e:
            sim.set_velocities(bad)
        assert e.value.status == gg.Status.ERR_ARRAY_LENGTH
    with pytest.raises(gg.GranularGasError):
        sim.disks(250, 7)
    x = [1.0, 2.0, 4.0, 8.0]
    with pytest.raises(gg.GranularGasError) as e:
        gg.fit_power_law(x, x[:3])
    assert e.value.status == gg.Status.ERR_ARRAY_LENGTH
    with pytest.raises(gg.GranularGasError):
        gg.fit_collision_rate(x, x, [1.0])


def test_checkpoints_resume_bit_for_bit(sim, tmp_path):
    sim.advance_time(0.3)
    data = sim.checkpoint()
    with gg.Sim.from_checkpoint(data) as b:
        sim.advance_time(0.3)
        b.advance_time(0.3)
        assert (sim.positions() == b.positions()).all()
    with pytest.raises(gg.GranularGasError) as e:
        gg.Sim.from_checkpoint(data[: len(data) // 2])
    assert e.value.status == gg.Status.ERR_CHECKPOINT
    sim.save(tmp_path / "c.ggc")
    with gg.Sim.load(tmp_path / "c.ggc") as c:
        assert (c.velocities() == sim.velocities()).all()


def test_collision_model_changes_live(sim):
    assert sim.collision_model().restitution == 0.8
    sim.set_collision_model(restitution=0.5, rotation_policy=gg.RotationPolicy.SKIP)
    assert sim.config().restitution == 0.5
    with pytest.raises(gg.GranularGasError):
        sim.set_collision_model(restitution=-1)


def test_power_law_fit_is_exact_on_exact_data():
    x = np.array([1.0, 2.0, 4.0, 8.0])
    fit = gg.fit_power_law(x, 4.97e-3 * x ** 0.65)
    assert abs(fit.params[1] - 0.65) < 1e-12
    assert abs(fit.params[0] / 4.97e-3 - 1) < 1e-12


def test_version_and_library():
    assert gg.version() == gg.__version__
    assert gg.status_string(gg.Status.ERR_BUSY)


def test_a_missing_library_is_a_clear_import_error(tmp_path):
    import os
    import subprocess
    import sys
    env = dict(os.environ, GRANULARGAS_LIBRARY=str(tmp_path / "libgranulargas.so.0"))
    env.pop("GRANULARGAS_LIB_DIR", None)
    r = subprocess.run([sys.executable, "-c", "import granulargas"], env=env, capture_output=True, text=True)
    assert r.returncode != 0
    assert "GRANULARGAS_LIBRARY" in r.stderr and "no such file" in r.stderr


def test_set_threads_keeps_the_trajectory():
    """The binding's set_threads: 20000 disks run on 2 threads from the
    start, and switched to 3 midway, give the one thread's positions,
    velocities and statistics bit for bit; counts outside [1, 256] and
    non-integers are refused. (20000 disks are below the library's floor of
    2^15 disks per thread: CTest's environment sets
    GRANULARGAS_SPLIT_THRESHOLD=4096, so that the passes split here; without
    it they run serial. The split passes' bits are also tested in C,
    test_threads, test_threads_engine and checksum_split.)"""
    for draws in (gg.RotationDraws.STREAM, gg.RotationDraws.KEYED):
        _threads_alike(dict(n_particles=20000, box_length=4.42, seed=5, rotation_draws=draws))


def _threads_alike(cfg):
    """test_set_threads_keeps_the_trajectory for one configuration (keyed
    angles: the windows' events also run by groups, docs/parallel_events.md)."""
    with gg.Sim(**cfg) as one, gg.Sim(**cfg) as two, gg.Sim(**cfg) as switched:
        two.set_threads(2)
        for s in (one, two, switched):
            s.advance_time(0.05)
        switched.set_threads(3)
        assert (one.config().threads, two.config().threads, switched.config().threads) == (1, 2, 3)
        for s in (one, two, switched):
            s.advance_time(0.05)
        for s in (two, switched):
            assert s.positions().tobytes() == one.positions().tobytes()
            assert s.velocities().tobytes() == one.velocities().tobytes()
            assert s.stats().energy_injected == one.stats().energy_injected
        assert one.stats().kicks == 50
        for bad in (0, -1, 257):
            with pytest.raises(gg.OutOfRangeError):
                one.set_threads(bad)
        with pytest.raises(gg.GranularGasError):
            one.set_threads(2.5)
