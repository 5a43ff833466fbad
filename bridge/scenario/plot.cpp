// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "plot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string_view>

extern char** environ;

namespace enliven::scenario {
namespace {

bool Fail(std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return false;
}

std::string Quoted(std::string_view s) {
  std::string q = "'";
  q.append(s).append("'");
  return q;
}

// ---------------------------------------------------------------------------------------
// Default panels

enum class Group { kEyelids, kBreathing, kHead, kEyes, kFace, kBones, kInputs, kOther, kCount };

struct GroupInfo {
  const char* title;
  const char* y_label;
};

constexpr GroupInfo kGroups[] = {
    {"eyelids", "weight"}, {"breathing", ""}, {"head", "deg"},  {"eyes", "deg"},
    {"face", "weight"},    {"bones", ""},     {"AI state", ""}, {"other", ""},
};
static_assert(sizeof kGroups / sizeof kGroups[0] == static_cast<size_t>(Group::kCount));

bool StartsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

// "guard.bone[chest.scaleY]" -> "guard", "bone[chest.scaleY]": the first dot outside
// brackets ends the character. The scenario's own inputs may come without one.
void SplitCharacter(const std::string& name, std::string* character, std::string* measure) {
  int depth = 0;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '[') ++depth;
    if (name[i] == ']') --depth;
    if (name[i] == '.' && depth == 0) {
      if (name.compare(0, i, "input") == 0) break;
      *character = name.substr(0, i);
      *measure = name.substr(i + 1);
      return;
    }
  }
  character->clear();
  *measure = name;
}

// Breathing shows in the chest and spine bones' scale and position (docs/breathing.md).
bool IsBreathingBone(std::string_view measure) {
  if (!StartsWith(measure, "bone[") || measure.back() != ']') return false;
  const std::string_view inner = measure.substr(5, measure.size() - 6);
  const size_t dot = inner.rfind('.');
  if (dot == std::string_view::npos) return false;
  std::string role(inner.substr(0, dot));
  for (char& c : role) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::string_view channel = inner.substr(dot + 1);
  return (role.find("chest") != std::string::npos || role.find("spine") != std::string::npos) &&
         (StartsWith(channel, "pos") || StartsWith(channel, "scale"));
}

Group GroupOf(const std::string& measure) {
  if (StartsWith(measure, "weight[eyeBlink") || StartsWith(measure, "eyelid_closure"))
    return Group::kEyelids;
  if (StartsWith(measure, "breath") || IsBreathingBone(measure)) return Group::kBreathing;
  if (StartsWith(measure, "head_") || StartsWith(measure, "gaze_")) return Group::kHead;
  if (StartsWith(measure, "eye_")) return Group::kEyes;
  if (StartsWith(measure, "weight[") || StartsWith(measure, "emotion_score") ||
      StartsWith(measure, "pspi"))
    return Group::kFace;
  if (StartsWith(measure, "bone[")) return Group::kBones;
  if (StartsWith(measure, "input.")) return Group::kInputs;
  return Group::kOther;
}

void AddLimits(const std::vector<double>& from, std::vector<double>* to) {
  for (double v : from)
    if (std::find(to->begin(), to->end(), v) == to->end()) to->push_back(v);
}

// ---------------------------------------------------------------------------------------
// Finding and running gnuplot

bool IsExecutableFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

bool FindGnuplot(std::string* path, std::string* error) {
  const char* env = std::getenv("ENLIVEN_GNUPLOT");
  const std::string name = env && *env ? env : "gnuplot";
  if (name.find('/') != std::string::npos) {
    if (IsExecutableFile(name)) {
      *path = name;
      return true;
    }
    const int reason = ::access(name.c_str(), X_OK) == 0 ? EISDIR : errno;
    return Fail(error, "ENLIVEN_GNUPLOT=" + name + ": not a program (" + std::strerror(reason) +
                           "); unset it to use gnuplot from PATH (Debian: install gnuplot-nox)");
  }
  const char* path_env = std::getenv("PATH");
  const std::string dirs = path_env ? path_env : "/usr/bin:/bin";
  for (size_t start = 0; start <= dirs.size();) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    // An empty entry means the current folder. Appended: GCC 12 gives a false -Wrestrict
    // on assigning "." or on "literal" + std::string here.
    std::string candidate = end > start ? dirs.substr(start, end - start) : std::string(1, '.');
    start = end + 1;
    candidate.append("/").append(name);
    if (IsExecutableFile(candidate)) {
      *path = candidate;
      return true;
    }
  }
  std::string message = name;
  message.append(
      " not found on PATH: enliven plot draws with gnuplot; install gnuplot-nox "
      "(scripts/install-deps.sh does) or set ENLIVEN_GNUPLOT to the program");
  return Fail(error, message);
}

