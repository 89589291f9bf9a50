#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <utility>

namespace rcdpr::systems {

// A type-erased, clonable value. LeafSystems declare abstract state with a model value; each
// Context holds its own clone (logs, random engines, solver workspaces live there, never in the
// const System).
class AbstractValue {
 public:
  virtual ~AbstractValue() = default;
  virtual std::unique_ptr<AbstractValue> Clone() const = 0;

  template <class T>
  const T& get_value() const;
  template <class T>
  T& get_mutable_value();
};

// The concrete holder of a T (T must be copy-constructible).
template <class T>
class Value final : public AbstractValue {
 public:
  explicit Value(T value) : value_(std::move(value)) {}
  std::unique_ptr<AbstractValue> Clone() const override { return std::make_unique<Value<T>>(value_); }
  const T& get() const { return value_; }
  T& get_mutable() { return value_; }

 private:
  T value_;
};

template <class T>
const T& AbstractValue::get_value() const {
  const auto* holder = dynamic_cast<const Value<T>*>(this);
  if (holder == nullptr) {
    throw std::logic_error(std::string("AbstractValue::get_value: the stored value is not a ") +
                           typeid(T).name());
  }
  return holder->get();
}

template <class T>
T& AbstractValue::get_mutable_value() {
  auto* holder = dynamic_cast<Value<T>*>(this);
  if (holder == nullptr) {
    throw std::logic_error(std::string("AbstractValue::get_mutable_value: the stored value is not a ") +
                           typeid(T).name());
  }
  return holder->get_mutable();
}

}  // namespace rcdpr::systems
