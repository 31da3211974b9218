# SPDX-License-Identifier: GPL-3.0-or-later
"""The raw layer: the C interface (granulargas.h, measure.h) through ctypes.

Every function has its argtypes and restype; every struct is a
ctypes.Structure field for field, and the event records also have numpy
structured dtypes with the same layout (tests/test_layout.py checks both
against the C compiler's sizeof and offsetof).

The library is found, in this order, at:
  1. $GRANULARGAS_LIBRARY (a path to libgranulargas.so*),
  2. $GRANULARGAS_LIB_DIR/libgranulargas.so.0 (a build tree),
  3. next to this package (a copy installed with it),
  4. pkg-config's libdir of granulargas (an installed library),
  5. the system's search path (libgranulargas.so.0).
"""
import ctypes
import os
import subprocess
from ctypes import (POINTER, Structure, c_char_p, c_double, c_int32, c_int64, c_uint32, c_uint64,
                    c_void_p)

import numpy as np

SONAME = "libgranulargas.so.0"


def _candidates():
    path = os.environ.get("GRANULARGAS_LIBRARY")
    if path:
        yield path
    libdir = os.environ.get("GRANULARGAS_LIB_DIR")
    if libdir:
        yield os.path.join(libdir, SONAME)
    here = os.path.dirname(os.path.abspath(__file__))
    yield os.path.join(here, SONAME)
    try:
        out = subprocess.run(["pkg-config", "--variable=libdir", "granulargas"],
                             capture_output=True, text=True, check=False)
        if out.returncode == 0 and out.stdout.strip():
            yield os.path.join(out.stdout.strip(), SONAME)
    except OSError:
        pass
    yield SONAME


def _load():
    tried = []
    explicit = bool(os.environ.get("GRANULARGAS_LIBRARY") or os.environ.get("GRANULARGAS_LIB_DIR"))
    for k, path in enumerate(_candidates()):
        if os.sep in path and not os.path.exists(path):
            tried.append(f"{path} (no such file)")
            if explicit and k == 0:
                break
            continue
        try:
            return ctypes.CDLL(path), path
        except OSError as e:
            tried.append(f"{path} ({e})")
            if explicit and k == 0:
                break
    raise ImportError("granulargas: cannot load the C library; set GRANULARGAS_LIBRARY to "
                      "libgranulargas.so.0 or GRANULARGAS_LIB_DIR to its directory. Tried: "
                      + "; ".join(tried))


lib, library_path = _load()

# ---- constants -------------------------------------------------------------
GG_OK, GG_STOPPED = 0, 1
GG_ERR_NULL_POINTER, GG_ERR_STRUCT_SIZE, GG_ERR_NOT_FINITE = 2, 3, 4
GG_ERR_OUT_OF_RANGE, GG_ERR_INVALID_ARGUMENT, GG_ERR_ARRAY_LENGTH = 5, 6, 7
GG_ERR_CALLBACK_FAILED = 14
GG_CONTINUE, GG_STOP = 0, 1
GG_MAGNITUDE_LIMIT = 1e280
GG_MIN_SAMPLE_FRACTION = 1e-6
GG_MIN_KICK_PERIOD_FRACTION = 1e-7
GG_OVERLAP_TOLERANCE = 1e-9


# ---- structs -----------------------------------------------------------------
class gg_config(Structure):
    _fields_ = [("struct_size", c_uint32), ("reserved0", c_uint32), ("n_particles", c_int64),
                ("box_length", c_double), ("diameter", c_double), ("area_fraction", c_double),
                ("mass", c_double), ("restitution", c_double), ("rotation_max", c_double),
                ("rotation_policy", c_int32), ("drive", c_int32), ("kick_period", c_double),
                ("kick_amplitude", c_double), ("kick_distribution", c_int32), ("com_policy", c_int32),
                ("init_positions", c_int32), ("init_velocities", c_int32), ("init_kT", c_double),
                ("seed", c_uint64), ("tc_time", c_double), ("tangential_restitution", c_double),
                ("restitution_law", c_int32), ("reserved1", c_int32), ("viscoelastic_delta", c_double),
                ("inertia", c_double), ("boundary_x", c_int32), ("boundary_y", c_int32),
                ("wall_restitution", c_double), ("wall_elastic_speed", c_double), ("gravity_x", c_double),
                ("gravity_y", c_double), ("vibrating_wall", c_int32), ("vibration_path", c_int32),
                ("vibration_amplitude", c_double), ("vibration_frequency", c_double), ("vibration_phase", c_double),
                ("threads", c_int32), ("rotation_draws", c_int32), ("shear_rate", c_double),
                ("wall_tangential_restitution", c_double)]


