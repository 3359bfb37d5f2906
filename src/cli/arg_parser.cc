#include "cli/arg_parser.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "dynav/input_error.h"

namespace dynav::cli {

ArgParser::ArgParser(std::string usage, std::string description)
    : usage_(std::move(usage)), description_(std::move(description)) {}

void ArgParser::AddFlag(const std::string& name, bool* out, const std::string& help) {
  options_.push_back({name, "", help, [out](const std::string&) { *out = true; }});
}

void ArgParser::AddString(const std::string& name, std::string* out, const std::string& metavar,
                          const std::string& help) {
  options_.push_back({name, metavar, help, [out](const std::string& v) { *out = v; }});
}

void ArgParser::AddInt(const std::string& name, long long* out, const std::string& metavar,
                       const std::string& help, long long min_value, long long max_value) {
  options_.push_back({name, metavar, help, [=](const std::string& v) {
                        errno = 0;
                        char* end = nullptr;
                        const long long parsed = std::strtoll(v.c_str(), &end, 10);
                        if (v.empty() || *end != '\0' || errno == ERANGE || parsed < min_value ||
                            parsed > max_value) {
                          throw InputError("dynav", "--" + name + " expects an integer in [" +
                                                        std::to_string(min_value) + ", " +
                                                        std::to_string(max_value) + "], got '" +
                                                        v + "'");
                        }
                        *out = parsed;
                      }});
}

const ArgParser::Option* ArgParser::Find(const std::string& name) const {
  for (const Option& o : options_)
    if (o.name == name) return &o;
  return nullptr;
}

bool ArgParser::Parse(const Args& args, std::vector<std::string>* positionals) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      PrintHelp();
      return false;
    }
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
      positionals->push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::string value;
    bool has_value = false;
    if (const size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
      has_value = true;
    }
    const Option* option = Find(name);
    if (option == nullptr)
      throw InputError("dynav", "unknown option '--" + name + "' (see dynav " +
                                    usage_.substr(0, usage_.find(' ')) + " --help)");
    if (option->metavar.empty()) {
      if (has_value) throw InputError("dynav", "option '--" + name + "' takes no value");
    } else if (!has_value) {
      if (i + 1 >= args.size())
        throw InputError("dynav", "option '--" + name + "' needs a value " + option->metavar);
      value = args[++i];
    }
    option->set(value);
  }
  return true;
}

void ArgParser::PrintHelp() const {
  std::printf("usage: dynav %s\n\n%s\n", usage_.c_str(), description_.c_str());
  if (options_.empty()) return;
  std::printf("\noptions:\n");
  for (const Option& o : options_) {
    std::string left = "--" + o.name + (o.metavar.empty() ? "" : " " + o.metavar);
    std::printf("  %-22s %s\n", left.c_str(), o.help.c_str());
  }
  std::printf("  %-22s %s\n", "--help", "show this help");
}

}  // namespace dynav::cli
