// JsonWriter: every document it writes parses, whatever bytes its strings hold.
#include "report/json_writer.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace dynav::report {
namespace {

// Issue 26: a non-UTF-8 byte in --out went into manifest.json as is, and
// neither dynav nor any JSON reader could read the manifest again.
TEST(JsonWriter, BytesThatAreNotUtf8BecomeReplacementCharacters) {
  JsonWriter json;
  json.BeginArray();
  for (const char* s : {"out\xff", "\xc3\xa9t\xc3\xa9", "\xe2\x82", "\xed\xa0\x80", "\xc0\xaf", "tab\there"})
    json.String(s);
  json.EndArray();
  const nlohmann::json doc = nlohmann::json::parse(json.Finish());
  EXPECT_EQ(doc[0], "out\xef\xbf\xbd");
  EXPECT_EQ(doc[1], "\xc3\xa9t\xc3\xa9");  // valid UTF-8 passes through
  EXPECT_EQ(doc[2], "\xef\xbf\xbd\xef\xbf\xbd");  // a cut sequence: one per byte
  EXPECT_EQ(doc[3], "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");  // a surrogate is not UTF-8
  EXPECT_EQ(doc[4], "\xef\xbf\xbd\xef\xbf\xbd");  // nor an overlong '/'
  EXPECT_EQ(doc[5], "tab\there");
}

}  // namespace
}  // namespace dynav::report
