# SPDX-License-Identifier: GPL-3.0-or-later
"""A sheared gas through the Python layer (Config.shear_rate,
Sim.shear_stress, Sim.reset_shear_stress, Sim.velocity_profile): an
elastic gas started in the imposed flow gains exactly the boundary's work,
its stress is symmetric with P_yx < 0, and its velocity profile, averaged
over 40 readings, has the slope gamma_dot to 15 % (measured within 3 %);
an unsheared gas has no shear stress; bad rates are refused by name."""
import math

import numpy as np
import pytest

import granulargas as gg

GAMMA = 1.0


def sheared(restitution=1.0, **fields):
    kw = dict(n_particles=400, area_fraction=0.2, restitution=restitution, rotation_max=0.0, drive=gg.Drive.NONE,
              shear_rate=GAMMA, init_kT=0.01, seed=31)
    kw.update(fields)
    return gg.Sim(**kw)


def impose_flow(sim):
    v = sim.velocities().copy()
    v[:, 0] += GAMMA * (sim.positions()[:, 1] - 0.5)  # the unit box
    sim.set_velocities(v)


def test_an_elastic_sheared_gas_gains_the_boundary_work():
    with sheared() as sim:
        assert sim.config().shear_rate == GAMMA
        impose_flow(sim)
        e0 = sim.stats().kinetic_energy
        sim.reset_shear_stress()
        bins, slopes, kinetic_yx = 8, [], []
        y = (np.arange(bins) + 0.5) / bins - 0.5
        for _ in range(40):
            sim.advance_time(0.05)
            u, counts = sim.velocity_profile(bins)
            assert u.shape == (bins, 2) and counts.sum() == 400
            slopes.append((y * u[:, 0]).sum() / (y * y).sum())
            kinetic_yx.append(sim.shear_stress().kinetic[1, 0])
        s, stats = sim.shear_stress(), sim.stats()
        assert isinstance(s, gg.ShearStress)
        assert s.shear_rate == GAMMA and s.work == stats.energy_injected_shear > 0
        assert abs(stats.kinetic_energy - e0 - s.work) < 1e-9 * stats.kinetic_energy
        assert s.temperature > 0 and s.collisions > 0 and s.since == 0 and s.time > 1.99
        assert s.kinetic[0, 1] == s.kinetic[1, 0]
        assert s.collisional[0, 1] == pytest.approx(s.collisional[1, 0], rel=1e-12)
        assert s.pressure[1, 0] < 0 and np.mean(kinetic_yx) + s.collisional[1, 0] < 0
        assert abs(np.mean(slopes) / GAMMA - 1) < 0.15, np.mean(slopes)
        sim.reset_shear_stress()
        r = sim.shear_stress()
        assert r.since == r.time and r.collisions == 0 and not r.collisional.any()


def test_an_unsheared_gas_has_no_shear_stress():
    with sheared(0.9, shear_rate=0.0) as sim:
        with pytest.raises(gg.InvalidArgumentError):
            sim.shear_stress()
        with pytest.raises(gg.InvalidArgumentError):
            sim.reset_shear_stress()
        with pytest.raises(gg.OutOfRangeError):
            sim.velocity_profile(0)


@pytest.mark.parametrize("fields, error", [
    (dict(shear_rate=-1.0), gg.OutOfRangeError),
    (dict(shear_rate=math.nan), gg.NotFiniteError),
    (dict(boundary_y=gg.Boundary.WALLS), gg.InvalidArgumentError),
])
def test_bad_shear_rates_are_refused(fields, error):
    with pytest.raises(error, match="shear_rate"):
        sheared(0.9, **fields)


def test_any_drive_shears_and_the_thermostat_needs_a_temperature():
    with sheared(0.9, drive=gg.Drive.PERIODIC) as sim:
        assert sim.advance_time(0.1)
    with pytest.raises(gg.OutOfRangeError, match="init_kT"):
        sheared(0.9, drive=gg.Drive.THERMOSTAT, init_kT=0.0)
