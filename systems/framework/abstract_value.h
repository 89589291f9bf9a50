#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>

#include "systems/framework/type_name.h"

namespace rcdpr::systems {

// A type-erased, clonable value: what abstract ports carry and what abstract parameters, abstract
// state and scratch hold. A LeafSystem declares each with a model value; every Context holds its
// own copy.
class AbstractValue {
 public:
  virtual ~AbstractValue() = default;
  virtual std::unique_ptr<AbstractValue> Clone() const = 0;
  // The type of the held value, and its readable name for messages.
  virtual const std::type_info& type() const = 0;
  std::string TypeName() const { return ReadableTypeName(type()); }
  // True when `other` holds an equal value of the same type; always false for a type without
  // operator== (such a value counts as changed whenever it is written).
  virtual bool Equals(const AbstractValue& other) const = 0;
  // Copies the value of `other` (of the same type) into this one, reusing this one's storage.
  virtual void SetFrom(const AbstractValue& other) = 0;

  // The held value; throws std::logic_error naming both types when it is not a T.
  template <class T>
  const T& get_value() const;
  template <class T>
  T& get_mutable_value();

 protected:
  [[noreturn]] void ThrowWrongType(const char* caller, const std::type_info& asked) const {
    throw std::logic_error(std::string(caller) + ": the value is a " + TypeName() + ", not a " +
                           ReadableTypeName(asked));
  }
};

namespace internal {

template <class T, class = void>
struct HasEquality : std::false_type {};
template <class T>
struct HasEquality<T, std::void_t<decltype(std::declval<const T&>() == std::declval<const T&>())>> : std::true_type {};

}  // namespace internal

// The concrete holder of a T. T must be copy-constructible; a value that abstract updates, ports
// or fixed inputs overwrite must also be copy-assignable (scratch need not be).
template <class T>
class Value final : public AbstractValue {
 public:
  explicit Value(T value) : value_(std::move(value)) {}
  std::unique_ptr<AbstractValue> Clone() const override { return std::make_unique<Value<T>>(value_); }
  const std::type_info& type() const override { return typeid(T); }
  bool Equals(const AbstractValue& other) const override {
    if constexpr (internal::HasEquality<T>::value) {
      return other.type() == typeid(T) && static_cast<bool>(static_cast<const Value<T>&>(other).value_ == value_);
    } else {
      return false;
    }
  }
  void SetFrom(const AbstractValue& other) override {
    if constexpr (std::is_copy_assignable_v<T>) {
      value_ = other.get_value<T>();
    } else {
      throw std::logic_error("AbstractValue::SetFrom: " + TypeName() +
                             " is not copy-assignable, so it cannot be an abstract state, port or parameter value");
    }
  }
  const T& get() const { return value_; }
  T& get_mutable() { return value_; }

 private:
  T value_;
};

template <class T>
const T& AbstractValue::get_value() const {
  if (type() != typeid(T)) ThrowWrongType("AbstractValue::get_value", typeid(T));
  return static_cast<const Value<T>*>(this)->get();
}

template <class T>
T& AbstractValue::get_mutable_value() {
  if (type() != typeid(T)) ThrowWrongType("AbstractValue::get_mutable_value", typeid(T));
  return static_cast<Value<T>*>(this)->get_mutable();
}

}  // namespace rcdpr::systems
