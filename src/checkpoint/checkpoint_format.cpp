// SPDX-License-Identifier: GPL-3.0-or-later
#include "checkpoint/checkpoint_format.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>

#include "checkpoint/archive.hpp"
#include "checkpoint/legacy_formats.hpp"
#include "checkpoint/state_fields.hpp"

namespace gg {

namespace {
constexpr unsigned char kMagic[8] = {'G', 'G', 'C', 'K', 'P', 'T', '\r', '\n'};
constexpr uint32_t kByteOrder = 0x01020304;

template <class T>
void put(std::vector<unsigned char>& out, size_t at, T x) {
    std::memcpy(out.data() + at, &x, sizeof x);
}
template <class T>
T get(const unsigned char* p, size_t at) {
    T x;
    std::memcpy(&x, p + at, sizeof x);
    return x;
}
// Covers the header (but its own field) and the payload.
uint64_t checksum(const unsigned char* data, size_t payload) {
    return fnv1a64(data + kCheckpointHeaderSize, payload, fnv1a64(data, 32));
}

// The bytes of the configuration formats 2 to 5 stored: 0.1's gg_config.
constexpr size_t kConfigBytesBefore6 = 128;
// Format 6 stored 0.3's (160 bytes); format 7 the configuration up to the
// thread count, which is no part of a simulation's state (it does not
// change the trajectory); format 8 those bytes, then shear_rate (which
// does), and the struct_size of the two (240); format 9 also
// wall_tangential_restitution (248); format 10 also rotation_draws (which
// changes the trajectory, unlike the thread count beside it) and 4 zero
// bytes (256).
constexpr size_t kConfigBytes6 = 160;
constexpr size_t kConfigBytes7 = offsetof(gg_config, threads);
constexpr size_t kConfigBytes8 = kConfigBytes7 + sizeof(double);
constexpr size_t kConfigBytes9 = kConfigBytes8 + sizeof(double);
constexpr size_t kConfigBytes10 = kConfigBytes9 + 2 * sizeof(int32_t);
static_assert(offsetof(gg_config, wall_tangential_restitution) + sizeof(double) == sizeof(gg_config) &&
                  offsetof(gg_config, shear_rate) + sizeof(double) == offsetof(gg_config, wall_tangential_restitution),
              "format 10 stores the fields before threads, shear_rate and wall_tangential_restitution, the last");
struct StoredConfig {
    unsigned char bytes[kConfigBytes10];
};
// The bytes format 10 stores, their struct_size theirs.
StoredConfig stored_config(gg_config c) {
    c.struct_size = kConfigBytes10;
    StoredConfig s{};
    std::memcpy(s.bytes, &c, kConfigBytes7);
    std::memcpy(s.bytes + kConfigBytes7, &c.shear_rate, 2 * sizeof(double));
    std::memcpy(s.bytes + kConfigBytes9, &c.rotation_draws, sizeof(int32_t));
    return s;
}

SavedMixture saved_mixture(const SpeciesTable& t) {
    SavedMixture m;
    for (const Species& s : t.species) {
        m.diameters.push_back(s.relative_diameter);
        m.masses.push_back(s.relative_mass);
        m.inertia.push_back(s.inertia);
        m.amplitudes.push_back(s.kick_amplitude);
    }
    m.restitution = t.restitution;
    m.species = t.of_disk;
    return m;
}

template <class A>
void payload_fields(A& a, const gg_config& config, const Engine& engine) {
    a.field(stored_config(config));
    const SavedMixture mixture = saved_mixture(engine.params().mixture);
    mixture_fields(a, mixture);
    const SavedState state = engine.save();
    saved_state_fields(a, state, kCheckpointVersion);
}
}  // namespace

std::vector<unsigned char> write_checkpoint(const gg_config& config, const Engine& engine) {
    ArchiveWriter w;
    w.bytes().resize(kCheckpointHeaderSize);
    payload_fields(w, config, engine);
    std::vector<unsigned char>& out = w.bytes();
    const size_t payload = out.size() - kCheckpointHeaderSize;
    std::memcpy(out.data(), kMagic, sizeof kMagic);
    put<uint32_t>(out, 8, kCheckpointVersion);
    put<uint32_t>(out, 12, kByteOrder);
    put<uint32_t>(out, 16, GG_VERSION_NUMBER);
    put<uint32_t>(out, 20, 0);
    put<uint64_t>(out, 24, payload);
    put<uint64_t>(out, 32, checksum(out.data(), payload));
    return std::move(out);
}

size_t checkpoint_size(const gg_config& config, const Engine& engine) {
    ArchiveSizer z;
    payload_fields(z, config, engine);
    return kCheckpointHeaderSize + z.size();
}

static std::string version_string(uint32_t v) {
    return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100);
}

