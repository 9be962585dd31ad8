// Outputs are whole or absent (common/atomic_file): a failed write, a full disk among them, leaves the old
// file as it was and no temporary behind, and says which file it could not write.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/atomic_file.hpp"
#include "tests/test_support.hpp"

namespace coral {
namespace {

namespace fs = std::filesystem;
using namespace coral::test;

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, ReplacesTheWholeFileOrThrowsNamingIt) {
  const ScratchDir dir("test_atomic_file");
  writeFileAtomically(dir / "a.txt", "first\n");
  writeFileAtomically(dir / "a.txt", "second\n");
  EXPECT_EQ(slurp(dir / "a.txt"), "second\n");
  EXPECT_EQ(entries(dir.path()), 1u);
  try {
    writeFileAtomically(dir / "missing" / "b.txt", "x");
    ADD_FAILURE() << "a write into a missing folder succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("b.txt"), std::string::npos) << e.what();
  }
}

// A 64 kB tmpfs stands for a nearly full disk. Mounting needs root: skipped with the reason elsewhere, but
// never under CI=true, where CI runs as root.
TEST(AtomicFile, AFullDiskKeepsTheOldFileAndLeavesNoTemporary) {
  const ScratchDir scratch("test_atomic_file_full");
  const fs::path& dir = scratch.path();
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
    const bool ci = std::getenv("CI") && std::string(std::getenv("CI")) == "true";
    if (ci) FAIL() << "cannot mount a tmpfs on " << dir << " (root is needed): " << std::strerror(errno);
    GTEST_SKIP() << "cannot mount a tmpfs (needs root): " << std::strerror(errno);
  }
  writeFileAtomically(dir / "summary.json", "{\"old\": true}\n");
  EXPECT_THROW(writeFileAtomically(dir / "summary.json", std::string(256 * 1024, 'x')), std::runtime_error);
  EXPECT_EQ(slurp(dir / "summary.json"), "{\"old\": true}\n");
  EXPECT_EQ(entries(dir), 1u) << "a temporary file was left behind";
  EXPECT_EQ(::umount(dir.c_str()), 0);
}

}  // namespace
}  // namespace coral
