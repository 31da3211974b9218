// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: any bytes as a scene file of the granulargas program.
// Reading must end in a SceneError (a message) or a scene whose resolved
// TOML reads back to itself; nothing else may escape, and nothing may
// crash, however deep or odd the TOML (toml++ is compiled in, header-only,
// so that the fuzzer sees its branches too).
#include <cstdint>
#include <string>
#include <string_view>

#include "base/toml_input.hpp"
#include "scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::string resolved;
    try {
        const toml::table t = ggp::parse_toml_text(text, "fuzz.toml");
        const ggp::Scene s = ggp::parse_scene(t, "fuzz.toml", "", "fuzz");
        resolved = ggp::scene_to_toml(s);
    } catch (const ggp::SceneError&) {
        return 0;
    }
    // The resolved scene is a scene, and the same one.
    try {
        const toml::table again = ggp::parse_toml_text(resolved, "resolved.toml");
        const ggp::Scene s2 = ggp::parse_scene(again, "resolved.toml", "", "fuzz");
        if (ggp::scene_to_toml(s2) != resolved) __builtin_trap();
    } catch (const ggp::SceneError&) {
        __builtin_trap();
    }
    return 0;
}
