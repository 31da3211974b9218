# SPDX-License-Identifier: GPL-3.0-or-later
"""Collision records (gg_collision_record) through the Python layer:
Sim.observe_collision_records and Recorder.records deliver
collision_record_dtype arrays whose detail is byte for byte the detailed
record, whose species are the disks', and whose spins obey the rough rule
(torques balance, the contact points' tangential speed becomes -beta times
itself) and are the disks' own (kicks change no spin); smooth equal disks
give species 0, no spin, beta = -1. Small systems: these also run under
valgrind."""
import numpy as np
import pytest

import granulargas as gg

BETA = 0.5
PAIRS = [[0.9, 0.8], [0.8, 0.7]]


def rough_binary(**fields):
    return gg.Sim.mixture([40, 24], diameters=[1.0, 1.4], masses=[1.0, 2.0], inertia=[0.4, 0.5],
                          kick_amplitudes=[0.01, 0.008], pair_restitution=PAIRS, n_particles=64,
                          area_fraction=0.2, rotation_max=0.0, tangential_restitution=BETA, seed=3, **fields)


def test_records_carry_the_detail_and_the_species():
    with rough_binary() as sim:
        with sim.record(collisions=False, details=True, records=True, batch_size=7) as rec:
            assert sim.advance_collisions(300)
        r, d = rec.records, rec.details
        assert r.dtype == gg.collision_record_dtype and len(r) == 300
        assert r["detail"].tobytes() == d.tobytes()
        ev = r["detail"]["event"]
        species = sim.species()
        assert (r["species_i"] == species[ev["i"]]).all() and (r["species_j"] == species[ev["j"]]).all()
        assert {0, 1} <= set(r["species_i"].tolist())
        assert (r["tangential_restitution"] == BETA).all()
        assert (r["detail"]["restitution"] == np.asarray(PAIRS)[r["species_i"], r["species_j"]]).all()
        assert ev["energy_dissipated"].sum() == pytest.approx(sim.stats().energy_dissipated, rel=1e-12)


def test_record_spins_follow_the_rough_rule_and_are_the_disks_own():
    with rough_binary() as sim:
        w0 = sim.angular_velocities()
        info = [sim.species_info(s) for s in range(2)]
        with sim.record(collisions=False, records=True, batch_size=64) as rec:
            assert sim.advance_collisions(400)
        r = rec.records
        si, sj = r["species_i"], r["species_j"]
        radius = np.array([s.diameter / 2 for s in info])
        lever = np.array([s.inertia * s.mass * s.diameter / 2 for s in info])  # q m r: torque per spin change
        dwi, dwj = r["wi_after"] - r["wi_before"], r["wj_after"] - r["wj_before"]
        assert np.abs(dwi).max() > 0
        np.testing.assert_allclose(lever[si] * dwi, lever[sj] * dwj, rtol=1e-9, atol=1e-15)
        det = r["detail"]
        t = np.stack([-det["normal"][:, 1], det["normal"][:, 0]], axis=1)
        g_after = det["vi_after"] - det["vj_after"]
        gt_after = (t * g_after).sum(axis=1) + radius[si] * r["wi_after"] + radius[sj] * r["wj_after"]
        np.testing.assert_allclose(gt_after, -BETA * r["contact_tangential_speed"], rtol=1e-9, atol=1e-14)
        # Spins change in collisions only: each disk's first record starts
        # from its initial spin, its last leaves the spin it has now.
        ev = det["event"]
        disks = np.concatenate([ev["i"], ev["j"]])
        before = np.concatenate([r["wi_before"], r["wj_before"]])
        after = np.concatenate([r["wi_after"], r["wj_after"]])
        order = np.argsort(np.tile(np.arange(len(r)), 2), kind="stable")
        disks, before, after = disks[order], before[order], after[order]
        first = {k: before[n] for n, k in reversed(list(enumerate(disks.tolist())))}
        last = {k: after[n] for n, k in enumerate(disks.tolist())}
        assert sim.stats().kicks > 0 and len(last) > 32
        w = sim.angular_velocities()
        assert all(w0[k] == v for k, v in first.items())
        assert all(w[k] == v for k, v in last.items())


def test_smooth_equal_disks_give_species_zero_and_no_spin():
    with gg.Sim(n_particles=64, seed=2) as sim:
        seen = []
        sim.observe_collision_records(seen.append, batch_size=16)
        assert sim.advance_collisions(100)
        r = np.concatenate(seen)
        assert len(r) == 100
        assert (r["species_i"] == 0).all() and (r["species_j"] == 0).all()
        for f in ("wi_before", "wj_before", "wi_after", "wj_after"):
            assert (r[f] == 0).all()
        assert (r["tangential_restitution"] == -1).all()
        assert (r["contact_tangential_speed"] == r["detail"]["tangential_speed"]).all()


def test_record_observers_stop_fail_and_are_removed():
    with rough_binary() as sim:
        with pytest.raises(gg.ArgumentTypeError):
            sim.observe_collision_records("not callable")
        with pytest.raises(gg.OutOfRangeError):
            sim.observe_collision_records(lambda r: None, batch_size=0)
        oid = sim.observe_collision_records(lambda r: gg.STOP, batch_size=1)
        before = sim.stats().collisions
        assert sim.advance_collisions(50) is False
        assert sim.stats().collisions == before + 1
        sim.remove_observer(oid)

        def bad(records):
            raise ZeroDivisionError("in the observer")
        oid = sim.observe_collision_records(bad, batch_size=1)
        with pytest.raises(ZeroDivisionError, match="in the observer"):
            sim.advance_collisions(10)
        sim.remove_observer(oid)
        assert sim.advance_collisions(10)
