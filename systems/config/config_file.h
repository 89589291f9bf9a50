#pragma once

#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace rcdpr::systems {

// A configuration file is wrong: the message names the file, the line and the field, and says
// what was expected and what was found.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ConfigNode;

// A YAML configuration file, parsed once and handed section by section (the top-level mappings)
// to the modules that own them; once every module has read its sections, RejectUnreadSections
// reports any section nobody knows. What YAML would resolve silently is an error here: a key given
// twice in one mapping ("duplicate field 'robot.mass_kg' (first at line 5, again at line 9)", at
// any depth, sections included), a second document after "---", and keys that are not plain names.
class ConfigFile {
 public:
  // Reads and parses the file at `path`; throws ConfigError naming the path when it cannot be
  // opened or read (a directory, an I/O error, more than 1 MiB) or does not parse (see Parse).
  static ConfigFile Load(const std::string& path);
  // Parses `text` as if read from a file called `name` (for tests and generated configs); throws
  // ConfigError with file and line for invalid YAML and for the cases above.
  static ConfigFile Parse(const std::string& text, const std::string& name);

  const std::string& path() const { return *path_; }
  bool HasSection(const std::string& name) const;
  // The top-level mapping `name`; throws ConfigError when it is missing or not a mapping.
  ConfigNode Section(const std::string& name) const;
  void RejectUnreadSections() const;

 private:
  ConfigFile(const YAML::Node& root, std::string path);

  YAML::Node root_;
  std::shared_ptr<const std::string> path_;
  std::shared_ptr<std::set<std::string>> read_sections_;
};

// One mapping of a configuration file, read field by field. Each read marks the field; after
// reading, RejectUnreadFields throws for fields that are present but unknown. Every error names
// "file:line: field 'section.key'".
class ConfigNode {
 public:
  bool Has(const std::string& key) const;
  double GetDouble(const std::string& key) const;
  // An integer in [min, max], written in decimal: an optional '-' and digits without leading zeros
  // ("0", "42", "-7"). Anything else (1e3, 3.5, -0, 007, +5, 0x10, a list) and anything outside
  // the range throws "field 'k': expected an integer in [min, max], got '...'", never a wrapped or
  // truncated value. Readers give every integer field the range it can sensibly take.
  int GetInt(const std::string& key, int min, int max) const;
  // The same over the whole range of int.
  int GetInt(const std::string& key) const;
  bool GetBool(const std::string& key) const;
  std::string GetString(const std::string& key) const;
  // A list of numbers; with expected_size >= 0 it must have exactly that many.
  std::vector<double> GetDoubles(const std::string& key, int expected_size = -1) const;
  ConfigNode GetMap(const std::string& key) const;
  // The keys of this mapping, in file order (for sections whose fields are names, e.g. overrides).
  std::vector<std::string> Keys() const;
  // A scalar as written, or a list of scalars joined by commas ("64,64").
  std::string GetText(const std::string& key) const;
  // A list of mappings.
  std::vector<ConfigNode> GetMaps(const std::string& key) const;

  // Throws ConfigError at `key`'s line: "field 'robot.mass_kg': expected <expectation>, got <value>".
  [[noreturn]] void Fail(const std::string& key, const std::string& expectation) const;
  void RejectUnreadFields() const;
  // The dotted path of `key` in this node ("robot.mass_kg").
  std::string FieldPath(const std::string& key) const;

 private:
  friend class ConfigFile;
  ConfigNode(const YAML::Node& node, std::string prefix, std::shared_ptr<const std::string> path);

  YAML::Node Find(const std::string& key, const char* kind) const;
  std::string Where(const YAML::Node& node) const;

  YAML::Node node_;
  std::string prefix_;
  std::shared_ptr<const std::string> path_;
  std::shared_ptr<std::set<std::string>> read_keys_;
};

}  // namespace rcdpr::systems
