#pragma once

#include <functional>
#include <string>

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"
#include "learning/config/config_fields.h"

namespace rcdpr::learning {

// How training checkpoints carry a trainer's settings: a count, then (name, value) strings.
void WriteConfigFields(const ConfigFields& fields, BinaryWriter* writer);
ConfigFields ReadConfigFields(BinaryReader* reader);

// The settings a checkpoint was written with against the trainer's own, field by field, skipping
// those `may_differ` accepts (a run's length, which a resumed run may extend): "name (expected A,
// got B)" entries joined by ", ", a field the trainer lacks as "(not a setting of this trainer)";
// empty when they agree.
std::string DescribeFieldDifferences(const ConfigFields& stored, const ConfigFields& own,
                                     const std::function<bool(const std::string& name)>& may_differ);

}  // namespace rcdpr::learning
