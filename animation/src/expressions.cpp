// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
//
// Channel expressions on muParser (Debian's libmuparser 2.3.3). Compile checks every formula
// with one prototype parser that knows every readable name of the channel space; each
// evaluator then builds its own parsers, bound to its own per-channel scalar slots.
//
// Why the evaluator does not use muParser's bulk mode, Eval(double* results, int n): in
// 2.3.3 that call starts with CreateRPN(), i.e. it re-tokenises the formula on every call
// (29 heap allocations per call for "x / 240 + 1", counted), and Debian builds the library
// with OpenMP (GetVersion(pviFULL) says "OPENMP", libmuparser links libgomp), so every call
// also calls omp_set_num_threads() and forks a parallel region of up to 16 threads. A
// per-frame job must not allocate nor start threads behind the game's job system. The scalar
// Eval() runs the bytecode built by the first evaluation on a stack buffer sized at parse
// time and allocates nothing, so the evaluator walks the characters itself: it copies one
// character's inputs into the slots the parsers read, runs the expressions in dependency
// order (a result lands in its channel's slot, where later expressions read it) and copies
// the outputs out. The ExpressionEvaluator constructor does that first evaluation.
#include "enliven/animation/expressions.h"

// /usr/include is a system directory, so muParser's own warnings stay out of our build.
#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <queue>
#include <utility>

