// SPDX-License-Identifier: GPL-3.0-or-later
// The checkpoint format, version 10 (versions 2 to 9 are read too):
//
//   offset  size  field
//        0     8  magic "GGCKPT\r\n" (the CR LF catches text-mode transfers)
//        8     4  format version (9)
//       12     4  byte order marker 0x01020304 as written by the host
//       16     4  library version that wrote it, MAJOR*10000+MINOR*100+PATCH;
//                 its major version must be the reader's
//       20     4  reserved, 0
//       24     8  payload size in bytes
//       32     8  FNV-1a 64 of bytes 0..31 followed by the payload
//       40     -  payload: gg_config as returned by gg_sim_get_config
//                 without its thread count (threads): its first 232 bytes,
//                 then shear_rate, wall_tangential_restitution,
//                 rotation_draws and 4 zero bytes, 256 bytes with
//                 struct_size 256; without the last two (rotation_draws
//                 STREAM), 248 bytes, in format 9; without the last (smooth
//                 walls), 240 bytes, in format 8; the first 232 bytes alone,
//                 with the walls, in format 7; 160, the layout of 0.3, in
//                 format 6; 128, the layout of 0.1 and 0.2, in formats 2 to 5),
//                 then (format 6) the mixture's species as mixture_fields
//                 lists them, then the engine's saved state
//                 (engine/saved_state.hpp) as saved_state_fields lists it
//                 (checkpoint/state_fields.hpp); versions 2 to 4 as
//                 checkpoint/legacy_formats.hpp reads them
//
// Observers are the host's and are not saved.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/failure.hpp"
#include "engine/engine.hpp"
#include "granulargas/granulargas.h"

namespace gg {

inline constexpr uint32_t kCheckpointVersion = 10;
inline constexpr uint32_t kOldestCheckpointVersion = 2;
inline constexpr size_t kCheckpointHeaderSize = 40;

std::vector<unsigned char> write_checkpoint(const gg_config& config, const Engine& engine);
// Bytes write_checkpoint() would return, computed without writing them.
size_t checkpoint_size(const gg_config& config, const Engine& engine);

// Checks the header and the checksum and reads the configuration (widened
// to this library's layout over `defaults`) and, format 6, the mixture; on
// success `rest` and `rest_size` describe the engine part of the payload,
// and `version` is the format version.
struct SavedMixture;
Failure read_checkpoint_header(const unsigned char* data, size_t size, const gg_config& defaults, gg_config& config,
                               SavedMixture& mixture, const unsigned char*& rest, size_t& rest_size,
                               uint32_t& version);

// Before an engine of n disks is allocated for it: refused when the engine
// part of a payload of `version` is too short for n disks.
Failure check_state_size(size_t rest_size, uint32_t version, int64_t n);

// Reads the engine part of a checkpoint of `version` into `engine` (made
// from the checkpoint's configuration) and checks that the state is one the
// engine could have produced; on failure the engine is unusable.
Failure read_engine_state(const unsigned char* rest, size_t rest_size, uint32_t version, Engine& engine);

}  // namespace gg
