#include "experiments/config/table_i.h"

#include <map>
#include <stdexcept>

namespace rcdpr::experiments {

const TableIRow& TableI(cdpr::Agent agent) {
  static const std::map<cdpr::Agent, TableIRow> kTableI = {
      {cdpr::Agent::kTau, {500, 1e-3, 1e-3, 10000, 512}},
      {cdpr::Agent::kEndToEnd, {5000, 1e-3, 1e-3, 100000, 2048}},
      {cdpr::Agent::kSlider, {500, 1e-3, 1e-5, 50000, 1024}},
      {cdpr::Agent::kTension, {1000, 1e-3, 1e-5, 50000, 2048}},
  };
  return kTableI.at(agent);
}

void ApplyTableI(cdpr::Agent agent, learning::Td3Config* td3, learning::OffPolicyConfig* loop) {
  const TableIRow& row = TableI(agent);
  loop->episodes = row.episodes;
  td3->critic_learning_rate = row.critic_learning_rate;
  td3->actor_learning_rate = row.actor_learning_rate;
  loop->buffer_capacity = row.buffer_capacity;
  loop->batch_size = row.batch_size;
}

}  // namespace rcdpr::experiments