Failure read_checkpoint_header(const unsigned char* data, size_t size, const gg_config& defaults, gg_config& config,
                               SavedMixture& mixture, const unsigned char*& rest, size_t& rest_size,
                               uint32_t& version) {
    if (size < kCheckpointHeaderSize || std::memcmp(data, kMagic, sizeof kMagic) != 0)
        return fail(GG_ERR_CHECKPOINT, "not a granulargas checkpoint (no magic header)");
    version = get<uint32_t>(data, 8);
    if (version < kOldestCheckpointVersion || version > kCheckpointVersion)
        return fail(GG_ERR_CHECKPOINT, "checkpoint format version " + std::to_string(version) +
                                           "; this library reads versions " +
                                           std::to_string(kOldestCheckpointVersion) + " to " +
                                           std::to_string(kCheckpointVersion));
    if (get<uint32_t>(data, 12) != kByteOrder)
        return fail(GG_ERR_CHECKPOINT, "checkpoint written on a machine of the other byte order");
    const uint64_t payload = get<uint64_t>(data, 24);
    if (payload != size - kCheckpointHeaderSize)
        return fail(GG_ERR_CHECKPOINT, "checkpoint truncated or padded: header announces " +
                                           std::to_string(payload) + " bytes of payload, " +
                                           std::to_string(size - kCheckpointHeaderSize) +
                                           " are present");
    const unsigned char* body = data + kCheckpointHeaderSize;
    if (checksum(data, payload) != get<uint64_t>(data, 32))
        return fail(GG_ERR_CHECKPOINT, "checkpoint damaged: checksum mismatch");
    if (get<uint32_t>(data, 20) != 0) return fail(GG_ERR_CHECKPOINT, "checkpoint header: reserved field set");
    // A writer of another major version promises nothing about its payload.
    const uint32_t writer = get<uint32_t>(data, 16);
    if (writer / 10000 != GG_VERSION_MAJOR || writer < 100)
        return fail(GG_ERR_CHECKPOINT, "checkpoint written by library version " + version_string(writer) +
                                           ", not a " + std::to_string(GG_VERSION_MAJOR) +
                                           ".x version (this library is " GG_VERSION_STRING ")");
    const size_t config_bytes = version >= 10  ? kConfigBytes10
                                : version >= 9 ? kConfigBytes9
                                : version >= 8 ? kConfigBytes8
                                : version >= 7 ? kConfigBytes7
                                : version >= 6 ? kConfigBytes6
                                               : kConfigBytesBefore6;
    if (payload < config_bytes) return fail(GG_ERR_CHECKPOINT, "checkpoint too short for its configuration");
    uint32_t stored_size = 0;
    std::memcpy(&stored_size, body, sizeof stored_size);
    if (stored_size != config_bytes)
        return fail(GG_ERR_CHECKPOINT, "checkpoint holds a configuration of " + std::to_string(stored_size) +
                                           " bytes; format " + std::to_string(version) + " stores " +
                                           std::to_string(config_bytes));
    config = defaults;
    std::memcpy(&config, body, version >= 8 ? kConfigBytes7 : config_bytes);
    // shear_rate (format 8) and wall_tangential_restitution (9) follow, adjacent in gg_config too.
    if (version >= 8)
        std::memcpy(&config.shear_rate, body + kConfigBytes7, std::min(config_bytes, kConfigBytes9) - kConfigBytes7);
    // rotation_draws (10) then 4 zero bytes; older formats load as GG_ROTATION_DRAWS_STREAM (the defaults').
    if (version >= 10) {
        std::memcpy(&config.rotation_draws, body + kConfigBytes9, sizeof(int32_t));
        int32_t zero = 0;
        std::memcpy(&zero, body + kConfigBytes9 + sizeof(int32_t), sizeof zero);
        if (zero != 0) return fail(GG_ERR_CHECKPOINT, "checkpoint configuration: reserved bytes set");
    }
    config.struct_size = sizeof(gg_config);
    rest = body + config_bytes;
    rest_size = payload - config_bytes;
    mixture = SavedMixture{};
    if (version >= 6) {
        ArchiveReader r(rest, rest_size);
        mixture_fields(r, mixture);
        if (!r.ok()) return fail(GG_ERR_CHECKPOINT, "checkpoint too short for its mixture");
        rest += rest_size - r.left();
        rest_size = r.left();
    }
    return ok();
}

Failure check_state_size(size_t rest_size, uint32_t version, int64_t n) {
    const size_t per_disk = version >= 5 ? kSavedBytesPerDisk : kLegacyBytesPerDisk;
    if (rest_size / per_disk < static_cast<size_t>(n))
        return fail(GG_ERR_CHECKPOINT, "checkpoint state of " + std::to_string(rest_size) +
                                           " bytes is too short for its N = " + std::to_string(n) +
                                           " disks (at least " + std::to_string(per_disk) + " bytes each)");
    return ok();
}

Failure read_engine_state(const unsigned char* rest, size_t rest_size, uint32_t version, Engine& engine) {
    SavedState state;
    if (version >= 5) {
        ArchiveReader r(rest, rest_size);
        saved_state_fields(r, state, version);
        if (!r.ok()) return fail(GG_ERR_CHECKPOINT, "checkpoint state is truncated or malformed");
        if (r.left() != 0)
            return fail(GG_ERR_CHECKPOINT, "checkpoint state has " + std::to_string(r.left()) + " bytes too many");
    } else {
        const Failure f = read_legacy_state(rest, rest_size, version, engine.params(), state);
        if (f.failed()) return f;
    }
    const std::string problem = engine.restore(state);
    if (!problem.empty()) return fail(GG_ERR_CHECKPOINT, "checkpoint state inconsistent: " + problem);
    return ok();
}

}  // namespace gg