// Runs `program script`, stdin from /dev/null, stdout and stderr into `*output`.
bool Run(const std::string& program, const std::string& script, std::string* output, int* status,
         std::string* error) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    return Fail(error, std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 2);
  std::string arg0 = program, arg1 = script;
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (spawned != 0) {
    ::close(pipe_fds[0]);
    return Fail(error, "cannot run " + program + ": " + std::strerror(spawned));
  }
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n > 0) {
      output->append(buffer, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(pipe_fds[0]);
  while (::waitpid(pid, status, 0) < 0) {
    if (errno != EINTR) return Fail(error, "waiting for " + program + ": " + std::strerror(errno));
  }
  return true;
}

// Removes a file when it goes out of scope unless kept.
struct RemoveOnExit {
  std::string path;
  ~RemoveOnExit() {
    if (!path.empty()) std::remove(path.c_str());
  }
};

// ---------------------------------------------------------------------------------------
// The gnuplot script

// A gnuplot single-quoted string: no escapes but '' for a quote; one line.
std::string GnuplotString(std::string_view s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q.append("''");
    else
      q.push_back(c == '\n' || c == '\r' ? ' ' : c);
  }
  q.push_back('\'');
  return q;
}

std::string Number(double v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

// [lo, hi] holding every finite value and limit, 5% wider on each side, never empty.
void YRange(const TraceTable& table, const std::vector<size_t>& columns,
            const std::vector<double>& limits, double* lo, double* hi) {
  *lo = std::numeric_limits<double>::infinity();
  *hi = -*lo;
  for (size_t c : columns)
    for (double v : table.columns[c].values)
      if (std::isfinite(v)) *lo = std::min(*lo, v), *hi = std::max(*hi, v);
  for (double v : limits)
    if (std::isfinite(v)) *lo = std::min(*lo, v), *hi = std::max(*hi, v);
  if (*lo > *hi) {
    *lo = -1, *hi = 1;
    return;
  }
  const double pad = *hi > *lo ? 0.05 * (*hi - *lo) : std::max(0.5, 0.1 * std::fabs(*lo));
  *lo -= pad;
  *hi += pad;
}

bool EndsWithNoCase(const std::string& s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i])
      return false;
  return true;
}

std::string ColumnList(const TraceTable& table) {
  std::string list;
  const size_t shown = std::min<size_t>(table.columns.size(), 12);
  for (size_t c = 0; c < shown; ++c) list.append(c ? ", " : "").append(table.columns[c].name);
  if (shown < table.columns.size())
    list.append(", ... (").append(std::to_string(table.columns.size())).append(" in all)");
  return list.empty() ? "none" : list;
}

}  // namespace

std::vector<PlotPanel> DefaultPanels(const TraceTable& table) {
  struct Bucket {
    std::string character;
    std::vector<size_t> by_group[static_cast<size_t>(Group::kCount)];
  };
  std::vector<Bucket> buckets;  // in the order characters first appear
  std::vector<std::string> measures(table.columns.size());
  for (size_t c = 0; c < table.columns.size(); ++c) {
    std::string character;
    SplitCharacter(table.columns[c].name, &character, &measures[c]);
    auto it = std::find_if(buckets.begin(), buckets.end(),
                           [&](const Bucket& b) { return b.character == character; });
    if (it == buckets.end()) it = buckets.insert(buckets.end(), Bucket{character, {}});
    it->by_group[static_cast<size_t>(GroupOf(measures[c]))].push_back(c);
  }
  std::vector<PlotPanel> panels;
  for (const Bucket& b : buckets) {
    for (size_t g = 0; g < static_cast<size_t>(Group::kCount); ++g) {
      const std::vector<size_t>& columns = b.by_group[g];
      const size_t parts = (columns.size() + kPlotMaxColumnsPerPanel - 1) / kPlotMaxColumnsPerPanel;
      for (size_t part = 0; part < parts; ++part) {
        PlotPanel panel;
        panel.title = b.character.empty() ? std::string() : b.character + ": ";
        panel.title.append(kGroups[g].title);
        if (parts > 1)
          panel.title.append(" (")
              .append(std::to_string(part + 1))
              .append(" of ")
              .append(std::to_string(parts))
              .append(")");
        panel.y_label = kGroups[g].y_label;
        const size_t end = std::min(columns.size(), (part + 1) * kPlotMaxColumnsPerPanel);
        for (size_t k = part * kPlotMaxColumnsPerPanel; k < end; ++k) {
          const TraceColumn& column = table.columns[columns[k]];
          panel.columns.push_back(column.name);
          panel.labels.push_back(measures[columns[k]]);
          AddLimits(column.limits, &panel.limits);
        }
        panels.push_back(std::move(panel));
      }
    }
  }
  return panels;
}