class gg_stats(Structure):
    _fields_ = [("struct_size", c_uint32), ("reserved0", c_uint32), ("time", c_double),
                ("n_particles", c_int64), ("collisions", c_int64), ("kicks", c_int64),
                ("events", c_int64), ("cell_crossings", c_int64), ("stale_events", c_int64),
                ("kinetic_energy", c_double), ("kinetic_energy_com", c_double),
                ("energy_injected", c_double), ("energy_dissipated", c_double),
                ("initial_kinetic_energy", c_double), ("roundoff_contacts", c_int64),
                ("repeat_collisions", c_int64), ("rotational_energy", c_double),
                ("wall_collisions", c_int64), ("energy_dissipated_walls", c_double), ("energy_injected_walls", c_double),
                ("potential_energy", c_double), ("energy_injected_shear", c_double)]


class gg_shear_stress(Structure):
    _fields_ = [("struct_size", c_uint32), ("reserved0", c_uint32), ("time", c_double), ("shear_rate", c_double),
                ("offset", c_double), ("temperature", c_double), ("kinetic", c_double * 4),
                ("collisional", c_double * 4), ("since", c_double), ("collisions", c_int64), ("work", c_double)]


class gg_collision_model(Structure):
    _fields_ = [("struct_size", c_uint32), ("reserved0", c_uint32), ("restitution", c_double),
                ("rotation_max", c_double), ("rotation_policy", c_int32), ("reserved1", c_int32),
                ("tc_time", c_double), ("tangential_restitution", c_double), ("restitution_law", c_int32),
                ("reserved2", c_int32), ("viscoelastic_delta", c_double)]


class gg_observer_def(Structure):
    _fields_ = [("struct_size", c_uint32), ("reserved0", c_uint32), ("user_data", c_void_p),
                ("batch_size", c_int64), ("sample_interval", c_double), ("sample_start", c_double)]


class gg_collision_event(Structure):
    _fields_ = [("time", c_double), ("i", c_int64), ("j", c_int64), ("x", c_double), ("y", c_double),
                ("normal_speed", c_double), ("energy_dissipated", c_double)]


class gg_kick_event(Structure):
    _fields_ = [("time", c_double), ("index", c_int64), ("energy_injected", c_double)]


class gg_sample_event(Structure):
    _fields_ = [("time", c_double), ("index", c_int64)]


class gg_collision_detail(Structure):
    _fields_ = [("event", gg_collision_event), ("vi_before", c_double * 2), ("vj_before", c_double * 2),
                ("vi_after", c_double * 2), ("vj_after", c_double * 2), ("normal", c_double * 2),
                ("tangential_speed", c_double), ("rotation_angle", c_double), ("restitution", c_double),
                ("flags", c_uint32), ("reserved0", c_uint32)]


class gg_mixture(Structure):
    _fields_ = [("struct_size", c_uint32), ("species_count", c_int32), ("counts", POINTER(c_int64)),
                ("diameters", POINTER(c_double)), ("masses", POINTER(c_double)), ("inertia", POINTER(c_double)),
                ("kick_amplitudes", POINTER(c_double)), ("restitution", POINTER(c_double)),
                ("species", POINTER(c_int32))]


class gg_species_info(Structure):
    _fields_ = [("struct_size", c_uint32), ("reserved0", c_uint32), ("count", c_int64), ("diameter", c_double),
                ("mass", c_double), ("inertia", c_double), ("kick_amplitude", c_double)]


class gg_impact(Structure):
    _fields_ = [("struct_size", c_uint32), ("reserved0", c_int32), ("time", c_double), ("i", c_int64),
                ("j", c_int64), ("species_i", c_int32), ("species_j", c_int32), ("normal_speed", c_double),
                ("tangential_speed", c_double), ("normal", c_double * 2), ("vi", c_double * 2),
                ("vj", c_double * 2), ("wi", c_double), ("wj", c_double)]


class gg_collision_record(Structure):
    _fields_ = [("detail", gg_collision_detail), ("species_i", c_int32), ("species_j", c_int32),
                ("wi_before", c_double), ("wj_before", c_double), ("wi_after", c_double), ("wj_after", c_double),
                ("tangential_restitution", c_double), ("contact_tangential_speed", c_double)]


