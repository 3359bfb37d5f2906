// SHA-256 against the known answers of FIPS 180-2 (appendix B) and the
// system's sha256sum.
#include "report/sha256.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "cli_runner.h"

namespace dynav {
namespace {

TEST(Sha256, FipsKnownAnswers) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, FileDigestMatchesSha256sum) {
  const auto dir = testing::FreshTempDir("sha256");
  const auto path = dir / "bytes.bin";
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes += static_cast<char>(i * 7 % 256);  // crosses read-buffer bounds
  { std::ofstream(path, std::ios::binary) << bytes; }
  FILE* pipe = popen(("sha256sum '" + path.string() + "'").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char hex[65] = {};
  ASSERT_EQ(std::fread(hex, 1, 64, pipe), 64u);
  pclose(pipe);
  EXPECT_EQ(Sha256OfFile(path.string()), hex);
  EXPECT_EQ(Sha256Hex(bytes), hex);
  EXPECT_THROW(Sha256OfFile((dir / "missing").string()), std::runtime_error);
}

}  // namespace
}  // namespace dynav
