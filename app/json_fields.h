// Typed access to the fields of a JSON object whose errors name the field by
// its path ("'steps[2].claims[0].below': expected a number"), for the tour
// reader and the headless state reader.
#pragma once
#include <nlohmann/json.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

namespace pl::app {

// The JSON of a file; throws std::runtime_error("PATH: cannot open WHAT") or
// ("PATH: not valid JSON (parse error at ...)"), also for a number too large
// for a double (nlohmann's out_of_range).
inline nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
    std::ifstream f(path);
    if (!f) throw std::runtime_error(path + ": cannot open " + what);
    try {
        return nlohmann::json::parse(f);
    } catch (const nlohmann::json::exception& e) {
        const std::string text = e.what();
        const auto pos = text.find("] ");  // after "[json.exception.parse_error.101] "
        throw std::runtime_error(path + ": not valid JSON (" +
                                 (pos == std::string::npos ? text : text.substr(pos + 2)) + ")");
    }
}

class JsonFields {
public:
    JsonFields(const nlohmann::json& j, std::string path) : j_(j), path_(std::move(path)) {}
    bool has(const char* key) const { return j_.contains(key) && !j_.at(key).is_null(); }
    const nlohmann::json& at(const char* key) const { return j_.at(key); }
    std::string where(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw std::runtime_error("'" + where(key) + "': " + what);
    }
    double number(const char* key, double def, double lo, double hi) const {
        if (!has(key)) return def;
        const nlohmann::json& v = at(key);
        if (!v.is_number()) fail(key, "expected a number");
        const double d = v.get<double>();
        if (!(d >= lo && d <= hi)) fail(key, "out of range [" + num(lo) + ", " + num(hi) + "]");
        return d;
    }
    int integer(const char* key, int def, int lo, int hi) const {
        if (has(key) && !at(key).is_number_integer()) fail(key, "expected an integer");
        return int(number(key, def, lo, hi));
    }
    bool boolean(const char* key, bool def) const {
        if (!has(key)) return def;
        if (!at(key).is_boolean()) fail(key, "expected true or false");
        return at(key).get<bool>();
    }
    std::string string(const char* key, const std::string& def) const {
        if (!has(key)) return def;
        if (!at(key).is_string()) fail(key, "expected a string");
        return at(key).get<std::string>();
    }
    // A string, or an array of strings joined by '\n' (captions).
    std::string text(const char* key) const {
        if (!has(key)) return "";
        const nlohmann::json& v = at(key);
        if (v.is_string()) return v.get<std::string>();
        if (!v.is_array()) fail(key, "expected a string or an array of lines");
        std::string out;
        for (size_t i = 0; i < v.size(); ++i) {
            if (!v[i].is_string()) fail(std::string(key) + "[" + std::to_string(i) + "]", "expected a string");
            out += (i ? "\n" : "") + v[i].get<std::string>();
        }
        return out;
    }
    // [a, b] of integers in [lo, hi].
    std::array<int, 2> intPair(const char* key, int lo, int hi, const char* shape) const {
        const nlohmann::json& v = at(key);
        if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer() ||
            v[0].get<long long>() < lo || v[1].get<long long>() < lo || v[0].get<long long>() > hi ||
            v[1].get<long long>() > hi)
            fail(key, std::string("expected ") + shape);
        return {v[0].get<int>(), v[1].get<int>()};
    }
    JsonFields object(const char* key) const {
        static const nlohmann::json empty = nlohmann::json::object();
        if (!has(key)) return {empty, where(key)};
        if (!at(key).is_object()) fail(key, "expected an object");
        return {at(key), where(key)};
    }
    // Keys not in `known` are a mistake (a typo would silently be ignored).
    void onlyKeys(std::initializer_list<const char*> known) const {
        for (auto it = j_.begin(); it != j_.end(); ++it) {
            bool ok = false;
            for (const char* k : known) ok = ok || it.key() == k;
            if (!ok) fail(it.key(), "unknown field");
        }
    }
    template <class E>
    E lookup(const char* key, const std::map<std::string, E>& names, E def) const {
        if (!has(key)) return def;
        const std::string v = string(key, "");
        auto it = names.find(v);
        if (it == names.end()) {
            std::string list;
            for (auto& [n, _] : names) list += (list.empty() ? "" : ", ") + n;
            fail(key, "unknown value '" + v + "' (use " + list + ")");
        }
        return it->second;
    }

private:
    static std::string num(double d) {
        char b[32];
        std::snprintf(b, sizeof b, "%g", d);
        return b;
    }
    const nlohmann::json& j_;
    std::string path_;
};

}  // namespace pl::app
