#pragma once
// MuJoCo models in the tests: pointers that own a model or its data, and a model compiled from MJCF text.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <string>

namespace coral::test {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// The model of an MJCF document given as text, through a one-file VFS; null, with a test failure that
// quotes MuJoCo's message, when it does not compile.
inline MjModelPtr compileMjcf(const std::string& xml) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  EXPECT_EQ(mj_makeEmptyFileVFS(&vfs, "m.xml", static_cast<int>(xml.size())), 0);
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "m.xml")], xml.data(), xml.size());
  char error[512] = "";
  MjModelPtr m(mj_loadXML("m.xml", &vfs, error, sizeof(error)));
  mj_deleteVFS(&vfs);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

}  // namespace coral::test
