// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The trace CSV (bridge/scenario/trace_csv.h): what is written reads back, and a file that
// is not a trace fails with the line that is wrong.
#include "trace_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include "scenario/test_files.h"

#ifndef ENLIVEN_TEST_OUTPUT_DIR
#define ENLIVEN_TEST_OUTPUT_DIR "."
#endif

namespace enliven::scenario {
namespace {

using test::OutputPath;

namespace fs = std::filesystem;

std::string WriteText(const std::string& text) {
  const std::string path = OutputPath(".csv");
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The error ReadTraceCsv gives for `text`, which must not read.
std::string ReadError(const std::string& text) {
  const std::string path = WriteText(text);
  TraceTable table;
  std::string error;
  EXPECT_FALSE(ReadTraceCsv(path, &table, &error)) << "read:\n" << text;
  EXPECT_EQ(error.rfind(path, 0), 0u) << "the error names the file: " << error;
  return error;
}

TraceTable SampleTable() {
  TraceTable t;
  t.title = "tests/scenarios/tired.json";
  // 1000 s in at 60 fps: frames 1/60 s apart must stay apart.
  t.time = {0.0, 1.0 / 60.0, 1000.0, 1000.0 + 1.0 / 60.0};
  t.columns.push_back({"guard.weight[eyeBlinkLeft]", {0.0, 0.25, 1.0, 0.123456789}, {}});
  t.columns.push_back({"guard.head_yaw_deg", {-59.5, 0.0, 60.0, 12.5}, {-60.0, 60.0}});
  t.columns.push_back({"guard.bone[chest.scaleY]", {1.0, 1.00312, NAN, 1e-9}, {}});
  t.columns.push_back({"guard.input.fatigue", {0.9, 0.9, 0.9, -0.0}, {}});
  return t;
}

TEST(TraceCsv, RoundTripKeepsTitleNamesLimitsAndNan) {
  const TraceTable in = SampleTable();
  const std::string path = OutputPath(".csv");
  std::string error;
  ASSERT_TRUE(WriteTraceCsv(path, in, &error)) << error;
  TraceTable out;
  ASSERT_TRUE(ReadTraceCsv(path, &out, &error)) << error;
  EXPECT_EQ(out.title, in.title);
  ASSERT_EQ(out.time.size(), in.time.size());
  for (size_t r = 0; r < in.time.size(); ++r) EXPECT_NEAR(out.time[r], in.time[r], 1e-6) << r;
  EXPECT_LT(out.time[2], out.time[3]);
  ASSERT_EQ(out.columns.size(), in.columns.size());
  for (size_t c = 0; c < in.columns.size(); ++c) {
    const TraceColumn& a = in.columns[c];
    const TraceColumn& b = out.columns[c];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.limits, a.limits) << a.name;
    ASSERT_EQ(b.values.size(), a.values.size());
    for (size_t r = 0; r < a.values.size(); ++r) {
      if (std::isnan(a.values[r])) {
        EXPECT_TRUE(std::isnan(b.values[r])) << a.name << " row " << r;
      } else {
        // 6 significant digits.
        EXPECT_NEAR(b.values[r], a.values[r], 5e-6 * std::fabs(a.values[r]))
            << a.name << " row " << r;
      }
    }
  }
  // Values that 6 digits hold come back exactly.
  EXPECT_EQ(out.columns[1].values[0], -59.5);
  EXPECT_EQ(out.columns[2].values[1], 1.00312);
}

TEST(TraceCsv, WritesTheDocumentedText) {
  TraceTable t;
  t.title = "two\nlines";
  t.time = {0.0, 0.5, 1000.0 + 1.0 / 60.0};
  // A negative nan (0 * -inf gives one) is still written "nan".
  t.columns.push_back({"a.head_yaw_deg", {1.0, NAN, -NAN}, {-60.0, 60.0}});
  const std::string path = OutputPath(".csv");
  std::string error;
  ASSERT_TRUE(WriteTraceCsv(path, t, &error)) << error;
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text,
            "# enliven trace: two lines\n"
            "# limits a.head_yaw_deg -60 60\n"
            "time_s,a.head_yaw_deg\n"
            "0,1\n"
            "0.5,nan\n"
            "1000.016667,nan\n");
}

TEST(TraceCsv, FindsColumnsByName) {
  const TraceTable t = SampleTable();
  ASSERT_NE(t.Find("guard.head_yaw_deg"), nullptr);
  EXPECT_EQ(t.Find("guard.head_yaw_deg")->limits.size(), 2u);
  EXPECT_EQ(t.Find("guard.head_yaw"), nullptr);
  EXPECT_EQ(t.Find("time_s"), nullptr);
}

TEST(TraceCsv, ReadsHandWrittenFiles) {
  // CRLF, comments anywhere, limits before the header, spaces around numbers, "nan", a
  // trailing blank line.
  const std::string path = WriteText(
      "# made by hand\r\n"
      "# limits x.head_yaw_deg -45  45\r\n"
      "time_s,x.head_yaw_deg,x.weight[jawOpen]\r\n"
      "0, 1.5 ,nan\r\n"
      "# a note between rows\r\n"
      "0.1,-2e1,0.25\r\n"
      "\r\n");
  TraceTable t;
  std::string error;
  ASSERT_TRUE(ReadTraceCsv(path, &t, &error)) << error;
  EXPECT_EQ(t.title, "");
  ASSERT_EQ(t.time, (std::vector<double>{0.0, 0.1}));
  ASSERT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.columns[0].values, (std::vector<double>{1.5, -20.0}));
  EXPECT_EQ(t.columns[0].limits, (std::vector<double>{-45.0, 45.0}));
  EXPECT_TRUE(std::isnan(t.columns[1].values[0]));
  EXPECT_EQ(t.columns[1].name, "x.weight[jawOpen]");
}

