// pamesh — the command-line tool over the C ABI (pam.h only).
//
//   pamesh COMMAND [ARGUMENTS] [OPTIONS]   run a command (the table in command_table())
//   pamesh COMMAND --help                  that command's arguments, options and defaults
//   pamesh --help | help [COMMAND]         every command's usage line and summary
//   pamesh --version                       the library's version
//
// Exit status: 0 success (info: the file is a valid PAM), 1 not a PAM or any
// other failure, 2 bad usage.
#include "commands.h"
#include "common.h"

#include <cstdio>
#include <string>
#include <string_view>

namespace pamesh::cli {

std::span<const CommandFactory> command_table() {
  static constexpr CommandFactory kCommands[] = {
      make_convert_command, make_info_command,      make_rig_command,
      make_quads_command,   make_subdivide_command, make_simplify_command,
      make_refit_command,   make_render_command,    make_demo_command,
  };
  return kCommands;
}

namespace {

// Every command's usage line and summary, generated from their tables.
void print_overview(std::FILE* out) {
  std::string usage, list;
  bool first = true;
  for (const CommandFactory make : command_table()) {
    const CommandSpec spec = make()->spec();
    usage += (first ? "usage: " : "       ") + synopsis(spec, 7) + "\n";
    char row[16];
    std::snprintf(row, sizeof row, "  %-11s", spec.name.c_str());
    list += row + spec.summary + "\n";
    first = false;
  }
  std::fprintf(out,
               "%s       pamesh COMMAND --help\n"
               "       pamesh --version\n"
               "\n"
               "pamesh converts triangle meshes into Polar-Annular Meshes (PAMs) and edits,\n"
               "checks and exports them.\n"
               "\n"
               "commands:\n%s"
               "\n"
               "'pamesh COMMAND --help' lists a command's options and their defaults.\n"
               "exit status: 0 ok / valid PAM, 1 not a PAM or error, 2 bad usage\n",
               usage.c_str(), list.c_str());
}

int top_usage_error(const std::string& message) {
  std::fprintf(stderr, "pamesh: %s\n", message.c_str());
  print_overview(stderr);
  return kExitUsage;
}

std::unique_ptr<Command> find_command(std::string_view name) {
  for (const CommandFactory make : command_table()) {
    std::unique_ptr<Command> c = make();
    if (c->spec().name == name) return c;
  }
  return nullptr;
}

}  // namespace

int run_main(int argc, char** argv) {
  if (argc < 2) return top_usage_error("missing command");
  const std::string_view word = argv[1];
  if (word == "--version" || word == "version") {
    std::printf("pamesh %s\n", pam_version());
    if (pam_version_number() != PAM_VERSION_NUMBER)
      std::fprintf(stderr, "pamesh: warning: built against pam.h %d, running library %d\n",
                   PAM_VERSION_NUMBER, pam_version_number());
    return kExitOk;
  }
  if (word == "help" || word == "--help" || word == "-h") {
    if (argc > 2) {  // `pamesh help COMMAND` is `pamesh COMMAND --help`
      std::unique_ptr<Command> c = find_command(argv[2]);
      if (!c) return top_usage_error("unknown command '" + std::string(argv[2]) + "'");
      std::fputs(command_help(c->spec()).c_str(), stdout);
      return kExitOk;
    }
    print_overview(stdout);
    return kExitOk;
  }
  std::unique_ptr<Command> command = find_command(word);
  if (!command) return top_usage_error("unknown command '" + std::string(word) + "'");
  return run_command(*command, std::span<char* const>(argv + 2, std::size_t(argc - 2)));
}

}  // namespace pamesh::cli

int main(int argc, char** argv) {
  return pamesh::cli::run_main(argc, argv);
}
