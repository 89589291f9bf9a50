#include "systems/framework/context_tree_builder.h"

#include <unordered_map>
#include <vector>

#include "systems/framework/leaf_system.h"
#include "systems/framework/system.h"

namespace rcdpr::systems::internal {
namespace {

// The tickets of each context, consecutive from its continuous-state ticket: continuous state,
// discrete state, parameters (numeric and abstract), abstract state.
constexpr int kTicketsPerContext = 4;

}  // namespace

// The dependency graph of one context tree. Nodes are the cached outputs of every leaf and the
// time derivatives of every leaf with continuous state; tickets seed it; an edge runs from a
// value to what is computed from it.
class ContextTreeBuilder::DependencyGraph {
 public:
  explicit DependencyGraph(Context* root) : root_(root) {}

  void Build();

 private:
  void Collect(Context* context, int index_in_parent);
  void LayOutState();
  void ResolvePorts();
  InputSource ResolveInput(Context* context, int port);
  OutputSource ResolveOutput(const Context* context, int port);
  void CreateTickets();
  void SeedLeafTickets();
  std::vector<int> NodesDependingOnInput(const Context* leaf, int port) const;
  int NodeOfOutput(const Context* leaf, int output) const { return node_base_.at(leaf) + output; }
  int DerivativeNode(const Context* leaf) const;
  void FinishTickets();

  static const LeafSystem& Leaf(const Context* context) { return *context->leaf_; }

