// cli/options.cpp — the option parser, the usage line and the help text,
// all generated from a command's table (see options.h).
#include "options.h"

#include "common.h"
#include "files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace pamesh::cli {

namespace {

constexpr std::size_t kWidth = 79;       // help and usage lines stay within this many columns
constexpr std::size_t kHelpColumn = 24;  // where an option's description starts

// "A, B or C" (`last` is "or" or "and").
std::string join_words(const std::vector<std::string>& words, const char* last) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i)
    s += (i == 0 ? "" : i + 1 == words.size() ? std::string(" ") + last + " " : ", ") + words[i];
  return s;
}

std::string with_article(const std::string& phrase) {
  const bool vowel =
      !phrase.empty() && std::string_view("aeiou").find(phrase[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + phrase;
}

// Counts: an upper bound at (or next to) UINT32_MAX means "no upper bound"
// (UINT32_MAX itself may be a sentinel such as PAM_RIG_ROOT_CENTRE).
bool unbounded_count(const OptionSpec& s) {
  return s.max >= double(UINT32_MAX) - 1;
}
double count_min(const OptionSpec& s) {
  return s.min > 0 ? s.min : 0;
}

// The error phrase for a bad count: "a level count 1..6", "a positive face
// count", "a level count of at least 2".
std::string count_phrase(const OptionSpec& s) {
  const double lo = count_min(s);
  std::string p;
  if (!unbounded_count(s))
    p = std::string(s.noun) + " " + format_number(lo) + ".." + format_number(s.max);
  else if (lo == 0)
    p = s.noun;
  else if (lo == 1)
    p = std::string("positive ") + s.noun;
  else
    p = std::string(s.noun) + " of at least " + format_number(lo);
  return with_article(p);
}

std::string count_range(const OptionSpec& s) {
  const double lo = count_min(s);
  if (!unbounded_count(s)) return format_number(lo) + ".." + format_number(s.max);
  return lo == 0 ? "" : "at least " + format_number(lo);
}

// The interval of a real option: "(0, 1]", "(0, 180] degrees", "> 0".
std::string real_range(const OptionSpec& s) {
  const bool lo = std::isfinite(s.min), hi = std::isfinite(s.max);
  std::string r;
  if (lo && hi)
    r = std::string(s.min_open ? "(" : "[") + format_number(s.min) + ", " + format_number(s.max) +
        (s.max_open ? ")" : "]");
  else if (lo)
    r = (s.min_open ? "> " : ">= ") + format_number(s.min);
  else if (hi)
    r = (s.max_open ? "< " : "<= ") + format_number(s.max);
  if (!r.empty() && *s.unit) r += std::string(" ") + s.unit;
  return r;
}

std::string real_phrase(const OptionSpec& s) {
  if (std::isfinite(s.min) && !std::isfinite(s.max) && s.min == 0 && s.min_open)
    return with_article(std::string("positive ") + s.noun);
  const std::string r = real_range(s);
  if (r.empty()) return with_article(s.noun);
  const bool interval = std::isfinite(s.min) && std::isfinite(s.max);
  return with_article(std::string(s.noun) + (interval ? " in " : " ") + r);
}

std::string default_of(const OptionSpec& s, double value) {
  if (s.special && value == s.special_value) return s.special;
  return format_number(value);
}

// Words of `text` laid out in lines of at most kWidth columns, the first
// starting after `first` columns already used, later ones indented by
// `indent`. A word longer than a line gets a line of its own.
std::string wrap(const std::string& text, std::size_t first, std::size_t indent) {
  std::string out;
  std::size_t column = first;
  bool line_start = true;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ' ') {
      ++i;
      continue;
    }
    if (text[i] == '\n') {  // an explicit break (paragraphs)
      out += '\n';
      out += std::string(indent, ' ');
      column = indent;
      line_start = true;
      ++i;
      continue;
    }
    std::size_t end = text.find_first_of(" \n", i);
    if (end == std::string::npos) end = text.size();
    const std::size_t len = end - i;
    if (!line_start && column + 1 + len > kWidth) {
      out += '\n';
      out += std::string(indent, ' ');
      column = indent;
      line_start = true;
    }
    if (!line_start) {
      out += ' ';
      ++column;
    }
    out.append(text, i, len);
    column += len;
    line_start = false;
    i = end;
  }
  return out;
}

