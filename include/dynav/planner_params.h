// A planner type's own parameters: one typed struct per type that describes
// its keys once, in Visit. Reading a world file, checking a world built in
// code and writing world.yaml all walk that one description, so a type's
// defaults, bounds and spelling live in one place (its planner's file).
//
//   struct GainParams final : dynav::PlannerParamsOf<GainParams> {
//     double gain = 2.0;
//     void Visit(dynav::ParamVisitor& v) override { v.Number("gain", &gain, 0, 10); }
//   };
#pragma once

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <vector>

namespace dynav {

// What walks a parameter struct: the world loader (reads the keys a file
// gives), ValidateWorld (checks every value), the world writer (writes every
// value) and the key lists. Each call names one key, its value and its bounds.
class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  // A real number in [min, max], or (min, max] when min_open.
  virtual void Number(const char* key, double* value, double min,
                      double max = std::numeric_limits<double>::infinity(), bool min_open = false) = 0;
  // An integer in [min, max] (a world file gives plain digits).
  virtual void Integer(const char* key, int* value, int min, int max) = 0;
  // One of words; *index is the chosen word's position in words.
  virtual void Word(const char* key, int* index, const std::vector<std::string>& words) = 0;

  // An enum whose values count 0, 1, ... in the order of words.
  template <typename Enum>
  void Choice(const char* key, Enum* value, const std::vector<std::string>& words) {
    int index = static_cast<int>(*value);
    Word(key, &index, words);
    *value = static_cast<Enum>(index);
  }
};

// The base of every type's parameter struct (derive from PlannerParamsOf).
class PlannerParams {
 public:
  virtual ~PlannerParams() = default;
  virtual std::unique_ptr<PlannerParams> Clone() const = 0;
  // Visits every key, in the order world.yaml writes them. Readers change
  // the values; every other visitor leaves them as they are.
  virtual void Visit(ParamVisitor& visitor) = 0;
};

template <typename Derived>
class PlannerParamsOf : public PlannerParams {
 public:
  std::unique_ptr<PlannerParams> Clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
};

// A type with no keys of its own.
struct NoParams final : PlannerParamsOf<NoParams> {
  void Visit(ParamVisitor&) override {}
};

// A PlannerDef's parameters: a copyable value holding one type's struct, or
// nothing, which stands for that type's defaults.
class AnyPlannerParams {
 public:
  AnyPlannerParams() = default;
  AnyPlannerParams(const AnyPlannerParams& other) : value_(other.value_ ? other.value_->Clone() : nullptr) {}
  AnyPlannerParams(AnyPlannerParams&&) noexcept = default;
  AnyPlannerParams& operator=(const AnyPlannerParams& other) {
    if (this != &other) value_ = other.value_ ? other.value_->Clone() : nullptr;
    return *this;
  }
  AnyPlannerParams& operator=(AnyPlannerParams&&) noexcept = default;
  explicit AnyPlannerParams(std::unique_ptr<PlannerParams> value) : value_(std::move(value)) {}

  bool empty() const { return value_ == nullptr; }
  const PlannerParams* get() const { return value_.get(); }
  PlannerParams* get() { return value_.get(); }

  // The parameters as T: the defaults while empty. Throws std::logic_error
  // when they are another type's (a PlannerDef whose type and parameters
  // disagree; ValidateWorld reports it first).
  template <typename T>
  const T& As() const {
    if (!value_) {
      static const T defaults;
      return defaults;
    }
    return Cast<T>(get());
  }
  // The parameters as T to change, made from T's defaults while empty.
  template <typename T>
  T& Mutable() {
    if (!value_) value_ = std::make_unique<T>();
    return Cast<T>(get());
  }

 private:
  template <typename T, typename Params>  // Params: PlannerParams, const or not
  static auto& Cast(Params* p) {
    auto* typed = dynamic_cast<std::conditional_t<std::is_const_v<Params>, const T, T>*>(p);
    if (typed == nullptr)
      throw std::logic_error(std::string("a planner's parameters are ") + typeid(*p).name() + ", not " +
                             typeid(T).name());
    return *typed;
  }

  std::unique_ptr<PlannerParams> value_;
};

}  // namespace dynav