TEST(TraceCsv, HeaderMustStartWithTime) {
  const std::string e = ReadError("# enliven trace: t\nt,a\n0,1\n");
  EXPECT_NE(e.find(":2: the header must start with time_s, not 't'"), std::string::npos) << e;
}

TEST(TraceCsv, RowWithTooFewFieldsNamesItsLine) {
  const std::string e = ReadError("time_s,a,b\n0,1,2\n0.1,1\n");
  EXPECT_NE(e.find(":3: 2 fields, the header has 3"), std::string::npos) << e;
}

TEST(TraceCsv, RowWithTooManyFieldsNamesItsLine) {
  const std::string e = ReadError("time_s,a\n0,1\n0.1,1,2\n");
  EXPECT_NE(e.find(":3: 3 fields, the header has 2"), std::string::npos) << e;
}

TEST(TraceCsv, NumberWithTrailingTextNamesItsLine) {
  const std::string e = ReadError("time_s,a\n0,1\n0.1,1.5x\n");
  EXPECT_NE(e.find(":3: 'a': '1.5x' is not a number"), std::string::npos) << e;
}

TEST(TraceCsv, EmptyFieldIsNotANumber) {
  const std::string e = ReadError("time_s,a,b\n0,,1\n");
  EXPECT_NE(e.find(":2: 'a': '' is not a number"), std::string::npos) << e;
}

TEST(TraceCsv, TimeMustBeFinite) {
  const std::string e = ReadError("time_s,a\n0,1\nnan,1\n");
  EXPECT_NE(e.find(":3: time_s 'nan' is not a finite number"), std::string::npos) << e;
}

TEST(TraceCsv, DuplicateColumnNamesItsLine) {
  const std::string e = ReadError("# x\ntime_s,a,b,a\n");
  EXPECT_NE(e.find(":2: column 'a' appears twice"), std::string::npos) << e;
}

TEST(TraceCsv, UnnamedColumnNamesItsLine) {
  const std::string e = ReadError("time_s,a,\n");
  EXPECT_NE(e.find(":1: column 3 has no name"), std::string::npos) << e;
}

TEST(TraceCsv, LimitsOfAnUnknownColumnNameTheirLine) {
  const std::string e = ReadError("time_s,a\n0,1\n# limits b -1 1\n");
  EXPECT_NE(e.find(":3: '# limits' of 'b', which is not a column"), std::string::npos) << e;
}

TEST(TraceCsv, LimitsMustBeNumbers) {
  const std::string e = ReadError("# limits a -1 one\ntime_s,a\n");
  EXPECT_NE(e.find(":1: limit 'one' of 'a' is not a number"), std::string::npos) << e;
}

TEST(TraceCsv, LimitsNeedAValue) {
  const std::string e = ReadError("time_s,a\n# limits a\n");
  EXPECT_NE(e.find(":2: '# limits' needs a column and at least one value"), std::string::npos) << e;
}

TEST(TraceCsv, BlankLineInsideTheRowsNamesItsLine) {
  const std::string e = ReadError("time_s,a\n0,1\n\n0.1,2\n");
  EXPECT_NE(e.find(":3: empty line inside the trace"), std::string::npos) << e;
}

TEST(TraceCsv, FileWithoutHeaderFails) {
  const std::string e = ReadError("# only a comment\n");
  EXPECT_NE(e.find("no header line"), std::string::npos) << e;
}

TEST(TraceCsv, MissingFileGivesTheOsReason) {
  TraceTable t;
  std::string error;
  EXPECT_FALSE(ReadTraceCsv(OutputPath(".missing.csv"), &t, &error));
  EXPECT_NE(error.find("cannot read"), std::string::npos) << error;
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
}

TEST(TraceCsv, FolderGivesTheOsReason) {
  TraceTable t;
  std::string error;
  EXPECT_FALSE(ReadTraceCsv(ENLIVEN_TEST_OUTPUT_DIR, &t, &error));
  EXPECT_NE(error.find("Is a directory"), std::string::npos) << error;
}

TEST(TraceCsv, UnwritablePathGivesTheOsReason) {
  std::string error;
  const std::string path = OutputPath(".no_such_folder") + "/trace.csv";
  EXPECT_FALSE(WriteTraceCsv(path, SampleTable(), &error));
  EXPECT_NE(error.find("cannot write " + path + ": No such file or directory"), std::string::npos)
      << error;
  EXPECT_FALSE(WriteTraceCsv(ENLIVEN_TEST_OUTPUT_DIR, SampleTable(), &error));
  EXPECT_NE(error.find("Is a directory"), std::string::npos) << error;
}

TEST(TraceCsv, ColumnOfTheWrongLengthIsNotWritten) {
  TraceTable t = SampleTable();
  t.columns[1].values.pop_back();
  std::string error;
  const std::string path = OutputPath(".csv");
  fs::remove(path);
  EXPECT_FALSE(WriteTraceCsv(path, t, &error));
  EXPECT_NE(error.find("'guard.head_yaw_deg' has 3 values for 4 rows"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(path));
}

TEST(TraceCsv, NameWithACommaIsNotWritten) {
  TraceTable t = SampleTable();
  t.columns[0].name = "a,b";
  std::string error;
  EXPECT_FALSE(WriteTraceCsv(OutputPath(".csv"), t, &error));
  EXPECT_NE(error.find("'a,b'"), std::string::npos) << error;
}

}  // namespace
}  // namespace enliven::scenario
