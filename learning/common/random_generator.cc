#include "learning/common/random_generator.h"

#include <string>

namespace rcdpr::learning {

void WriteRandomGenerator(const RandomGenerator& generator, BinaryWriter* writer) {
  for (uint64_t word : generator.state()) writer->WriteU64(word);
}

void ReadRandomGenerator(BinaryReader* reader, const char* what, RandomGenerator* generator) {
  RandomGenerator::State state;
  for (uint64_t& word : state) word = reader->ReadU64(what);
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
    reader->Fail(std::string("corrupt payload: ") + what + " is the invalid all-zero state");
  }
  generator->set_state(state);
}

}  // namespace rcdpr::learning
