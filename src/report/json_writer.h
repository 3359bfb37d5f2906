// A minimal pretty-printing JSON writer: enough for summary.json, no deps.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dynav::report {

// Call Key() before every value inside an object. Numbers use %.10g;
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

}  // namespace dynav::report
