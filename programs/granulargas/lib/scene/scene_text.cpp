// SPDX-License-Identifier: GPL-3.0-or-later
// A scene written out: the resolved scene as JSON (run.json) and as TOML
// that reads back to the same scene (scene.toml, --check), and the key
// documentation (`granulargas defaults`, docs/program.md).
#include <charconv>
#include <cmath>
#include <set>

#include "scene/key_table.hpp"
#include "scene/species.hpp"
#include "scene/values.hpp"

namespace ggp {

nlohmann::ordered_json scene_to_json(const Scene& s) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const Key& k : keys()) {
        if (left_out(k, s)) continue;
        const size_t dot = k.path.find('.');
        if (dot == std::string::npos)
            j[k.path] = k.write(s);
        else
            j[k.path.substr(0, dot)][k.path.substr(dot + 1)] = k.write(s);
    }
    // Derived values, for the reader (a checkpoint start fills them from the checkpoint).
    nlohmann::ordered_json measures = nlohmann::ordered_json::array();
    for (const MeasureSpec& m : s.measures) {
        nlohmann::ordered_json e;
        e["name"] = m.name;
        e["kind"] = m.kind;
        e["during"] = during_name(m.during);
        const KindInfo* kind = find_kind(m.kind_id);
        for (const MeasureKey& mk : measure_keys())
            if (kind_reads(*kind, mk.name)) e[mk.name] = mk.write(m);
        measures.push_back(e);
    }
    j["measure"] = measures;
    if (!s.species.empty()) j["species"] = species_to_json(s);
    return j;
}

namespace {
void put_toml(toml::table& t, const std::string& key, const nlohmann::ordered_json& v, bool is_float) {
    if (v.is_null()) return;
    if (v.is_boolean()) t.insert_or_assign(key, v.get<bool>());
    else if (v.is_string()) t.insert_or_assign(key, v.get<std::string>());
    else if (v.is_number_float() || (is_float && v.is_number())) t.insert_or_assign(key, v.get<double>());
    else if (v.is_number_unsigned()) t.insert_or_assign(key, static_cast<int64_t>(v.get<uint64_t>()));
    else if (v.is_number_integer()) t.insert_or_assign(key, v.get<int64_t>());
    else if (v.is_array()) {
        toml::array a;
        for (const auto& e : v) {
            if (e.is_string()) a.push_back(e.get<std::string>());
            else if (e.is_number_integer()) a.push_back(e.get<int64_t>());
            else a.push_back(e.get<double>());
        }
        t.insert_or_assign(key, a);
    }
}
}  // namespace

namespace {
// TOML text of a table: toml++ writes doubles with 17 digits; this writes
// the shortest text that reads back to the same double (std::to_chars).
std::string emit_value(const toml::node& n) {
    if (auto v = n.as_floating_point()) {
        const double x = v->get();
        if (std::isnan(x)) return "nan";
        if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, x);
        std::string t(buf, r.ptr);
        if (t.find_first_of(".eE") == std::string::npos) t += ".0";
        return t;
    }
    if (auto v = n.as_integer()) return std::to_string(v->get());
    if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
    if (auto v = n.as_string()) {
        std::string t = "\"";
        for (char c : v->get()) {
            if (c == '"' || c == '\\') t += '\\';
            if (c == '\n') {
                t += "\\n";
                continue;
            }
            t += c;
        }
        return t + "\"";
    }
    if (auto a = n.as_array()) {
        std::string t = "[";
        for (size_t i = 0; i < a->size(); ++i) t += (i ? ", " : "") + emit_value((*a)[i]);
        return t + "]";
    }
    return "\"\"";
}

std::string emit_toml(const toml::table& root) {
    std::string out;
    for (const auto& [k, v] : root)
        if (!v.is_table() && !(v.is_array() && v.as_array()->is_array_of_tables() && !v.as_array()->empty()))
            out += std::string(k.str()) + " = " + emit_value(v) + "\n";
    for (const auto& [k, v] : root)
        if (const toml::table* t = v.as_table()) {
            out += "\n[" + std::string(k.str()) + "]\n";
            for (const auto& [k2, v2] : *t) out += std::string(k2.str()) + " = " + emit_value(v2) + "\n";
        }
    for (const auto& [k, v] : root)
        if (v.is_array() && v.as_array()->is_array_of_tables() && !v.as_array()->empty())
            for (const auto& e : *v.as_array()) {
                out += "\n[[" + std::string(k.str()) + "]]\n";
                for (const auto& [k2, v2] : *e.as_table()) out += std::string(k2.str()) + " = " + emit_value(v2) + "\n";
            }
    return out;
}
}  // namespace

