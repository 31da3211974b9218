// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/toml_input.hpp"

#include <cctype>
#include <vector>

#include "common/regular_file.hpp"

namespace ggp {

namespace {

// A lexer of just enough TOML to follow nesting (and to see where
// non-ASCII characters are): strings (so that brackets
// and dots in them do not count), comments, keys (dotted, bare or quoted),
// table headers, and values with their arrays and inline tables. Every
// header component, key component, array bracket and inline-table brace
// counts as one level along the path to a value. On text that is not TOML
// it goes on as best it can: toml++ stops at the first error, which comes no
// later than the point where this scan loses track of the structure.
class DepthScan {
public:
    DepthScan(std::string_view text, int limit) : t_(text), limit_(limit) {
        if (t_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;  // a byte-order mark, which TOML allows
    }

    ScanProblem run() {
        int header = 0;
        while (!end() && !hit_.line) {
            skip_blank();
            const char c = peek();
            if (c == '\n') {
                step();
            } else if (c == '#') {
                skip_comment();
            } else if (c == '[') {
                const bool array = peek(1) == '[';
                step();
                if (array) step();
                header = key() + (array ? 1 : 0);
                deeper(header);
                skip_line();
            } else {
                const int k = key();
                if (k > 0 && !deeper(header + k)) {
                    skip_blank();
                    if (peek() == '=') {
                        step();
                        value(header + k);
                    }
                }
                skip_line();
            }
        }
        return hit_;
    }

private:
    bool end() const { return i_ >= t_.size(); }
    char peek(size_t k = 0) const { return i_ + k < t_.size() ? t_[i_ + k] : '\0'; }
    void step() {
        if (static_cast<unsigned char>(t_[i_]) >= 0x80 && !in_text_ && !hit_.line)
            hit_ = ScanProblem{line_, column_, "a character outside ASCII outside a string or comment"};
        if (t_[i_] == '\n') {
            ++line_;
            column_ = 1;
        } else {
            ++column_;
        }
        ++i_;
    }
    // Records the first place deeper than the limit; true once there is one.
    bool deeper(int depth) {
        if (depth > limit_ && !hit_.line)
            hit_ = ScanProblem{line_, column_,
                               "nested deeper than " + std::to_string(limit_) +
                                   " levels (table header and dotted-key components, arrays and inline tables "
                                   "counted together)"};
        return hit_.line != 0;
    }
    static bool bare(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }

    void skip_blank() {
        while (!end() && (peek() == ' ' || peek() == '\t' || peek() == '\r')) step();
    }
    void skip_comment() {
        in_text_ = true;
        while (!end() && peek() != '\n') step();
        in_text_ = false;
    }
    // Blanks, comments and line ends (inside arrays and inline tables).
    void skip_space() {
        for (;;) {
            skip_blank();
            if (peek() == '\n') step();
            else if (peek() == '#') skip_comment();
            else return;
        }
    }
    // The rest of a line at document level (after a header or a value),
    // strings included.
    void skip_line() {
        while (!end() && peek() != '\n') {
            if (peek() == '"' || peek() == '\'') skip_string();
            else if (peek() == '#') skip_comment();
            else step();
        }
    }

    // At a quote: a basic or literal string, on one line or three-quoted.
    void skip_string() {
        in_text_ = true;
        string_body();
        in_text_ = false;
    }
    void string_body() {
        const char q = peek();
        const bool escapes = q == '"';
        if (peek(1) == q && peek(2) == q) {
            step(), step(), step();
            while (!end()) {
                if (escapes && peek() == '\\') {
                    step();
                    after_backslash();
                    if (!end()) step();
                } else if (peek() == q && peek(1) == q && peek(2) == q) {
                    step(), step(), step();
                    for (int extra = 0; extra < 2 && peek() == q; ++extra) step();  // """a"""" ends in a quote
                    return;
                } else {
                    step();
                }
            }
            return;
        }
        step();
        while (!end() && peek() != '\n') {
            if (escapes && peek() == '\\') {
                step();
                after_backslash();
                if (!end() && peek() != '\n') step();
            } else if (peek() == q) {
                step();
                return;
            } else {
                step();
            }
        }
    }

    // Just after a backslash in a basic string. toml++ 3.3 skips the blanks
    // and line ends of a line-ending backslash with the whitespace test that
    // reaches __builtin_unreachable() on most non-ASCII characters
    // (marzer/tomlplusplus#190; fuzz_scene: """\ then U+FE7F). So a non-ASCII
    // character there, after blanks and line ends or none, is refused; TOML
    // allows it only after a line-ending backslash, as the text that
    // continues the string.
    void after_backslash() {
        size_t k = 0;
        while (peek(k) == ' ' || peek(k) == '\t' || peek(k) == '\r' || peek(k) == '\n') ++k;
        if (static_cast<unsigned char>(peek(k)) >= 0x80 && !hit_.line)
            hit_ = ScanProblem{line_, column_,
                               "a character outside ASCII after a backslash in a basic string (with or without "
                               "blanks and line ends between them), which toml++ 3.3 cannot read safely"};
    }

    // A dotted key: the number of its components (0: none here).
    int key() {
        int k = 0;
        for (;;) {
            skip_blank();
            if (peek() == '"' || peek() == '\'') {
                skip_string();
            } else if (bare(peek())) {
                while (bare(peek())) step();
            } else {
                return k;
            }
            ++k;
            skip_blank();
            if (peek() != '.') return k;
            step();
        }
    }

    // One value whose key path is `depth` deep.
    void value(int depth) {
        skip_blank();
        const char c = peek();
        if (c == '"' || c == '\'') return skip_string();
        if (c == '[') return array(depth + 1);
        if (c == '{') return inline_table(depth + 1);
        const size_t from = i_;
        scalar();
        // A date and a time may be separated by a space: 1979-05-27 07:32:00.
        const std::string_view s = t_.substr(from, i_ - from);
        if (s.size() == 10 && s[4] == '-' && s[7] == '-' && peek() == ' ' &&
            std::isdigit(static_cast<unsigned char>(peek(1)))) {
            step();
            scalar();
        }
    }
    void scalar() {
        while (!end()) {
            const char c = peek();
            if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ',' || c == ']' || c == '}' || c == '#') return;
            step();
        }
    }
    void array(int depth) {
        step();  // '['
        if (deeper(depth)) return;
        for (;;) {
            skip_space();
            if (end() || hit_.line) return;
            if (peek() == ']') return step();
            value(depth);
            skip_space();
            if (peek() == ',') step();
            else if (peek() == ']') return step();
            else return;  // not TOML: the parser stops here or earlier
        }
    }
    void inline_table(int depth) {
        step();  // '{'
        if (deeper(depth)) return;
        for (;;) {
            skip_space();
            if (end() || hit_.line) return;
            if (peek() == '}') return step();
            const int k = key();
            if (k == 0 || deeper(depth + k)) return;
            skip_blank();
            if (peek() != '=') return;
            step();
            value(depth + k);
            skip_space();
            if (peek() == ',') step();
            else if (peek() == '}') return step();
            else return;
        }
    }

