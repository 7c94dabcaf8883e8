// cli/options.h — the command table's types and the one option parser.
//
// Every command declares its options once, as a table of `Option`s built by
// the functions below (name, value kind, help text, where the value is
// stored). That table drives the parsing, the usage line and the `--help`
// text, so they cannot disagree. An option's default is not written here or
// in the command: the command first fills its settings from the library
// (`pam_*_options_init`), and each table entry reads the value it will
// store into as its default, before anything is parsed.
//
// One parsing style for every command: `--name VALUE` or `--name=VALUE`
// (VALUE taken verbatim, so `--faces -5` is a bad value, not an option);
// flags take no value; `--` ends the options; `-h`/`--help` anywhere before
// `--` prints the command's help. Unknown options, missing or bad values,
// two options of one exclusive group, missing or extra arguments and wrong
// file extensions are usage errors (exit 2) that name the culprit.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pamesh::cli {

// What a table entry says about one option. Fields a kind does not use are
// ignored (designated initializers keep the tables readable).
struct OptionSpec {
  const char* name = "";     // "--angle"
  const char* metavar = "";  // what the value is called in the help ("DEG"); "" for flags
  std::string help = {};     // what it does (the help adds the range and the default)
  const char* noun = "";     // numbers: what a value is, for messages ("level count")
  double min = -std::numeric_limits<double>::infinity();  // numbers: allowed range
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;  // reals: is the bound itself excluded?
  const char* unit = "";                    // reals: after the range ("degrees")
  // A value with a meaning of its own (a library sentinel such as 0 for
  // "no face target"): the help names it instead of printing the number.
  const char* special = nullptr;
  double special_value = 0;
  // Options sharing a non-empty group exclude each other ("give A or B,
  // not both"); the usage line shows them as [A | B].
  const char* group = "";
  // Paths: the extensions allowed (lower case, with the dot), and whether
  // the command writes the file (then it is checked before any work).
  std::vector<std::string> extensions = {};
  bool output = false;
};

// One parsed option: the spec plus how to store its values.
struct Option {
  OptionSpec spec;
  int arity = 0;             // values it takes: 0 for a flag
  std::string default_text;  // its value before parsing ("" when it has none)
  std::string range_text;    // the values allowed, for the help ("1..6", "auto or axis")
  // Stores `values` (arity of them); returns "" or what is wrong with them.
  std::function<std::string(std::span<const std::string> values)> store;
};

// Value kinds. Each reads `target` now for its default and, when the option
// is given, parses and range-checks the value and writes it to `target`
// (which must outlive the Option); a bad value leaves `target` unchanged and
// becomes a usage error naming the option, the value and what was expected
// ("--levels: '7' is not a level count 1..6"). O(1) each.

// A flag: giving it sets target = value. Its default is "on" when the
// library's default already equals `value`, otherwise "off".
Option flag(OptionSpec spec, int& target, int value);
Option flag(OptionSpec spec, double& target, double value);
Option flag(OptionSpec spec, bool& target);

// An unsigned 32-bit count in [spec.min, spec.max].
Option count(OptionSpec spec, std::uint32_t& target);
// A finite real in the range of spec (bounds open or closed).
Option real(OptionSpec spec, double& target);
// A file path, with spec.extensions if any.
Option path(OptionSpec spec, std::string& target);

// One word of `choices`; the default is the word whose value target holds.
template <class T>
Option choice(OptionSpec spec, T& target, std::vector<std::pair<std::string, T>> choices);

// Anything else: `arity` values handed to `store`, which returns "" or the
// message; `default_text` as the help should print it ("" for none).
Option custom(OptionSpec spec, int arity,
              std::function<std::string(std::span<const std::string> values)> store,
              std::string default_text = "");

// A positional argument (FILE, OUTPUT, ...).
struct Positional {
  std::string name = {};
  std::vector<std::string> extensions = {};  // allowed, lower case with the dot; empty: any
  bool output = false;                       // written by the command: checked before any work
  bool optional = false;                     // only trailing arguments may be optional
};

// What a command's table row holds: its name, its one-line summary for
// `pamesh --help`, its arguments, the paragraph of its own help and its
// option table.
struct CommandSpec {
  std::string name = {};
  std::string summary = {};
  std::vector<Positional> positionals = {};
  std::string description = {};
  std::vector<Option> options = {};
  // An option that, when given, makes every positional argument an input
  // like the first (a batch: INPUT..., one or more, each checked against
  // the first positional's extensions; none is an output). "" for none.
  std::string batch_option = {};
};

// What the parser hands the command.
struct Arguments {
  std::vector<std::string> positional;
  std::vector<std::string> given;    // option names given, in order (repeats kept)
  std::vector<std::string> outputs;  // files the command will write (positional and options)
  bool has(std::string_view option) const;
};

// A command: a settings object that fills itself from the library's
// defaults when constructed, describes itself as a CommandSpec whose option
// table stores into those settings, and runs.
class Command {
 public:
  virtual ~Command() = default;
  // The table row. Called once per run; the options it returns keep
  // pointers into this object.
  virtual CommandSpec spec() = 0;
  // Checks that need several options or arguments together, after parsing:
  // "" or a usage error (exit 2). Nothing is read or written yet.
  virtual std::string check(const Arguments&) { return ""; }
  // The work, once the arguments are valid and every output is writable.
  virtual int run(const Arguments& args) = 0;
};

// Parses `args` (the words after the command's name) into the options'
// targets and `out`. Returns "" or a usage error message (not yet
// prefixed with the command). Sets `help` when -h/--help was given (then
// nothing else is parsed). Cost O(args * options).
std::string parse_arguments(const CommandSpec& spec, std::span<char* const> args, Arguments& out,
                            bool& help);

// The usage line(s) of a command, wrapped after `indent` columns (e.g.
// "pamesh subdivide FILE OUTPUT [--levels N] [--gltf FILE]"); "[options]"
// replaces the option list when that would take more than two lines.
std::string synopsis(const CommandSpec& spec, std::size_t indent);

// `pamesh COMMAND --help`: usage, description, options with their ranges
// and defaults, exit status.
std::string command_help(const CommandSpec& spec);

// Parses, checks, verifies the outputs are writable and runs `command`:
// the whole life of `pamesh NAME ARGS...`. Returns the exit status.
int run_command(Command& command, std::span<char* const> args);

// "pamesh: NAME: MESSAGE", the usage line and a pointer to --help on
// stderr; returns kExitUsage. For errors the parser cannot see (a value
// the library refuses as out of range, for instance).
int usage_error(const CommandSpec& spec, const std::string& message);

// --- template definition -------------------------------------------------------

template <class T>
Option choice(OptionSpec spec, T& target, std::vector<std::pair<std::string, T>> choices) {
  std::string default_text;
  for (const auto& [word, value] : choices)
    if (value == target) default_text = word;
  std::string words;
  for (std::size_t i = 0; i < choices.size(); ++i)
    words += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
  auto store = [&target, choices, words,
                name = std::string(spec.name)](std::span<const std::string> values) -> std::string {
    for (const auto& [word, value] : choices)
      if (word == values[0]) {
        target = value;
        return "";
      }
    return name + ": '" + values[0] + "' is not " + words;
  };
  return Option{std::move(spec), 1, std::move(default_text), "one of " + words, std::move(store)};
}

}  // namespace pamesh::cli
