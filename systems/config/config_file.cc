#include "systems/config/config_file.h"

#include <cmath>

namespace rcdpr::systems {
namespace {

std::string Show(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

ConfigFile::ConfigFile(YAML::Node root, std::string path)
    : root_(std::move(root)),
      path_(std::make_shared<const std::string>(std::move(path))),
      read_sections_(std::make_shared<std::set<std::string>>()) {
  if (!root_.IsMap()) throw ConfigError(*path_ + ": expected a YAML mapping of sections at the top level");
}

ConfigFile ConfigFile::Load(const std::string& path) {
  try {
    return ConfigFile(YAML::LoadFile(path), path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open the configuration file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
}

ConfigFile ConfigFile::Parse(const std::string& text, const std::string& name) {
  try {
    return ConfigFile(YAML::Load(text), name);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
}

bool ConfigFile::HasSection(const std::string& name) const { return static_cast<bool>(root_[name]); }

ConfigNode ConfigFile::Section(const std::string& name) const {
  const YAML::Node node = root_[name];
  if (!node) throw ConfigError(*path_ + ": missing section '" + name + "'");
  if (!node.IsMap()) {
    throw ConfigError(*path_ + ":" + std::to_string(node.Mark().line + 1) + ": section '" + name +
                      "': expected a mapping, got " + Show(node));
  }
  read_sections_->insert(name);
  return ConfigNode(node, name, path_);
}

void ConfigFile::RejectUnreadSections() const {
  std::string unknown;
  for (const auto& entry : root_) {
    const std::string name = entry.first.as<std::string>();
    if (read_sections_->count(name) == 0) {
      unknown += (unknown.empty() ? "" : ", ") + ("'" + name + "' (line " + std::to_string(entry.first.Mark().line + 1) + ")");
    }
  }
  if (!unknown.empty()) throw ConfigError(*path_ + ": unknown section(s): " + unknown);
}

ConfigNode::ConfigNode(YAML::Node node, std::string prefix, std::shared_ptr<const std::string> path)
    : node_(std::move(node)),
      prefix_(std::move(prefix)),
      path_(std::move(path)),
      read_keys_(std::make_shared<std::set<std::string>>()) {}

std::string ConfigNode::FieldPath(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

std::string ConfigNode::Where(const YAML::Node& node) const {
  return *path_ + ":" + std::to_string(node.Mark().line + 1);
}

bool ConfigNode::Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node ConfigNode::Find(const std::string& key, const char* kind) const {
  const YAML::Node value = node_[key];
  if (!value) {
    throw ConfigError(Where(node_) + ": missing field '" + FieldPath(key) + "' (" + kind + ")");
  }
  read_keys_->insert(key);
  return value;
}

void ConfigNode::Fail(const std::string& key, const std::string& expectation) const {
  const YAML::Node value = node_[key];
  const YAML::Node& at = value ? value : node_;
  throw ConfigError(Where(at) + ": field '" + FieldPath(key) + "': expected " + expectation + ", got " + Show(value));
}

double ConfigNode::GetDouble(const std::string& key) const {
  const YAML::Node value = Find(key, "a number");
  double number = 0.0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, number) || !std::isfinite(number)) {
    Fail(key, "a finite number");
  }
  return number;
}

int ConfigNode::GetInt(const std::string& key) const {
  const YAML::Node value = Find(key, "an integer");
  int number = 0;
  if (!value.IsScalar() || !YAML::convert<int>::decode(value, number)) Fail(key, "an integer");
  return number;
}

bool ConfigNode::GetBool(const std::string& key) const {
  const YAML::Node value = Find(key, "true or false");
  bool flag = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, flag)) Fail(key, "true or false");
  return flag;
}

std::string ConfigNode::GetString(const std::string& key) const {
  const YAML::Node value = Find(key, "a string");
  if (!value.IsScalar()) Fail(key, "a string");
  return value.Scalar();
}

std::vector<double> ConfigNode::GetDoubles(const std::string& key, int expected_size) const {
  const YAML::Node value = Find(key, "a list of numbers");
  const std::string expectation =
      expected_size >= 0 ? "a list of " + std::to_string(expected_size) + " finite numbers" : "a list of finite numbers";
  if (!value.IsSequence()) Fail(key, expectation);
  if (expected_size >= 0 && static_cast<int>(value.size()) != expected_size) {
    throw ConfigError(Where(value) + ": field '" + FieldPath(key) + "': expected " + expectation + ", got " +
                      std::to_string(value.size()) + " entries");
  }
  std::vector<double> numbers;
  for (const auto& element : value) {
    double number = 0.0;
    if (!element.IsScalar() || !YAML::convert<double>::decode(element, number) || !std::isfinite(number)) {
      throw ConfigError(Where(element) + ": field '" + FieldPath(key) + "': expected " + expectation + ", got " +
                        Show(element) + " in the list");
    }
    numbers.push_back(number);
  }
  return numbers;
}

std::vector<std::string> ConfigNode::Keys() const {
  std::vector<std::string> keys;
  for (const auto& entry : node_) keys.push_back(entry.first.as<std::string>());
  return keys;
}

std::string ConfigNode::GetText(const std::string& key) const {
  const YAML::Node value = Find(key, "a value or a list of values");
  if (value.IsScalar()) return value.Scalar();
  if (!value.IsSequence()) Fail(key, "a value or a list of values");
  std::string text;
  for (const auto& element : value) {
    if (!element.IsScalar()) Fail(key, "a list of plain values");
    text += (text.empty() ? "" : ",") + element.Scalar();
  }
  return text;
}

ConfigNode ConfigNode::GetMap(const std::string& key) const {
  const YAML::Node value = Find(key, "a mapping");
  if (!value.IsMap()) Fail(key, "a mapping");
  return ConfigNode(value, FieldPath(key), path_);
}

std::vector<ConfigNode> ConfigNode::GetMaps(const std::string& key) const {
  const YAML::Node value = Find(key, "a list of mappings");
  if (!value.IsSequence()) Fail(key, "a list of mappings");
  std::vector<ConfigNode> maps;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!value[i].IsMap()) {
      throw ConfigError(Where(value[i]) + ": field '" + FieldPath(key) + "[" + std::to_string(i) +
                        "]': expected a mapping, got " + Show(value[i]));
    }
    maps.push_back(ConfigNode(value[i], FieldPath(key) + "[" + std::to_string(i) + "]", path_));
  }
  return maps;
}

void ConfigNode::RejectUnreadFields() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (read_keys_->count(key) == 0) {
      throw ConfigError(Where(entry.first) + ": unknown field '" + FieldPath(key) + "'");
    }
  }
}

}  // namespace rcdpr::systems
