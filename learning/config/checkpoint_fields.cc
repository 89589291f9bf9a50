#include "learning/config/checkpoint_fields.h"

#include <algorithm>

namespace rcdpr::learning {

void WriteConfigFields(const ConfigFields& fields, BinaryWriter* writer) {
  writer->WriteU64(fields.size());
  for (const auto& [name, value] : fields) {
    writer->WriteString(name);
    writer->WriteString(value);
  }
}

ConfigFields ReadConfigFields(BinaryReader* reader) {
  const uint64_t count = reader->ReadU64("configuration field count");
  ConfigFields fields;
  for (uint64_t i = 0; i < count; ++i) {
    std::string name = reader->ReadString("configuration field name");
    std::string value = reader->ReadString("configuration field value");
    fields.emplace_back(std::move(name), std::move(value));
  }
  return fields;
}

std::string DescribeFieldDifferences(const ConfigFields& stored, const ConfigFields& own,
                                     const std::function<bool(const std::string& name)>& may_differ) {
  std::string differences;
  const auto add = [&differences](const std::string& entry) {
    differences += (differences.empty() ? "" : ", ") + entry;
  };
  for (const auto& [name, value] : own) {
    if (may_differ(name)) continue;
    const auto found =
        std::find_if(stored.begin(), stored.end(), [&name = name](const auto& field) { return field.first == name; });
    if (found == stored.end()) {
      add(name + " (expected " + value + ", got none)");
    } else if (found->second != value) {
      add(name + " (expected " + value + ", got " + found->second + ")");
    }
  }
  for (const auto& [name, value] : stored) {
    const bool known =
        std::any_of(own.begin(), own.end(), [&name = name](const auto& field) { return field.first == name; });
    if (!known) add(name + " (not a setting of this trainer)");
  }
  return differences;
}

}  // namespace rcdpr::learning
