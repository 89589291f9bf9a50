#include "systems/config/config_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

namespace rcdpr::systems {
namespace {

// Configuration files are read whole and copied into the metadata of every checkpoint and policy
// trained from them; the shipped ones are about 7 kB. A file beyond this is not a configuration
// (and /dev/zero must not fill the memory).
constexpr std::size_t kMaxConfigBytes = 1 << 20;

std::string Show(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

std::string Line(const YAML::Mark& mark) { return std::to_string(mark.line + 1); }

// Walks the parser's events (before any tree is built, so that aliases are not followed) and
// rejects what yaml-cpp 0.7 would silently resolve: a key given twice in one mapping (yaml-cpp
// keeps the first), a second document (YAML::Load reads only the first), and keys that are not
// plain names (lists, mappings, aliases or empty keys, which no reader can name). Keeps a stack of
// the open collections, so nesting depth costs no recursion here.
class KeyChecker final : public YAML::EventHandler {
 public:
  explicit KeyChecker(const std::string& name) : name_(name) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      throw ConfigError(name_ + ":" + Line(mark) +
                        ": a second YAML document ('---'); a configuration file is one document");
    }
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Leaf(mark, "an empty key"); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Leaf(mark, "an alias"); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    if (ExpectingKey()) {
      Key(mark, value);
    } else {
      Advance();
    }
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Open(mark, false);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Open(mark, true);
  }
  void OnMapEnd() override { Close(); }

 private:
  struct Collection {
    bool is_map = false;
    std::string path;                  // dotted path of this collection ("" for the top level)
    std::map<std::string, int> lines;  // mappings: each key's 1-based line
    std::string key;                   // mappings: the key whose value is being read
    bool expecting_key = true;
    int index = 0;  // lists: the element being read
  };

  bool ExpectingKey() const { return !open_.empty() && open_.back().is_map && open_.back().expecting_key; }

  [[noreturn]] void FailKey(const YAML::Mark& mark, const std::string& what) const {
    const std::string& where = open_.back().path;
    throw ConfigError(name_ + ":" + Line(mark) + ": expected a plain name as a key" +
                      (where.empty() ? "" : " in '" + where + "'") + ", got " + what);
  }

  void Key(const YAML::Mark& mark, const std::string& key) {
    Collection& map = open_.back();
    const int line = mark.line + 1;
    const auto [first, inserted] = map.lines.emplace(key, line);
    if (!inserted) {
      const bool section = map.path.empty();
      throw ConfigError(name_ + ":" + std::to_string(line) + ": duplicate " + (section ? "section '" : "field '") +
                        (section ? key : map.path + "." + key) + "' (first at line " + std::to_string(first->second) +
                        ", again at line " + std::to_string(line) + ")");
    }
    map.key = key;
    map.expecting_key = false;
  }

  // A scalar, alias or empty value: the current collection moves on.
  void Leaf(const YAML::Mark& mark, const char* what) {
    if (ExpectingKey()) FailKey(mark, what);
    Advance();
  }

  void Advance() {
    if (open_.empty()) return;
    Collection& top = open_.back();
    if (top.is_map) {
      top.expecting_key = true;
    } else {
      ++top.index;
    }
  }

  void Open(const YAML::Mark& mark, bool is_map) {
    if (ExpectingKey()) FailKey(mark, is_map ? "a mapping" : "a list");
    Collection child;
    child.is_map = is_map;
    if (!open_.empty()) {
      const Collection& parent = open_.back();
      child.path = parent.is_map ? (parent.path.empty() ? parent.key : parent.path + "." + parent.key)
                                 : parent.path + "[" + std::to_string(parent.index) + "]";
    }
    open_.push_back(std::move(child));
  }

  void Close() {
    open_.pop_back();
    Advance();
  }

