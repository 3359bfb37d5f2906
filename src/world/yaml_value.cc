#include "world/yaml_value.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "dynav/input_error.h"
#include "world/yaml_message.h"

namespace dynav::yaml {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string ChildPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// What a plain scalar spells, by YAML's core schema: an integer, a real, a
// NaN or infinity (which dynav never accepts), or something else.
struct Number {
  enum Kind { kInteger, kReal, kNaN, kInfinity, kNotANumber } kind = kNotANumber;
  long long integer = 0;  // valid for kInteger unless overflow
  double real = 0.0;      // valid for kInteger and kReal unless overflow
  bool overflow = false;
};

Number ParseNumber(const std::string& text) {
  Number number;
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // from_chars takes no '+'; YAML does.
  const size_t sign = (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) ? 1 : 0;
  const std::string word = lower.substr(sign);
  if (word == ".nan" || word == "nan") return {Number::kNaN};
  if (word == ".inf" || word == "inf" || word == "infinity") return {Number::kInfinity};
  if (word.empty() || !(std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '.'))
    return number;
  const std::string signed_text = (lower[0] == '-' ? "-" : "") + word;
  const char* begin = signed_text.data();
  const char* end = begin + signed_text.size();
  const bool all_digits = word.find_first_not_of("0123456789") == std::string::npos;
  if (all_digits) {
    const auto [ptr, ec] = std::from_chars(begin, end, number.integer);
    number.kind = Number::kInteger;
    number.overflow = ec == std::errc::result_out_of_range;
    number.real = std::strtod(signed_text.c_str(), nullptr);
    return number;
  }
  const auto [ptr, ec] = std::from_chars(begin, end, number.real, std::chars_format::general);
  if (ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range)) return number;
  number.kind = Number::kReal;
  number.overflow = ec == std::errc::result_out_of_range;
  return number;
}

}  // namespace

Where WhereOf(const YAML::Mark& mark) {
  if (mark.line < 0) return {};
  return {mark.line + 1, mark.column + 1};
}

Where WhereOf(const YAML::Node& node) { return WhereOf(node.Mark()); }

Range Range::Finite() { return {-kInfinity, kInfinity}; }
Range Range::AtLeast(double min) { return {min, kInfinity}; }
Range Range::Positive() { return {0.0, kInfinity, false, true}; }
Range Range::Closed(double min, double max) { return {min, max}; }
Range Range::LeftOpen(double min, double max) { return {min, max, false, true}; }

bool Range::Contains(double x) const {
  const bool above = min_inclusive ? x >= min : x > min;
  const bool below = max_inclusive ? x <= max : x < max;
  return above && below;
}

std::string Range::Describe() const {
  if (min == -kInfinity && max == kInfinity) return "";
  if (max == kInfinity) return (min_inclusive ? ">= " : "> ") + FormatNumber(min);
  return std::string("in ") + (min_inclusive ? "[" : "(") + FormatNumber(min) + ", " +
         FormatNumber(max) + (max_inclusive ? "]" : ")");
}

Value::Value(YAML::Node node, std::string path, std::string file, Where fallback)
    : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)), fallback_(fallback) {}

Where Value::where() const {
  const Where own = WhereOf(node_);
  return (node_.IsNull() || own.line == 0) ? fallback_ : own;
}

void Value::Fail(const std::string& message) const {
  const Where at = where();
  throw InputError(file_, at.line, at.column, path_.empty() ? message : path_ + ": " + message);
}