const Option* find_option(const CommandSpec& spec, std::string_view name) {
  for (const Option& o : spec.options)
    if (name == o.spec.name) return &o;
  return nullptr;
}

// "[--levels N]", "[--limit]".
std::string option_token(const Option& o) {
  std::string t = std::string("[") + o.spec.name;
  if (o.arity > 0) t += std::string(" ") + o.spec.metavar;
  return t + "]";
}

}  // namespace

// --- value kinds ---------------------------------------------------------------

Option flag(OptionSpec spec, int& target, int value) {
  std::string default_text = target == value ? "on" : "off";
  auto store = [&target, value](std::span<const std::string>) -> std::string {
    target = value;
    return "";
  };
  return Option{std::move(spec), 0, std::move(default_text), "", std::move(store)};
}

Option flag(OptionSpec spec, double& target, double value) {
  std::string default_text = target == value ? "on" : "off";
  auto store = [&target, value](std::span<const std::string>) -> std::string {
    target = value;
    return "";
  };
  return Option{std::move(spec), 0, std::move(default_text), "", std::move(store)};
}

Option flag(OptionSpec spec, bool& target) {
  std::string default_text = target ? "on" : "off";
  auto store = [&target](std::span<const std::string>) -> std::string {
    target = true;
    return "";
  };
  return Option{std::move(spec), 0, std::move(default_text), "", std::move(store)};
}

Option count(OptionSpec spec, std::uint32_t& target) {
  std::string default_text = default_of(spec, double(target));
  std::string range = count_range(spec);
  auto store = [&target, spec](std::span<const std::string> values) -> std::string {
    std::uint32_t n = 0;
    if (!parse_u32(values[0], n) || double(n) < spec.min || double(n) > spec.max)
      return std::string(spec.name) + ": '" + values[0] + "' is not " + count_phrase(spec);
    target = n;
    return "";
  };
  return Option{std::move(spec), 1, std::move(default_text), std::move(range), std::move(store)};
}

Option real(OptionSpec spec, double& target) {
  std::string default_text = default_of(spec, target);
  std::string range = real_range(spec);
  auto store = [&target, spec](std::span<const std::string> values) -> std::string {
    double x = 0;
    const bool ok = parse_finite(values[0], x) && (spec.min_open ? x > spec.min : x >= spec.min) &&
                    (spec.max_open ? x < spec.max : x <= spec.max);
    if (!ok) return std::string(spec.name) + ": '" + values[0] + "' is not " + real_phrase(spec);
    target = x;
    return "";
  };
  return Option{std::move(spec), 1, std::move(default_text), std::move(range), std::move(store)};
}

Option path(OptionSpec spec, std::string& target) {
  std::string default_text = target;
  auto store = [&target, spec](std::span<const std::string> values) -> std::string {
    const std::string& file = values[0];
    if (file.empty()) return std::string(spec.name) + ": the file name is empty";
    if (!spec.extensions.empty()) {
      const std::string ext = lower_extension(file);
      bool known = false;
      for (const std::string& e : spec.extensions) known = known || e == ext;
      if (!known)
        return std::string(spec.name) + ": the file must end in " +
               join_words(spec.extensions, "or") + ", not '" + file + "'";
    }
    target = file;
    return "";
  };
  return Option{std::move(spec), 1, std::move(default_text), "", std::move(store)};
}

Option custom(OptionSpec spec, int arity,
              std::function<std::string(std::span<const std::string> values)> store,
              std::string default_text) {
  return Option{std::move(spec), arity, std::move(default_text), "", std::move(store)};
}

// --- parsing ---------------------------------------------------------------------

