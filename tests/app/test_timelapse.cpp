// The time-lapse engine (app/timelapse.h, library vitrail_timelapse) driven directly: the door's
// parsers, --resume, the merge of shards and --force. Series only (--frames none): no GPU needed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/timelapse.h"
#include "core/error.h"

namespace vitrail::app {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t lines(const fs::path& p) {
  const std::string text = slurp(p);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

std::string message_of(const TimelapseSettings& s) {
  try {
    run_timelapse(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class Timelapse : public testing::Test {
protected:
  void SetUp() override {
    root_ = fs::path(testing::TempDir()) / ("vitrail-test-timelapse-" + std::to_string(::getpid()) + "-" +
                                           testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  // 12:00 to 12:30 at 10 min on the solstice: four instants, series only.
  TimelapseSettings settings(const std::string& out) const {
    TimelapseSettings s;
    s.scene = fs::path(VITRAIL_TESTS_DIR) / "scenes" / "facings.toml";
    s.date = parse_date("2026-06-21");
    s.from = parse_day_clock("12:00", "from");
    s.to = parse_day_clock("12:30", "to");
    s.step = {std::chrono::minutes{10}, "10min"};
    s.frames = FrameSet{};
    s.out = root_ / out;
    return s;
  }
  std::size_t siblings_of(const std::string& name) const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(root_))
      if (e.path().filename().string().rfind(name + ".", 0) == 0) ++n;
    return n;
  }
  fs::path root_;
};

TEST(TimelapseDoor, ParsesShardsFramesAndClocks) {
  const Shard s = parse_shard("1/4");
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 4);
  EXPECT_TRUE(s.holds(5));
  EXPECT_FALSE(s.holds(4));
  EXPECT_EQ(s.to_string(), "1/4");
  for (const char* bad : {"4/4", "-1/2", "1", "a/b", "0/0"}) EXPECT_THROW(parse_shard(bad), InputError) << bad;
  try {
    parse_shard("0/2000000");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--shard '0/2000000': N is over the limit of 1000000 shards");
  }

  const FrameSet f = parse_frame_set("png, exr");
  EXPECT_TRUE(f.has(FrameSet::exr) && f.has(FrameSet::png) && !f.has(FrameSet::mp4));
  EXPECT_EQ(f.to_string(), "exr,png");
  EXPECT_TRUE(parse_frame_set("none").empty());
  EXPECT_EQ(parse_frame_set("none").to_string(), "none");
  try {
    parse_frame_set("exr,gif");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--frames 'exr,gif': 'gif' is not one of exr, png, mp4, none");
  }

  const DayClock c = parse_day_clock("06:30:15", "from");
  EXPECT_EQ(c.kind, DayClock::Kind::clock);
  EXPECT_EQ(c.since_midnight, std::chrono::hours{6} + std::chrono::minutes{30} + std::chrono::seconds{15});
  EXPECT_FALSE(c.offset);
  const DayClock z = parse_day_clock("12:00+02:00", "to");
  ASSERT_TRUE(z.offset);
  EXPECT_EQ(*z.offset, std::chrono::hours{2});
  EXPECT_EQ(z.since_midnight, std::chrono::hours{12});
  EXPECT_EQ(parse_day_clock("sunset", "to").kind, DayClock::Kind::sunset);
  try {
    parse_day_clock("25:00", "from");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    // The user's text alone, never the made-up date it was parsed on.
    EXPECT_STREQ(e.what(), "--from '25:00': expected HH:MM, sunrise or sunset");
  }
}

TEST_F(Timelapse, ResumeCompletesAnInterruptedRunAndRefusesOtherSettings) {
  run_timelapse(settings("full"));
  EXPECT_EQ(lines(root_ / "full" / "panes.csv"), 17u);

  // A run stopped after its first instant leaves an incomplete manifest; --resume finishes it.
  std::atomic<bool> cancel = false;
  TimelapseSettings s = settings("resumed");
  s.cancel = &cancel;
  s.progress = [&](const char*, std::size_t done, std::size_t) { cancel = done >= 1; };
  EXPECT_EQ(message_of(s), "cancelled");
  EXPECT_NE(slurp(root_ / "resumed" / "manifest.json").find("\"complete\": false"), std::string::npos);
  EXPECT_FALSE(fs::exists(root_ / "resumed" / "panes.csv"));
  s.cancel = nullptr;
  s.progress = nullptr;
  EXPECT_NE(message_of(s).find("already holds a time-lapse (manifest.json): use --resume"), std::string::npos);
  s.resume = true;
  run_timelapse(s);
  EXPECT_EQ(slurp(root_ / "resumed" / "panes.csv"), slurp(root_ / "full" / "panes.csv"));
  EXPECT_EQ(slurp(root_ / "resumed" / "panes.svg"), slurp(root_ / "full" / "panes.svg"));
  EXPECT_NE(slurp(root_ / "resumed" / "manifest.json").find("\"complete\": true"), std::string::npos);

  TimelapseSettings other = settings("full");
  other.resume = true;
  other.step = {std::chrono::minutes{5}, "5min"};
  EXPECT_NE(message_of(other).find("does not match this run: step = \"10min\"; this run has \"5min\""), std::string::npos);
}

TEST_F(Timelapse, MergedShardsEqualOneRun) {
  run_timelapse(settings("full"));
  for (int i = 0; i < 2; ++i) {
    TimelapseSettings s = settings("s" + std::to_string(i));
    s.shard = Shard{i, 2};
    run_timelapse(s);
  }
  // A shard holds only its own instants: two of four.
  EXPECT_EQ(lines(root_ / "s1" / "panes.csv"), 9u);

  TimelapseSettings m;
  m.out = root_ / "merged";
  m.merge = {root_ / "s0", root_ / "s1"};
  run_timelapse(m);
  for (const char* f : {"panes.csv", "panes.svg", "heatmap.png", "sunpath.svg"})
    EXPECT_EQ(slurp(root_ / "merged" / f), slurp(root_ / "full" / f)) << f;

  TimelapseSettings part;
  part.out = root_ / "part";
  part.merge = {root_ / "s0"};
  EXPECT_NE(message_of(part).find("the shards hold 2 of 4 instants; missing 2 (indices 1, 3); shards not given: 1/2"),
            std::string::npos);
  part.merge = {root_ / "s0", root_ / "s0"};
  EXPECT_NE(message_of(part).find("shard 0/2 is given twice"), std::string::npos);
  EXPECT_FALSE(fs::exists(root_ / "part" / "manifest.json"));
  // Into a folder that holds a time-lapse: refused without --force.
  EXPECT_NE(message_of(m).find("already holds a time-lapse"), std::string::npos);
}

TEST_F(Timelapse, ForceReplacesOnlyWithACompleteRun) {
  run_timelapse(settings("out"));
  std::ofstream(root_ / "out" / "stale.txt") << "from before";
  const std::string before = slurp(root_ / "out" / "panes.csv");

  // A forced run that fails (here: cancelled after its first instant) leaves the old folder as it was.
  std::atomic<bool> cancel = false;
  TimelapseSettings s = settings("out");
  s.force = true;
  s.step = {std::chrono::minutes{5}, "5min"};
  s.cancel = &cancel;
  s.progress = [&](const char*, std::size_t done, std::size_t) { cancel = done >= 1; };
  EXPECT_EQ(message_of(s), "cancelled");
  EXPECT_TRUE(fs::exists(root_ / "out" / "stale.txt"));
  EXPECT_EQ(slurp(root_ / "out" / "panes.csv"), before);
  EXPECT_EQ(siblings_of("out"), 0u);  // its staging folder is gone

  // A complete forced run replaces it: nothing of the old folder remains.
  s.cancel = nullptr;
  s.progress = nullptr;
  run_timelapse(s);
  EXPECT_FALSE(fs::exists(root_ / "out" / "stale.txt"));
  EXPECT_NE(slurp(root_ / "out" / "manifest.json").find("\"step\": \"5min\""), std::string::npos);
  EXPECT_EQ(lines(root_ / "out" / "panes.csv"), 29u);
  EXPECT_EQ(siblings_of("out"), 0u);

  // --force with --resume is refused; a forced run into a missing folder simply makes it.
  s.resume = true;
  EXPECT_NE(message_of(s).find("--force and --resume exclude each other"), std::string::npos);
  TimelapseSettings fresh = settings("fresh/");
  fresh.force = true;
  run_timelapse(fresh);
  EXPECT_EQ(slurp(root_ / "fresh" / "panes.csv"), before);
}

TEST_F(Timelapse, ForcedMergeThatFailsKeepsTheOldFolder) {
  for (int i = 0; i < 2; ++i) {
    TimelapseSettings s = settings("s" + std::to_string(i));
    s.shard = Shard{i, 2};
    run_timelapse(s);
  }
  fs::create_directories(root_ / "out");
  std::ofstream(root_ / "out" / "manifest.json") << "{}";
  TimelapseSettings m;
  m.out = root_ / "out";
  m.force = true;
  m.merge = {root_ / "s0"};  // a gap: the merge fails after the folder check
  EXPECT_NE(message_of(m).find("missing 2"), std::string::npos);
  EXPECT_EQ(slurp(root_ / "out" / "manifest.json"), "{}");
  EXPECT_EQ(siblings_of("out"), 0u);
  m.merge = {root_ / "s0", root_ / "s1"};
  run_timelapse(m);
  EXPECT_NE(slurp(root_ / "out" / "manifest.json").find("\"merged_from\""), std::string::npos);
  EXPECT_EQ(siblings_of("out"), 0u);
}

}  // namespace
}  // namespace vitrail::app