    std::string_view t_;
    int limit_;
    size_t i_ = 0, line_ = 1, column_ = 1;
    bool in_text_ = false;  // inside a string or a comment
    ScanProblem hit_;
};

}  // namespace

std::string where(const toml::source_region& r) {
    if (!r.begin) return "";
    std::string s = r.path ? *r.path : std::string("<scene>");
    return s + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column) + ": ";
}

ScanProblem scan_toml(std::string_view text, int limit) { return DepthScan(text, limit).run(); }

toml::table parse_toml_text(std::string_view text, const std::string& source) {
    const ScanProblem at = scan_toml(text, kMaxTomlDepth);
    if (at.line)
        throw SceneError(source + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " + at.why +
                         "; refused before parsing");
    try {
        return toml::parse(text, std::string_view(source));
    } catch (const toml::parse_error& e) {
        throw SceneError(source + ":" + std::to_string(e.source().begin.line) + ":" +
                         std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
    }
}

toml::table parse_set(const std::string& arg) {
    if (arg.find_first_of("\n\r") != std::string::npos)
        throw SceneError("--set: \"" + arg.substr(0, arg.find_first_of("\n\r")) +
                         "...\" holds a line break; a --set is one KEY=VALUE on one line (VALUE is one TOML value)");
    if (arg.find('=') == std::string::npos) throw SceneError("--set " + arg + ": expected KEY=VALUE");
    return parse_toml_text(arg, "--set");
}

toml::table parse_toml_file(const std::string& path) {
    std::vector<unsigned char> bytes;
    const std::string problem = gg::read_regular_file(path, kMaxTomlBytes, bytes);
    if (!problem.empty()) throw SceneError(problem);
    return parse_toml_text(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

}  // namespace ggp
