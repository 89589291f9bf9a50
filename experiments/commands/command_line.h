#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcdpr::experiments {

// The command line is wrong; a program prints the message and points at the command's --help
// (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The flags of one command ("--name value" or "--name=value", and switches "--name"), with their
// help text, and for a command that takes them, operands (the arguments that are not flags, e.g.
// the files of "rcdpr animate a.csv b.csv --out view.html"). Unknown flags, missing values, flags
// given twice, missing required flags, too few operands and operands where the command takes none
// are usage errors; every message starts with the command ("rcdpr compare: ...").
class CommandLine {
 public:
  struct Flag {
    std::string name;        // without the dashes
    std::string value_name;  // empty for a switch
    std::string help;
    std::string default_value;  // empty: none
    bool required = false;
  };

  // The operands a command takes: their name in the usage ("LOG.csv"; empty: none), and at least how many.
  struct Operands {
    std::string value_name;
    std::string help;
    int min_count = 0;
  };

  // `command`: how the command is invoked, e.g. "rcdpr compare" or "my_program simulate".
  CommandLine(std::string command, std::string summary, std::vector<Flag> flags);
  CommandLine(std::string command, std::string summary, std::vector<Flag> flags, Operands operands);

  // Returns false when --help was given (the caller prints Usage() and exits 0).
  bool Parse(const std::vector<std::string>& arguments);
  std::string Usage() const;
  const std::string& command() const { return command_; }
  // The operands, in the order given.
  const std::vector<std::string>& operands() const { return operand_values_; }

  bool Has(const std::string& name) const;    // given, or with a default
  bool Given(const std::string& name) const;  // on the command line, not by its default
  bool GetSwitch(const std::string& name) const;
  std::string Get(const std::string& name) const;
  // An integer within [min, max] (decimal digits with an optional sign, nothing else).
  long long GetInt(const std::string& name, long long min, long long max) const;
  // A non-negative integer up to `max` (a seed: a leading '-' is an error, not a wrap-around).
  std::uint64_t GetUnsigned(const std::string& name, std::uint64_t max = UINT64_MAX) const;
  double GetDouble(const std::string& name) const;
  // A comma-separated list of exactly `count` numbers ("x,y,phi").
  std::vector<double> GetDoubles(const std::string& name, int count) const;
  // A comma-separated list of names ("pi0,pi3"); empty items are an error.
  std::vector<std::string> GetList(const std::string& name) const;

 private:
  const Flag& Find(const std::string& name) const;
  [[noreturn]] void Fail(const std::string& name, const std::string& expectation, const std::string& text) const;

  std::string command_;
  std::string summary_;
  std::vector<Flag> flags_;
  Operands operands_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> operand_values_;
};

}  // namespace rcdpr::experiments
