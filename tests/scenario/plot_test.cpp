// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Plots of trace CSVs (bridge/scenario/plot.h), read back from the SVG gnuplot draws: one
// line per column per panel at the height its data says, the titles, legends and dashed
// limits a person reads; PNGs of the requested size; errors that say what is wrong.
// gnuplot is required (scripts/install-deps.sh installs gnuplot-nox): without it these
// tests fail and Plot's error says to install it.
#include "plot.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>
#include "scenario/test_files.h"

#ifndef ENLIVEN_TEST_OUTPUT_DIR
#define ENLIVEN_TEST_OUTPUT_DIR "."
#endif
#ifndef ENLIVEN_SOURCE_DIR
#define ENLIVEN_SOURCE_DIR "."
#endif

namespace enliven::scenario {
namespace {

using test::OutputPath;
using test::ReadAll;

namespace fs = std::filesystem;

const std::string kFixture =
    std::string(ENLIVEN_SOURCE_DIR) + "/tests/scenario/data/small_trace.csv";

// Sets an environment variable for one test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      setenv(name, value, 1);
    else
      unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_, old_->c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// ---------------------------------------------------------------------------------------
// What gnuplot 5.4's SVG terminal draws, read back. Each plotted column or limit is a
// <g id="gnuplot_plot_<N><panel letter>"> holding its legend text (when titled) and one
// path whose first segment is the legend's line sample; the axes' tick marks are paths
// followed by their label. Written against gnuplot 5.4 (Debian 12): if a later gnuplot
// draws differently, these readers fail loudly rather than pass.

struct Point {
  double x, y;
};
using Segment = std::vector<Point>;

struct Element {
  std::string legend;  // "" when notitle
  bool dashed = false;
  std::vector<Segment> segments;  // segments[0] is the legend sample when titled
};

struct Tick {
  double pixel;
  double value;
};

struct SvgPanel {
  std::string letter;
  std::vector<Element> elements;
  std::vector<Tick> x_ticks, y_ticks;
};

std::vector<Segment> ParsePathData(const std::string& d) {
  std::vector<Segment> segments;
  size_t i = 0;
  while (i < d.size()) {
    const char c = d[i];
    if (c != 'M' && c != 'L') {
      ++i;
      continue;
    }
    char* end = nullptr;
    const double x = std::strtod(d.c_str() + i + 1, &end);
    if (*end != ',') break;
    const double y = std::strtod(end + 1, &end);
    if (c == 'M' || segments.empty()) segments.emplace_back();
    segments.back().push_back({x, y});
    i = static_cast<size_t>(end - d.c_str());
  }
  return segments;
}

struct SvgPath {
  std::string d;
  bool dashed = false;
  size_t end = 0;  // just after "/>"
};

std::optional<SvgPath> ParsePathAt(const std::string& svg, size_t at) {
  const size_t close = svg.find("/>", at);
  if (close == std::string::npos) return std::nullopt;
  const std::string tag = svg.substr(at, close - at);
  const size_t d = tag.find("d='");
  if (d == std::string::npos) return std::nullopt;
  SvgPath p;
  p.d = tag.substr(d + 3, tag.find('\'', d + 3) - d - 3);
  p.dashed = tag.find("stroke-dasharray") != std::string::npos;
  p.end = close + 2;
  return p;
}

bool ParseNumber(std::string text, double* v) {
  text.erase(0, text.find_first_not_of(" \t"));
  text.erase(text.find_last_not_of(" \t") + 1);
  if (text.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(text.c_str(), &end);
  return *end == '\0';
}

std::vector<SvgPanel> ReadSvgPanels(const std::string& svg) {
  std::vector<SvgPanel> panels;
  std::vector<Tick> x_ticks, y_ticks;  // drawn before the plots of the panel they belong to
  const std::string group_tag = "<g id=\"gnuplot_plot_";
  size_t pos = 0;
  for (;;) {
    const size_t group = svg.find(group_tag, pos);
    const size_t path = svg.find("<path ", pos);
    if (path == std::string::npos) break;
    if (group != std::string::npos && group < path) {
      size_t i = group + group_tag.size();
      while (i < svg.size() && std::isdigit(static_cast<unsigned char>(svg[i]))) ++i;
      std::string letter;
      while (i < svg.size() && std::islower(static_cast<unsigned char>(svg[i]))) letter += svg[i++];
      if (panels.empty() || panels.back().letter != letter) {
        panels.push_back({letter, {}, x_ticks, y_ticks});
        x_ticks.clear();
        y_ticks.clear();
      }
      const std::optional<SvgPath> p = ParsePathAt(svg, path);
      if (!p) break;
      Element e;
      const size_t text = svg.find("<text>", group);
      if (text < path) e.legend = svg.substr(text + 6, svg.find("</text>", text) - text - 6);
      e.dashed = p->dashed;
      e.segments = ParsePathData(p->d);
      panels.back().elements.push_back(std::move(e));
      pos = p->end;
      continue;
    }
    const std::optional<SvgPath> p = ParsePathAt(svg, path);
    if (!p) break;
    pos = p->end;
    // A tick mark is a path followed at once by its label's group.
    size_t next = svg.find_first_not_of(" \t\r\n", p->end);
    if (next == std::string::npos || svg.compare(next, 20, "<g transform=\"transl") != 0) continue;
    const size_t tag_end = svg.find('>', next);
    const std::string tag = svg.substr(next, tag_end - next);
    const size_t text = svg.find("<text>", tag_end);
    const size_t text_end = svg.find("</text>", text);
    double value = 0;
    if (text == std::string::npos ||
        !ParseNumber(svg.substr(text + 6, text_end - text - 6), &value))
      continue;
    const std::vector<Segment> s = ParsePathData(p->d);
    if (s.empty() || s[0].size() != 2) continue;
    if (tag.find("text-anchor=\"end\"") != std::string::npos && s[0][0].y == s[0][1].y)
      y_ticks.push_back({s[0][0].y, value});
    else if (tag.find("text-anchor=\"middle\"") != std::string::npos && s[0][0].x == s[0][1].x)
      x_ticks.push_back({s[0][0].x, value});
  }
  return panels;
}

// The value at `pixel` on an axis, from its first and last tick.
double AxisValue(const std::vector<Tick>& ticks, double pixel) {
  const Tick& a = ticks.front();
  const Tick& b = ticks.back();
  return a.value + (pixel - a.pixel) * (b.value - a.value) / (b.pixel - a.pixel);
}

struct Extent {
  double lo = INFINITY, hi = -INFINITY;
};

// The data of an element (its legend sample left out) in axis units.
void DataExtent(const SvgPanel& panel, const Element& e, Extent* x, Extent* y) {
  for (size_t s = e.legend.empty() ? 0 : 1; s < e.segments.size(); ++s)
    for (const Point& p : e.segments[s]) {
      const double vx = AxisValue(panel.x_ticks, p.x), vy = AxisValue(panel.y_ticks, p.y);
      x->lo = std::min(x->lo, vx), x->hi = std::max(x->hi, vx);
      y->lo = std::min(y->lo, vy), y->hi = std::max(y->hi, vy);
    }
}

Extent ColumnExtent(const TraceColumn& c) {
  Extent e;
  for (double v : c.values)
    if (std::isfinite(v)) e.lo = std::min(e.lo, v), e.hi = std::max(e.hi, v);
  return e;
}

size_t Count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// ---------------------------------------------------------------------------------------
// Default panels

TEST(DefaultPanels, GroupsColumnsByCharacterAndFamily) {
  TraceTable t;
  t.time = {0};
  for (const char* name :
       {"guard.weight[eyeBlinkLeft]", "guard.head_yaw_deg", "guard.input.fatigue",
        "guard.weight[jawOpen]", "guard.bone[chest.scaleY]", "guard.bone[head.rotX]",
        "guard.eye_yaw_deg[left]", "guard.eyelid_closure[right]", "guard.breath_signal",
        "guard.gaze_on_target", "guard.emotion_score[joy]", "guard.pspi", "guard.bone[spine.posY]",
        "guard.bone[chest.rotZ]", "guard.grip_curl_deg[left]", "merchant.head_pitch_deg",
        "input.target"})
    t.columns.push_back({name, {0}, {}});
  t.columns[1].limits = {-60, 60};
  t.columns[15].limits = {-30, 60};
  const std::vector<PlotPanel> panels = DefaultPanels(t);
  struct Expected {
    std::string title, y_label;
    std::vector<std::string> labels;
    std::vector<double> limits;
  };
  const std::vector<Expected> expected = {
      {"guard: eyelids", "weight", {"weight[eyeBlinkLeft]", "eyelid_closure[right]"}, {}},
      {"guard: breathing", "", {"bone[chest.scaleY]", "breath_signal", "bone[spine.posY]"}, {}},
      {"guard: head", "deg", {"head_yaw_deg", "gaze_on_target"}, {-60, 60}},
      {"guard: eyes", "deg", {"eye_yaw_deg[left]"}, {}},
      {"guard: face", "weight", {"weight[jawOpen]", "emotion_score[joy]", "pspi"}, {}},
      {"guard: bones", "", {"bone[head.rotX]", "bone[chest.rotZ]"}, {}},
      {"guard: AI state", "", {"input.fatigue"}, {}},
      {"guard: other", "", {"grip_curl_deg[left]"}, {}},
      {"merchant: head", "deg", {"head_pitch_deg"}, {-30, 60}},
      {"AI state", "", {"input.target"}, {}},
  };
  ASSERT_EQ(panels.size(), expected.size());
  for (size_t p = 0; p < panels.size(); ++p) {
    SCOPED_TRACE(expected[p].title);
    EXPECT_EQ(panels[p].title, expected[p].title);
    EXPECT_EQ(panels[p].y_label, expected[p].y_label);
    EXPECT_EQ(panels[p].labels, expected[p].labels);
    EXPECT_EQ(panels[p].limits, expected[p].limits);
    ASSERT_EQ(panels[p].columns.size(), panels[p].labels.size());
    for (size_t k = 0; k < panels[p].columns.size(); ++k) {
      const std::string prefix =
          expected[p].title == "AI state"
              ? ""
              : expected[p].title.substr(0, expected[p].title.find(':')) + ".";
      EXPECT_EQ(panels[p].columns[k], prefix + panels[p].labels[k]);
    }
  }
}

TEST(DefaultPanels, SplitsAGroupTooLargeToRead) {
  TraceTable t;
  t.time = {0};
  for (int k = 0; k < 11; ++k)
    t.columns.push_back({"npc.weight[m" + std::to_string(k) + "]", {0}, {}});
  const std::vector<PlotPanel> panels = DefaultPanels(t);
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[0].title, "npc: face (1 of 2)");
  EXPECT_EQ(panels[1].title, "npc: face (2 of 2)");
  EXPECT_EQ(panels[0].columns.size(), kPlotMaxColumnsPerPanel);
  EXPECT_EQ(panels[1].columns.size(), 11 - kPlotMaxColumnsPerPanel);
  EXPECT_EQ(panels[1].columns.back(), "npc.weight[m10]");
}

TEST(DefaultPanels, NoColumnsNoPanels) {
  TraceTable t;
  t.time = {0, 1};
  EXPECT_TRUE(DefaultPanels(t).empty());
}

// ---------------------------------------------------------------------------------------
// Drawing

TEST(Plot, SvgHasALinePerColumnAtTheHeightOfItsData) {
  TraceTable table;
  std::string error;
  ASSERT_TRUE(ReadTraceCsv(kFixture, &table, &error)) << error;
  const std::vector<PlotPanel> panels = DefaultPanels(table);
  ASSERT_EQ(panels.size(), 6u);

  PlotRequest request;
  request.csv_path = kFixture;
  request.out_path = OutputPath(".svg");
  ASSERT_TRUE(Plot(request, &error)) << error;
  const std::string svg = ReadAll(request.out_path);

  // Well-formed enough for a browser: one document, balanced groups, the requested size.
  ASSERT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(Count(svg, "<svg"), 1u);
  EXPECT_EQ(svg.substr(svg.find_last_not_of("\n") - 5, 6), "</svg>");
  EXPECT_EQ(Count(svg, "<g ") + Count(svg, "<g>"), Count(svg, "</g>"));
  const int height = kPlotTopPixels + 6 * request.panel_height + kPlotBottomPixels;
  EXPECT_NE(svg.find("width=\"1200\" height=\"" + std::to_string(height) + "\""),
            std::string::npos);
  // The title over all panels is the CSV's.
  EXPECT_NE(svg.find("<text>small_trace: a blink, a head turn to 45 deg, tiring</text>"),
            std::string::npos);
  EXPECT_NE(svg.find("<text>time (s)</text>"), std::string::npos);

  const std::vector<SvgPanel> drawn = ReadSvgPanels(svg);
  ASSERT_EQ(drawn.size(), panels.size()) << "one drawn panel per PlotPanel";
  for (size_t p = 0; p < panels.size(); ++p) {
    const PlotPanel& panel = panels[p];
    const SvgPanel& d = drawn[p];
    SCOPED_TRACE(panel.title);
    EXPECT_NE(svg.find("<text>" + panel.title + "</text>"), std::string::npos);
    ASSERT_GE(d.y_ticks.size(), 2u);
    ASSERT_GE(d.x_ticks.size(), 2u);
    std::vector<const Element*> lines, limits;
    for (const Element& e : d.elements) (e.dashed ? limits : lines).push_back(&e);
    ASSERT_EQ(lines.size(), panel.columns.size());
    EXPECT_EQ(limits.size(), panel.limits.size());
    for (size_t k = 0; k < lines.size(); ++k) {
      SCOPED_TRACE(panel.columns[k]);
      EXPECT_EQ(lines[k]->legend, panel.labels[k]);
      Extent x, y;
      DataExtent(d, *lines[k], &x, &y);
      const Extent want = ColumnExtent(*table.Find(panel.columns[k]));
      // 0.5% of the axis: the SVG's coordinates have 2 decimals.
      const double y_tol = 0.005 * std::fabs(d.y_ticks.back().value - d.y_ticks.front().value);
      EXPECT_NEAR(y.lo, want.lo, y_tol);
      EXPECT_NEAR(y.hi, want.hi, y_tol);
      EXPECT_NEAR(x.lo, table.time.front(), 0.02);
      EXPECT_NEAR(x.hi, table.time.back(), 0.02);
    }
  }

  // The head panel: the CSV's "# limits" of the head's yaw, dashed at -60 and 60 deg,
  // named once in the legend.
  const SvgPanel& head = drawn[2];
  ASSERT_EQ(panels[2].title, "guard: head");
  std::vector<double> limit_values;
  for (const Element& e : head.elements) {
    if (!e.dashed) continue;
    Extent x, y;
    DataExtent(head, e, &x, &y);
    EXPECT_NEAR(y.lo, y.hi, 0.1);
    EXPECT_NEAR(x.lo, 0.0, 0.02);
    EXPECT_NEAR(x.hi, 4.0, 0.02);
    limit_values.push_back(std::round(y.lo));
  }
  EXPECT_EQ(limit_values, (std::vector<double>{-60, 60}));
  EXPECT_EQ(head.elements[1].legend, "limits");
  EXPECT_EQ(head.elements[2].legend, "");

  // The eyes panel: the nan at 2.5 s leaves a gap, so the line is two pieces.
  ASSERT_EQ(panels[3].title, "guard: eyes");
  ASSERT_EQ(drawn[3].elements.size(), 1u);
  EXPECT_EQ(drawn[3].elements[0].segments.size(), 3u) << "legend sample + two pieces";
}

TEST(Plot, ChosenPanelsDrawTheirColumnsWithTheCsvLimits) {
  PlotRequest request;
  request.csv_path = kFixture;
  request.out_path = OutputPath(".svg");
  request.title = "chosen";
  PlotPanel angles;
  angles.title = "angles";
  angles.columns = {"guard.head_yaw_deg", "guard.eye_yaw_deg[left]"};
  angles.limits = {-30};
  PlotPanel fatigue;
  fatigue.columns = {"guard.input.fatigue"};
  request.panels = {angles, fatigue};
  std::string error;
  ASSERT_TRUE(Plot(request, &error)) << error;
  const std::string svg = ReadAll(request.out_path);
  EXPECT_NE(svg.find("<text>chosen</text>"), std::string::npos);
  const std::vector<SvgPanel> drawn = ReadSvgPanels(svg);
  ASSERT_EQ(drawn.size(), 2u);
  // Legends are the full column names when a panel gives no labels.
  ASSERT_EQ(drawn[0].elements.size(), 5u) << "2 columns and 3 limits (-30, then the CSV's -60, 60)";
  EXPECT_EQ(drawn[0].elements[0].legend, "guard.head_yaw_deg");
  EXPECT_EQ(drawn[0].elements[1].legend, "guard.eye_yaw_deg[left]");
  for (size_t k = 2; k < 5; ++k) EXPECT_TRUE(drawn[0].elements[k].dashed) << k;
  ASSERT_EQ(drawn[1].elements.size(), 1u);
  EXPECT_EQ(drawn[1].elements[0].legend, "guard.input.fatigue");
  // The fatigue panel's axis spans its own data (0.5 .. 0.6), not the angles'.
  Extent x, y;
  DataExtent(drawn[1], drawn[1].elements[0], &x, &y);
  EXPECT_NEAR(y.lo, 0.5, 0.001);
  EXPECT_NEAR(y.hi, 0.6, 0.001);
}

TEST(Plot, PngHasTheRequestedSize) {
  PlotRequest request;
  request.csv_path = kFixture;
  request.out_path = OutputPath(".png");
  request.width = 640;
  request.panel_height = 150;
  PlotPanel p;
  p.columns = {"guard.breath_signal"};
  request.panels = {p, p};
  std::string error;
  ASSERT_TRUE(Plot(request, &error)) << error;
  const std::string png = ReadAll(request.out_path);
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  const auto be32 = [&](size_t at) {
    uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(png[at + k]);
    return v;
  };
  EXPECT_EQ(be32(16), 640u);
  EXPECT_EQ(be32(20), static_cast<uint32_t>(kPlotTopPixels + 2 * 150 + kPlotBottomPixels));
}

TEST(Plot, NamesAColumnTheCsvDoesNotHave) {
  PlotRequest request;
  request.csv_path = kFixture;
  request.out_path = OutputPath(".svg");
  fs::remove(request.out_path);
  PlotPanel p;
  p.columns = {"guard.head_yaw_deg", "guard.nope"};
  request.panels = {p};
  std::string error;
  EXPECT_FALSE(Plot(request, &error));
  EXPECT_NE(error.find("column 'guard.nope' is not in " + kFixture), std::string::npos) << error;
  EXPECT_NE(error.find("guard.head_yaw_deg"), std::string::npos) << "lists the columns: " << error;
  EXPECT_FALSE(fs::exists(request.out_path));
}

TEST(Plot, UnwritableOutputGivesTheOsReason) {
  PlotRequest request;
  request.csv_path = kFixture;
  request.out_path = OutputPath(".no_such_folder") + "/plot.svg";
  std::string error;
  EXPECT_FALSE(Plot(request, &error));
  EXPECT_NE(error.find("cannot write " + request.out_path + ": No such file or directory"),
            std::string::npos)
      << error;
  // A folder where the file should go.
  const std::string folder = OutputPath(".svg");
  fs::remove_all(folder);
  fs::create_directories(folder);
  request.out_path = folder;
  EXPECT_FALSE(Plot(request, &error));
  EXPECT_NE(error.find("Is a directory"), std::string::npos) << error;
}

TEST(Plot, OutputMustBeSvgOrPng) {
  PlotRequest request;
  request.csv_path = kFixture;
  request.out_path = OutputPath(".pdf");
  std::string error;
  EXPECT_FALSE(Plot(request, &error));
  EXPECT_NE(error.find("must end in .svg or .png"), std::string::npos) << error;
}

TEST(Plot, UnreadableCsvFails) {
  PlotRequest request;
  request.csv_path = OutputPath(".missing.csv");
  request.out_path = OutputPath(".svg");
  std::string error;
  EXPECT_FALSE(Plot(request, &error));
  EXPECT_NE(error.find("cannot read " + request.csv_path + ": No such file or directory"),
            std::string::npos)
      << error;
}

TEST(Plot, SizeOutOfRangeFails) {
  PlotRequest request;
  request.csv_path = kFixture;
  request.out_path = OutputPath(".svg");
  request.width = 100;
  std::string error;
  EXPECT_FALSE(Plot(request, &error));
  EXPECT_NE(error.find("width 100"), std::string::npos) << error;
}

TEST(Plot, MissingGnuplotSaysWhatToInstall) {
  PlotRequest request;
  request.csv_path = kFixture;
  request.out_path = OutputPath(".svg");
  std::string error;
  {
    ScopedEnv gnuplot("ENLIVEN_GNUPLOT", nullptr);
    ScopedEnv path("PATH", "/nonexistent-enliven");
    EXPECT_FALSE(Plot(request, &error));
    EXPECT_NE(error.find("gnuplot not found on PATH"), std::string::npos) << error;
    EXPECT_NE(error.find("install gnuplot-nox"), std::string::npos) << error;
  }
  {
    ScopedEnv gnuplot("ENLIVEN_GNUPLOT", "/nonexistent-enliven/gnuplot");
    EXPECT_FALSE(Plot(request, &error));
    EXPECT_NE(
        error.find("ENLIVEN_GNUPLOT=/nonexistent-enliven/gnuplot: not a program (No such file"),
        std::string::npos)
        << error;
    EXPECT_NE(error.find("gnuplot-nox"), std::string::npos) << error;
  }
}

TEST(Plot, GnuplotFailureCarriesItsMessageAndLeavesNoOutput) {
  // A stand-in gnuplot that fails the way gnuplot does: a message on stderr, non-zero exit.
  const std::string fake = OutputPath(".fake_gnuplot.sh");
  std::ofstream(fake) << "#!/bin/sh\necho \"line 7: something gnuplot did not like\" >&2\nexit 3\n";
  ASSERT_EQ(chmod(fake.c_str(), 0755), 0);
  ScopedEnv gnuplot("ENLIVEN_GNUPLOT", fake.c_str());
  // A folder of its own, so that the other tests' scripts are not in it.
  const std::string folder = OutputPath(".folder");
  fs::remove_all(folder);
  fs::create_directories(folder);
  PlotRequest request;
  request.csv_path = kFixture;
  request.out_path = folder + "/plot.svg";
  std::string error;
  EXPECT_FALSE(Plot(request, &error));
  EXPECT_NE(error.find("failed (exit status 3)"), std::string::npos) << error;
  EXPECT_NE(error.find("line 7: something gnuplot did not like"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(request.out_path));
  // Nor the script it was given.
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(Plot, GnuplotThatWritesNothingFails) {
  ScopedEnv gnuplot("ENLIVEN_GNUPLOT", "/bin/true");
  PlotRequest request;
  request.csv_path = kFixture;
  request.out_path = OutputPath(".svg");
  std::string error;
  EXPECT_FALSE(Plot(request, &error));
  EXPECT_NE(error.find("wrote nothing to " + request.out_path), std::string::npos) << error;
}

}  // namespace
}  // namespace enliven::scenario