bool Arguments::has(std::string_view option) const {
  for (const std::string& g : given)
    if (g == option) return true;
  return false;
}

std::string parse_arguments(const CommandSpec& spec, std::span<char* const> args, Arguments& out,
                            bool& help) {
  help = false;
  // Help wins over everything before it, so `pamesh convert --bogus --help`
  // still explains the command.
  for (const char* a : args) {
    const std::string_view s(a);
    if (s == "--") break;
    if (s == "-h" || s == "--help") {
      help = true;
      return "";
    }
  }
  std::map<std::string, std::string> last_output;  // option -> the file it names last
  bool options_done = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string a = args[i];
    if (!options_done && a == "--") {
      options_done = true;
      continue;
    }
    if (options_done || a.size() < 2 || a[0] != '-') {
      out.positional.push_back(a);
      continue;
    }
    std::string name = a;
    bool has_inline = false;
    std::string inline_value;
    if (const std::size_t eq = a.find('='); a.starts_with("--") && eq != std::string::npos) {
      name = a.substr(0, eq);
      inline_value = a.substr(eq + 1);
      has_inline = true;
    }
    const Option* o = find_option(spec, name);
    if (!o) return "unknown option '" + name + "'";
    std::vector<std::string> values;
    if (o->arity == 0) {
      if (has_inline) return name + " takes no value";
    } else if (has_inline) {
      if (o->arity != 1)
        return name + " takes " + std::to_string(o->arity) + " values (" + o->spec.metavar +
               "): give them as separate arguments";
      values.push_back(inline_value);
    } else {
      if (args.size() - i - 1 < std::size_t(o->arity))
        return o->arity == 1 ? name + " needs a value (" + o->spec.metavar + ")"
                             : name + " needs " + std::to_string(o->arity) + " values (" +
                                   o->spec.metavar + ")";
      for (int k = 0; k < o->arity; ++k) values.emplace_back(args[++i]);
    }
    if (*o->spec.group)
      for (const std::string& g : out.given) {
        const Option* other = find_option(spec, g);
        if (g != name && std::string_view(other->spec.group) == o->spec.group)
          return "give " + g + " or " + name + ", not both";
      }
    if (std::string error = o->store(values); !error.empty()) return error;
    out.given.push_back(name);
    if (o->spec.output) last_output[name] = values.at(0);
  }

  const std::vector<Positional>& p = spec.positionals;
  if (!spec.batch_option.empty() && out.has(spec.batch_option) && !p.empty()) {
    if (out.positional.empty())
      return "missing " + p[0].name + " (one or more with " + spec.batch_option + ")";
    for (const std::string& value : out.positional) {
      if (p[0].extensions.empty()) continue;
      const std::string ext = lower_extension(value);
      if (std::find(p[0].extensions.begin(), p[0].extensions.end(), ext) == p[0].extensions.end())
        return p[0].name + " must end in " + join_words(p[0].extensions, "or") + ", not '" + value +
               "'";
    }
    for (const auto& [option, file] : last_output) out.outputs.push_back(file);
    return "";
  }
  std::size_t required = 0;
  for (const Positional& x : p) required += x.optional ? 0 : 1;
  if (out.positional.size() < required) {
    std::vector<std::string> missing;
    for (std::size_t k = out.positional.size(); k < required; ++k) missing.push_back(p[k].name);
    return "missing " + join_words(missing, "and");
  }
  if (out.positional.size() > p.size()) {
    std::string expected;
    for (const Positional& x : p)
      expected += (expected.empty() ? "" : " ") + (x.optional ? "[" + x.name + "]" : x.name);
    return "too many arguments: expected " + (p.empty() ? std::string("none") : expected) +
           ", got also '" + out.positional[p.size()] + "'";
  }
  for (std::size_t k = 0; k < out.positional.size(); ++k) {
    const std::string& value = out.positional[k];
    if (!p[k].extensions.empty()) {
      const std::string ext = lower_extension(value);
      bool known = false;
      for (const std::string& e : p[k].extensions) known = known || e == ext;
      if (!known)
        return p[k].name + " must end in " + join_words(p[k].extensions, "or") + ", not '" + value +
               "'";
    }
    if (p[k].output) out.outputs.push_back(value);
  }
  for (const auto& [option, file] : last_output) out.outputs.push_back(file);
  return "";
}

