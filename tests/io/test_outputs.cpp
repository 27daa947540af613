// Output targets (symlinks, FIFOs, directories, inputs), all-or-nothing output batches, input-file checks,
// and the readers' bounds on hostile files.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <thread>

#include "common/numbers.h"
#include "homap/error.h"
#include "homap/io.h"
#include "test_files.h"

using namespace homap;
using test::read_bytes;
using test::TempDir;
using test::write_bytes;

namespace {

void write_text(const std::string& path, const std::string& text) {
  write_atomically(path, [&](std::ostream& os) { os << text; });
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

}  // namespace

TEST(Outputs, SymlinkIsFollowedAndKept) {
  TempDir dir;
  write_bytes(dir.file("target.txt"), "old");
  ASSERT_EQ(symlink("target.txt", dir.file("link.txt").c_str()), 0);
  write_text(dir.file("link.txt"), "new");
  struct stat st {};
  ASSERT_EQ(lstat(dir.file("link.txt").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(read_bytes(dir.file("target.txt")), "new");
  EXPECT_EQ(dir.entries(), 2u);
}

TEST(Outputs, FifoIsWrittenInPlace) {
  TempDir dir;
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_bytes(fifo); });
  write_text(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(received, "through the pipe");
  struct stat st {};
  ASSERT_EQ(lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(Outputs, BatchWritesAllOrNothing) {
  TempDir dir;
  write_bytes(dir.file("a.txt"), "old a");
  {
    OutputBatch batch;
    write_text(dir.file("a.txt"), "new a");
    EXPECT_EQ(read_bytes(dir.file("a.txt")), "old a") << "replaced before commit";
    EXPECT_THROW(write_atomically(dir.file("b.txt"), [](std::ostream&) { throw InputError("boom"); }), InputError);
  }  // no commit: the temporary of a.txt is removed
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "old a");
  EXPECT_EQ(dir.entries(), 1u);
  {
    OutputBatch batch;
    write_text(dir.file("a.txt"), "new a");
    write_text(dir.file("b.txt"), "new b");
    EXPECT_NE(error_of([&] { write_text(dir.file("a.txt"), "again"); }).find("twice"), std::string::npos);
    batch.commit();
  }
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "new a");
  EXPECT_EQ(read_bytes(dir.file("b.txt")), "new b");
  EXPECT_EQ(dir.entries(), 2u);
}

TEST(Outputs, ReplacingKeepsTheFileMode) {
  TempDir dir;
  write_bytes(dir.file("x.txt"), "old");
  ASSERT_EQ(chmod(dir.file("x.txt").c_str(), 0640), 0);
  write_text(dir.file("x.txt"), "new");
  struct stat st {};
  ASSERT_EQ(stat(dir.file("x.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(Outputs, BadLocationsFailBeforeTheWork) {
  TempDir dir;
  EXPECT_NE(error_of([&] { check_output_path(dir.file("no/x.json")); }).find("does not exist"), std::string::npos);
  std::filesystem::create_directory(dir.file("d"));
  EXPECT_NE(error_of([&] { check_output_path(dir.file("d")); }).find("it is a directory"), std::string::npos);
  write_bytes(dir.file("in.obj"), "v 0 0 0\n");
  ASSERT_EQ(symlink("in.obj", dir.file("alias.obj").c_str()), 0);
  EXPECT_NE(error_of([&] { check_output_path(dir.file("alias.obj"), {dir.file("in.obj")}); })
                .find("is the input file"),
            std::string::npos);
  check_output_path(dir.file("new.json"), {dir.file("in.obj")});
  EXPECT_EQ(dir.entries(), 3u);  // checking writes nothing
}

TEST(Inputs, OnlyRegularFilesAreRead) {
  TempDir dir;
  write_bytes(dir.file("x.obj"), "12345");
  EXPECT_EQ(check_input_file(dir.file("x.obj")), 5u);
  EXPECT_NE(error_of([] { check_input_file("/dev/zero"); }).find("/dev/zero: is a character device"),
            std::string::npos);
  std::filesystem::create_directory(dir.file("d.obj"));
  EXPECT_NE(error_of([&] { read_surface(dir.file("d.obj")); }).find("d.obj: is a directory"), std::string::npos);
  ASSERT_EQ(symlink("/dev/zero", dir.file("zero.obj").c_str()), 0);
  EXPECT_NE(error_of([&] { read_mesh_arrays(dir.file("zero.obj")); }).find("character device"), std::string::npos);
  EXPECT_NE(error_of([&] { read_vertex_loops(dir.file("zero.obj")); }).find("character device"), std::string::npos);
}

TEST(Inputs, ByteOrderMarkIsSkipped) {
  TempDir dir;
  const std::string tetra = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  write_bytes(dir.file("bom.obj"), "\xEF\xBB\xBF" + tetra);
  EXPECT_EQ(read_mesh_arrays(dir.file("bom.obj")).V.rows(), 4);
  write_bytes(dir.file("bom.off"), "\xEF\xBB\xBFOFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(read_surface(dir.file("bom.off")).num_vertices(), 4);
  write_bytes(dir.file("loops.txt"), "\xEF\xBB\xBF" "0 1 2\n");
  EXPECT_EQ(read_vertex_loops(dir.file("loops.txt")).front(), (std::vector<Index>{0, 1, 2}));
}

TEST(Inputs, HugeDeclaredCountsEndInTruncationNotAllocation) {
  TempDir dir;
  write_bytes(dir.file("a.off"), "OFF\n999999999 999999999 0\n0 0 0\n");
  EXPECT_NE(error_of([&] { read_mesh_arrays(dir.file("a.off")); }).find("expected 999999999 vertices, found 1"),
            std::string::npos);
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty double x\n"
                             "property double y\nproperty double z\nend_header\n";
  write_bytes(dir.file("b.ply"), header + std::string(24, '\0'));
  EXPECT_NE(error_of([&] { read_mesh_arrays(dir.file("b.ply")); }).find("expected 2000000000 vertex elements, found 1"),
            std::string::npos);
  write_bytes(dir.file("c.ply"), "ply\nformat ascii 1.0\nelement vertex 999999999999\nproperty float x\nend_header\n");
  EXPECT_NE(error_of([&] { read_mesh_arrays(dir.file("c.ply")); }).find("c.ply:3: element vertex 999999999999"),
            std::string::npos);
}

TEST(Numbers, UnderflowIsZeroOverflowIsInfinite) {
  double x = 1;
  EXPECT_TRUE(common::parse_double("1e-400", x));
  EXPECT_EQ(x, 0.0);
  EXPECT_TRUE(common::parse_double("-1e-400", x));
  EXPECT_EQ(x, 0.0);
  EXPECT_TRUE(std::signbit(x));
  EXPECT_TRUE(common::parse_double("2.5e-320", x));
  EXPECT_GT(x, 0.0);
  EXPECT_TRUE(common::parse_double("1e400", x));
  EXPECT_EQ(x, HUGE_VAL);
  EXPECT_TRUE(common::parse_double("-1e99999", x));
  EXPECT_EQ(x, -HUGE_VAL);
  EXPECT_TRUE(common::parse_double("1e-99999", x));
  EXPECT_EQ(x, 0.0);
}
