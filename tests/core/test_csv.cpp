// core/csv.h: the RFC 4180 reader and writer; core/text.h's message helpers; core/parallel.h.
#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/csv.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "core/text.h"

namespace vitrail {
namespace {

std::vector<std::vector<std::string>> read_all(const std::string& text, CsvOptions options = {}) {
  std::istringstream in(text);
  CsvReader reader(in, "t.csv", options);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> fields;
  while (reader.next(fields)) rows.push_back(fields);
  return rows;
}

std::string error_of(const std::string& text, CsvOptions options = {}) {
  try {
    read_all(text, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

using Rows = std::vector<std::vector<std::string>>;

TEST(Csv, ReadsQuotesEmbeddedCommasAndCrlf) {
  EXPECT_EQ(read_all("a,b\r\n1,2\r\n"), (Rows{{"a", "b"}, {"1", "2"}}));
  EXPECT_EQ(read_all("name,x\n\"Rose, north\",1\n"), (Rows{{"name", "x"}, {"Rose, north", "1"}}));
  EXPECT_EQ(read_all("\"say \"\"hi\"\"\",\"\"\n"), (Rows{{"say \"hi\"", ""}}));
  EXPECT_EQ(read_all("\"two\nlines\",x\n"), (Rows{{"two\nlines", "x"}}));
  EXPECT_EQ(read_all(" a , b \n"), (Rows{{"a", "b"}}));          // unquoted fields are trimmed
  EXPECT_EQ(read_all("\" a \",b\n"), (Rows{{" a ", "b"}}));      // quoted ones are kept
  EXPECT_EQ(read_all("a,\n\n   \nb,c"), (Rows{{"a", ""}, {"b", "c"}}));  // blank lines skipped, no final newline
}

TEST(Csv, SkipsTheUtf8ByteOrderMark) {
  EXPECT_EQ(read_all("\xEF\xBB\xBFtime,latitude\n"), (Rows{{"time", "latitude"}}));
  EXPECT_NE(error_of("\xEF\xBBxtime\n").find("byte-order mark"), std::string::npos);
}

TEST(Csv, CommentLinesWhenAsked) {
  CsvOptions o;
  o.comment = '#';
  EXPECT_EQ(read_all("# source\nwavelength,v\n#x\n1,2\n", o), (Rows{{"wavelength", "v"}, {"1", "2"}}));
  EXPECT_EQ(read_all("#x,1\n"), (Rows{{"#x", "1"}}));  // without a comment character, '#' is text
}

TEST(Csv, NamesTheLineOfEachError) {
  EXPECT_NE(error_of("a\n\"open\n\n").find("t.csv:2: a quoted field is not closed"), std::string::npos) << error_of("a\n\"open\n\n");
  EXPECT_NE(error_of("a\n\"x\"y\n").find("t.csv:2: field 1: text after a closing quote"), std::string::npos);
  EXPECT_NE(error_of("a\nx\"y\n").find("t.csv:2: field 1: a '\"' inside an unquoted field"), std::string::npos);
  EXPECT_NE(error_of(std::string("a\nx\0y\n", 6)).find("t.csv:2: the file holds a NUL byte"), std::string::npos);
  // Lines are counted through quoted line breaks.
  EXPECT_NE(error_of("\"a\nb\",c\nd\"\n").find("t.csv:3:"), std::string::npos);
}

TEST(Csv, CapsTheRecordLength) {
  CsvOptions o;
  o.max_record_bytes = 1024;
  EXPECT_NO_THROW(read_all(std::string(1024, 'x') + "\n", o));
  const std::string m = error_of("ok\n" + std::string(5000, 'x'), o);
  EXPECT_NE(m.find("t.csv:2: the record is longer than the limit of 1 KiB"), std::string::npos) << m;
  // The default cap: 1 MiB (a file with no line break, such as /dev/zero, stops there).
  EXPECT_NE(error_of(std::string((1 << 20) + 10, 'z')).find("limit of 1 MiB"), std::string::npos);
}

TEST(Csv, OpenRefusesADirectoryAndAMissingFile) {
  EXPECT_THROW(CsvReader::open("/", "batch file"), InputError);
  try {
    CsvReader::open("/nonexistent/x.csv", "batch file");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.csv: cannot open the batch file"), std::string::npos) << e.what();
  }
}

TEST(Csv, HeaderLooksUpColumnsByName) {
  const CsvHeader h({"time", "latitude", "longitude"}, "b.csv:1");
  EXPECT_EQ(h.require("longitude"), 2u);
  EXPECT_FALSE(h.find("elevation"));
  try {
    h.require("pressure");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "b.csv:1: the header lacks the column 'pressure'");
  }
  try {
    CsvHeader({"a", "b", "a"}, "b.csv:1");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "b.csv:1: column 'a': the column appears twice (columns 1 and 3)");
  }
  EXPECT_THROW(CsvHeader({"a", ""}, "b.csv:1"), InputError);
}

TEST(Csv, WriterQuotesOnlyWhatMustBeQuoted) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
  EXPECT_EQ(csv_field(" pad"), "\" pad\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_row({"a", "b,c", ""}), "a,\"b,c\",\n");
}

TEST(Csv, LongNamesAndHostileFieldsRoundTrip) {
  std::mt19937 rng(7);
  const std::string alphabet = "ab ,\"\r\n\txé";
  std::vector<std::vector<std::string>> rows;
  std::string text;
  for (int r = 0; r < 200; ++r) {
    std::vector<std::string> row;
    for (int c = 0; c < 5; ++c) {
      std::string f;
      const int len = r == 0 && c == 0 ? 600 : static_cast<int>(rng() % 40);  // a 600-character name (5.10)
      for (int k = 0; k < len; ++k) f += alphabet[rng() % alphabet.size()];
      row.push_back(f);
    }
    text += csv_row(row);
    // What the reader gives back: unquoted fields lose their blanks, so the writer quotes those.
    rows.push_back(row);
  }
  const Rows back = read_all(text);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) EXPECT_EQ(back[r], rows[r]) << "row " << r;
  // Written again, the bytes are the same: a merge re-writing rows it read keeps them identical.
  std::string again;
  for (const auto& row : back) again += csv_row(row);
  EXPECT_EQ(again, text);
}

TEST(Csv, BoundedLineReader) {
  std::istringstream in("v 1 2 3\r\n" + std::string(100, 'x') + "\n");
  std::string line;
  ASSERT_TRUE(read_bounded_line(in, line, 64, "m.obj", 1));
  EXPECT_EQ(line, "v 1 2 3");
  try {
    read_bounded_line(in, line, 64, "m.obj", 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "m.obj:2: the line is longer than the limit of 64 bytes");
  }
}

TEST(Text, ClipsEchoedInputAndSuggestsInLinearTime) {
  EXPECT_EQ(clip_for_message("short"), "short");
  const std::string big(2'000'000, 'Z');
  const std::string clipped = clip_for_message(big);
  EXPECT_LT(clipped.size(), 200u);
  EXPECT_NE(clipped.find("(2000000 bytes)"), std::string::npos);
  EXPECT_EQ(clip_for_message("ééé", 3), "é...(6 bytes)");  // never half a UTF-8 sequence
  const std::vector<std::string> zones = {"Europe/Prague", "Europe/Paris"};
  EXPECT_EQ(closest_match("Europe/Prag", zones), "Europe/Prague");
  EXPECT_FALSE(closest_match(big, zones));  // no 2 MB edit distance
  EXPECT_FALSE(closest_match("Europe/Pragueeeeeeeeeeeeeeeeeeeeeeeeeee", zones));
}

TEST(Text, RoundTripReadsBackExactly) {
  for (double v : {431.0749999999999, 0.1, 1e-300, 123456789.123456789, -2.5}) {
    EXPECT_EQ(*parse_double(round_trip(v)), v) << round_trip(v);
  }
}

TEST(Parallel, ExceptionsReachTheCaller) {
  std::atomic<int> ran{0};
  try {
    parallel_for(10000, [&](std::size_t i) {
      ++ran;
      if (i == 1234) throw std::runtime_error("pane 1234 failed");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "pane 1234 failed");
  }
  EXPECT_GE(ran.load(), 1);
  // An InputError keeps its type.
  EXPECT_THROW(parallel_for(64, [](std::size_t i) { if (i == 63) throw InputError("bad"); }), InputError);
  EXPECT_THROW(parallel_for(64, [](std::size_t) { throw InputError("bad"); }, 2), InputError);
}

TEST(Parallel, VisitsEveryIndexOnceOnPersistentThreads) {
  std::vector<std::atomic<int>> seen(5000);
  parallel_for(seen.size(), [&](std::size_t i) { ++seen[i]; });
  for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i].load(), 1) << i;
  // A thread started per call would construct its thread_local afresh in every call: 200 calls on
  // a pool construct it at most once per worker.
  static std::atomic<int> constructed{0};
  struct Probe {
    Probe() { ++constructed; }
  };
  for (int call = 0; call < 200; ++call)
    parallel_for(64, [](std::size_t) {
      thread_local Probe probe;
      (void)probe;
    });
  EXPECT_LE(constructed.load(), static_cast<int>(std::thread::hardware_concurrency()) + 2);
  parallel_for(0, [](std::size_t) { FAIL(); });
}

