# SPDX-License-Identifier: GPL-3.0-or-later
"""Mixtures and rough disks through the Python layer: a mixture made from
its species (counts or per-disk species, diameters, masses, pair
restitutions), refusals naming the bad input, spins read and set (the
rotational energy they carry, conserved with the translational one by
elastic perfectly rough disks), and the species measurement's results (an
elastic binary mixture started at T_1 / T_0 = 4 relaxes to equipartition)."""
import math

import numpy as np
import pytest

import granulargas as gg


def binary(**fields):
    return gg.Sim.mixture([300, 100], diameters=[1.0, 2.0], masses=[1.0, 4.0], n_particles=400,
                          area_fraction=0.1, **fields)


def test_mixture_from_counts_has_its_species():
    with binary(mass=2.0, pair_restitution=[[0.9, 0.5], [0.5, float("nan")]]) as s:
        assert s.species_count == 2
        sp = s.species()
        assert sp.dtype == np.int32 and (sp[:300] == 0).all() and (sp[300:] == 1).all()
        small, large = s.species_info(0), s.species_info(1)
        assert (small.count, large.count) == (300, 100)
        assert large.mass == 4.0 * 2.0 and small.mass == 2.0
        assert large.diameter == pytest.approx(2.0 * small.diameter, rel=1e-15)
        assert s.pair_restitution(0, 1) == 0.5 and s.pair_restitution(1, 0) == 0.5
        assert s.pair_restitution(0, 0) == 0.9
        assert s.pair_restitution(1, 1) == s.config().restitution  # NaN: follows the model
        s.set_pair_restitution(1, 0, 0.25)
        assert s.pair_restitution(0, 1) == 0.25
        assert s.advance_collisions(2000) and s.validate() < 1e-9


def test_mixture_from_per_disk_species():
    ids = np.arange(200) % 3
    with gg.Sim.mixture(species=ids, masses=[1.0, 2.0, 3.0], n_particles=200) as s:
        assert s.species_count == 3
        assert (s.species() == ids).all()
        assert [s.species_info(k).count for k in range(3)] == [67, 67, 66]


def test_mixture_refusals_name_the_input():
    with pytest.raises(gg.ArrayLengthError, match="masses"):
        gg.Sim.mixture([300, 100], masses=[1.0, 2.0, 3.0], n_particles=400)
    with pytest.raises(gg.GranularGasError, match="counts"):
        gg.Sim.mixture([300, 99], n_particles=400)
    with pytest.raises(gg.GranularGasError, match="restitution"):
        gg.Sim.mixture([300, 100], n_particles=400, pair_restitution=[[0.9, 0.5], [0.4, 0.9]])
    with pytest.raises(gg.ArrayLengthError, match="pair_restitution|restitution"):
        gg.Sim.mixture([300, 100], n_particles=400, pair_restitution=[0.9, 0.5, 0.5])
    with pytest.raises(gg.ArgumentTypeError, match="diameters"):
        gg.Sim.mixture([300, 100], n_particles=400, diameters=["a", "b"])
    with binary() as s:
        with pytest.raises(gg.OutOfRangeError):
            s.species_info(2)
        with pytest.raises(gg.OutOfRangeError):
            s.set_pair_restitution(0, 1, 1.5)
        assert s.pair_restitution(0, 1) == s.config().restitution


def test_spins_carry_the_rotational_energy_elastic_rough_disks_conserve():
    with gg.Sim(n_particles=256, restitution=1.0, tangential_restitution=1.0, rotation_max=0.0,
                drive=gg.Drive.NONE, seed=5) as s:
        cfg = s.config()
        assert cfg.tangential_restitution == 1.0 and cfg.inertia == 0.5
        w = s.angular_velocities()
        assert w.shape == (256,) and w.std() > 0   # Maxwellian spins for rough disks
        inertia = cfg.inertia * cfg.mass * (cfg.diameter / 2) ** 2
        st = s.stats()
        assert st.rotational_energy == pytest.approx(0.5 * inertia * (w ** 2).sum(), rel=1e-12)
        total = st.kinetic_energy + st.rotational_energy
        assert s.advance_collisions(5000)
        st = s.stats()
        assert abs(st.kinetic_energy + st.rotational_energy - total) < 1e-12 * total
        # Spins exchange energy with the translation: the split moved.
        assert st.rotational_energy != pytest.approx(0.5 * inertia * (w ** 2).sum(), rel=1e-6)
        s.set_angular_velocities(np.zeros(256))
        assert s.stats().rotational_energy == 0.0 and (s.angular_velocities() == 0).all()
        with pytest.raises(gg.ArrayLengthError):
            s.set_angular_velocities(np.zeros(255))
        with pytest.raises(gg.NotFiniteError):
            s.set_angular_velocities(np.full(256, math.nan))
        assert (s.angular_velocities() == 0).all()   # a refusal changes nothing


