// Turning the text of a YAML file into one node tree, with the checks that
// yaml-cpp leaves out: binary bytes, several documents, duplicate keys.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace dynav::yaml {

// Parses text as at most one YAML document. Returns a null node for a file
// with no content. Throws InputError (naming file) for bytes that are not
// UTF-8 text, syntax errors, more than one document, non-scalar keys and
// duplicate keys.
YAML::Node ParseDocument(const std::string& text, const std::string& file);

}  // namespace dynav::yaml
