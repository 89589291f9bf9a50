#pragma once

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"
#include "systems/framework/random_generator.h"

namespace rcdpr::learning {

// The learning library draws from the project's one engine (systems/framework/random_generator.h:
// xoshiro256** seeded by SplitMix64, distributions without hidden state), so that a checkpoint
// stores a generator exactly as its four words and resuming continues the identical sequence.
using RandomGenerator = systems::RandomGenerator;

// Writes the generator's four state words.
void WriteRandomGenerator(const RandomGenerator& generator, BinaryWriter* writer);
// Restores a state written by WriteRandomGenerator; `what` names the generator in error messages
// (a stored all-zero state is rejected as a corrupt payload).
void ReadRandomGenerator(BinaryReader* reader, const char* what, RandomGenerator* generator);

}  // namespace rcdpr::learning