def test_collision_model_has_the_new_fields():
    with gg.Sim(n_particles=64, tangential_restitution=0.5) as s:
        m = s.collision_model()
        assert m.tangential_restitution == 0.5 and m.restitution_law is gg.RestitutionLaw.CONSTANT
        s.set_collision_model(restitution_law=gg.RestitutionLaw.VISCOELASTIC, viscoelastic_delta=0.1)
        m = s.collision_model()
        assert m.restitution_law is gg.RestitutionLaw.VISCOELASTIC and m.viscoelastic_delta == 0.1
        with pytest.raises(gg.GranularGasError, match="tangential_restitution"):
            s.set_collision_model(tangential_restitution=2.0)


def test_species_measurement_sees_equipartition_reached():
    ratios = []
    for seed in range(1, 5):
        with gg.Sim.mixture([250, 250], masses=[1.0, 2.0], n_particles=500, area_fraction=0.1,
                            restitution=1.0, rotation_max=0.0, drive=gg.Drive.NONE, seed=seed) as s:
            v = np.array(s.velocities())
            v[s.species() == 1] *= 2.0
            s.set_velocities(v)
            m = s.measure(gg.Kind.SPECIES, interval=0.5, fit_min=5.0)
            s.advance_time(20.0)
            r = m.results()
            assert r["T"].size == 2 * r["time"].size and r["collision_rate"].shape == (4,)
            T = r["T"].reshape(-1, 2)   # a row per sample, a column per species
            assert T[0, 1] / T[0, 0] == pytest.approx(4.0, rel=0.1)  # the start (sampled T per species)
            ratios.append(r["T_ratio"][1])
    mean, err = np.mean(ratios), np.std(ratios, ddof=1) / math.sqrt(len(ratios))
    assert abs(mean - 1.0) < max(3 * err, 0.01), (mean, err)


def free_gas(**fields):
    return gg.Sim(n_particles=256, drive=gg.Drive.NONE, rotation_max=0.0,
                  restitution_law=gg.RestitutionLaw.HOST, seed=9, **fields)


def test_a_host_law_sets_each_collisions_restitution():
    impacts = []

    def law(impact):
        impacts.append(impact)
        return 0.7

    with free_gas() as s:
        with pytest.raises(gg.GranularGasError, match="restitution_law|callback"):
            s.advance_collisions(10)   # HOST without a law
        s.set_restitution_law(law)
        assert s.advance_collisions(3000)
        st = s.stats()
        assert len(impacts) == st.collisions == 3000
        assert all(im.normal_speed > 0 and im.i != im.j for im in impacts)
        # Each collision of equal disks m dissipates (1 - e^2) (m / 4) v_n^2.
        m = s.config().mass
        expected = sum((1 - 0.7 ** 2) * m / 4 * im.normal_speed ** 2 for im in impacts)
        assert st.energy_dissipated == pytest.approx(expected, rel=1e-9)
        s.set_restitution_law(None)
        with pytest.raises(gg.GranularGasError):
            s.advance_collisions(10)


def test_a_failing_law_leaves_the_state_as_it_was():
    calls = []

    def law(impact):
        calls.append(impact)
        if len(calls) == 50:
            raise ValueError("law failed on purpose")
        return 0.9

    with free_gas() as s:
        s.set_restitution_law(law)
        with pytest.raises(ValueError, match="on purpose"):
            s.advance_collisions(100)
        assert s.stats().collisions == 49 and s.validate() < 1e-9
        s.set_restitution_law(lambda impact: 1.5)
        with pytest.raises(gg.CallbackFailedError):
            s.advance_collisions(100)
        assert s.stats().collisions == 49
        s.set_restitution_law(lambda impact: (0.9, "rough"))
        with pytest.raises(ValueError):
            s.advance_collisions(100)
        s.set_restitution_law(lambda impact: 0.9)
        assert s.advance_collisions(100) and s.stats().collisions == 149


def test_a_host_law_gives_rough_disks_their_tangential_restitution():
    # The model's beta = 0 would dissipate; the law's beta = +1 conserves.
    with free_gas(restitution=1.0, tangential_restitution=0.0) as s:
        s.set_angular_velocities(np.zeros(256))
        s.set_restitution_law(lambda impact: (1.0, 1.0))   # elastic, perfectly rough
        total = s.stats().kinetic_energy
        assert s.advance_collisions(2000)
        st = s.stats()
        assert st.rotational_energy > 1e-3 * total    # the spins were given energy
        assert abs(st.kinetic_energy + st.rotational_energy - total) < 1e-12 * total
