// Typed, checked access to a parsed YAML tree. Every value knows its dotted
// path ("robot.start") and its place in the file, so any type or range error
// becomes an InputError that points at it.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "dynav/geometry.h"

namespace dynav::yaml {

// A place in the file, 1-based; 0 means unknown.
struct Where {
  int line = 0;
  int column = 0;
};

// yaml-cpp marks are 0-based, with -1 for "no mark".
Where WhereOf(const YAML::Mark& mark);
Where WhereOf(const YAML::Node& node);

// An interval of allowed real values, for checks and for messages.
struct Range {
  double min;
  double max;
  bool min_inclusive = true;
  bool max_inclusive = true;

  static Range Finite();                         // any finite number
  static Range AtLeast(double min);
  static Range Positive();                       // (0, inf)
  static Range Closed(double min, double max);   // [min, max]
  static Range LeftOpen(double min, double max); // (min, max]

  bool Contains(double x) const;
  std::string Describe() const;  // e.g. ">= 0", "in (0, 1]"; "" for Finite()
};

class Mapping;

class Value {
 public:
  // fallback is reported when the node has no mark of its own (an empty
  // value's mark points past its key, so the key's place is used instead).
  Value(YAML::Node node, std::string path, std::string file, Where fallback);

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  Where where() const;

  // Plain decimal digits with an optional sign, in [min, max]: every integer
  // key reads through these, so `2.0`, `1e1`, `0x10` and `"20"` fail alike.
  int AsInt(int min, int max) const;
  long long AsInteger(long long min, long long max) const;
  double AsDouble(const Range& range) const;  // NaN and infinities never pass
  std::string AsString() const;
  Cell AsCell() const;                        // [x, y] of two integers
  Vec2 AsVec2(const Range& each) const;       // [x, y] of two numbers
  std::vector<Value> AsSequence() const;
  Mapping AsMapping() const;

  // One of a fixed set of words, e.g. {{"fixed", kFixed}, {"uniform", kUniform}}.
  template <typename T>
  T AsChoice(std::initializer_list<std::pair<const char*, T>> choices) const {
    const std::string word = AsString();
    std::vector<std::string> names;
    for (const auto& [name, choice] : choices) {
      if (word == name) return choice;
      names.emplace_back(name);
    }
    FailChoice(word, names);
  }

  // The index in words of this word (AsChoice for words known at run time).
  int AsWordIndex(const std::vector<std::string>& words) const;

  // Throws "FILE:LINE:COL: error: PATH: message" at this value.
  [[noreturn]] void Fail(const std::string& message) const;

 private:
  friend class Mapping;
  std::string Describe() const;  // what the value is, for "expected X, got Y"
  const std::string& PlainScalar(const char* expected) const;
  [[noreturn]] void FailChoice(const std::string& word, const std::vector<std::string>& names) const;

  YAML::Node node_;
  std::string path_;
  std::string file_;
  Where fallback_;
};

// A YAML map with its keys in file order (duplicates were rejected when the
// document was parsed).
class Mapping {
 public:
  struct Entry {
    std::string key;
    Where key_where;
    Value value;
  };

  explicit Mapping(const Value& value);  // fails unless value is a map

  const std::string& path() const { return self_.path(); }
  const std::vector<Entry>& entries() const { return entries_; }
  bool Has(const std::string& key) const { return Find(key) != nullptr; }
  std::optional<Value> Get(const std::string& key) const;
  Value Require(const std::string& key) const;  // missing: error at this map

  // Every key must be one of keys; an unknown one is an error at the key,
  // with the nearest allowed key as a suggestion.
  void AllowOnly(const std::vector<std::string>& keys) const;

  [[noreturn]] void FailKey(const std::string& key, const std::string& message) const;
  [[noreturn]] void Fail(const std::string& message) const { self_.Fail(message); }

 private:
  const Entry* Find(const std::string& key) const;

  Value self_;
  std::vector<Entry> entries_;
};

}  // namespace dynav::yaml