bool Plot(const PlotRequest& request, std::string* error) {
  const bool svg = EndsWithNoCase(request.out_path, ".svg");
  if (!svg && !EndsWithNoCase(request.out_path, ".png"))
    return Fail(error,
                "plot output " + Quoted(request.out_path) + ": the name must end in .svg or .png");
  if (request.width < 320 || request.width > 10000)
    return Fail(error, "plot width " + std::to_string(request.width) + " is not in 320..10000");
  if (request.panel_height < 100 || request.panel_height > 2000)
    return Fail(error, "plot panel height " + std::to_string(request.panel_height) +
                           " is not in 100..2000");
  TraceTable table;
  if (!ReadTraceCsv(request.csv_path, &table, error)) return false;
  if (table.time.empty()) return Fail(error, request.csv_path + ": no rows to plot");
  std::vector<PlotPanel> panels = request.panels.empty() ? DefaultPanels(table) : request.panels;
  if (panels.empty()) return Fail(error, request.csv_path + ": no columns to plot besides time_s");

  // Resolve names to CSV columns before anything runs: gnuplot would only warn.
  std::vector<std::vector<size_t>> indices(panels.size());
  for (size_t p = 0; p < panels.size(); ++p) {
    PlotPanel& panel = panels[p];
    if (panel.columns.empty())
      return Fail(error, "plot panel " + std::to_string(p + 1) + " has no columns");
    if (!panel.labels.empty() && panel.labels.size() != panel.columns.size())
      return Fail(error, "plot panel " + std::to_string(p + 1) + " has " +
                             std::to_string(panel.labels.size()) + " labels for " +
                             std::to_string(panel.columns.size()) + " columns");
    for (const std::string& name : panel.columns) {
      const TraceColumn* column = table.Find(name);
      if (!column)
        return Fail(error, "column " + Quoted(name) + " is not in " + request.csv_path +
                               " (its columns: " + ColumnList(table) + ")");
      indices[p].push_back(static_cast<size_t>(column - table.columns.data()));
      AddLimits(column->limits, &panel.limits);
    }
  }

  std::string gnuplot;
  if (!FindGnuplot(&gnuplot, error)) return false;

  // Opening the output first names the real problem (a missing folder, no permission)
  // rather than gnuplot's "cannot open file; output not changed". Emptied, so that an old
  // plot cannot pass for one gnuplot did not write.
  errno = 0;
  std::FILE* probe = std::fopen(request.out_path.c_str(), "wb");
  if (!probe) return Fail(error, "cannot write " + request.out_path + ": " + std::strerror(errno));
  std::fclose(probe);
  RemoveOnExit output_on_failure{request.out_path};

  // Layout in pixels from the top; gnuplot takes screen fractions from the bottom.
  const double width = request.width;
  const double height = kPlotTopPixels + static_cast<double>(panels.size()) * request.panel_height +
                        kPlotBottomPixels;
  size_t longest_label = 0;
  for (const PlotPanel& panel : panels)
    for (size_t k = 0; k < panel.columns.size(); ++k)
      longest_label = std::max(longest_label,
                               (panel.labels.empty() ? panel.columns[k] : panel.labels[k]).size());
  // One legend width for all panels so that the time axes line up (about 7.5 px a character
  // at 10 pt, plus the line sample and gaps).
  const double legend_px =
      std::clamp(7.5 * static_cast<double>(longest_label) + 70.0, 120.0, width / 2);
  const auto from_top = [&](double px) { return Number(1.0 - px / height); };

  std::string title = request.title.empty() ? table.title : request.title;
  if (title.empty()) title = std::filesystem::path(request.csv_path).filename().string();
  const double t0 = table.time.front(), t1 = table.time.back();
  const double x_lo = std::min(t0, t1),
               x_hi = std::max(t0, t1) > x_lo ? std::max(t0, t1) : x_lo + 1;

  std::string s;
  s.append("set terminal ")
      .append(svg ? "svg" : "pngcairo")
      .append(" size ")
      .append(std::to_string(request.width))
      .append(",")
      .append(std::to_string(static_cast<int>(height)))
      // noenhanced: names like weight[eye_blink] are text, not sub- and superscripts.
      .append(" noenhanced font 'sans,10'")
      .append(svg ? " background rgb 'white'\n" : "\n");
  s.append("set output ").append(GnuplotString(request.out_path)).append("\n");
  s.append(
      "set datafile separator ','\n"
      "set datafile columnheaders\n"
      "set samples 2\n"  // limit lines are constants: two points each
      "set key vertical Left reverse noautotitle\n"
      "set grid xtics ytics lt 1 lw 0.5 lc rgb '#dddddd'\n"
      "set format y '%g'\n"
      "set format x '%g'\n");
  s.append("set xrange [").append(Number(x_lo)).append(":").append(Number(x_hi)).append("]\n");
  s.append("set lmargin at screen ").append(Number(72.0 / width)).append("\n");
  s.append("set rmargin at screen ").append(Number(1.0 - legend_px / width)).append("\n");
  // Each legend starts 10 px right of its panel: long names run off the image, not over
  // the lines.
  const std::string key_x = Number(1.0 - (legend_px - 10.0) / width);
  s.append("set multiplot title ").append(GnuplotString(title)).append("\n");
  const std::string csv = GnuplotString(request.csv_path);
  for (size_t p = 0; p < panels.size(); ++p) {
    const PlotPanel& panel = panels[p];
    const double top = kPlotTopPixels + static_cast<double>(p) * request.panel_height;
    double y_lo = 0, y_hi = 0;
    YRange(table, indices[p], panel.limits, &y_lo, &y_hi);
    s.append("set title ").append(GnuplotString(panel.title)).append("\n");
    s.append("set ylabel ").append(GnuplotString(panel.y_label)).append("\n");
    s.append("set xlabel ").append(p + 1 == panels.size() ? "'time (s)'" : "''").append("\n");
    // 34 px above for the panel's title, 26 px below for the time labels.
    s.append("set tmargin at screen ").append(from_top(top + 34)).append("\n");
    s.append("set bmargin at screen ")
        .append(from_top(top + request.panel_height - 26))
        .append("\n");
    s.append("set key at screen ").append(key_x).append(", screen ").append(from_top(top + 34));
    s.append(" left top\n");
    s.append("set yrange [").append(Number(y_lo)).append(":").append(Number(y_hi)).append("]\n");
    s.append("plot ");
    for (size_t k = 0; k < indices[p].size(); ++k) {
      const std::string& label = panel.labels.empty() ? panel.columns[k] : panel.labels[k];
      // Columns by index (time_s is 1): names with brackets and dots are no gnuplot syntax.
      s.append(k ? ", \\\n     " : "")
          .append(csv)
          .append(" using 1:")
          .append(std::to_string(indices[p][k] + 2))
          .append(" with lines lw 1.5 title ")
          .append(GnuplotString(label));
    }
    for (size_t k = 0; k < panel.limits.size(); ++k) {
      s.append(", \\\n     ")
          .append(Number(panel.limits[k]))
          .append(" with lines dt 2 lw 1 lc rgb '#666666' ")
          .append(k ? "notitle" : "title 'limits'");
    }
    s.append("\n");
  }
  s.append("unset multiplot\nset output\n");

  // The script goes next to the output: a folder we know we may write to.
  std::string dir = std::filesystem::path(request.out_path).parent_path().string();
  if (dir.empty()) dir = ".";
  std::string script_path = dir;
  script_path.append("/.enliven_plot_XXXXXX.gp");
  const int fd = ::mkstemps(script_path.data(), 3);
  if (fd < 0)
    return Fail(error, "cannot write a gnuplot script in " + dir + ": " + std::strerror(errno));
  RemoveOnExit script_on_exit{script_path};
  bool written = true;
  for (size_t done = 0; done < s.size() && written;) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n > 0)
      done += static_cast<size_t>(n);
    else if (n < 0 && errno != EINTR)
      written = false;
  }
  const int write_errno = errno;
  ::close(fd);
  if (!written)
    return Fail(error, "cannot write " + script_path + ": " + std::strerror(write_errno));

  std::string output;
  int status = 0;
  if (!Run(gnuplot, script_path, &output, &status, error)) return false;
  while (!output.empty() && std::isspace(static_cast<unsigned char>(output.back())))
    output.pop_back();
  if (output.size() > 4000) output = output.substr(0, 4000).append(" ...");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string message = gnuplot;
    if (WIFEXITED(status))
      message.append(" failed (exit status ").append(std::to_string(WEXITSTATUS(status)));
    else
      message.append(" failed (signal ").append(std::to_string(WTERMSIG(status)));
    message.append(") drawing ").append(request.out_path);
    message.append(output.empty() ? std::string() : ":\n" + output);
    return Fail(error, message);
  }
  struct stat st {};
  if (::stat(request.out_path.c_str(), &st) != 0 || st.st_size == 0) {
    std::string message = gnuplot;
    message.append(" wrote nothing to ").append(request.out_path);
    message.append(output.empty() ? std::string() : ":\n" + output);
    return Fail(error, message);
  }
  output_on_failure.path.clear();
  return true;
}

}  // namespace enliven::scenario