class gg_wall_event(Structure):
    _fields_ = [("time", c_double), ("disk", c_int64), ("wall", c_int32), ("flags", c_uint32), ("x", c_double),
                ("y", c_double), ("wall_velocity", c_double), ("normal_velocity_before", c_double),
                ("normal_velocity_after", c_double), ("restitution", c_double), ("energy_dissipated", c_double),
                ("energy_injected", c_double), ("tangential_velocity_before", c_double),
                ("tangential_velocity_after", c_double), ("spin_before", c_double), ("spin_after", c_double),
                ("tangential_restitution", c_double)]


class gg_measure_def(Structure):
    _fields_ = [("struct_size", c_uint32), ("kind", c_int32), ("interval", c_double),
                ("start", c_double), ("stop", c_double), ("frame", c_int32), ("window", c_int32),
                ("bins", c_int64), ("range_min", c_double), ("range_max", c_double),
                ("cell_size", c_double), ("segment_length", c_int64), ("capacity", c_int64),
                ("blocks", c_int64), ("particles", POINTER(c_int64)), ("particle_count", c_int64),
                ("fit_min", c_double), ("fit_max", c_double), ("fit2_min", c_double),
                ("fit2_max", c_double), ("repeat_window", c_double), ("axis", c_int32)]


class gg_fit(Structure):
    _fields_ = [("struct_size", c_uint32), ("n_params", c_int32), ("params", c_double * 4),
                ("errors", c_double * 4), ("chi2_dof", c_double), ("dof", c_int64)]


# numpy views of the event records (the same layouts, explicit offsets).
collision_dtype = np.dtype({
    "names": ["time", "i", "j", "x", "y", "normal_speed", "energy_dissipated"],
    "formats": ["<f8", "<i8", "<i8", "<f8", "<f8", "<f8", "<f8"],
    "offsets": [0, 8, 16, 24, 32, 40, 48], "itemsize": 56})
kick_dtype = np.dtype({"names": ["time", "index", "energy_injected"], "formats": ["<f8", "<i8", "<f8"],
                       "offsets": [0, 8, 16], "itemsize": 24})
sample_dtype = np.dtype({"names": ["time", "index"], "formats": ["<f8", "<i8"], "offsets": [0, 8],
                         "itemsize": 16})
collision_detail_dtype = np.dtype({
    "names": ["event", "vi_before", "vj_before", "vi_after", "vj_after", "normal", "tangential_speed",
              "rotation_angle", "restitution", "flags", "reserved0"],
    "formats": [collision_dtype, ("<f8", (2,)), ("<f8", (2,)), ("<f8", (2,)), ("<f8", (2,)),
                ("<f8", (2,)), "<f8", "<f8", "<f8", "<u4", "<u4"],
    "offsets": [0, 56, 72, 88, 104, 120, 136, 144, 152, 160, 164], "itemsize": 168})
# gg_collision_record as this layer knows it (0.3): its itemsize is the
# record_size the observers register with, the stride of what they receive.
collision_record_dtype = np.dtype({
    "names": ["detail", "species_i", "species_j", "wi_before", "wj_before", "wi_after", "wj_after",
              "tangential_restitution", "contact_tangential_speed"],
    "formats": [collision_detail_dtype, "<i4", "<i4", "<f8", "<f8", "<f8", "<f8", "<f8", "<f8"],
    "offsets": [0, 168, 172, 176, 184, 192, 200, 208, 216], "itemsize": 224})

# gg_wall_event (0.4, with the rough walls' tangential part): one collision
# of a disk with a wall; its itemsize is the record_size the wall observers
# register with.
wall_dtype = np.dtype({
    "names": ["time", "disk", "wall", "flags", "x", "y", "wall_velocity", "normal_velocity_before",
              "normal_velocity_after", "restitution", "energy_dissipated", "energy_injected",
              "tangential_velocity_before", "tangential_velocity_after", "spin_before", "spin_after",
              "tangential_restitution"],
    "formats": ["<f8", "<i8", "<i4", "<u4"] + ["<f8"] * 13,
    "offsets": [0, 8, 16, 20, 24, 32, 40, 48, 56, 64, 72, 80, 88, 96, 104, 112, 120], "itemsize": 128})

