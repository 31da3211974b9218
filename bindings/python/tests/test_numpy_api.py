# SPDX-License-Identifier: GPL-3.0-or-later
"""The package as numpy users expect it (issue 25): state as read-only
arrays without a copy per call, or filled into the caller's arrays; events
recorded as structured arrays; every measurement's results as a dict of
arrays; docstrings, type hints, reprs and discoverable configuration
fields; py.typed."""
import inspect
import os

import numpy as np
import pytest

import granulargas as gg


@pytest.fixture
def sim():
    with gg.Sim(n_particles=200, seed=11) as s:
        yield s


def test_state_arrays_are_read_only_snapshots_reused_until_the_state_changes(sim):
    p = sim.positions()
    assert p.shape == (200, 2) and p.dtype == np.float64 and not p.flags.writeable
    with pytest.raises(ValueError):
        p[0, 0] = 0.5
    assert sim.positions() is p                 # no copy while nothing changed
    v = sim.velocities(gg.Frame.COM)
    assert sim.velocities(gg.Frame.COM) is v and sim.velocities() is not v
    kept = p.copy()
    sim.advance_time(0.05)
    q = sim.positions()
    assert q is not p and (p == kept).all()     # the old snapshot stays what it was
    assert not (q == p).all()


def test_out_arrays_are_filled_in_place(sim):
    out = np.empty((200, 2))
    assert sim.positions(out=out) is out
    assert (out == sim.positions()).all()
    vout = np.empty((200, 2))
    assert sim.velocities(gg.Frame.COM, out=vout) is vout
    assert (vout == sim.velocities(gg.Frame.COM)).all()
    for bad, kind in [(np.empty((200, 3)), ValueError), (np.empty((200, 2), np.float32), TypeError),
                      (np.empty((2, 200)).T, ValueError), ([[0.0] * 2] * 200, TypeError)]:
        with pytest.raises(kind, match="out"):
            sim.positions(out=bad)
    ro = np.empty((200, 2))
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="out"):
        sim.velocities(out=ro)


def test_state_read_from_an_observer_is_fresh_at_each_event(sim):
    seen = []
    sim.observe_collisions(lambda ev: seen.append(sim.positions()), batch_size=1)
    sim.advance_collisions(3)
    assert len(seen) == 3 and not (seen[0] == seen[2]).all()


def test_a_recorder_returns_the_events_of_a_span_as_structured_arrays(sim):
    plain, kicks = [], []
    sim.observe_collisions(plain.append, batch_size=7)
    sim.observe_kicks(kicks.append, batch_size=3)
    with sim.record(collisions=True, details=True, kicks=True) as rec:
        sim.advance_time(0.3)
    sim.advance_time(0.1)                       # after the span: not recorded
    c, d, k = rec.collisions, rec.details, rec.kicks
    assert c.dtype == gg.collision_dtype and d.dtype == gg.collision_detail_dtype and k.dtype == gg.kick_dtype
    assert c.ndim == d.ndim == k.ndim == 1
    n_span = len(c)
    assert n_span > 0 and len(d) == n_span and len(k) == 150
    assert (d["event"].tobytes() == c.tobytes())
    everything = np.concatenate(plain)
    assert c.tobytes() == everything[:n_span].tobytes()
    assert (k["time"] <= 0.3).all() and k.tobytes() == np.concatenate(kicks)[:150].tobytes()
    assert "collisions" in repr(rec)
    empty = sim.record(kicks=False, collisions=False, details=True)
    empty.stop()
    assert empty.details.shape == (0,) and empty.details.dtype == gg.collision_detail_dtype


ALL_KINDS = {gg.Kind.ENERGY: {}, gg.Kind.COLLISION_RATE: {}, gg.Kind.SNAPSHOTS: {"interval": 0.1},
             gg.Kind.DISSIPATION_PLACES: {}, gg.Kind.VELOCITY: {}, gg.Kind.CORRELATIONS: {},
             gg.Kind.STRUCTURE: {}, gg.Kind.DISSIPATED_ENERGY: {}, gg.Kind.TRACERS: {"particles": [0, 3, 9]},
             gg.Kind.REPEATS: {"repeat_window": 1e-3}, gg.Kind.PLACE_WINDOWS: {"capacity": 2048}}


def test_every_kind_gives_its_results_as_a_dict_of_arrays():
    with gg.Sim(n_particles=256, seed=2) as s:
        ms = {kind: s.measure(kind, **params) for kind, params in ALL_KINDS.items()}
        s.advance_time(1.0)
        for kind, m in ms.items():
            r = m.results()
            assert set(r) | set(r.missing) == set(m.names()), kind
            assert len(r) > 0, kind
            for name, a in r.items():
                assert isinstance(a, np.ndarray) and a.dtype == np.float64, (kind, name)
                assert (a == m.get(name)).all() or np.isnan(a).all(), (kind, name)
                assert getattr(r, name) is a
            for name, why in r.missing.items():
                assert isinstance(why, str) and why, (kind, name)
            assert kind.name in repr(m)


def _public(obj):
    for name, member in inspect.getmembers(obj):
        if name.startswith("_") and name not in ("__init__",):
            continue
        yield name, member


def test_every_public_function_and_method_has_a_docstring_and_hints():
    missing, unhinted = [], []
    for name in gg.__all__:
        obj = getattr(gg, name)
        if inspect.isclass(obj):
            if not inspect.getdoc(obj):
                missing.append(name)
            for mname, member in _public(obj):
                fn = member.fget if isinstance(member, property) else member
                if not (inspect.isfunction(fn) or inspect.ismethod(fn)):
                    continue
                if fn.__qualname__.split(".")[0] != obj.__name__:
                    continue   # inherited from a standard class
                if not inspect.getdoc(fn):
                    missing.append(f"{name}.{mname}")
                if fn.__annotations__ == {} and mname != "__init__":
                    unhinted.append(f"{name}.{mname}")
        elif inspect.isfunction(obj):
            if not inspect.getdoc(obj):
                missing.append(name)
            if not obj.__annotations__:
                unhinted.append(name)
    assert missing == [], missing
    assert unhinted == [], unhinted
    text = gg.Sim.advance_time.__doc__ + gg.Sim.stats.__doc__ + gg.Sim.set_velocities.__doc__
    assert "duration" in text and "KeyboardInterrupt" in text


def test_the_package_is_typed():
    assert os.path.exists(os.path.join(os.path.dirname(gg.__file__), "py.typed"))
    hints = inspect.signature(gg.Sim.advance_time)
    assert hints.return_annotation in (bool, "bool")


def test_reprs_say_what_an_object_is(sim):
    sim.advance_time(0.01)
    r = repr(sim)
    assert "Sim" in r and "N=200" in r and "t=0.01" in r
    m = sim.measure(gg.Kind.VELOCITY)
    assert "VELOCITY" in repr(m) and "attached" in repr(m)
    sim.close()
    assert "closed" in repr(sim) and "detached" in repr(m) or "orphaned" in repr(m)
    assert repr(gg.Config(mass=2.0)).startswith("Config(") and "mass=2.0" in repr(gg.Config(mass=2.0))


def test_configuration_fields_are_discoverable():
    c = gg.Config()
    fields = gg.Config.fields()
    assert fields[0] == "n_particles" and "tc_time" in fields and len(fields) == 37
    assert set(fields) <= set(dir(c))
    for f in fields:
        assert getattr(gg.Config, f).__doc__, f
    assert c.as_dict()["seed"] == 1
    assert c.replace(mass=3.0).mass == 3.0 and c.mass == 1.0
    assert gg.Config(**c.as_dict()) == c