// --- usage and help -----------------------------------------------------------------

std::string synopsis(const CommandSpec& spec, std::size_t indent) {
  std::string head = "pamesh " + spec.name;
  for (const Positional& x : spec.positionals)
    head += " " + (x.optional ? "[" + x.name + "]" : x.name);
  // Option tokens; neighbours of one exclusive group become [A | B].
  std::vector<std::string> tokens;
  for (std::size_t i = 0; i < spec.options.size(); ++i) {
    const Option& o = spec.options[i];
    std::string t = option_token(o);
    while (*o.spec.group && i + 1 < spec.options.size() &&
           std::string_view(spec.options[i + 1].spec.group) == o.spec.group) {
      t.pop_back();
      t += " | " + option_token(spec.options[++i]).substr(1);
    }
    tokens.push_back(t);
  }
  // Continuation lines start under the first argument after the command's name.
  const std::size_t continuation = indent + std::string("pamesh " + spec.name + " ").size();
  std::string text = head;
  std::size_t column = indent + head.size(), lines = 1;
  for (const std::string& t : tokens) {
    if (column + 1 + t.size() > kWidth) {
      text += "\n" + std::string(continuation, ' ') + t;
      column = continuation + t.size();
      ++lines;
    } else {
      text += " " + t;
      column += 1 + t.size();
    }
  }
  if (lines > 2) return head + " [options]";
  return text;
}

std::string command_help(const CommandSpec& spec) {
  std::string h = "usage: " + synopsis(spec, 7) + "\n\n";
  h += wrap(spec.description, 0, 0) + "\n";
  h += "\noptions:\n";
  auto entry = [&](const std::string& left, const std::string& text) {
    std::string line = "  " + left;
    if (line.size() + 2 > kHelpColumn)
      line += "\n" + std::string(kHelpColumn, ' ');
    else
      line += std::string(kHelpColumn - line.size(), ' ');
    h += line + wrap(text, kHelpColumn, kHelpColumn) + "\n";
  };
  for (const Option& o : spec.options) {
    std::string left = o.spec.name;
    if (o.arity > 0) left += std::string(" ") + o.spec.metavar;
    std::string text = o.spec.help;
    std::string note = o.range_text;
    if (!o.default_text.empty())
      note += (note.empty() ? "" : "; ") + ("default: " + o.default_text);
    if (!note.empty()) text += " (" + note + ")";
    entry(left, text);
  }
  entry("-h, --help", "print this help and exit");
  h += "\nexit status: 0 success, 1 failure, 2 bad usage\n";
  return h;
}

int usage_error(const CommandSpec& spec, const std::string& message) {
  std::fprintf(stderr, "pamesh: %s: %s\nusage: %s\n(pamesh %s --help lists the options)\n",
               spec.name.c_str(), message.c_str(), synopsis(spec, 7).c_str(), spec.name.c_str());
  return kExitUsage;
}

int run_command(Command& command, std::span<char* const> args) {
  const CommandSpec spec = command.spec();
  Arguments parsed;
  bool help = false;
  std::string error = parse_arguments(spec, args, parsed, help);
  if (help) {
    std::fputs(command_help(spec).c_str(), stdout);
    return kExitOk;
  }
  if (error.empty()) error = command.check(parsed);
  if (!error.empty()) return usage_error(spec, error);
  // Before any work (a conversion can take minutes): a file that cannot be
  // written fails now, not after the work is done.
  for (const std::string& file : parsed.outputs)
    if (!check_writable(spec.name, file)) return kExitFailure;
  return command.run(parsed);
}

}  // namespace pamesh::cli
