#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcdpr::tool {

// The command line is wrong; the tool prints the message and the command's usage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The flags of one subcommand ("--name value" or "--name=value", and switches "--name"), with
// their help text. Unknown flags, missing values and missing required flags are usage errors.
class CommandLine {
 public:
  struct Flag {
    std::string name;        // without the dashes
    std::string value_name;  // empty for a switch
    std::string help;
    std::string default_value;  // empty: none
    bool required = false;
  };

  CommandLine(std::string command, std::string summary, std::vector<Flag> flags);

  // Returns false when --help was given (the caller prints Usage() and exits 0).
  bool Parse(const std::vector<std::string>& arguments);
  std::string Usage() const;

  bool Has(const std::string& name) const;  // given, or with a default
  bool GetSwitch(const std::string& name) const;
  std::string Get(const std::string& name) const;
  long GetInt(const std::string& name) const;
  double GetDouble(const std::string& name) const;
  // A comma-separated list of exactly `count` numbers ("x,y,phi").
  std::vector<double> GetDoubles(const std::string& name, int count) const;

 private:
  const Flag& Find(const std::string& name) const;

  std::string command_;
  std::string summary_;
  std::vector<Flag> flags_;
  std::map<std::string, std::string> values_;
};

}  // namespace rcdpr::tool
