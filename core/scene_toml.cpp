#include "core/scene_toml.h"

#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/text.h"

namespace vitrail::toml_read {

std::string location(const std::string& file, const toml::source_region& region) {
  return file + ":" + std::to_string(region.begin.line) + ":" + std::to_string(region.begin.column);
}

void check_keys(const std::string& file, const toml::table& table, std::span<const std::string> allowed,
                const std::string& context) {
  for (auto&& [key, node] : table) {
    bool known = false;
    for (const std::string& a : allowed) known = known || a == key.str();
    if (!known)
      throw InputError(location(file, key.source()) + ": unknown key '" + std::string(key.str()) + "' in " + context +
                       did_you_mean(key.str(), allowed));
  }
}

namespace {
const toml::node* find(const toml::table& t, const char* key) { return t.get(key); }
}  // namespace

std::optional<double> number(const std::string& file, const toml::table& t, const char* key) {
  const toml::node* n = find(t, key);
  if (!n) return std::nullopt;
  if (const auto v = n->value<double>(); v && n->is_number()) {
    if (!std::isfinite(*v)) throw InputError(location(file, n->source()) + ": '" + key + "' must be a finite number (not nan or inf)");
    return *v;
  }
  throw InputError(location(file, n->source()) + ": '" + key + "' must be a number");
}

std::optional<long long> integer(const std::string& file, const toml::table& t, const char* key) {
  const toml::node* n = find(t, key);
  if (!n) return std::nullopt;
  if (n->is_integer()) {
    // Callers keep counts in an int: a larger value would wrap (4294967297 → 1).
    const long long v = n->as_integer()->get();
    if (v < -2147483647LL || v > 2147483647LL)
      throw InputError(location(file, n->source()) + ": '" + key + "' = " + std::to_string(v) + " is outside the integer range ±2147483647");
    return v;
  }
  throw InputError(location(file, n->source()) + ": '" + key + "' must be an integer");
}

std::optional<std::string> string(const std::string& file, const toml::table& t, const char* key) {
  const toml::node* n = find(t, key);
  if (!n) return std::nullopt;
  if (n->is_string()) return n->as_string()->get();
  throw InputError(location(file, n->source()) + ": '" + key + "' must be a string");
}

double required_number(const std::string& file, const toml::table& t, const char* key, const std::string& context) {
  const auto v = number(file, t, key);
  if (!v) throw InputError(location(file, t.source()) + ": " + context + " lacks the required key '" + key + "'");
  return *v;
}

std::string required_string(const std::string& file, const toml::table& t, const char* key, const std::string& context) {
  const auto v = string(file, t, key);
  if (!v) throw InputError(location(file, t.source()) + ": " + context + " lacks the required key '" + key + "'");
  return *v;
}

std::optional<std::vector<double>> numbers(const std::string& file, const toml::table& t, const char* key, std::size_t n) {
  const toml::node* node = find(t, key);
  if (!node) return std::nullopt;
  const toml::array* a = node->as_array();
  if (!a || a->size() != n)
    throw InputError(location(file, node->source()) + ": '" + key + "' must be an array of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const toml::node& e : *a) {
    if (!e.is_number()) throw InputError(location(file, e.source()) + ": '" + key + "' must hold numbers only");
    if (!std::isfinite(*e.value<double>()))
      throw InputError(location(file, e.source()) + ": '" + key + "' must hold finite numbers (not nan or inf)");
    out.push_back(*e.value<double>());
  }
  return out;
}

}  // namespace vitrail::toml_read
