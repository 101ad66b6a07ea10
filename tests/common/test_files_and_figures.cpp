// The shared helpers behind saved maps and reported figures.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "slamnav/common/atomic_file.hpp"
#include "slamnav/common/percentile.hpp"

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("slamnav-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST(Percentile, RanksRoundPTimesNMinusOne) {
  EXPECT_EQ(slamnav::percentile({}, 0.5), 0.0);
  EXPECT_EQ(slamnav::percentile({4.0, 1.0, 3.0, 2.0, 5.0}, 0.0), 1.0);
  EXPECT_EQ(slamnav::percentile({4.0, 1.0, 3.0, 2.0, 5.0}, 1.0), 5.0);
  EXPECT_EQ(slamnav::median({4.0, 1.0, 3.0, 2.0, 5.0}), 3.0);
  EXPECT_EQ(slamnav::median({4.0, 1.0, 3.0, 2.0}), 3.0);  // the upper of the two middle ones
  EXPECT_EQ(slamnav::percentile({1.0, 2.0}, 7.0), 2.0);   // p is clamped to [0, 1]
  std::vector<double> hundred;
  for (int i = 100; i >= 1; --i) hundred.push_back(i);
  EXPECT_EQ(slamnav::percentile(hundred, 0.95), 95.0);  // rank round(94.05) = 94
}

TEST(AtomicFile, ReplacesTheFileAndLeavesNoTemporary) {
  const auto dir = fresh_dir("atomic");
  const std::string path = (dir / "map_from_odom.txt").string();
  slamnav::write_text_atomically(path, "old\n");
  slamnav::write_text_atomically(path, "new\n");
  EXPECT_EQ(read(path), "new\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, AWriterThatFailsLeavesTheOldFileWhole) {
  const auto dir = fresh_dir("atomic-fail");
  const std::string path = (dir / "visual.png").string();
  slamnav::write_text_atomically(path, "the old map");
  std::string seen;
  EXPECT_THROW(slamnav::write_atomically(path,
                                         [&](const std::string& tmp) {
                                           seen = tmp;
                                           std::ofstream(tmp) << "half a ma";
                                           throw std::runtime_error("disk full");
                                         }),
               std::runtime_error);
  EXPECT_EQ(read(path), "the old map");
  EXPECT_EQ(std::filesystem::path(seen).extension(), ".png");  // writers that go by the extension
  EXPECT_EQ(std::filesystem::path(seen).parent_path(), dir);
  EXPECT_FALSE(std::filesystem::exists(seen));
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, AnUnwritableTargetNamesTheFile) {
  try {
    slamnav::write_text_atomically("/nonexistent-dir/x.txt", "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x"), std::string::npos) << e.what();
  }
}
