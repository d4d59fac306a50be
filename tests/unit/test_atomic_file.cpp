// dem::write_file_atomically: a writer that fails leaves the target as it was (absent, or the old
// file byte for byte) and no temporary file beside it; one that succeeds leaves exactly its bytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "dem/atomic_file.h"
#include "dem/types.h"

namespace fs = std::filesystem;
using tillage::dem::ConfigError;
using tillage::dem::write_file_atomically;
using tillage::dem::write_file_atomically_by_name;

namespace {

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("test_atomic_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    target_ = (dir_ / "out.txt").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  void put_old_file() { std::ofstream(target_) << "old content\n"; }
  // The directory holds exactly the target (if `with_target`) and nothing else: no .partial.
  void expect_only_target(bool with_target) const {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) {
      ++n;
      EXPECT_EQ(e.path().string(), target_) << "left behind: " << e.path();
    }
    EXPECT_EQ(n, with_target ? 1u : 0u);
  }
  fs::path dir_;
  std::string target_;
};

struct WriterFailed : std::runtime_error {
  WriterFailed() : std::runtime_error("the writer failed") {}
};

TEST_F(AtomicFile, AWriterThatThrowsLeavesNoFileWhereThereWasNone) {
  EXPECT_THROW(write_file_atomically(target_, [](std::ostream& out) {
                 out << "half of it";
                 throw WriterFailed();
               }),
               WriterFailed);
  expect_only_target(false);
}

TEST_F(AtomicFile, AWriterThatThrowsLeavesTheOldFileIntact) {
  put_old_file();
  EXPECT_THROW(write_file_atomically(target_, [](std::ostream& out) {
                 out << "half of it";
                 throw WriterFailed();
               }),
               WriterFailed);
  EXPECT_EQ(read(target_), "old content\n");
  expect_only_target(true);
}

TEST_F(AtomicFile, AWriterThatOpensTheFileItselfAndThrowsLeavesTheOldFileAndNoPartial) {
  put_old_file();
  EXPECT_THROW(write_file_atomically_by_name(target_, [](const std::string& partial) {
                 std::ofstream(partial) << "half of it";  // created, then the writer gives up
                 throw WriterFailed();
               }),
               WriterFailed);
  EXPECT_EQ(read(target_), "old content\n");
  expect_only_target(true);
}

TEST_F(AtomicFile, AWriterThatCreatesNoFileIsAnErrorNamingTheTarget) {
  put_old_file();
  try {
    write_file_atomically_by_name(target_, [](const std::string&) {});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(target_), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(target_), "old content\n");
  expect_only_target(true);
}

TEST_F(AtomicFile, AFailedStreamIsAFailedWrite) {
  put_old_file();
  EXPECT_THROW(write_file_atomically(target_, [](std::ostream& out) { out.setstate(std::ios::failbit); }), ConfigError);
  EXPECT_EQ(read(target_), "old content\n");
  expect_only_target(true);
}

TEST_F(AtomicFile, AnUnwritableDirectoryIsAnErrorNamingTheFile) {
  const std::string path = (dir_ / "no_such_dir" / "out.txt").string();
  try {
    write_file_atomically(path, std::string("x"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  expect_only_target(false);
}

TEST_F(AtomicFile, SuccessReplacesTheOldFileWithExactlyTheNewBytes) {
  put_old_file();
  const std::string bytes("new\0bytes\n", 10);  // an embedded NUL: bytes, not a C string
  write_file_atomically(target_, bytes);
  EXPECT_EQ(read(target_), bytes);
  write_file_atomically(target_, [](std::ostream& out) { out << "streamed " << 42 << "\n"; });
  EXPECT_EQ(read(target_), "streamed 42\n");
  write_file_atomically_by_name(target_, [](const std::string& partial) { std::ofstream(partial) << "by name\n"; });
  EXPECT_EQ(read(target_), "by name\n");
  expect_only_target(true);
}

}  // namespace
