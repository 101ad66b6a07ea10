#include "slamnav/common/lcm_log.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace slamnav {
namespace {

class LcmLogReaderTest : public ::testing::Test {
 protected:
  std::string path = (std::filesystem::temp_directory_path() /
                      ("lcm_log_test_" + std::to_string(::getpid()) + ".lcm"))
                         .string();
  void TearDown() override { std::filesystem::remove(path); }

  // A log of three odometry events; the byte offset where each event starts.
  std::vector<int64_t> write_three_events() {
    std::vector<int64_t> starts;
    {
      lcm::LogFile log(path, "w");
      for (int i = 0; i < 3; ++i) {
        starts.push_back(static_cast<int64_t>(ftello(log.getFilePtr())));
        wheel_odometry_t m{};
        m.utime = 1000 * (i + 1);
        write_log_event(log, "WHEEL_ODOMETRY", m.utime, m, path);
      }
    }
    return starts;
  }

  std::string bytes() const {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void write(const std::string& b) const { std::ofstream(path, std::ios::binary) << b; }

  // The time stamps of the events the reader gives, to its end.
  std::vector<int64_t> read_all(LcmLogReader& reader) const {
    std::vector<int64_t> times;
    while (const lcm::LogEvent* e = reader.next()) times.push_back(e->timestamp);
    return times;
  }
};

TEST_F(LcmLogReaderTest, AWholeLogIsReadToItsEnd) {
  write_three_events();
  LcmLogReader reader(path);
  EXPECT_EQ(read_all(reader), (std::vector<int64_t>{1000, 2000, 3000}));
  EXPECT_FALSE(reader.damaged());
  EXPECT_EQ(reader.damage_note(), "");
}

TEST_F(LcmLogReaderTest, ATruncatedLogGivesTheWholeEventsAndSaysWhereItStopped) {
  const auto starts = write_three_events();
  const std::string whole = bytes();
  write(whole.substr(0, whole.size() - 5));
  LcmLogReader reader(path);
  EXPECT_EQ(read_all(reader), (std::vector<int64_t>{1000, 2000}));
  EXPECT_TRUE(reader.damaged());
  EXPECT_EQ(reader.first_skipped_at(), starts[2]);
  EXPECT_EQ(reader.skipped_bytes(), static_cast<int64_t>(whole.size() - 5) - starts[2]);
  EXPECT_NE(reader.damage_note().find(path), std::string::npos);
}

TEST_F(LcmLogReaderTest, AHeaderClaimingMoreThanTheFileLosesOnlyItsOwnEvent) {
  const auto starts = write_three_events();
  std::string b = bytes();
  // The data length of the second event (the header's last four bytes): 1 GB.
  const size_t length_at = static_cast<size_t>(starts[1]) + 24;
  b[length_at] = 0x40;
  write(b);
  LcmLogReader reader(path);
  EXPECT_EQ(read_all(reader), (std::vector<int64_t>{1000, 3000}));
  EXPECT_EQ(reader.first_skipped_at(), starts[1]);
  EXPECT_EQ(reader.skipped_bytes(), starts[2] - starts[1]);
}

TEST_F(LcmLogReaderTest, GarbageBetweenEventsIsSkippedAndCountedAndNoEventIsLost) {
  const auto starts = write_three_events();
  std::string b = bytes();
  b.insert(static_cast<size_t>(starts[1]), "garbage bytes");
  write(b);
  LcmLogReader reader(path);
  EXPECT_EQ(read_all(reader), (std::vector<int64_t>{1000, 2000, 3000}));
  EXPECT_EQ(reader.skipped_bytes(), 13);
  EXPECT_EQ(reader.first_skipped_at(), starts[1]);
}

TEST_F(LcmLogReaderTest, ALogCutAnywhereGivesExactlyTheEventsThatEndBeforeTheCut) {
  auto starts = write_three_events();
  const std::string whole = bytes();
  starts.push_back(static_cast<int64_t>(whole.size()));
  for (size_t cut = 0; cut <= whole.size(); ++cut) {
    write(whole.substr(0, cut));
    LcmLogReader reader(path);
    std::vector<int64_t> expected;
    for (int i = 0; i < 3; ++i)
      if (starts[i + 1] <= static_cast<int64_t>(cut)) expected.push_back(1000 * (i + 1));
    ASSERT_EQ(read_all(reader), expected) << "cut at byte " << cut;
    const int64_t whole_events_end = starts[expected.size()];
    EXPECT_EQ(reader.skipped_bytes(), static_cast<int64_t>(cut) - whole_events_end);
  }
}

TEST_F(LcmLogReaderTest, AFileThatIsNoLogGivesNoEventAndAMissingOneIsNamed) {
  write("not an LCM log at all");
  LcmLogReader reader(path);
  EXPECT_TRUE(read_all(reader).empty());
  EXPECT_EQ(reader.skipped_bytes(), 21);
  try {
    LcmLogReader missing(path + ".missing");
    FAIL() << "a missing log was opened";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ".missing"), std::string::npos);
  }
}

}  // namespace
}  // namespace slamnav
