#include "experiments/commands/command_line.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

namespace rcdpr::experiments {

CommandLine::CommandLine(std::string command, std::string summary, std::vector<Flag> flags)
    : CommandLine(std::move(command), std::move(summary), std::move(flags), Operands{}) {}

CommandLine::CommandLine(std::string command, std::string summary, std::vector<Flag> flags, Operands operands)
    : command_(std::move(command)),
      summary_(std::move(summary)),
      flags_(std::move(flags)),
      operands_(std::move(operands)) {}

const CommandLine::Flag& CommandLine::Find(const std::string& name) const {
  for (const Flag& flag : flags_) {
    if (flag.name == name) return flag;
  }
  throw UsageError(command_ + ": unknown flag '--" + name + "'");
}

void CommandLine::Fail(const std::string& name, const std::string& expectation, const std::string& text) const {
  throw UsageError(command_ + ": '--" + name + "' expects " + expectation + ", got '" + text + "'");
}

bool CommandLine::Parse(const std::vector<std::string>& arguments) {
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    if (argument == "--help" || argument == "-h") return false;
    if (argument.rfind("--", 0) != 0) {
      if (operands_.value_name.empty()) throw UsageError(command_ + ": unexpected argument '" + argument + "'");
      operand_values_.push_back(argument);
      continue;
    }
    std::string name = argument.substr(2), value;
    const auto equals = name.find('=');
    const bool inline_value = equals != std::string::npos;
    if (inline_value) {
      value = name.substr(equals + 1);
      name = name.substr(0, equals);
    }
    const Flag& flag = Find(name);
    if (flag.value_name.empty()) {
      if (inline_value) throw UsageError(command_ + ": '--" + name + "' is a switch and takes no value");
      value = "true";
    } else if (!inline_value) {
      if (i + 1 >= arguments.size()) {
        throw UsageError(command_ + ": '--" + name + "' needs a value (" + flag.value_name + ")");
      }
      value = arguments[++i];
    }
    if (values_.count(name) != 0) throw UsageError(command_ + ": '--" + name + "' given twice");
    values_[name] = value;
  }
  for (const Flag& flag : flags_) {
    if (flag.required && values_.count(flag.name) == 0) {
      throw UsageError(command_ + ": missing required flag '--" + flag.name + " " + flag.value_name + "'");
    }
  }
  if (static_cast<int>(operand_values_.size()) < operands_.min_count) {
    throw UsageError(command_ + ": needs at least " + std::to_string(operands_.min_count) + " " + operands_.value_name +
                     " (got " + std::to_string(operand_values_.size()) + ")");
  }
  return true;
}

std::string CommandLine::Usage() const {
  std::ostringstream out;
  out << "usage: " << command_;
  if (!operands_.value_name.empty()) {
    const std::string& name = operands_.value_name;
    out << (operands_.min_count > 0 ? " " + name : " [" + name + "]") << " [" << name << " ...]";
  }
  for (const Flag& flag : flags_) {
    const std::string text = "--" + flag.name + (flag.value_name.empty() ? "" : " " + flag.value_name);
    out << (flag.required ? " " + text : " [" + text + "]");
  }
  out << "\n\n" << summary_ << "\n\n";
  if (!operands_.value_name.empty()) {
    std::string text = "  " + operands_.value_name + " ...";
    if (text.size() < 30) text.resize(30, ' ');
    out << "operands:\n" << text << " " << operands_.help << "\n\n";
  }
  out << "flags:\n";
  for (const Flag& flag : flags_) {
    std::string text = "  --" + flag.name + (flag.value_name.empty() ? "" : " " + flag.value_name);
    if (text.size() < 30) text.resize(30, ' ');
    out << text << " " << flag.help;
    if (!flag.default_value.empty()) out << " (default: " << flag.default_value << ")";
    out << "\n";
  }
  out << "  --help                       print this help\n";
  return out.str();
}

bool CommandLine::Has(const std::string& name) const {
  return values_.count(name) != 0 || !Find(name).default_value.empty();
}

bool CommandLine::Given(const std::string& name) const {
  Find(name);
  return values_.count(name) != 0;
}

bool CommandLine::GetSwitch(const std::string& name) const { return Given(name); }

std::string CommandLine::Get(const std::string& name) const {
  const Flag& flag = Find(name);
  const auto found = values_.find(name);
  if (found != values_.end()) return found->second;
  if (!flag.default_value.empty()) return flag.default_value;
  throw UsageError(command_ + ": '--" + name + "' is needed here");
}

long long CommandLine::GetInt(const std::string& name, long long min, long long max) const {
  const std::string text = Get(name);
  const std::string expectation = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
  const char* end = text.data() + text.size();
  long long value = 0;
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (text.empty() || error != std::errc() || stop != end || value < min || value > max) Fail(name, expectation, text);
  return value;
}

std::uint64_t CommandLine::GetUnsigned(const std::string& name, std::uint64_t max) const {
  const std::string text = Get(name);
  const std::string expectation = "an integer in [0, " + std::to_string(max) + "]";
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || value > max) Fail(name, expectation, text);
  return value;
}

double CommandLine::GetDouble(const std::string& name) const {
  const std::string text = Get(name);
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(value)) Fail(name, "a finite number", text);
  return value;
}

std::vector<double> CommandLine::GetDoubles(const std::string& name, int count) const {
  const std::string text = Get(name);
  const std::string expectation = std::to_string(count) + " comma-separated finite numbers";
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || item.empty() || !std::isfinite(value)) Fail(name, expectation, text);
    values.push_back(value);
  }
  if (static_cast<int>(values.size()) != count || (!text.empty() && text.back() == ',')) Fail(name, expectation, text);
  return values;
}

std::vector<std::string> CommandLine::GetList(const std::string& name) const {
  const std::string text = Get(name);
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (item.empty()) Fail(name, "a comma-separated list of names", text);
    items.push_back(item);
  }
  if (items.empty() || text.back() == ',') Fail(name, "a comma-separated list of names", text);
  return items;
}

}  // namespace rcdpr::experiments
