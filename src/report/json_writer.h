// A minimal pretty-printing JSON writer: enough for summary.json, no deps.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace dynav::report {

// Call Key() before every value inside an object. Strings are UTF-8: a byte
// that is not becomes U+FFFD, so the document always parses. Numbers use %.10g;
// non-finite numbers, which JSON cannot hold, become null.
class JsonWriter {
 public:
  void BeginObject();
  void EndObject();
  void BeginArray();
  void EndArray();
  void Key(const std::string& name);
  void String(const std::string& value);
  void Number(double value);
  void Integer(std::int64_t value);
  void Bool(bool value);
  void Null();

  // Key and value in one call. An empty optional is written as null.
  void Field(const std::string& key, const std::string& value) { Key(key), String(value); }
  void Field(const std::string& key, const char* value) { Key(key), String(value); }
  void Field(const std::string& key, double value) { Key(key), Number(value); }
  void Field(const std::string& key, bool value) { Key(key), Bool(value); }
  template <typename Int,
            std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>, int> = 0>
  void Field(const std::string& key, Int value) {
    Key(key), Integer(static_cast<std::int64_t>(value));
  }
  template <typename T>
  void Field(const std::string& key, const std::optional<T>& value) {
    if (value) return Field(key, *value);
    Key(key), Null();
  }

  // The document, ending in a newline.
  std::string Finish() const { return out_ + "\n"; }

 private:
  void BeforeValue();
  void Open(char bracket);
  void Close(char bracket);
  void Indent();

  std::string out_;
  std::vector<int> counts_;  // values written so far in each open container
  bool after_key_ = false;
};

// value where it is defined, else an empty optional (written as null):
// json.Field("regret", WhenDefined(p.has_oracle, p.regret)).
template <typename T>
std::optional<T> WhenDefined(bool defined, T value) {
  return defined ? std::optional<T>(value) : std::nullopt;
}

}  // namespace dynav::report