  Context* root_;
  std::vector<Context*> contexts_;  // pre-order: a subtree's leaves are contiguous
  std::vector<Context*> leaves_;
  std::unordered_map<const Context*, int> node_base_;
  std::vector<CacheEntry*> node_entry_;  // null for derivative nodes
  std::vector<std::vector<int>> edges_;
  std::vector<std::vector<int>> ticket_seeds_;
};

void ContextTreeBuilder::DependencyGraph::Build() {
  Collect(root_, -1);
  LayOutState();
  ResolvePorts();
  CreateTickets();
  SeedLeafTickets();
  FinishTickets();
}

void ContextTreeBuilder::DependencyGraph::Collect(Context* context, int index_in_parent) {
  context->root_ = root_;
  context->index_in_parent_ = index_in_parent;
  contexts_.push_back(context);
  const System& system = *context->system_;
  context->leaf_ = dynamic_cast<const LeafSystem*>(&system);
  if (context->leaf_ != nullptr) {
    leaves_.push_back(context);
    return;
  }
  for (int i = 0; i < system.num_subsystems(); ++i) {
    context->children_.push_back(std::unique_ptr<Context>(new Context(&system.get_subsystem(i))));
    context->children_.back()->parent_ = context;
    Collect(context->children_.back().get(), i);
  }
}

void ContextTreeBuilder::DependencyGraph::LayOutState() {
  int continuous_offset = 0;
  int discrete_offset = 0;
  for (Context* leaf : leaves_) {
    const LeafSystem& system = Leaf(leaf);
    leaf->continuous_offset_ = continuous_offset;
    leaf->continuous_size_ = system.num_continuous_states();
    continuous_offset += leaf->continuous_size_;
    for (int g = 0; g < system.num_discrete_state_groups(); ++g) {
      const int size = static_cast<int>(system.default_discrete_state(g).size());
      leaf->groups_.push_back(static_cast<int>(root_->all_groups_.size()));
      root_->all_groups_.push_back({discrete_offset, size, leaf});
      discrete_offset += size;
    }
    leaf->parameters_.resize(system.num_numeric_parameters());
    leaf->abstract_parameters_.resize(system.num_abstract_parameters());
    leaf->abstract_states_.resize(system.num_abstract_states());
    leaf->scratch_.resize(system.num_scratch());
    leaf->cache_.resize(system.num_output_ports());
    for (int o = 0; o < system.num_output_ports(); ++o) {
      const OutputPort& port = system.get_output_port(o);
      if (port.is_abstract()) {
        leaf->cache_[o].abstract_value = port.abstract_model().Clone();
      } else {
        leaf->cache_[o].value = Eigen::VectorXd::Zero(port.size());
      }
    }
  }
  root_->continuous_storage_ = Eigen::VectorXd::Zero(continuous_offset);
  root_->discrete_storage_ = Eigen::VectorXd::Zero(discrete_offset);

  // Diagram contexts view the union of their leaves, which pre-order made contiguous. Walk in
  // reverse pre-order so that children are complete before their parent.
  for (auto it = contexts_.rbegin(); it != contexts_.rend(); ++it) {
    Context* context = *it;
    if (context->leaf_ != nullptr) {
      if (context->continuous_size_ > 0) context->leaves_with_continuous_state_.push_back(context);
      continue;
    }
    context->continuous_offset_ = context->children_.empty() ? 0 : context->children_.front()->continuous_offset_;
    for (const auto& child : context->children_) {
      context->continuous_size_ += child->continuous_size_;
      context->groups_.insert(context->groups_.end(), child->groups_.begin(), child->groups_.end());
      context->leaves_with_continuous_state_.insert(context->leaves_with_continuous_state_.end(),
                                                    child->leaves_with_continuous_state_.begin(),
                                                    child->leaves_with_continuous_state_.end());
    }
  }
}

void ContextTreeBuilder::DependencyGraph::ResolvePorts() {
  for (Context* context : contexts_) {
    const System& system = *context->system_;
    const int num_inputs = system.num_input_ports();
    context->fixed_values_.resize(num_inputs);
    context->fixed_abstract_values_.resize(num_inputs);
    context->fixed_.assign(num_inputs, 0);
    context->fixable_.assign(num_inputs, 0);
    for (int p = 0; p < num_inputs; ++p) {
      const InputPort& port = system.get_input_port(p);
      if (port.is_abstract()) {
        context->fixed_abstract_values_[p] = port.abstract_model().Clone();
      } else {
        context->fixed_values_[p] = Eigen::VectorXd::Zero(port.size());
      }
      bool fixable = context->parent_ == nullptr;
      if (!fixable) {
        const SubsystemInputSource source =
            context->parent_->system_->GetSubsystemInputSource(context->index_in_parent_, p);
        fixable = source.kind == SubsystemInputSource::Kind::kUnconnected;
      }
      context->fixable_[p] = fixable ? 1 : 0;
    }
  }
  for (Context* context : contexts_) {
    const System& system = *context->system_;
    for (int p = 0; p < system.num_input_ports(); ++p) context->input_sources_.push_back(ResolveInput(context, p));
    if (context->leaf_ == nullptr) {
      for (int o = 0; o < system.num_output_ports(); ++o) context->output_sources_.push_back(ResolveOutput(context, o));
    }
  }
}

InputSource ContextTreeBuilder::DependencyGraph::ResolveInput(Context* context, int port) {
  if (context->parent_ != nullptr) {
    Context* parent = context->parent_;
    const SubsystemInputSource source = parent->system_->GetSubsystemInputSource(context->index_in_parent_, port);
    switch (source.kind) {
      case SubsystemInputSource::Kind::kSubsystemOutput: {
        const OutputSource upstream = ResolveOutput(parent->children_[source.subsystem].get(), source.port);
        InputSource resolved;
        resolved.upstream = upstream.leaf;
        resolved.upstream_output = upstream.output;
        return resolved;
      }
      case SubsystemInputSource::Kind::kDiagramInput: return ResolveInput(parent, source.port);
      case SubsystemInputSource::Kind::kUnconnected: break;
    }
  }
  InputSource fixed;
  fixed.fixed_owner = context;
  fixed.fixed_port = port;
  return fixed;
}

OutputSource ContextTreeBuilder::DependencyGraph::ResolveOutput(const Context* context, int port) {
  if (context->leaf_ != nullptr) return {context, port};
  const SubsystemOutputRef ref = context->system_->GetExportedOutputSource(port);
  return ResolveOutput(context->children_[ref.subsystem].get(), ref.port);
}

void ContextTreeBuilder::DependencyGraph::CreateTickets() {
  ticket_seeds_.emplace_back();  // time
  for (Context* context : contexts_) {
    context->ticket_continuous_ = static_cast<int>(ticket_seeds_.size());
    context->ticket_discrete_ = context->ticket_continuous_ + 1;
    context->ticket_parameters_ = context->ticket_continuous_ + 2;
    context->ticket_abstract_state_ = context->ticket_continuous_ + 3;
    ticket_seeds_.resize(ticket_seeds_.size() + kTicketsPerContext);
    for (int p = 0; p < context->system_->num_input_ports(); ++p) {
      context->ticket_fixed_inputs_.push_back(static_cast<int>(ticket_seeds_.size()));
      ticket_seeds_.emplace_back();
    }
  }
  for (Context* leaf : leaves_) {
    node_base_[leaf] = static_cast<int>(node_entry_.size());
    for (auto& entry : leaf->cache_) node_entry_.push_back(&entry);
    if (leaf->continuous_size_ > 0) node_entry_.push_back(nullptr);
  }
  edges_.resize(node_entry_.size());
}

int ContextTreeBuilder::DependencyGraph::DerivativeNode(const Context* leaf) const {
  return leaf->continuous_size_ > 0 ? node_base_.at(leaf) + static_cast<int>(leaf->cache_.size()) : -1;
}

std::vector<int> ContextTreeBuilder::DependencyGraph::NodesDependingOnInput(const Context* leaf, int port) const {
  std::vector<int> nodes;
  const LeafSystem& system = Leaf(leaf);
  for (int o = 0; o < system.num_output_ports(); ++o) {
    if (system.output_prerequisites(o).DependsOnInput(port)) nodes.push_back(NodeOfOutput(leaf, o));
  }
  if (DerivativeNode(leaf) >= 0) nodes.push_back(DerivativeNode(leaf));
  return nodes;
}

void ContextTreeBuilder::DependencyGraph::SeedLeafTickets() {
  for (Context* leaf : leaves_) {
    const LeafSystem& system = Leaf(leaf);
    // Time derivatives depend on everything.
    const int derivative = DerivativeNode(leaf);
    for (int ticket : {0, leaf->ticket_continuous_, leaf->ticket_discrete_, leaf->ticket_parameters_,
                       leaf->ticket_abstract_state_}) {
      if (derivative >= 0) ticket_seeds_[ticket].push_back(derivative);
    }
    for (int o = 0; o < system.num_output_ports(); ++o) {
      const Prerequisites& prerequisites = system.output_prerequisites(o);
      const int node = NodeOfOutput(leaf, o);
      if (prerequisites.time()) ticket_seeds_[0].push_back(node);
      if (prerequisites.continuous_state()) ticket_seeds_[leaf->ticket_continuous_].push_back(node);
      if (prerequisites.discrete_state()) ticket_seeds_[leaf->ticket_discrete_].push_back(node);
      if (prerequisites.parameters()) ticket_seeds_[leaf->ticket_parameters_].push_back(node);
      if (prerequisites.abstract_state()) ticket_seeds_[leaf->ticket_abstract_state_].push_back(node);
    }
    for (int p = 0; p < system.num_input_ports(); ++p) {
      const InputSource& source = leaf->input_sources_[p];
      const std::vector<int> dependents = NodesDependingOnInput(leaf, p);
      if (source.upstream != nullptr) {
        auto& out_edges = edges_[NodeOfOutput(source.upstream, source.upstream_output)];
        out_edges.insert(out_edges.end(), dependents.begin(), dependents.end());
      } else {
        auto& seeds = ticket_seeds_[source.fixed_owner->ticket_fixed_inputs_[source.fixed_port]];
        seeds.insert(seeds.end(), dependents.begin(), dependents.end());
      }
    }
  }
  // A diagram's state and parameter tickets (the context's kTicketsPerContext consecutive tickets)
  // cover all of its leaves.
  for (auto it = contexts_.rbegin(); it != contexts_.rend(); ++it) {
    Context* context = *it;
    for (const auto& child : context->children_) {
      for (int k = 0; k < kTicketsPerContext; ++k) {
        const auto& from = ticket_seeds_[child->ticket_continuous_ + k];
        auto& to = ticket_seeds_[context->ticket_continuous_ + k];
        to.insert(to.end(), from.begin(), from.end());
      }
    }
  }
}

void ContextTreeBuilder::DependencyGraph::FinishTickets() {
  root_->tickets_.resize(ticket_seeds_.size());
  std::vector<int> visited(node_entry_.size(), -1);
  std::vector<int> stack;
  for (std::size_t t = 0; t < ticket_seeds_.size(); ++t) {
    Ticket& ticket = root_->tickets_[t];
    stack = ticket_seeds_[t];
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      if (visited[node] == static_cast<int>(t)) continue;
      visited[node] = static_cast<int>(t);
      if (node_entry_[node] != nullptr) {
        ticket.dependents.push_back(node_entry_[node]);
      } else {
        ticket.reaches_derivatives = true;
      }
      stack.insert(stack.end(), edges_[node].begin(), edges_[node].end());
    }
  }
}

