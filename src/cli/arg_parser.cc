#include "cli/arg_parser.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <CLI/CLI.hpp>

#include "dynav/input_error.h"

namespace dynav::cli {
namespace {

// dynav's help layout: the synopsis first, then what the command does, then
// its arguments and options with their defaults.
class HelpFormatter : public CLI::Formatter {
 public:
  explicit HelpFormatter(std::string usage) : usage_(std::move(usage)) {
    column_width(30);
    label("Positionals", "arguments");
  }

  std::string make_usage(const CLI::App*, std::string) const override {
    return "usage: dynav " + usage_ + "\n";
  }

  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override {
    return make_usage(app, name) + "\n" + make_description(app) + make_positionals(app) +
           make_groups(app, mode);
  }

 private:
  std::string usage_;
};

// "jobs" is taken as "--jobs": to CLI11 a name without a dash would be a
// positional.
std::string OptionNames(const std::string& names) { return names.rfind('-', 0) == 0 ? names : "--" + names; }

// "--jobs" from "-j,--jobs": the name messages use.
std::string LongName(const std::string& names) {
  const size_t at = names.find("--");
  return at == std::string::npos ? names : names.substr(at);
}

std::string WithDefault(const std::string& help, const std::string& value) {
  return help + " (default: " + value + ")";
}

}  // namespace

struct ArgParser::Impl {
  CLI::App app;
  std::string command;  // "run", for "see dynav run --help"
};

ArgParser::ArgParser(std::string usage, std::string description) : impl_(std::make_unique<Impl>()) {
  impl_->command = usage.substr(0, usage.find(' '));
  impl_->app.description(std::move(description));
  impl_->app.formatter(std::make_shared<HelpFormatter>(std::move(usage)));
  impl_->app.option_defaults()->group("options");
  impl_->app.set_help_flag("-h,--help", "show this help");
}

ArgParser::~ArgParser() = default;

void ArgParser::AddFlag(const std::string& names, bool* out, const std::string& help) {
  impl_->app.add_flag(OptionNames(names), *out, help)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void ArgParser::AddString(const std::string& names, std::string* out, const std::string& metavar,
                          const std::string& help) {
  impl_->app.add_option(OptionNames(names), *out, out->empty() ? help : WithDefault(help, *out))
      ->type_name(metavar)
      ->option_text(metavar)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void ArgParser::AddInt(const std::string& names, long long* out, const std::string& metavar,
                       const std::string& help, long long min_value, long long max_value) {
  const std::string name = LongName(OptionNames(names));
  const bool has_default = *out >= min_value && *out <= max_value;
  // Parsed here rather than by CLI11 so that the message names the range.
  auto set = [=](const std::string& v) {
    errno = 0;
    char* end = nullptr;
    const long long parsed = std::strtoll(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || errno == ERANGE || parsed < min_value || parsed > max_value) {
      throw InputError("dynav", name + " expects an integer in [" + std::to_string(min_value) + ", " +
                                    std::to_string(max_value) + "], got '" + v + "'");
    }
    *out = parsed;
  };
  impl_->app
      .add_option_function<std::string>(OptionNames(names), set, has_default ? WithDefault(help, std::to_string(*out)) : help)
      ->type_name(metavar)  // for CLI11's "--runs: 1 required N missing"
      ->option_text(metavar)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void ArgParser::AddRepeatedString(const std::string& names, std::vector<std::string>* out,
                                  const std::string& metavar, const std::string& help) {
  impl_->app.add_option(OptionNames(names), *out, help + " (may be repeated)")
      ->type_name(metavar)
      ->option_text(metavar)
      ->expected(1)
      ->allow_extra_args(false)  // one value per occurrence: a positional after it stays one
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void ArgParser::AddPositionals(const std::string& name, std::vector<std::string>* out,
                               const std::string& help) {
  impl_->app.add_option(name, *out, help)->option_text("...");
}

void ArgParser::AddPositional(const std::string& name, std::string* out, const std::string& help) {
  impl_->app.add_option(name, *out, help)->option_text(" ");
}

bool ArgParser::Given(const std::string& long_name) const {
  const CLI::Option* option = impl_->app.get_option_no_throw(long_name);
  return option != nullptr && option->count() > 0;
}

bool ArgParser::Parse(const Args& args) {
  CLI::App& app = impl_->app;
  const std::string see = " (see dynav " + impl_->command + " --help)";
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    PrintHelp();
    return false;
  } catch (const CLI::ExtrasError&) {
    const std::vector<std::string> extras = app.remaining();
    const std::string first = extras.empty() ? "" : extras.front();
    if (!first.empty() && first[0] == '-' && first != "-")
      throw InputError("dynav", "unknown option '" + first + "'" + see);
    throw InputError("dynav", "unexpected argument '" + first + "'" + see);
  } catch (const CLI::ParseError& e) {
    throw InputError("dynav", e.what() + see);
  }
  // CLI11 keeps the last of a repeated option; a repeat is more likely a
  // mistake (an edited command line) than a wish, so it is an error.
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_positional() || option->count() < 2 ||
        option->get_multi_option_policy() == CLI::MultiOptionPolicy::TakeAll)
      continue;
    throw InputError("dynav", "option " + option->get_name() + " given " + std::to_string(option->count()) +
                                  " times; give it once" + see);
  }
  return true;
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) parts.push_back(item);
  return parts;
}

void ParseShard(const std::string& text, int* index, int* count) {
  int k = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 1 || k > n)
    throw InputError("dynav", "--shard expects K/N with 1 <= K <= N, got '" + text + "'");
  *index = k;
  *count = n;
}

void ArgParser::PrintHelp() const { std::fputs(impl_->app.help().c_str(), stdout); }

}  // namespace dynav::cli
