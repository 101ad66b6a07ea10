#include "slamnav/common/config.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace slamnav::config {

Check<std::string> one_of(std::vector<std::string> allowed) {
  return [allowed = std::move(allowed)](const std::string& v) {
    for (const auto& a : allowed) {
      if (v == a) return std::string{};
    }
    return "must be one of: " + join(allowed);
  };
}

std::string join(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

namespace detail {
std::string mark_prefix(const std::string& file, const YAML::Node& node) {
  if (node && node.Mark().line >= 0) return file + ":" + std::to_string(node.Mark().line + 1);
  return file;
}
}  // namespace detail

Loader::Loader(YAML::Node node, std::string file, std::string prefix)
    : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)) {}

void Loader::fail(const YAML::Node& where, const std::string& key,
                  const std::string& reason) const {
  const YAML::Node& anchor = where ? where : node_;
  throw ConfigError(detail::mark_prefix(file_, anchor) + ": " + full_key(key) + ": " + reason);
}

void Loader::finish() const {
  std::map<std::string, int> seen;  // key -> its first line
  for (const auto& entry : node_) {
    // YAML allows a mapping or a list as a key ("? a: 1"); no field is named by one.
    if (!entry.first.IsScalar())
      throw ConfigError(
          detail::mark_prefix(file_, entry.first) + ": a key under '" +
          (prefix_.empty() ? std::string("the top level") : prefix_.substr(0, prefix_.size() - 1)) +
          "' is a " + (entry.first.IsMap() ? "mapping" : "list") + ", not a name");
    const std::string key = entry.first.as<std::string>();
    // YAML takes the first of two equal keys: the second, often the edit meant to count, would
    // be dropped without a word.
    const auto first = seen.find(key);
    if (first != seen.end()) {
      throw ConfigError(detail::mark_prefix(file_, entry.first) + ": key '" + full_key(key) +
                        "' given twice (first at line " + std::to_string(first->second) +
                        "): remove one");
    }
    seen.emplace(key, entry.first.Mark().line + 1);
    if (used_.count(key)) continue;
    std::string known;
    for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
    throw ConfigError(detail::mark_prefix(file_, entry.first) + ": unknown key '" + full_key(key) +
                      "' (known keys here: " + known + ")");
  }
}

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) +
                      ": not valid YAML: " + e.msg);
  }
}

YAML::Node read_yaml_file(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw ConfigError(path + ": is a directory, not a config file");
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the config file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_yaml(text.str(), path);
}

}  // namespace slamnav::config