std::string scene_to_toml(const Scene& s) {
    toml::table root;
    for (const Key& k : keys()) {
        if (left_out(k, s)) continue;
        const nlohmann::ordered_json v = k.write(s);
        const bool is_float = k.type == "float";
        const size_t dot = k.path.find('.');
        if (dot == std::string::npos) {
            put_toml(root, k.path, v, is_float);
        } else {
            const std::string sec = k.path.substr(0, dot);
            if (!root.contains(sec)) root.insert(sec, toml::table{});
            // A checkpoint start must not repeat the system it carries.
            if (!s.checkpoint_file.empty() &&
                (sec == "system" || sec == "drive" || sec == "collision" || default_when_periodic(k.path) ||
                 (sec == "initial" && k.path != "initial.checkpoint")))
                continue;
            if (k.path == "system.diameter" && s.config.diameter <= 0) continue;
            if (k.path == "system.area_fraction" && s.config.area_fraction <= 0) continue;
            if (k.path == "initial.file" && s.state_file.empty()) continue;
            if (k.path == "initial.checkpoint" && s.checkpoint_file.empty()) continue;
            put_toml(*root[sec].as_table(), k.path.substr(dot + 1), v, is_float);
        }
    }
    if (!s.checkpoint_file.empty()) root.erase("seed");
    toml::array measures;
    for (const MeasureSpec& m : s.measures) {
        toml::table e;
        e.insert("name", m.name);
        e.insert("kind", m.kind);
        e.insert("during", during_name(m.during));
        const KindInfo* kind = find_kind(m.kind_id);
        for (const MeasureKey& mk : measure_keys()) {
            if (!kind_reads(*kind, mk.name)) continue;
            if (mk.name == "start" && !m.start_given) continue;
            nlohmann::ordered_json v = mk.write(m);
            if (v.is_null()) {
                // nan (automatic) and inf (no end) are TOML values.
                const double x = mk.name == "stop" ? m.def.stop
                                 : mk.name == "fit_min" ? m.def.fit_min
                                 : mk.name == "fit_max" ? m.def.fit_max
                                 : mk.name == "fit2_min" ? m.def.fit2_min
                                                         : m.def.fit2_max;
                e.insert(mk.name, x);
                continue;
            }
            put_toml(e, mk.name, v, mk.type.rfind("float", 0) == 0);
        }
        measures.push_back(e);
    }
    root.insert("measure", measures);
    if (!s.species.empty()) root.insert("species", species_to_toml(s));
    return emit_toml(root);
}

std::vector<KeyDoc> scene_key_docs() {
    std::vector<KeyDoc> out;
    const Scene s;
    for (const Key& k : keys()) {
        nlohmann::ordered_json v = k.write(s);
        std::string def = v.dump();
        if (k.path == "system.diameter") def = "0 (derived from system.area_fraction)";
        if (k.path == "output.directory") def = "\"\" (the scene's name)";
        if (k.path == "name") def = "the file's stem (\"fig1\" for the built-in scene)";
        if (v.is_number_float()) def = num(v.get<double>());
        out.push_back(KeyDoc{k.path, k.type, def, k.unit, k.doc});
    }
    for (KeyDoc& d : species_key_docs()) out.push_back(std::move(d));
    for (const MeasureKey& mk : measure_keys()) {
        std::string kinds;
        for (const KindInfo& kd : measure_kinds())
            if (kind_reads(kd, mk.name)) kinds += std::string(kinds.empty() ? "" : ", ") + kd.name;
        // The library's default for each kind that reads the key.
        std::string def;
        std::set<std::string> texts;
        for (const KindInfo& kd : measure_kinds()) {
            if (!kind_reads(kd, mk.name)) continue;
            MeasureSpec m = make_measure(kd, kd.name, During::run);
            nlohmann::ordered_json v = mk.write(m);
            std::string text = v.is_number_float() ? num(v.get<double>()) : v.dump();
            if (mk.name == "start") text = "when `during` begins";
            if (v.is_null() && mk.name != "start") text = mk.name == "stop" ? "inf" : "nan";
            def += std::string(def.empty() ? "" : "; ") + kd.name + ": " + text;
            texts.insert(text);
        }
        if (texts.size() == 1) def = *texts.begin();  // the same for every kind
        out.push_back(KeyDoc{"measure." + mk.name, mk.type, def, mk.unit, mk.doc + " Read by: " + kinds + "."});
    }
    return out;
}

}  // namespace ggp
