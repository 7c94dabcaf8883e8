// cli/commands.h — the command table. Each command lives in its own file
// (cli/<name>.cpp) and is reached through the factory it exports here; its
// CommandSpec (options.h) is its row: name, one-line summary, arguments,
// option table, and its run() the handler.
#pragma once

#include "options.h"

#include <memory>
#include <span>

namespace pamesh::cli {

std::unique_ptr<Command> make_convert_command();    // triangle mesh -> PAM (§4)
std::unique_ptr<Command> make_info_command();       // describe a mesh file (§3)
std::unique_ptr<Command> make_rig_command();        // skinned glTF of the rig (§5)
std::unique_ptr<Command> make_quads_command();      // quad-only export (§5, Figure 10)
std::unique_ptr<Command> make_subdivide_command();  // polar subdivision (§5)
std::unique_ptr<Command> make_simplify_command();   // region/co-region contraction (§5)
std::unique_ptr<Command> make_refit_command();      // move a PAM onto a mesh (§5)
std::unique_ptr<Command> make_render_command();     // a PNG picture of a PAM
std::unique_ptr<Command> make_demo_command();       // the Figure 4 meshes and the creature

using CommandFactory = std::unique_ptr<Command> (*)();

// Every command, in the order `pamesh --help` lists them.
std::span<const CommandFactory> command_table();

}  // namespace pamesh::cli
