// SPDX-License-Identifier: GPL-3.0-or-later
#include "replica/tables.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "base/atomic_file.hpp"

namespace ggp {

namespace {
const char* kT = "time";
const char* kL = "length";
const char* kE = "mass*length^2/time^2";
const char* kV = "length/time";
const char* kV2 = "length^2/time^2";
const char* k1 = "1";
const char* kCount = "count";

struct KindUnits {
    std::string kind;
    std::vector<Table> tables;
    std::vector<std::pair<std::string, std::string>> scalars;  // name, unit
    std::vector<std::string> ranges;
};

std::vector<Column> cols(std::initializer_list<std::pair<const char*, const char*>> list) {
    std::vector<Column> c;
    for (const auto& [name, unit] : list) c.push_back(Column{name, name, unit});
    return c;
}

// The kinds of Figs. 1-5.
void early_figures(std::vector<KindUnits>& v) {
    v.push_back({"energy",
                 {{"", cols({{"time", kT}, {"energy", kE}})}},
                 {{"mean", kE}, {"mean_error", kE}, {"E_inf", kE}, {"E_inf_error", kE}, {"A", kE}, {"A_error", kE},
                  {"tau", kT}, {"tau_error", kT}, {"fit_residual_rms", kE}},
                 {}});
    v.push_back({"collision_rate",
                 {{"", cols({{"time", kT}, {"count", kCount}})}},
                 {{"rate", "1/time"}, {"rate_error", "1/time"}, {"rate_per_particle", "1/time"},
                  {"rate_per_particle_error", "1/time"}},
                 {}});
    v.push_back({"snapshots",
                 {{"", {{"time", "time", kT}, {"positions", "x", kL}, {"positions", "y", kL},
                        {"velocities", "vx", kV}, {"velocities", "vy", kV}}, "snapshots"}},
                 {},
                 {}});
    const char* kP = "length^2*collision";
    v.push_back({"dissipation_places",
                 {{"", cols({{"time", kT}, {"x", kL}, {"y", kL}})},
                  {"spectrum", cols({{"frequency", "1/collision"}, {"power", kP}})},
                  {"log_spectrum", cols({{"log_frequency", "1/collision"}, {"log_power", kP}, {"log_power_error", kP}})}},
                 {{"alpha", k1}, {"alpha_error", k1}},
                 {}});
    v.push_back({"velocity",
                 {{"", {{"v2_edges", "v2", kV2}, {"v2_counts", "count", kCount}}, "edges"},
                  {"components", {{"v_edges", "v", kV}, {"vx_counts", "vx_count", kCount}, {"vy_counts", "vy_count", kCount}}, "edges"}},
                 {{"v2_overflow", kCount}, {"v_overflow", kCount}, {"T_g", kV2}, {"T_g_error", kV2},
                  {"kurtosis", k1}, {"kurtosis_error", k1}, {"a2", k1}, {"a2_error", k1}},
                 {}});
}

// The kinds of Figs. 7-11 and the paper's extras.
void late_figures(std::vector<KindUnits>& v) {
    v.push_back({"correlations",
                 {{"", cols({{"r", "sigma"}, {"C_rhorho", k1}, {"C_rhorho_error", k1}, {"C_par", kV2},
                             {"C_par_error", kV2}, {"C_perp", kV2}, {"C_perp_error", kV2},
                             {"C_ee", "mass^2*length^4/time^4"}, {"C_ee_error", "mass^2*length^4/time^4"}})}},
                 {{"cell_size", "sigma"}},
                 {}});
    v.push_back({"structure",
                 {{"", cols({{"k", "1/length"}, {"modes", kCount}, {"S_rho", k1}, {"S_rho_error", k1},
                             {"S_v", kV2}, {"S_v_error", kV2}, {"S_rho_raw", k1}, {"S_rho_raw_error", k1},
                             {"S_v_raw", kV2}, {"S_v_raw_error", kV2}})}},
                 {{"beta1", k1}, {"beta1_error", k1}, {"beta2", k1}, {"beta2_error", k1}, {"s0", k1},
                  {"s0_error", k1}, {"s1", "length^2"}, {"s1_error", "length^2"}, {"beta1_chi2_dof", k1},
                  {"beta2_chi2_dof", k1}, {"s_chi2_dof", k1}},
                 {}});
    v.push_back({"dissipated_energy",
                 {{"", cols({{"dE", kE}, {"density", "time^2/(mass*length^2)"},
                             {"density_error", "time^2/(mass*length^2)"}, {"counts", kCount}})},
                  {"series", cols({{"series_time", kT}, {"series_dE", kE}})}},
                 {{"zero_count", kCount}, {"collisions", kCount}, {"mu", k1}, {"mu_error", k1},
                  {"amplitude", "energy^(mu-1)"}, {"amplitude_error", "energy^(mu-1)"}, {"rate", "1/time"},
                  {"input_rate", "mass*length^2/time^3"}, {"total_dissipated", kE}, {"total_injected", kE},
                  {"cutoff", kE}},
                 {}});
    v.push_back({"tracers",
                 {{"", {{"time", "time", kT}, {"x", "x", kL}, {"y", "y", kL}, {"x_com", "x_com", kL},
                        {"y_com", "y_com", kL}}, "tracers"},
                  {"msd", cols({{"lag", kT}, {"msd", "length^2"}, {"msd_com", "length^2"}})},
                  {"spectrum", cols({{"frequency", "1/time"}, {"S", "length^2*time"}, {"S_com", "length^2*time"}})},
                  {"com", cols({{"time", kT}, {"com_x", kL}, {"com_y", kL}})}},
                 {{"slope_low", k1}, {"slope_low_error", k1}, {"slope_high", k1}, {"slope_high_error", k1},
                  {"slope_low_com", k1}, {"slope_low_com_error", k1}, {"slope_high_com", k1},
                  {"slope_high_com_error", k1}, {"unwrap_warnings", kCount}, {"fit_range_low", "1/time"},
                  {"fit_range_high", "1/time"}},
                 {"fit_range_low", "fit_range_high"}});
    v.push_back({"repeats",
                 {{"recollisions", cols({{"recollision_log10_dt", "log10(time)"}, {"recollision_counts", kCount}})}},
                 {{"collisions", kCount}, {"repeats", kCount}, {"repeat_fraction", k1},
                  {"repeat_dissipated_fraction", k1}, {"rate", "1/time"}, {"rate_without_repeats", "1/time"}},
                 {}});
    v.push_back({"place_windows",
                 {{"windows", cols({{"window_time", kT}, {"window_alpha", k1}, {"window_alpha_error", k1},
                                    {"window_dispersion", k1}})}},
                 {{"windows", kCount}, {"alpha", k1}, {"alpha_error", k1}, {"dispersion", k1},
                  {"dispersion_error", k1}, {"cells", kCount}, {"disk_dispersion", k1},
                  {"disk_dispersion_error", k1}},
                 {}});
    // Per species s (a column "species", its index in [[species]]).
    v.push_back({"species",
                 {{"", cols({{"time", kT}, {"T", kE}, {"T_rot", kE}}), "species_series"},
                  {"means", cols({{"T_mean", kE}, {"T_mean_error", kE}, {"T_rot_mean", kE}, {"T_rot_mean_error", kE},
                                  {"T_ratio", k1}, {"T_ratio_error", k1}, {"a2", k1}, {"a2_error", k1}}),
                   "species_values"},
                  {"rates", cols({{"collision_rate", "1/time"}, {"collision_rate_error", "1/time"}}), "species_pairs"},
                  {"speeds", {{"c_edges", "c", k1}, {"c_density", "density", k1}}, "species_edges"}},
                 // One species: these are single values, reported as scalars too.
                 {{"T_mean", kE}, {"T_mean_error", kE}, {"T_rot_mean", kE}, {"T_rot_mean_error", kE},
                  {"T_ratio", k1}, {"T_ratio_error", k1}, {"a2", k1}, {"a2_error", k1},
                  {"collision_rate", "1/time"}, {"collision_rate_error", "1/time"}},
                 {}});
    const char* kN = "1/length^2";
    v.push_back({"profile",
                 {{"", {{"z_edges", "z", kL}, {"density", "density", kN}, {"density_error", "density_error", kN},
                        {"u_z", "u_z", kV}, {"u_z_error", "u_z_error", kV}, {"u_t", "u_t", kV},
                        {"u_t_error", "u_t_error", kV}, {"T", "T", kE}, {"T_error", "T_error", kE}}, "edges"},
                  {"com", cols({{"time", kT}, {"com_series", kL}})}},
                 {{"axis", k1}, {"T_mean", kE}, {"T_mean_error", kE}, {"com_height", kL}, {"com_height_error", kL},
                  {"com_fluctuation", kL}, {"com_fluctuation_error", kL}, {"samples", kCount}},
                 {}});
    // The program's record of a sheared scene (replica/shear_record.hpp).
    const char* kP = "mass/time^2";
    std::vector<std::pair<std::string, std::string>> shear{{"T", kE}, {"T_star", k1}};
    for (const char* part : {"P_", "kinetic_", "collisional_"})
        for (const char* c : {"xx", "xy", "yx", "yy"}) shear.emplace_back(std::string(part) + c, kP);
    for (const auto& [name, unit] : std::initializer_list<std::pair<const char*, const char*>>{
             {"p", kP}, {"stress_ratio", k1}, {"a_star", k1}, {"eta_star", k1}, {"P_yx_from_work", kP},
             {"span", kT}, {"collisions", kCount}, {"samples", kCount}})
        shear.emplace_back(name, unit);
    // shear_stress.csv: a row per replica (its values are scalars too).
    std::vector<Column> table;
    for (const auto& [name, unit] : shear) table.push_back(Column{name, name, unit});
    v.push_back({"shear_stress", {{"", table}}, shear, {}});
}

const std::vector<KindUnits>& all_units() {
    static const std::vector<KindUnits> u = [] {
        std::vector<KindUnits> v;
        early_figures(v);
        late_figures(v);
        return v;
    }();
    return u;
}

const KindUnits* units_of(const std::string& kind) {
    for (const KindUnits& k : all_units())
        if (k.kind == kind) return &k;
    return nullptr;
}

std::string head(const std::string& name, const std::string& unit) {
    return unit.empty() ? name : name + " [" + unit + "]";
}

}  // namespace

const std::vector<Table>& tables_of(const std::string& kind) {
    static const std::vector<Table> none;
    const KindUnits* k = units_of(kind);
    return k ? k->tables : none;
}

std::string scalar_unit(const std::string& kind, const std::string& result) {
    const KindUnits* k = units_of(kind);
    if (!k) return "";
    std::string base = result;
    for (const char* suffix : {"_min", "_max"})
        if (base.size() > 4 && base.compare(base.size() - 4, 4, suffix) == 0 &&
            std::find(k->ranges.begin(), k->ranges.end(), base.substr(0, base.size() - 4)) != k->ranges.end())
            base = base.substr(0, base.size() - 4);
    for (const auto& [name, unit] : k->scalars)
        if (name == base) return unit;
    return "";
}

bool is_scalar_name(const std::string& kind, const std::string& result) {
    const KindUnits* k = units_of(kind);
    if (!k) return false;
    for (const auto& [name, unit] : k->scalars)
        if (name == result) return true;
    return false;
}

bool is_range_name(const std::string& kind, const std::string& result) {
    const KindUnits* k = units_of(kind);
    return k && std::find(k->ranges.begin(), k->ranges.end(), result) != k->ranges.end();
}

namespace {

using Values = std::vector<const std::vector<double>*>;

const std::vector<double>* result_of(const MeasureResult* m, const std::string& r) {
    auto it = m->values.find(r);
    return it == m->values.end() ? nullptr : &it->second;
}

bool species_shape(const Table& t) { return t.shape.rfind("species", 0) == 0; }

std::string header(const Table& t) {
    std::string text = "replica";
    if (t.shape == "edges") {
        const Column& e = t.columns[0];
        text += "," + head(e.header + "_low", e.unit) + "," + head(e.header + "_high", e.unit);
        for (size_t k = 1; k < t.columns.size(); ++k) text += "," + head(t.columns[k].header, t.columns[k].unit);
        return text + "\n";
    }
    if (t.shape == "species_pairs") text += ",species_a,species_b";
    else if (species_shape(t)) text += ",species";
    if (t.shape == "species_edges") {
        const Column& e = t.columns[0];
        text += "," + head(e.header + "_low", e.unit) + "," + head(e.header + "_high", e.unit);
        return text + "," + head(t.columns[1].header, t.columns[1].unit) + "\n";
    }
    if (t.shape == "snapshots") text += ",snapshot,disk";
    if (t.shape == "tracers") text += ",tracer";
    for (const Column& c : t.columns) text += "," + head(c.header, c.unit);
    return text + "\n";
}

// Bin edges (n + 1) as low, high, then the per-bin columns.
void edge_rows(const std::string& rep, const Values& v, std::string& text) {
    const size_t n = v[1]->size();
    for (size_t i = 0; i < n && i + 1 < v[0]->size(); ++i) {
        text += rep + "," + shortest((*v[0])[i]) + "," + shortest((*v[0])[i + 1]);
        for (size_t k = 1; k < v.size(); ++k) text += "," + shortest(i < v[k]->size() ? (*v[k])[i] : NAN);
        text += "\n";
    }
}

// time (n_s); positions and velocities n_s x 2N: a row per disk and snapshot.
void snapshot_rows(const std::string& rep, const Values& v, std::string& text) {
    const size_t ns = v[0]->size();
    const size_t n2 = ns ? v[1]->size() / ns : 0;
    for (size_t s = 0; s < ns; ++s)
        for (size_t d = 0; 2 * d + 1 < n2; ++d) {
            const size_t at = s * n2 + 2 * d;
            text += rep + "," + std::to_string(s) + "," + std::to_string(d) + "," + shortest((*v[0])[s]) + "," +
                    shortest((*v[1])[at]) + "," + shortest((*v[2])[at + 1]) + "," + shortest((*v[3])[at]) + "," +
                    shortest((*v[4])[at + 1]) + "\n";
        }
}

// time (n_s); x, y, x_com, y_com: one row of n_s per tracer.
void tracer_rows(const std::string& rep, const Values& v, std::string& text) {
    const size_t ns = v[0]->size();
    const size_t tracers = ns ? v[1]->size() / ns : 0;
    for (size_t p = 0; p < tracers; ++p)
        for (size_t s = 0; s < ns; ++s) {
            const size_t at = p * ns + s;
            text += rep + "," + std::to_string(p) + "," + shortest((*v[0])[s]);
            for (size_t k = 1; k < v.size(); ++k) text += "," + shortest((*v[k])[at]);
            text += "\n";
        }
}

// Column k of row i is result k's value i (empty cells past a shorter one).
void plain_rows(const std::string& rep, const Values& v, std::string& text) {
    size_t n = 0;
    for (const auto* a : v) n = std::max(n, a->size());
    for (size_t i = 0; i < n; ++i) {
        text += rep;
        for (const auto* a : v) text += "," + (i < a->size() ? shortest((*a)[i]) : std::string());
        text += "\n";
    }
}

// Species tables (tables.hpp): the first column fixes the shape, a column
// the replica lacks (an error with too few samples) is left empty.
std::string cell(const std::vector<double>* a, size_t i) {
    return a && i < a->size() ? shortest((*a)[i]) : std::string();
}

// time (n_s); the others n_s x S: a row per sample and species.
void species_series_rows(const std::string& rep, const Values& v, std::string& text) {
    const size_t ns = v[0]->size();
    const size_t S = ns && v[1] ? v[1]->size() / ns : 0;
    for (size_t i = 0; i < ns; ++i)
        for (size_t sp = 0; sp < S; ++sp) {
            text += rep + "," + std::to_string(sp) + "," + shortest((*v[0])[i]);
            for (size_t k = 1; k < v.size(); ++k) text += "," + cell(v[k], i * S + sp);
            text += "\n";
        }
}

// S values each: a row per species.
void species_value_rows(const std::string& rep, const Values& v, std::string& text) {
    for (size_t sp = 0; sp < v[0]->size(); ++sp) {
        text += rep + "," + std::to_string(sp);
        for (const auto* a : v) text += "," + cell(a, sp);
        text += "\n";
    }
}

// S x S values each: a row per ordered pair.
void species_pair_rows(const std::string& rep, const Values& v, std::string& text) {
    const size_t S = static_cast<size_t>(std::llround(std::sqrt(static_cast<double>(v[0]->size()))));
    for (size_t a = 0; a < S; ++a)
        for (size_t b = 0; b < S; ++b) {
            text += rep + "," + std::to_string(a) + "," + std::to_string(b);
            for (const auto* c : v) text += "," + cell(c, a * S + b);
            text += "\n";
        }
}

// Edges (bins + 1), then S x bins densities: a row per species and bin.
void species_edge_rows(const std::string& rep, const Values& v, std::string& text) {
    const size_t bins = v[0]->size() > 1 ? v[0]->size() - 1 : 0;
    const size_t S = bins && v[1] ? v[1]->size() / bins : 0;
    for (size_t sp = 0; sp < S; ++sp)
        for (size_t i = 0; i < bins; ++i)
            text += rep + "," + std::to_string(sp) + "," + shortest((*v[0])[i]) + "," + shortest((*v[0])[i + 1]) + "," +
                    cell(v[1], sp * bins + i) + "\n";
}

// The columns of a table of rows that the run kept: a result the
// measurement's `results` left out is in neither the values nor the
// reasons of any replica. (Other shapes need all their columns.)
Table kept_columns(const Table& t, const std::vector<const MeasureResult*>& replicas) {
    if (t.shape != "rows") return t;
    Table kept = t;
    kept.columns.clear();
    for (const Column& c : t.columns) {
        bool known = false;
        for (const MeasureResult* m : replicas) known = known || m->values.count(c.result) || m->unavailable.count(c.result);
        if (known) kept.columns.push_back(c);
    }
    return kept;
}

// The table's text, or "" when no replica has all its columns.
std::string table_text(const Table& table, const std::vector<const MeasureResult*>& replicas) {
    const Table t = kept_columns(table, replicas);
    if (t.columns.empty()) return "";
    std::string text;
    for (size_t ri = 0; ri < replicas.size(); ++ri) {
        Values v;
        bool all = true;
        for (const Column& c : t.columns) {
            v.push_back(result_of(replicas[ri], c.result));
            all = all && (v.back() || (species_shape(t) && v.size() > 1));
        }
        if (!all) continue;
        if (text.empty()) text = header(t);
        const std::string rep = std::to_string(ri);
        if (t.shape == "edges") edge_rows(rep, v, text);
        else if (t.shape == "snapshots") snapshot_rows(rep, v, text);
        else if (t.shape == "tracers") tracer_rows(rep, v, text);
        else if (t.shape == "species_series") species_series_rows(rep, v, text);
        else if (t.shape == "species_values") species_value_rows(rep, v, text);
        else if (t.shape == "species_pairs") species_pair_rows(rep, v, text);
        else if (t.shape == "species_edges") species_edge_rows(rep, v, text);
        else plain_rows(rep, v, text);
    }
    return text;
}

}  // namespace

std::vector<std::string> write_measure_tables(const std::string& dir, const std::string& name,
                                              const std::string& kind,
                                              const std::vector<const MeasureResult*>& replicas) {
    std::vector<std::string> files;
    std::set<std::string> covered;
    for (const Table& t : tables_of(kind)) {
        for (const Column& c : t.columns) covered.insert(c.result);
        const std::string text = table_text(t, replicas);
        if (text.empty()) continue;
        const std::string file = name + (t.suffix.empty() ? "" : "_" + t.suffix) + ".csv";
        write_file_atomic(dir + "/" + file, text);
        files.push_back(file);
    }
    // Arrays no table has (a newer library's, or a kind's lone arrays): one table each.
    std::set<std::string> extra;
    for (const MeasureResult* m : replicas)
        for (const auto& [r, values] : m->values)
            if (!covered.count(r) && !is_scalar_name(kind, r) && !is_range_name(kind, r) && values.size() != 1)
                extra.insert(r);
    for (const std::string& r : extra) {
        std::string text = "replica,index," + r + "\n";
        for (size_t ri = 0; ri < replicas.size(); ++ri) {
            const auto* a = result_of(replicas[ri], r);
            if (!a) continue;
            for (size_t i = 0; i < a->size(); ++i)
                text += std::to_string(ri) + "," + std::to_string(i) + "," + shortest((*a)[i]) + "\n";
        }
        const std::string file = name + "_" + r + ".csv";
        write_file_atomic(dir + "/" + file, text);
        files.push_back(file);
    }
    return files;
}

}  // namespace ggp
