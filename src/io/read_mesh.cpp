// OBJ, OFF and PLY readers. Hand-written (not OpenMesh's readers) so that every error names the file, the
// line and the element; whole-file buffers and std::from_chars keep a 1M-vertex file well under a second.
// One file per format (read_obj.cpp, read_off.cpp, read_ply.cpp); this one reads the file and dispatches.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "io/mesh_readers.h"

namespace homap {
namespace io_detail {

std::string read_file_contents(const std::string& path) {
  const std::uintmax_t size = check_input_file(path);
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw InputError("cannot open " + path + ": " + std::strerror(errno));
  // Straight into the string's buffer (the size from stat; a file that grew meanwhile is read to its end).
  std::string data(size_t(size), '\0');
  size_t have = std::fread(data.data(), 1, data.size(), file);
  data.resize(have);
  char buffer[1 << 16];
  for (size_t got; (got = std::fread(buffer, 1, sizeof buffer, file)) > 0;) data.append(buffer, got);
  const bool failed = std::ferror(file);
  std::fclose(file);
  if (failed) throw InputError("cannot read " + path + ": read error");
  return data;
}

}  // namespace io_detail

using namespace io_detail;

MeshArrays read_mesh_arrays(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  if (ext != ".obj" && ext != ".off" && ext != ".ply")
    throw InputError(path + ": unknown mesh format '" + ext + "' (expected .obj, .off or .ply)");
  const std::string contents = read_file_contents(path);
  const std::string_view text = skip_byte_order_mark(contents);
  if (ext == ".obj") return read_obj(path, text);
  if (ext == ".off") return read_off(path, text);
  return read_ply(path, text);
}

Surface read_surface(const std::string& path) {
  MeshArrays arrays = read_mesh_arrays(path);
  const std::vector<int> face_line = std::move(arrays.face_line);
  try {
    return Surface(std::move(arrays.V), std::move(arrays.F), path);
  } catch (const InputError& e) {
    // Surface names triangles by index; for text formats also say which file line the triangle came from.
    const std::string message = e.what();
    const auto digit = [&](size_t i) { return i < message.size() && message[i] >= '0' && message[i] <= '9'; };
    size_t at = message.find("face ");  // the first "face <number>"
    while (at != std::string::npos && !digit(at + 5)) at = message.find("face ", at + 1);
    if (!face_line.empty() && at != std::string::npos) {
      size_t end = at + 5;
      while (digit(end)) ++end;
      const std::string number = message.substr(at + 5, end - at - 5);
      const size_t f = number.size() < 10 ? std::stoul(number) : face_line.size();
      if (f < face_line.size()) throw InputError(message + " [face " + number + " is on line " +
                                                 std::to_string(face_line[f]) + "]");
    }
    throw;
  }
}

}  // namespace homap