// The grid-accelerated self-intersection test finds what the all-pairs scan finds, with the same
// first pair of edges.
TEST(Polygon, SelfIntersectionMatchesTheAllPairsScan) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = 65 + rng() % 200;
    Polygon p;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = 2 * 3.141592653589793 * static_cast<double>(i) / static_cast<double>(n);
      const double r = trial % 3 == 0 ? 1.0 + 0.3 * u(rng) : 1.0;
      p.push_back({r * std::cos(a), r * std::sin(a)});
    }
    if (trial % 2 == 1) std::swap(p[rng() % n], p[rng() % n]);  // usually crossing
    // The reference: the scan polygon_problem did before.
    std::string expected;
    for (std::size_t i = 0; i < n && expected.empty(); ++i)
      for (std::size_t j = i + 1; j < n && expected.empty(); ++j) {
        if (j == i + 1 || (i == 0 && j == n - 1)) continue;
        Polygon seg = {p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]};
        // segments_intersect is internal: ask polygon_problem about the 4-gon a-b-d-c? Use the
        // orientation test directly instead.
        const auto cross = [](glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; };
        const glm::dvec2 a = seg[0], b = seg[1], c = seg[2], d = seg[3];
        const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
        if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
          expected = "is self-intersecting (edges " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " cross)";
      }
    const auto problem = polygon_problem(p);
    if (expected.empty()) {
      if (problem) {
        EXPECT_EQ(problem->find("self-intersecting"), std::string::npos) << *problem;
      }
    } else {
      ASSERT_TRUE(problem) << trial;
      EXPECT_EQ(*problem, expected) << trial;
    }
  }
}

TEST(Polygon, GeometryIsBounded) {
  const Polygon huge = {{-1e300, -1e300}, {1e300, -1e300}, {0, 1e300}};
  ASSERT_TRUE(polygon_problem(huge));
  EXPECT_NE(polygon_problem(huge)->find("beyond the limit of 1000 m"), std::string::npos);
  // A large valid outline still samples and terminates.
  const Polygon big = {{-999, -999}, {999, -999}, {999, 999}, {-999, 999}};
  EXPECT_FALSE(polygon_problem(big));
  EXPECT_GE(stratified_points(big, 16, 0.01, 1).size(), 12u);
}

}  // namespace
}  // namespace vitrail