# ---- callbacks ------------------------------------------------------------------
# The record pointers are declared void*: the same ABI, and ctypes then
# hands the callback a plain address instead of building a pointer object
# per call.
gg_collision_callback = ctypes.CFUNCTYPE(c_int32, c_void_p, c_void_p, c_void_p, c_int64)
gg_kick_callback = ctypes.CFUNCTYPE(c_int32, c_void_p, c_void_p, c_void_p, c_int64)
gg_sample_callback = ctypes.CFUNCTYPE(c_int32, c_void_p, c_void_p, POINTER(gg_sample_event))
gg_collision_detail_callback = ctypes.CFUNCTYPE(c_int32, c_void_p, c_void_p, c_void_p, c_int64)
gg_collision_record_callback = ctypes.CFUNCTYPE(c_int32, c_void_p, c_void_p, c_void_p, c_int64)
gg_wall_callback = ctypes.CFUNCTYPE(c_int32, c_void_p, c_void_p, c_void_p, c_int64)
gg_restitution_callback = ctypes.CFUNCTYPE(c_int32, c_void_p, POINTER(gg_impact), POINTER(c_double),
                                           POINTER(c_double))

# ---- functions: (name, restype, argtypes), every function of the two headers --
_sim = c_void_p
_measure = c_void_p
_D = POINTER(c_double)
_I64 = POINTER(c_int64)
PROTOTYPES = [
    ("gg_status_string", c_char_p, [c_int32]),
    ("gg_last_error", c_char_p, []),
    ("gg_last_error_field", c_char_p, []),
    ("gg_version", c_uint32, []),
    ("gg_version_string", c_char_p, []),
    ("gg_config_default", c_int32, [POINTER(gg_config), c_uint32]),
    ("gg_sim_create", c_int32, [POINTER(gg_config), POINTER(_sim)]),
    ("gg_sim_destroy", c_int32, [_sim]),
    ("gg_sim_last_error", c_char_p, [_sim]),
    ("gg_sim_get_config", c_int32, [_sim, POINTER(gg_config)]),
    ("gg_sim_advance_until", c_int32, [_sim, c_double]),
    ("gg_sim_advance_time", c_int32, [_sim, c_double]),
    ("gg_sim_advance_collisions", c_int32, [_sim, c_int64]),
    ("gg_sim_advance_events", c_int32, [_sim, c_int64]),
    ("gg_sim_request_stop", c_int32, [_sim]),
    ("gg_sim_withdraw_stop_request", c_int32, [_sim, POINTER(c_int32)]),
    ("gg_stats_init", c_int32, [POINTER(gg_stats), c_uint32]),
    ("gg_sim_get_stats", c_int32, [_sim, POINTER(gg_stats)]),
    ("gg_shear_stress_init", c_int32, [POINTER(gg_shear_stress), c_uint32]),
    ("gg_sim_get_shear_stress", c_int32, [_sim, POINTER(gg_shear_stress)]),
    ("gg_sim_reset_shear_stress", c_int32, [_sim]),
    ("gg_sim_get_velocity_profile", c_int32, [_sim, c_int32, _D, _I64, c_int64]),
    ("gg_sim_get_positions", c_int32, [_sim, _D, c_int64]),
    ("gg_sim_get_velocities", c_int32, [_sim, c_int32, _D, c_int64]),
    ("gg_sim_get_disks", c_int32, [_sim, c_int64, c_int64, c_int32, _D, _D, c_int64]),
    ("gg_sim_set_positions", c_int32, [_sim, _D, c_int64]),
    ("gg_sim_set_velocities", c_int32, [_sim, _D, c_int64]),
    ("gg_sim_validate", c_int32, [_sim, _D]),
    ("gg_collision_model_default", c_int32, [POINTER(gg_collision_model), c_uint32]),
    ("gg_sim_get_collision_model", c_int32, [_sim, POINTER(gg_collision_model)]),
    ("gg_sim_set_collision_model", c_int32, [_sim, POINTER(gg_collision_model)]),
    ("gg_sim_set_threads", c_int32, [_sim, c_int32]),
    ("gg_mixture_default", c_int32, [POINTER(gg_mixture), c_uint32]),
    ("gg_sim_create_mixture", c_int32, [POINTER(gg_config), POINTER(gg_mixture), POINTER(_sim)]),
    ("gg_sim_get_species_count", c_int32, [_sim, POINTER(c_int32)]),
    ("gg_sim_get_species", c_int32, [_sim, POINTER(c_int32), c_int64]),
    ("gg_species_info_init", c_int32, [POINTER(gg_species_info), c_uint32]),
    ("gg_sim_get_species_info", c_int32, [_sim, c_int32, POINTER(gg_species_info)]),
    ("gg_sim_get_pair_restitution", c_int32, [_sim, c_int32, c_int32, _D]),
    ("gg_sim_set_pair_restitution", c_int32, [_sim, c_int32, c_int32, c_double]),
    ("gg_sim_get_angular_velocities", c_int32, [_sim, _D, c_int64]),
    ("gg_sim_set_angular_velocities", c_int32, [_sim, _D, c_int64]),
    ("gg_sim_set_restitution_callback", c_int32, [_sim, gg_restitution_callback, c_void_p]),
    ("gg_viscoelastic_restitution", c_double, [c_double, c_double]),
    ("gg_sim_checkpoint_size", c_int32, [_sim, _I64]),
    ("gg_sim_save_buffer", c_int32, [_sim, c_void_p, c_int64, _I64]),
    ("gg_sim_create_from_buffer", c_int32, [c_void_p, c_int64, POINTER(_sim)]),
    ("gg_sim_create_from_file", c_int32, [c_char_p, POINTER(_sim)]),
    ("gg_sim_load_buffer", c_int32, [c_void_p, c_int64, POINTER(_sim)]),
    ("gg_sim_save_file", c_int32, [_sim, c_char_p]),
    ("gg_sim_load_file", c_int32, [c_char_p, POINTER(_sim)]),
    ("gg_observer_def_default", c_int32, [POINTER(gg_observer_def), c_uint32]),
    ("gg_sim_observe_collisions", c_int32, [_sim, POINTER(gg_observer_def), gg_collision_callback, _I64]),
    ("gg_sim_observe_collision_details", c_int32,
     [_sim, POINTER(gg_observer_def), gg_collision_detail_callback, _I64]),
    ("gg_sim_observe_collision_records", c_int32,
     [_sim, POINTER(gg_observer_def), c_uint32, gg_collision_record_callback, _I64]),
    ("gg_sim_observe_wall_collisions", c_int32,
     [_sim, POINTER(gg_observer_def), c_uint32, gg_wall_callback, _I64]),
    ("gg_sim_observe_kicks", c_int32, [_sim, POINTER(gg_observer_def), gg_kick_callback, _I64]),
    ("gg_sim_observe_samples", c_int32, [_sim, POINTER(gg_observer_def), gg_sample_callback, _I64]),
    ("gg_sim_remove_observer", c_int32, [_sim, c_int64]),
    ("gg_measure_def_default", c_int32, [POINTER(gg_measure_def), c_int32, c_uint32]),
    ("gg_measure_create", c_int32, [_sim, POINTER(gg_measure_def), POINTER(_measure)]),
    ("gg_measure_destroy", c_int32, [_measure]),
    ("gg_measure_detach", c_int32, [_measure]),
    ("gg_measure_reset", c_int32, [_measure]),
    ("gg_measure_result_count", c_int32, [_measure, _I64]),
    ("gg_measure_result_name", c_char_p, [_measure, c_int64]),
    ("gg_measure_get_result_name", c_int32, [_measure, c_int64, POINTER(c_char_p)]),
    ("gg_measure_get", c_int32, [_measure, c_char_p, _D, c_int64, _I64]),
    ("gg_measure_get_scalar", c_int32, [_measure, c_char_p, _D]),
    ("gg_measure_create_detached", c_int32, [POINTER(gg_config), POINTER(gg_measure_def), POINTER(_measure)]),
    ("gg_measure_feed_collisions", c_int32, [_measure, c_void_p, c_int64]),
    ("gg_measure_feed_kicks", c_int32, [_measure, c_void_p, c_int64]),
    ("gg_measure_feed_sample", c_int32, [_measure, c_double, _D, _D, c_int64]),
    ("gg_measure_set_baseline", c_int32, [_measure, _measure]),
    ("gg_fit_init", c_int32, [POINTER(gg_fit), c_uint32]),
    ("gg_fit_collision_rate", c_int32, [_D, _D, _D, c_int64, POINTER(gg_fit)]),
    ("gg_fit_power_law", c_int32, [_D, _D, _D, c_int64, POINTER(gg_fit)]),
]

for _name, _restype, _argtypes in PROTOTYPES:
    _f = getattr(lib, _name)
    _f.restype = _restype
    _f.argtypes = _argtypes
del _name, _restype, _argtypes, _f
