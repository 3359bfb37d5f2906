// SHA-256 digests for manifests (docs/PROVENANCE.md), by OpenSSL.
#pragma once

#include <string>
#include <string_view>

namespace dynav {

// The digest of bytes as 64 lowercase hex digits.
std::string Sha256Hex(std::string_view bytes);

// The digest of a file's bytes; throws std::runtime_error naming the file
// when it cannot be read.
std::string Sha256OfFile(const std::string& path);

}  // namespace dynav
