// cli/scripted_modelling.h — the §6 tools driven by scripted touch strokes:
// a creature grown from scratch, as the iPad app would build it.
#pragma once

#include <cstddef>
#include <filesystem>

namespace pamesh::cli {

// Grows a creature through the C ABI from touch strokes on a fixed camera:
// a two-finger stroke for the body (§6 initial shape), mirrored legs, a head
// and a tail extended from the poles, a horn that is deleted again, and a
// pair of legs cloned from the first; validates it, prints its summary and
// writes sculpted_creature.obj and .glb to `dir` (counting them in
// `written`). False on any failure.
bool demo_scripted_modelling(const std::filesystem::path& dir, std::size_t& written);

}  // namespace pamesh::cli
