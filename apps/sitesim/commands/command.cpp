// The command line: main.cpp's command table turned into a CLI11 parser.
// Values are kept as text here; each command checks its own (cli_util.h),
// so that a bad value is reported in the same words whatever the option.
#include "command.h"

#include "sitesim/activities/version.h"

#include <CLI/CLI.hpp>

#include <map>
#include <memory>

namespace sitesim::cli {
namespace {

const char* const kExitCodes =
    "exit codes: 0 success, 1 a check failed, 2 bad input or usage (docs/cli.md)";

// The help's usage line is the command's own synopsis (which shows the
// options that go together), not CLI11's generic `[OPTIONS]`.
class Formatter : public CLI::Formatter {
 public:
  explicit Formatter(std::map<std::string, std::string> usage) : usage_(std::move(usage)) {}
  std::string make_usage(const CLI::App* app, std::string name) const override {
    const auto it = usage_.find(app->get_name());
    return it == usage_.end() ? CLI::Formatter::make_usage(app, std::move(name))
                              : "usage: " + it->second + "\n";
  }
  // `sitesim --help` lists each command by its synopsis, its summary below.
  std::string make_subcommand(const CLI::App* sub) const override {
    const auto it = usage_.find(sub->get_name());
    if (it == usage_.end()) return CLI::Formatter::make_subcommand(sub);
    return "  " + it->second + "\n      " + sub->get_description() + "\n";
  }

 private:
  std::map<std::string, std::string> usage_;
};

// The long name of an option given in CLI11 form (`-o,--output` -> `output`).
std::string long_name(const std::string& names) {
  const auto at = names.rfind("--");
  return at == std::string::npos ? names.substr(names.rfind('-') + 1) : names.substr(at + 2);
}

// Two spellings CLI11 2.1 does not read as we document them (docs/cli.md,
// "Option syntax"): `--name=` (an explicit empty value, which CLI11 would
// replace by the next word) and `--set KEY VALUE` (the two-word form of
// `--set KEY=VALUE`; a key never holds '=', docs/scenario-format.md).
std::vector<std::string> normalized(const std::vector<std::string>& argv) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() > 3 && a.rfind("--", 0) == 0 && a.back() == '=' && a.find('=') == a.size() - 1) {
      out.push_back(a.substr(0, a.size() - 1));
      out.emplace_back();
    } else if (a == "--set" && i + 2 < argv.size() && argv[i + 1].find('=') == std::string::npos &&
               !argv[i + 1].empty() && argv[i + 1][0] != '-') {
      out.push_back(a);
      out.push_back(argv[i + 1] + "=" + argv[i + 2]);
      i += 2;
    } else {
      out.push_back(a);
    }
  }
  return out;
}

// CLI11's message in the words the rest of sitesim uses.
std::string usage_message(const CLI::ParseError& e) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    // "The following argument(s) was/were not expected: A B"
    const auto colon = what.find(": ");
    const std::string extra = colon == std::string::npos ? what : what.substr(colon + 2);
    const std::string first = extra.substr(0, extra.find(' '));
    return (first.rfind('-', 0) == 0 ? "unknown option '" : "unexpected argument '") + first + "'";
  }
  if (const auto at = what.find(" was given a disallowed flag override"); at != std::string::npos)
    return "option --" + what.substr(0, at) + " is a switch and takes no value";
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    const auto colon = what.find(':');
    if (colon != std::string::npos && what.rfind("--", 0) == 0 &&
        what.find("required", colon) != std::string::npos)
      return "option " + what.substr(0, colon) + " needs a value";
  }
  return what;
}

}  // namespace

CommandLine parse_command_line(const std::vector<Command>& commands,
                               const std::vector<std::string>& argv) {
  std::map<std::string, std::string> usage;
  for (const Command& c : commands) usage[c.name] = c.usage;
  usage["sitesim"] = "sitesim COMMAND [ARGS...] | sitesim --version | sitesim --help";
  CLI::App app("sitesim: finds struck-by hazards on construction sites before the work starts.",
               "sitesim");
  auto formatter = std::make_shared<Formatter>(usage);
  formatter->label("Positionals", "Arguments");
  formatter->label("Subcommands", "Commands");
  app.formatter(formatter);
  app.set_version_flag("--version", std::string("sitesim ") + activities::version(),
                       "print the version and exit");
  app.set_help_flag("-h,--help", "print this help and exit");
  app.footer(std::string("sitesim COMMAND --help lists a command's options.\n") + kExitCodes);
  struct Bound {
    const Command* command;
    CLI::App* app;
    struct Bound_option {
      std::string name;
      bool is_switch;
      CLI::Option* option;
    };
    std::vector<Bound_option> options;
    std::vector<std::string> positional;
  };
  std::vector<std::unique_ptr<Bound>> bound;
  for (const Command& c : commands) {
    auto b = std::make_unique<Bound>();
    b->command = &c;
    b->app = app.add_subcommand(c.name, c.summary);
    b->app->set_help_flag("-h,--help", "print this help and exit");
    b->app->footer(kExitCodes);
    if (!c.positional.empty())
      b->app->add_option(c.positional, b->positional, c.positional_help)->type_name("");
    for (const OptionSpec& o : c.options) {
      CLI::Option* opt = nullptr;
      if (o.value.empty()) {
        opt = b->app->add_flag(o.names, o.help)->disable_flag_override();
      } else {
        opt = b->app->add_option(o.names, o.help)
                  ->type_name(o.value)
                  ->expected(1)
                  ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
      }
      if (o.hidden) opt->group("");
      b->options.push_back({long_name(o.names), o.value.empty(), opt});
    }
    bound.push_back(std::move(b));
  }
  CommandLine out;
  std::vector<std::string> args =
      normalized(std::vector<std::string>(argv.begin() + (argv.empty() ? 0 : 1), argv.end()));
  std::vector<std::string> reversed(args.rbegin(),
                                    args.rend());  // CLI11 takes its arguments last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out.action = CommandLine::Action::help;
    out.text = app.help();
    for (const auto& b : bound) {
      if (!b->app->parsed()) continue;
      out.command = b->command;
      out.text = b->app->help();
    }
    return out;
  } catch (const CLI::CallForVersion& e) {
    out.action = CommandLine::Action::version;
    out.text = e.what();
    return out;
  } catch (const CLI::ParseError& e) {
    for (const auto& b : bound)
      if (b->app->parsed()) out.command = b->command;
    if (!out.command && !args.empty() && args[0].rfind('-', 0) != 0) {
      out.text = "unknown command '" + args[0] + "'";
    } else {
      out.text = usage_message(e);
    }
    return out;
  }
  for (const auto& b : bound) {
    if (!b->app->parsed()) continue;
    out.command = b->command;
    for (const auto& p : b->positional) out.args.add_positional(p);
    for (const auto& o : b->options) {
      if (o.is_switch) {
        if (o.option->count() > 0) out.args.add_flag(o.name);
      } else {
        for (const auto& v : o.option->results()) out.args.add_value(o.name, v);
      }
    }
  }
  if (!out.command) {
    out.text = "no command given";
    return out;
  }
  out.action = CommandLine::Action::run;
  return out;
}

}  // namespace sitesim::cli