namespace enliven::animation {
namespace {

// muParser's default name characters plus '.', which every bone channel name contains
// ("leftLowerArm.rotX"). Numbers still parse as numbers: muParser tries a value before a name.
constexpr char kNameChars[] = "0123456789_abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ.";

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Added functions. Plain double callbacks so that muParser may fold them over constants.
double Clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

// GLSL smoothstep. GLSL leaves e0 >= e1 undefined; a zero-width edge is taken as a step
// so that a typo in a limit gives a visible switch rather than a NaN.
double Smoothstep(double e0, double e1, double x) {
  if (e0 == e1) return x < e0 ? 0.0 : 1.0;
  const double t = Clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double Lerp(double a, double b, double t) { return a + (b - a) * t; }
double Deg2Rad(double degrees) { return degrees * kDegToRad; }
double Rad2Deg(double radians) { return radians / kDegToRad; }
double Sind(double degrees) { return std::sin(degrees * kDegToRad); }
double Cosd(double degrees) { return std::cos(degrees * kDegToRad); }

void ConfigureParser(mu::Parser& parser) {
  parser.DefineNameChars(kNameChars);
  parser.DefineFun("clamp", Clamp);
  parser.DefineFun("smoothstep", Smoothstep);
  parser.DefineFun("lerp", Lerp);
  parser.DefineFun("deg2rad", Deg2Rad);
  parser.DefineFun("rad2deg", Rad2Deg);
  parser.DefineFun("sind", Sind);
  parser.DefineFun("cosd", Cosd);
}

bool IsNameChar(char c) {
  return c != '\0' && std::char_traits<char>::find(kNameChars, sizeof(kNameChars) - 1, c);
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// A name an expression can spell: muParser refuses to define any other.
bool IsIdentifier(std::string_view name) {
  return !name.empty() && !IsDigit(name[0]) && std::all_of(name.begin(), name.end(), IsNameChar);
}

// Whether `name` stands at `pos` in `text` as a whole name, not inside a longer one.
bool NameAt(std::string_view text, size_t pos, std::string_view name) {
  if (pos > text.size() || text.compare(pos, name.size(), name) != 0) return false;
  if (pos > 0 && IsNameChar(text[pos - 1])) return false;
  const size_t end = pos + name.size();
  return end >= text.size() || !IsNameChar(text[end]);
}

int32_t FindName(std::string_view text, std::string_view name) {
  for (size_t pos = text.find(name); pos != std::string_view::npos;
       pos = text.find(name, pos + 1)) {
    if (NameAt(text, pos, name)) return static_cast<int32_t>(pos);
  }
  return -1;
}

// muParser treats a lone '=' as assignment to a variable: "a.rotX = 3" would write an input
// channel behind the caller's back, so it is refused. Returns its offset or -1.
int32_t FindAssignment(std::string_view text) {
  for (size_t i = 0; i < text.size(); ++i) {
    if (i + 1 < text.size() && text[i + 1] == '=' &&
        (text[i] == '=' || text[i] == '<' || text[i] == '>' || text[i] == '!')) {
      ++i;  // a two-character comparison
      continue;
    }
    if (text[i] == '=') return static_cast<int32_t>(i);
  }
  return -1;
}

// The first ',' outside parentheses: muParser reads "a, b" as two results.
int32_t FindTopLevelComma(std::string_view text) {
  int depth = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    if (text[i] == ')') --depth;
    if (text[i] == ',' && depth <= 0) return static_cast<int32_t>(i);
  }
  return -1;
}

bool Fail(ExpressionError* error, int32_t index, std::string expression, int32_t position,
          std::string message) {
  if (error) {
    error->index = index;
    error->expression = std::move(expression);
    error->position = position;
    error->message = std::move(message);
  }
  return false;
}

// Appends rather than `"'" + std::string(s)`, on which GCC 12 gives a false -Wrestrict.
std::string Quoted(std::string_view s) {
  std::string quoted;
  quoted.reserve(s.size() + 2);
  quoted += '\'';
  quoted += s;
  quoted += '\'';
  return quoted;
}

std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// Turns a muParser error into what a rigger can act on: the 0-based offset in their text and
// what was expected there, with muParser's own words after it.
bool FailSyntax(ExpressionError* error, int32_t index, const std::string& text,
                const mu::ParserError& e) {
  const std::string token = e.GetToken();
  const auto length = static_cast<int32_t>(text.size());
  int32_t pos = e.GetPos();
  // muParser parses the text with a blank appended, so "at the end" may come one past it.
  if (pos > length) pos = length;
  std::string what;
  switch (e.GetCode()) {
    case mu::ecUNEXPECTED_EOF:
      what = "unexpected end of expression, expected a value or '('";
      break;
    case mu::ecUNASSIGNABLE_TOKEN: {
      // An unknown name is reported with the rest of the text; keep the name only.
      size_t n = 0;
      while (n < token.size() && IsNameChar(token[n])) ++n;
      const std::string name = token.substr(0, n);
      if (IsIdentifier(name)) {
        if (pos < 0 || !NameAt(text, static_cast<size_t>(pos), name)) pos = FindName(text, name);
        size_t after = pos < 0 ? text.size() : static_cast<size_t>(pos) + name.size();
        while (after < text.size() && text[after] == ' ') ++after;
        what = (after < text.size() && text[after] == '(')
                   ? "unknown function " + Quoted(name) + ", see docs/expressions.md"
                   : "unknown channel " + Quoted(name) + ", expected a channel of this character";
      } else {
        what = "unexpected character " + Quoted(token.substr(0, 1)) +
               ", expected a value, a channel, an operator or a parenthesis";
      }
      break;
    }
    case mu::ecUNEXPECTED_OPERATOR:
      what = "unexpected operator " + Quoted(token) + ", expected a value, a channel or '('";
      break;
    case mu::ecUNEXPECTED_ARG_SEP:
      what = "unexpected ',', commas only separate function arguments";
      break;
    case mu::ecUNEXPECTED_ARG:
      what = "unexpected argument list, expected a function name before '('";
      break;
    case mu::ecUNEXPECTED_VAL:
      what = "unexpected value " + Quoted(token) + ", expected an operator or ')'";
      break;
    case mu::ecUNEXPECTED_VAR:
      what = "unexpected channel " + Quoted(token) + ", expected an operator or ')'";
      break;
    case mu::ecUNEXPECTED_PARENS:
      what = token == "(" ? std::string("unexpected '(', expected an operator before it")
                          : std::string("unexpected ')', expected a value (or a '(' earlier)");
      break;
    case mu::ecMISSING_PARENS:
      what = "missing ')'";
      break;
    case mu::ecUNEXPECTED_FUN:
      what = "unexpected function " + Quoted(token) + ", expected an operator or ')'";
      break;
    case mu::ecTOO_MANY_PARAMS:
      what = "too many arguments for " + Quoted(token);
      break;
    case mu::ecTOO_FEW_PARAMS:
      what = "too few arguments for " + Quoted(token);
      break;
    case mu::ecUNEXPECTED_STR:
    case mu::ecSTRING_EXPECTED:
    case mu::ecUNTERMINATED_STRING:
    case mu::ecOPRT_TYPE_CONFLICT:
    case mu::ecSTR_RESULT:
      what = "strings are not supported, expected a number";
      break;
    case mu::ecVAL_EXPECTED:
      what = "expected a value";
      break;
    case mu::ecEMPTY_EXPRESSION:
    case mu::ecINVALID_CHARACTERS_FOUND:
      what = "empty expression, expected a value";
      if (pos < 0) pos = 0;
      break;
    case mu::ecUNEXPECTED_CONDITIONAL:
      what = "unexpected '?', expected a condition before it";
      break;
    case mu::ecMISSING_ELSE_CLAUSE: {
      what = "'?' without its ':' part, expected 'condition ? value : value'";
      const size_t q = text.rfind('?');
      if (pos < 0 && q != std::string::npos) pos = static_cast<int32_t>(q);
      break;
    }
    case mu::ecMISPLACED_COLON:
      what = "':' without a '?' before it";
      break;
    case mu::ecIDENTIFIER_TOO_LONG:
      what = "name too long";
      break;
    case mu::ecEXPRESSION_TOO_LONG:
      what = "expression too long";
      break;
    default:
      what = "syntax error";
      break;
  }
  return Fail(error, index, text, pos, what + " (muParser: " + e.GetMsg() + ")");
}

// One checked expression.
struct Program {
  std::string expression;
  int32_t output = -1;
  std::vector<std::pair<std::string, int32_t>> reads;  // channel names and ids, sorted by name
  double min = 0.0, max = 0.0;
};

// Output, limits and syntax of every definition, in the order given.
bool CheckDefinitions(std::span<const ExpressionDef> defs, const ExpressionChannelSpace& space,
                      std::vector<Program>* programs, ExpressionError* error) {
  mu::Parser prototype;
  ConfigureParser(prototype);
  // Every readable name bound to one dummy: a parse then both checks the syntax and reports
  // an unknown name at its position, and GetUsedVar lists what the expression reads.
  double dummy = 0.0;
  for (size_t id = 0; id < space.size(); ++id) {
    const std::string& name = space.name(static_cast<int32_t>(id));
    if (!IsIdentifier(name)) continue;  // no expression can spell it; it may still be an output
    try {
      prototype.DefineVar(name, &dummy);
    } catch (const mu::ParserError&) {
      // Clashes with a muParser constant (_pi, _e) or too long: unreadable, like the above.
    }
  }

  std::vector<int32_t> writer(space.size(), -1);
  for (size_t i = 0; i < defs.size(); ++i) {
    const ExpressionDef& def = defs[i];
    const auto index = static_cast<int32_t>(i);
    const std::string& text = def.expression;
    const int32_t out = space.Find(def.output);
    if (out < 0)
      return Fail(error, index, text, -1, "unknown output channel " + Quoted(def.output));
    if (!space.writable(out))
      return Fail(error, index, text, -1, "output channel " + Quoted(def.output) + " is read-only");
    if (writer[static_cast<size_t>(out)] >= 0)
      return Fail(error, index, text, -1,
                  "output channel " + Quoted(def.output) + " is already written by expression " +
                      std::to_string(writer[static_cast<size_t>(out)]));
    if (std::isnan(def.min) || std::isnan(def.max))
      return Fail(error, index, text, -1, "min and max must be numbers");
    if (def.min > def.max)
      return Fail(error, index, text, -1,
                  "min (" + FormatNumber(def.min) + ") is greater than max (" +
                      FormatNumber(def.max) + ")");
    if (const int32_t at = FindAssignment(text); at >= 0)
      return Fail(error, index, text, at,
                  "'=' is not allowed, an expression only computes its output; "
                  "expected '==' to compare");
    try {
      prototype.SetExpr(text);
      prototype.Eval();
    } catch (const mu::ParserError& e) {
      return FailSyntax(error, index, text, e);
    }
    if (prototype.GetNumResults() > 1)
      return Fail(error, index, text, FindTopLevelComma(text),
                  "unexpected ',', an expression gives one value; commas only separate "
                  "function arguments");

    Program program;
    program.expression = text;
    program.output = out;
    program.min = def.min;
    program.max = def.max;
    for (const auto& [name, ptr] : prototype.GetUsedVar()) {
      const int32_t id = space.Find(name);
      if (id < 0)  // only space names are defined, so this is a bug, not a user error
        return Fail(error, index, text, FindName(text, name),
                    "unknown channel " + Quoted(name) + ", expected a channel of this character");
      program.reads.emplace_back(name, id);
    }
    writer[static_cast<size_t>(out)] = index;
    programs->push_back(std::move(program));
  }
  return true;
}

// Orders the programs so that each runs after the writers of its inputs, keeping the given
// order where the dependencies allow (a stable topological sort). Refuses cycles.
bool OrderPrograms(const std::vector<Program>& programs, const ExpressionChannelSpace& space,
                   std::vector<size_t>* order, ExpressionError* error) {
  const size_t n = programs.size();
  std::vector<int32_t> writer(space.size(), -1);
  for (size_t e = 0; e < n; ++e)
    writer[static_cast<size_t>(programs[e].output)] = static_cast<int32_t>(e);

  std::vector<std::vector<size_t>> deps(n), users(n);
  std::vector<size_t> pending(n, 0);
  for (size_t e = 0; e < n; ++e) {
    for (const auto& read : programs[e].reads) {
      const int32_t w = writer[static_cast<size_t>(read.second)];
      if (w < 0) continue;
      const auto d = static_cast<size_t>(w);
      if (std::find(deps[e].begin(), deps[e].end(), d) != deps[e].end()) continue;
      deps[e].push_back(d);
      users[d].push_back(e);
      ++pending[e];
    }
  }

  std::priority_queue<size_t, std::vector<size_t>, std::greater<>> ready;
  for (size_t e = 0; e < n; ++e)
    if (pending[e] == 0) ready.push(e);
  std::vector<uint8_t> done(n, 0);
  while (!ready.empty()) {
    const size_t e = ready.top();
    ready.pop();
    done[e] = 1;
    order->push_back(e);
    for (size_t u : users[e])
      if (--pending[u] == 0) ready.push(u);
  }
  if (order->size() == n) return true;

  // Every program left waits on another program left, so following those waits from any of
  // them must come back to one already seen: that loop is the cycle to show.
  size_t cur = 0;
  while (done[cur]) ++cur;
  std::vector<int32_t> seen_at(n, -1);
  std::vector<size_t> path;
  while (seen_at[cur] < 0) {
    seen_at[cur] = static_cast<int32_t>(path.size());
    path.push_back(cur);
    for (size_t d : deps[cur]) {
      if (!done[d]) {
        cur = d;
        break;
      }
    }
  }
  std::string chain, members;
  for (size_t k = static_cast<size_t>(seen_at[cur]); k < path.size(); ++k) {
    chain += space.name(programs[path[k]].output) + " -> ";
    members += (members.empty() ? "" : ", ") + std::to_string(path[k]);
  }
  chain += space.name(programs[cur].output);
  if (path.size() - static_cast<size_t>(seen_at[cur]) == 1)
    return Fail(error, -1, chain, -1,
                "cycle: expression " + members + " reads its own output " +
                    Quoted(space.name(programs[cur].output)));
  return Fail(error, -1, chain, -1,
              "cycle: each channel's expression reads the next (expressions " + members +
                  "), so none can run first");
}

// The output rule: NaN (0/0, sqrt(-1), a NaN input) becomes 0, then the limits apply.
double Limit(double value, double lo, double hi) {
  if (std::isnan(value)) value = 0.0;
  return std::min(std::max(value, lo), hi);
}

}  // namespace

// ----------------------------------------------------------------------------------------

// Linear searches: a space holds a few hundred names and is searched only at load time.
int32_t ExpressionChannelSpace::Add(std::string name, bool writable) {
  if (const int32_t id = Find(name); id >= 0) return id;
  names_.push_back(std::move(name));
  writable_.push_back(writable ? 1 : 0);
  return static_cast<int32_t>(names_.size() - 1);
}

int32_t ExpressionChannelSpace::Find(std::string_view name) const {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int32_t>(i);
  return -1;
}

std::string ExpressionError::ToString() const {
  std::string s = index >= 0 ? "expression " + std::to_string(index) : "expression set";
  if (!expression.empty()) s += " " + Quoted(expression);
  if (position >= 0) s += " at " + std::to_string(position);
  return s + ": " + message;
}

struct ExpressionSet::Impl {
  std::vector<Program> programs;  // in evaluation order
  size_t channel_count = 0;       // of the space the set was compiled against
};

ExpressionSet::ExpressionSet() : impl_(std::make_unique<Impl>()) {}
ExpressionSet::~ExpressionSet() = default;

std::shared_ptr<const ExpressionSet> ExpressionSet::Compile(std::span<const ExpressionDef> defs,
                                                            const ExpressionChannelSpace& space,
                                                            ExpressionError* error) {
  try {
    std::vector<Program> programs;
    std::vector<size_t> order;
    if (!CheckDefinitions(defs, space, &programs, error)) return nullptr;
    if (!OrderPrograms(programs, space, &order, error)) return nullptr;

    std::shared_ptr<ExpressionSet> set(new ExpressionSet());
    set->impl_->channel_count = space.size();
    std::vector<uint8_t> written(space.size(), 0);
    for (const Program& p : programs) written[static_cast<size_t>(p.output)] = 1;
    for (size_t e : order) {
      set->outputs_.push_back(programs[e].output);
      set->defs_.push_back(defs[e]);
      for (const auto& read : programs[e].reads)
        if (!written[static_cast<size_t>(read.second)]) set->inputs_.push_back(read.second);
      set->impl_->programs.push_back(std::move(programs[e]));
    }
    std::sort(set->inputs_.begin(), set->inputs_.end());
    set->inputs_.erase(std::unique(set->inputs_.begin(), set->inputs_.end()), set->inputs_.end());
    return set;
  } catch (const std::exception& e) {  // bad_alloc, or a muParser surprise: never to the caller
    Fail(error, -1, "", -1, std::string("internal error: ") + e.what());
  } catch (...) {
    Fail(error, -1, "", -1, "internal error");
  }
  return nullptr;
}

std::shared_ptr<const ExpressionSet> ExpressionSet::CompileJson(std::string_view json,
                                                                const ExpressionChannelSpace& space,
                                                                ExpressionError* error) {
  using Json = nlohmann::json;
  try {
    Json doc;
    try {
      doc = Json::parse(json.begin(), json.end());
    } catch (const Json::parse_error& e) {
      // e.byte counts the characters read, the offending one included.
      const size_t at = e.byte > 0 ? e.byte - 1 : 0;
      Fail(error, -1, "",
           static_cast<int32_t>(std::min<size_t>(at, std::numeric_limits<int32_t>::max())),
           std::string("JSON syntax error: ") + e.what());
      return nullptr;
    }
    if (!doc.is_object()) {
      Fail(error, -1, "", -1, "expected a JSON object {\"expressions\": [...]}");
      return nullptr;
    }
    for (const auto& item : doc.items()) {
      if (item.key() != "expressions") {
        Fail(error, -1, "", -1,
             "unknown key " + Quoted(item.key()) + " at the top level, expected \"expressions\"");
        return nullptr;
      }
    }
    const auto list = doc.find("expressions");
    if (list == doc.end() || !list->is_array()) {
      Fail(error, -1, "", -1, "expected \"expressions\": [...] at the top level");
      return nullptr;
    }

    std::vector<ExpressionDef> defs;
    for (size_t i = 0; i < list->size(); ++i) {
      const Json& entry = (*list)[i];
      const auto index = static_cast<int32_t>(i);
      if (!entry.is_object()) {
        Fail(error, index, "", -1, "expected an object {\"output\": ..., \"expression\": ...}");
        return nullptr;
      }
      ExpressionDef def;
      if (const auto it = entry.find("expression"); it != entry.end() && it->is_string())
        def.expression = it->get<std::string>();
      for (const auto& item : entry.items()) {
        const std::string& key = item.key();
        const Json& value = item.value();
        if (key == "output" || key == "expression") {
          if (!value.is_string()) {
            Fail(error, index, def.expression, -1, Quoted(key) + " must be a string");
            return nullptr;
          }
          if (key == "output") def.output = value.get<std::string>();
        } else if (key == "min" || key == "max") {
          const double limit = value.is_number() ? value.get<double>() : 0.0;
          // The limits are floats, like the channels they clamp.
          if (!value.is_number() || std::abs(limit) > std::numeric_limits<float>::max()) {
            Fail(error, index, def.expression, -1,
                 Quoted(key) + " must be a number within the float range");
            return nullptr;
          }
          (key == "min" ? def.min : def.max) = static_cast<float>(limit);
        } else {
          Fail(error, index, def.expression, -1,
               "unknown key " + Quoted(key) + " in expression " + std::to_string(i) +
                   ", expected output, expression, min or max");
          return nullptr;
        }
      }
      if (!entry.contains("output") || !entry.contains("expression")) {
        Fail(error, index, def.expression, -1,
             std::string("missing \"") + (entry.contains("output") ? "expression" : "output") +
                 "\"");
        return nullptr;
      }
      defs.push_back(std::move(def));
    }
    return Compile(defs, space, error);
  } catch (const std::exception& e) {
    Fail(error, -1, "", -1, std::string("internal error: ") + e.what());
  } catch (...) {
    Fail(error, -1, "", -1, "internal error");
  }
  return nullptr;
}

// ----------------------------------------------------------------------------------------

struct ExpressionEvaluator::State {
  // One double per channel the set touches; the parsers hold pointers into it, so it is
  // sized once and never reallocated.
  std::vector<double> slots;
  std::vector<int32_t> input_column, output_column;  // by channel id, -1 if none
  std::vector<size_t> input_slot;                    // by input column
  std::vector<size_t> output_slot;                   // by program = output column
  std::vector<double> lo, hi;                        // by program
  std::vector<std::unique_ptr<mu::Parser>> parsers;  // by program; null if it failed to build
  // Column k at [k * capacity, +capacity). Inputs are doubles, as muParser computes: the
  // time channel (seconds since the character was made) needs them after a long session.
  std::vector<double> inputs;
  std::vector<float> outputs;
};

ExpressionEvaluator::ExpressionEvaluator(std::shared_ptr<const ExpressionSet> set, size_t capacity)
    : set_(std::move(set)), capacity_(capacity), state_(std::make_unique<State>()) {
  if (!set_) return;
  State& s = *state_;
  const ExpressionSet::Impl& impl = *set_->impl_;
  std::vector<int32_t> slot_of(impl.channel_count, -1);
  size_t slot_count = 0;
  const auto slot = [&](int32_t id) {
    int32_t& k = slot_of[static_cast<size_t>(id)];
    if (k < 0) k = static_cast<int32_t>(slot_count++);
    return static_cast<size_t>(k);
  };
  s.input_column.assign(impl.channel_count, -1);
  s.output_column.assign(impl.channel_count, -1);
  for (int32_t id : set_->inputs_) {
    s.input_column[static_cast<size_t>(id)] = static_cast<int32_t>(s.input_slot.size());
    s.input_slot.push_back(slot(id));
  }
  for (const Program& p : impl.programs) {
    s.output_column[static_cast<size_t>(p.output)] = static_cast<int32_t>(s.output_slot.size());
    s.output_slot.push_back(slot(p.output));
    s.lo.push_back(p.min);
    s.hi.push_back(p.max);
  }
  s.slots.assign(slot_count, 0.0);
  s.inputs.assign(s.input_slot.size() * capacity_, 0.0);
  s.outputs.assign(s.output_slot.size() * capacity_, 0.0f);

  for (const Program& p : impl.programs) {
    auto parser = std::make_unique<mu::Parser>();
    try {
      ConfigureParser(*parser);
      for (const auto& [name, id] : p.reads)
        parser->DefineVar(name, &s.slots[static_cast<size_t>(slot_of[static_cast<size_t>(id)])]);
      parser->SetExpr(p.expression);
      // The first evaluation parses and builds the bytecode and its stack buffer; after it
      // Eval() only runs the bytecode.
      parser->Eval();
    } catch (const mu::ParserError&) {
      parser.reset();  // Compile parsed the same text with the same names, so not expected
    }
    s.parsers.push_back(std::move(parser));
  }
}

ExpressionEvaluator::~ExpressionEvaluator() = default;

std::span<double> ExpressionEvaluator::input(int32_t id) {
  const State& s = *state_;
  if (id < 0 || static_cast<size_t>(id) >= s.input_column.size()) return {};
  const int32_t k = s.input_column[static_cast<size_t>(id)];
  if (k < 0) return {};
  return {state_->inputs.data() + static_cast<size_t>(k) * capacity_, capacity_};
}

std::span<const float> ExpressionEvaluator::output(int32_t id) const {
  const State& s = *state_;
  if (id < 0 || static_cast<size_t>(id) >= s.output_column.size()) return {};
  const int32_t k = s.output_column[static_cast<size_t>(id)];
  if (k < 0) return {};
  return {s.outputs.data() + static_cast<size_t>(k) * capacity_, capacity_};
}

void ExpressionEvaluator::Evaluate(size_t count) {
  State& s = *state_;
  count = std::min(count, capacity_);
  const size_t input_count = s.input_slot.size();
  const size_t program_count = s.output_slot.size();
  double* const slots = s.slots.data();
  try {
    for (size_t i = 0; i < count; ++i) {
      for (size_t k = 0; k < input_count; ++k)
        slots[s.input_slot[k]] = s.inputs[k * capacity_ + i];
      for (size_t k = 0; k < program_count; ++k) {
        const double value = s.parsers[k] ? s.parsers[k]->Eval() : 0.0;
        slots[s.output_slot[k]] = Limit(value, s.lo[k], s.hi[k]);
      }
      for (size_t k = 0; k < program_count; ++k)
        s.outputs[k * capacity_ + i] = static_cast<float>(slots[s.output_slot[k]]);
    }
  } catch (...) {
    // muParser throws from bytecode only on internal errors in text that Compile accepted,
    // i.e. not expected; the frame still gets defined outputs and no exception.
    for (size_t k = 0; k < program_count; ++k)
      std::fill_n(s.outputs.begin() + static_cast<std::ptrdiff_t>(k * capacity_), count,
                  static_cast<float>(Limit(0.0, s.lo[k], s.hi[k])));
  }
}

}  // namespace enliven::animation