  const std::string& name_;
  int documents_ = 0;
  std::vector<Collection> open_;
};

// Reads the whole file at `path`, failing with the path and the reason.
std::string ReadConfigText(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw ConfigError(path + ": cannot open the configuration file (" + std::strerror(errno) + ")");
  }
  struct stat status {};
  if (::fstat(fd, &status) == 0 && S_ISDIR(status.st_mode)) {
    ::close(fd);
    throw ConfigError(path + ": cannot read the configuration file: it is a directory");
  }
  std::string text;
  char buffer[65536];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string reason = std::strerror(errno);
      ::close(fd);
      throw ConfigError(path + ": cannot read the configuration file (" + reason + ")");
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kMaxConfigBytes) {
      ::close(fd);
      throw ConfigError(path + ": cannot read the configuration file: it is larger than " +
                        std::to_string(kMaxConfigBytes >> 20) + " MiB");
    }
  }
  ::close(fd);
  return text;
}

// An integer as configuration files write it: an optional '-' and decimal digits without leading
// zeros, so that every value has one spelling (YAML 1.1 reads 010 as octal 8, "-0" is no negative
// number, 1e3 and 3.5 are not integers). False for anything else or beyond the range of int64.
bool ParseDecimalInteger(const std::string& text, std::int64_t* value) {
  const bool negative = !text.empty() && text[0] == '-';
  const std::string digits = negative ? text.substr(1) : text;
  if (digits.empty() || digits.size() > 18 || (digits[0] == '0' && (digits.size() > 1 || negative))) return false;
  std::int64_t magnitude = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return false;
    magnitude = 10 * magnitude + (c - '0');  // at most 18 digits: no overflow
  }
  *value = negative ? -magnitude : magnitude;
  return true;
}

}  // namespace

ConfigFile::ConfigFile(const YAML::Node& root, std::string path)
    : root_(root),
      path_(std::make_shared<const std::string>(std::move(path))),
      read_sections_(std::make_shared<std::set<std::string>>()) {
  if (!root_.IsMap()) throw ConfigError(*path_ + ": expected a YAML mapping of sections at the top level");
}

ConfigFile ConfigFile::Load(const std::string& path) { return Parse(ReadConfigText(path), path); }

ConfigFile ConfigFile::Parse(const std::string& text, const std::string& name) {
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    KeyChecker checker(name);
    while (parser.HandleNextDocument(checker)) {
    }
    return ConfigFile(YAML::Load(text), name);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp calls its depth limit a "bad file"; say what it is.
    throw ConfigError(name + ":" + Line(e.mark) + ": invalid YAML: nested " + std::to_string(e.depth()) +
                      " levels deep, deeper than the YAML reader follows (a configuration nests a few levels)");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(name + ":" + Line(e.mark) + ": invalid YAML: " + e.msg);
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
      unknown +=
          (unknown.empty() ? "" : ", ") + ("'" + name + "' (line " + std::to_string(entry.first.Mark().line + 1) + ")");
    }
  }
  if (!unknown.empty()) throw ConfigError(*path_ + ": unknown section(s): " + unknown);
}

ConfigNode::ConfigNode(const YAML::Node& node, std::string prefix, std::shared_ptr<const std::string> path)
    : node_(node),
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
  // A field that is absent (an optional one whose value another implies) is reported at its
  // mapping; yaml-cpp's node for a missing key must not be asked anything else.
  if (!value)
    throw ConfigError(Where(node_) + ": field '" + FieldPath(key) + "': expected " + expectation + ", got nothing");
  throw ConfigError(Where(value) + ": field '" + FieldPath(key) + "': expected " + expectation + ", got " +
                    Show(value));
}

double ConfigNode::GetDouble(const std::string& key) const {
  const YAML::Node value = Find(key, "a number");
  double number = 0.0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, number) || !std::isfinite(number)) {
    Fail(key, "a finite number");
  }
  return number;
}

int ConfigNode::GetInt(const std::string& key, int min, int max) const {
  const std::string expectation = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  const YAML::Node value = Find(key, expectation.c_str());
  std::int64_t number = 0;
  if (!value.IsScalar() || !ParseDecimalInteger(value.Scalar(), &number) || number < min || number > max) {
    Fail(key, expectation);
  }
  return static_cast<int>(number);
}

int ConfigNode::GetInt(const std::string& key) const {
  return GetInt(key, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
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
  const std::string expectation = expected_size >= 0 ? "a list of " + std::to_string(expected_size) + " finite numbers"
                                                     : "a list of finite numbers";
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
