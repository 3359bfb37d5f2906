#include "world/yaml_document.h"

#include <cstdio>
#include <sstream>
#include <unordered_map>
#include <vector>

#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "base/text_input.h"
#include "dynav/input_error.h"
#include "world/yaml_message.h"
#include "world/yaml_value.h"

namespace dynav::yaml {
namespace {

// Aliases can make a small file expand to a huge tree; real worlds stay far
// below this.
constexpr long kMaxNodes = 2'000'000;
// yaml-cpp registers an anchor before its node's content, so an alias inside
// it ("a: &x {b: *x}") makes a cycle; walking that would recurse until the
// stack overflows. World files nest four levels deep.
constexpr int kMaxDepth = 64;

// Rejects control bytes and invalid UTF-8 before yaml-cpp sees them: it
// would otherwise read binary garbage as one long scalar.
void CheckText(const std::string& text, const std::string& file) {
  int line = 1;
  int column = 1;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const size_t length = Utf8Length(text, i);
    const bool control = c < 0x20 && c != '\t' && c != '\n' && c != '\r';
    if (length == 0 || control || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      throw InputError(file, line, column,
                       std::string("not a YAML text file: byte ") + hex +
                           " is not printable UTF-8 text");
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
}

// yaml-cpp keeps every pair of a map, so a repeated key is still visible
// here (node["key"] would silently return the first one).
void CheckKeys(const YAML::Node& node, const std::string& file, long* visited, int depth) {
  if (++*visited > kMaxNodes) {
    const Where where = WhereOf(node);  // the alias that went past the limit
    throw InputError(file, where.line, where.column,
                     "the document expands to more than " + std::to_string(kMaxNodes) + " nodes (aliases?)");
  }
  if (depth > kMaxDepth) {
    const Where where = WhereOf(node);
    throw InputError(file, where.line, where.column,
                     "nested more than " + std::to_string(kMaxDepth) +
                         " levels deep (an alias inside its own anchor?)");
  }
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) CheckKeys(item, file, visited, depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::unordered_map<std::string, Where> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const Where where = WhereOf(it->first);
    if (!it->first.IsScalar())
      throw InputError(file, where.line, where.column, "keys must be plain names");
    const auto [first, inserted] = seen.emplace(it->first.Scalar(), where);
    if (!inserted)
      throw InputError(file, where.line, where.column,
                       "duplicate key " + Quote(it->first.Scalar()) + " (first given at line " +
                           std::to_string(first->second.line) + ", column " +
                           std::to_string(first->second.column) + ")");
    CheckKeys(it->second, file, visited, depth + 1);
  }
}

// Where each document's first node is, from the parser's events alone.
class DocumentStarts : public YAML::EventHandler {
 public:
  const std::vector<YAML::Mark>& marks() const { return marks_; }

  void OnDocumentStart(const YAML::Mark&) override { in_new_document_ = true; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Node(mark);
  }
  void OnMapEnd() override {}

 private:
  void Node(const YAML::Mark& mark) {
    if (in_new_document_) marks_.push_back(mark);
    in_new_document_ = false;
  }

  std::vector<YAML::Mark> marks_;
  bool in_new_document_ = false;
};

// Parses the first document and finds whether a second one follows.
// YAML::LoadAll cannot be used: yaml-cpp 0.7 (Debian 12) loops forever, and
// grows without bound, on text such as a lone ',' whose token no rule
// consumes (yaml-cpp issue #1040, fixed upstream after 0.8.0). Such a token
// starts one empty document after another at the same place, so reading
// three documents tells a stray token from a genuine second document.
YAML::Node ParseFirstDocument(const std::string& text, const std::string& file) {
  std::istringstream events_in(text);
  YAML::Parser parser(events_in);
  DocumentStarts starts;
  for (int i = 0; i < 3 && parser.HandleNextDocument(starts); ++i) {
  }
  const std::vector<YAML::Mark>& marks = starts.marks();
  for (size_t i = 1; i < marks.size(); ++i) {
    const size_t pos = static_cast<size_t>(marks[i].pos);
    if (pos == static_cast<size_t>(marks[i - 1].pos) && pos < text.size()) {
      const Where where = WhereOf(marks[i]);
      throw InputError(file, where.line, where.column,
                       "YAML syntax: unexpected " + Quote(text.substr(pos, 1)));
    }
  }
  if (marks.size() >= 2) {
    const Where where = WhereOf(marks[1]);
    throw InputError(file, where.line, where.column,
                     "a world file holds one YAML document, this is the second");
  }
  return YAML::Load(text);
}

}  // namespace

YAML::Node ParseDocument(const std::string& text, const std::string& file) {
  CheckText(text, file);
  YAML::Node document;
  try {
    document = ParseFirstDocument(text, file);
  } catch (const YAML::DeepRecursion& e) {
    const Where where = WhereOf(e.mark);
    throw InputError(file, where.line, where.column, "nesting is too deep");
  } catch (const YAML::Exception& e) {
    const Where where = WhereOf(e.mark);
    throw InputError(file, where.line, where.column, "YAML syntax: " + e.msg);
  }
  long visited = 0;
  CheckKeys(document, file, &visited, 0);
  return document;
}

}  // namespace dynav::yaml