std::string Value::Describe() const {
  if (node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a sequence";
  return (node_.Tag() == "!" ? "the quoted string " : "") + Quote(node_.Scalar());
}

// Numbers must be plain scalars: "1" in quotes is a string in YAML.
const std::string& Value::PlainScalar(const char* expected) const {
  if (!node_.IsScalar() || node_.Tag() == "!")
    Fail(std::string("expected ") + expected + ", got " + Describe());
  return node_.Scalar();
}

int Value::AsInt(int min, int max) const { return static_cast<int>(AsInteger(min, max)); }

long long Value::AsInteger(long long min, long long max) const {
  const std::string& text = PlainScalar("an integer");
  const Number number = ParseNumber(text);
  if (number.kind != Number::kInteger) Fail("expected an integer, got " + Describe());
  if (number.overflow || number.integer < min || number.integer > max)
    Fail("must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
         "], got " + Quote(text));
  return number.integer;
}

double Value::AsDouble(const Range& range) const {
  const Number number = ParseNumber(PlainScalar("a number"));
  const std::string expected = range.Describe().empty() ? "a finite number"
                                                        : "a finite number " + range.Describe();
  switch (number.kind) {
    case Number::kNaN:
      Fail("NaN is not allowed (expected " + expected + ")");
    case Number::kInfinity:
      Fail("infinity is not allowed (expected " + expected + ")");
    case Number::kNotANumber:
      Fail("expected a number, got " + Describe());
    case Number::kInteger:
    case Number::kReal:
      break;
  }
  if (number.overflow || !std::isfinite(number.real))
    Fail("number is out of the range of a double, got " + Quote(node_.Scalar()));
  if (!range.Contains(number.real))
    Fail("must be " + range.Describe() + ", got " + node_.Scalar());
  return number.real;
}

std::string Value::AsString() const {
  if (!node_.IsScalar()) Fail("expected a string, got " + Describe());
  return node_.Scalar();
}

std::vector<Value> Value::AsSequence() const {
  if (!node_.IsSequence()) Fail("expected a sequence, got " + Describe());
  std::vector<Value> items;
  for (size_t i = 0; i < node_.size(); ++i)
    items.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", file_, where());
  return items;
}

Cell Value::AsCell() const {
  const std::vector<Value> items = AsSequence();
  if (items.size() != 2) Fail("expected [x, y] (two integers), got " + std::to_string(items.size()) + " values");
  const int limit = std::numeric_limits<int>::max();
  return Cell{items[0].AsInt(-limit, limit), items[1].AsInt(-limit, limit)};
}

Vec2 Value::AsVec2(const Range& each) const {
  const std::vector<Value> items = AsSequence();
  if (items.size() != 2) Fail("expected [x, y] (two numbers), got " + std::to_string(items.size()) + " values");
  return Vec2(items[0].AsDouble(each), items[1].AsDouble(each));
}

Mapping Value::AsMapping() const { return Mapping(*this); }

int Value::AsWordIndex(const std::vector<std::string>& words) const {
  const std::string word = AsString();
  for (size_t i = 0; i < words.size(); ++i)
    if (word == words[i]) return static_cast<int>(i);
  FailChoice(word, words);
}

void Value::FailChoice(const std::string& word, const std::vector<std::string>& names) const {
  const std::string suggestion = Suggest(word, names);
  Fail("unknown value " + Quote(word) +
       (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?") +
       " (expected one of: " + JoinNames(names) + ")");
}

Mapping::Mapping(const Value& value) : self_(value) {
  if (!value.node_.IsMap()) value.Fail("expected a map of keys, got " + value.Describe());
  for (auto it = value.node_.begin(); it != value.node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    const Where key_where = WhereOf(it->first);
    entries_.push_back({key, key_where, Value(it->second, ChildPath(value.path(), key),
                                              value.file(), key_where)});
  }
}

const Mapping::Entry* Mapping::Find(const std::string& key) const {
  for (const Entry& entry : entries_)
    if (entry.key == key) return &entry;
  return nullptr;
}

std::optional<Value> Mapping::Get(const std::string& key) const {
  const Entry* entry = Find(key);
  if (entry == nullptr) return std::nullopt;
  return entry->value;
}

Value Mapping::Require(const std::string& key) const {
  const Entry* entry = Find(key);
  if (entry == nullptr) Fail("missing required key '" + key + "'");
  return entry->value;
}

void Mapping::AllowOnly(const std::vector<std::string>& keys) const {
  for (const Entry& entry : entries_) {
    bool known = false;
    for (const std::string& key : keys) known = known || key == entry.key;
    if (known) continue;
    const std::string where = path().empty() ? "at the top level" : "in " + path();
    const std::string suggestion = Suggest(entry.key, keys);
    FailKey(entry.key, "unknown key " + Quote(entry.key) + " " + where +
                           (suggestion.empty() ? "; expected one of: " + JoinNames(keys)
                                               : "; did you mean '" + suggestion + "'?"));
  }
}

void Mapping::FailKey(const std::string& key, const std::string& message) const {
  const Entry* entry = Find(key);
  const Where at = entry != nullptr ? entry->key_where : self_.where();
  throw InputError(self_.file(), at.line, at.column, message);
}

}  // namespace dynav::yaml
