#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "error_message.hpp"
#include "slopenav/common/output_files.hpp"

using namespace slopenav;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::function<void()>& fn) { return test::messageOf<std::runtime_error>(fn); }

// A fresh folder for one test, with a regular file `a_file` in it.
fs::path freshFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("slopenav_output_files_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  std::ofstream(folder / "a_file") << "kept\n";
  return folder;
}

std::string contents(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(OutputFiles, AFolderIsCreatedWithItsParentsAndLeftEmpty) {
  const fs::path root = freshFolder("create");
  prepareOutputFolder(root / "a" / "b", "--out");
  EXPECT_TRUE(fs::is_directory(root / "a" / "b"));
  EXPECT_TRUE(fs::is_empty(root / "a" / "b"));  // the write check leaves nothing behind
}

TEST(OutputFiles, FoldersThatCannotTakeFilesAreErrorsNamingTheInput) {
  const fs::path root = freshFolder("folders");
  EXPECT_EQ(errorOf([] { prepareOutputFolder("", "--out"); }),
            "--out: cannot write to '': the path is empty (give a folder)");
  EXPECT_EQ(errorOf([&] { prepareOutputFolder(root / "a_file", "--out"); }),
            "--out: cannot write to '" + (root / "a_file").string() + "': it is a file, not a folder");
  const std::string through_a_file = errorOf([&] { prepareOutputFolder(root / "a_file" / "sub", "--out"); });
  EXPECT_EQ(through_a_file.rfind("--out: cannot write to '" + (root / "a_file" / "sub").string() + "': ", 0),
            0u)
      << through_a_file;
  EXPECT_EQ(contents(root / "a_file"), "kept\n");
}

TEST(OutputFiles, AFileIsCheckedWithoutTouchingAnExistingOne) {
  const fs::path root = freshFolder("file");
  checkOutputFile(root / "a_file", "--markdown");
  EXPECT_EQ(contents(root / "a_file"), "kept\n");
  checkOutputFile(root / "new" / "tables.md", "--markdown");
  EXPECT_TRUE(fs::is_directory(root / "new"));
  EXPECT_FALSE(fs::exists(root / "new" / "tables.md"));  // not created by the check
  EXPECT_EQ(errorOf([&] { checkOutputFile(root / "new", "--markdown"); }),
            "--markdown: cannot write to '" + (root / "new").string() + "': it is a folder, not a file");
  EXPECT_EQ(errorOf([] { checkOutputFile("", "--markdown"); }),
            "--markdown: cannot write to '': the path is empty (give a file)");
  EXPECT_NE(errorOf([&] { checkOutputFile(root / "a_file" / "tables.md", "--markdown"); }), "");
}

TEST(OutputFiles, WritingReportsAFileThatDidNotTakeTheText) {
  const fs::path root = freshFolder("write");
  writeTextFile(root / "a_file", "new\n");
  EXPECT_EQ(contents(root / "a_file"), "new\n");
  // A device that is always full: the text is lost when the stream flushes.
  if (fs::exists("/dev/full")) {
    EXPECT_EQ(errorOf([] { writeTextFile("/dev/full", std::string(1 << 16, 'x')); }),
              "cannot write '/dev/full'");
  }
  EXPECT_EQ(errorOf([&] { writeTextFile(root, "x"); }), "cannot write '" + root.string() + "'");
}
