// Reading and writing the MDP as OUT/mdp.json (format in docs/mdp-format.md). This is the hand-off
// between `tradeoff abstract` and every later step, so the reader validates everything and
// reports the JSON path of the first problem; the writer is deterministic (fixed key order).
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

#include "abstraction/triangular_mdp.h"

namespace tradeoff {

void write_mdp_json(const TriangularMdp& mdp, std::ostream& out);
void write_mdp_json(const TriangularMdp& mdp, const std::string& path);  // atomic

// Throws InputError naming `source_name` and the offending field on any problem.
TriangularMdp read_mdp_json(std::istream& in, const std::string& source_name);
TriangularMdp read_mdp_json(const std::string& path);

// Reading parses the whole document first: about kJsonBytesPerFileByte (common/bounded_json.h)
// bytes of memory per byte of file. This overload refuses (InputError) a file whose reading
// would need more than `max_memory_bytes`, before reading it.
TriangularMdp read_mdp_json(const std::string& path, std::size_t max_memory_bytes);

}  // namespace tradeoff
