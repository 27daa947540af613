// Loops files: one closed vertex loop per line.
#include <vector>

#include "homap/io.h"
#include "io/text.h"

namespace homap {

std::vector<std::vector<Index>> read_vertex_loops(const std::string& path) {
  using namespace io_detail;
  const std::string contents = read_file_contents(path);
  LineCursor lines(skip_byte_order_mark(contents));
  std::string_view line, token;
  std::vector<std::vector<Index>> loops;
  while (lines.next(line)) {
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    Tokens tokens(line);
    std::vector<Index> loop;
    while (tokens.next(token)) {
      long long v;
      if (!parse_integer(token, v))
        fail(path, lines.line_number(), "loop " + std::to_string(loops.size()) + ": " + quoted(token) +
                                            " is not a vertex index");
      if (v < 0 || v > (1LL << 31) - 1)
        fail(path, lines.line_number(), "loop " + std::to_string(loops.size()) + ": vertex index " +
                                            std::to_string(v) + " is out of range");
      loop.push_back(Index(v));
    }
    if (loop.empty()) continue;
    if (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
    if (loop.size() < 2)
      fail(path, lines.line_number(), "loop " + std::to_string(loops.size()) +
                                          " has a single vertex; a closed loop needs at least 2");
    loops.push_back(std::move(loop));
  }
  if (loops.empty()) throw InputError(path + ": empty file: no loops found");
  return loops;
}

}  // namespace homap