void ContextTreeBuilder::ResetLeaf(Context* leaf) {
  const LeafSystem& system = *leaf->leaf_;
  leaf->get_mutable_continuous_state() = system.default_continuous_state();
  for (int g = 0; g < system.num_discrete_state_groups(); ++g) {
    leaf->get_mutable_discrete_state(g) = system.default_discrete_state(g);
  }
  for (int i = 0; i < system.num_numeric_parameters(); ++i) {
    leaf->get_mutable_numeric_parameter(i) = system.default_numeric_parameter(i);
  }
  for (int i = 0; i < system.num_abstract_parameters(); ++i) {
    leaf->abstract_parameters_[i] = system.abstract_parameter_model(i).Clone();
  }
  if (system.num_abstract_parameters() > 0) leaf->InvalidateTicket(leaf->ticket_parameters_, true);
  for (int i = 0; i < system.num_abstract_states(); ++i) {
    leaf->abstract_states_[i] = system.abstract_state_model(i).Clone();
  }
  if (system.num_abstract_states() > 0) leaf->InvalidateTicket(leaf->ticket_abstract_state_, true);
  for (int i = 0; i < system.num_scratch(); ++i) leaf->scratch_[i] = system.scratch_model(i).Clone();
}

void ContextTreeBuilder::ResetToDefaults(Context* context) {
  if (context->leaf_ != nullptr) {
    ResetLeaf(context);
    return;
  }
  for (auto& child : context->children_) ResetToDefaults(child.get());
}

std::unique_ptr<Context> ContextTreeBuilder::Build(const System& system) {
  std::unique_ptr<Context> root(new Context(&system));
  DependencyGraph(root.get()).Build();
  ResetToDefaults(root.get());
  root->SetRandomSeed(0);
  return root;
}

}  // namespace rcdpr::systems::internal
