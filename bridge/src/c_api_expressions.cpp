// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Channel expressions: compile once, share between characters, evaluate every frame.
#include <fstream>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "c_api_checks.h"
#include "enliven/runtime/expression_channels.h"

using enliven::bridge::CheckContext;
using enliven::bridge::CheckPointer;
using enliven::bridge::Fail;
using enliven::bridge::ResolveCharacter;

namespace {

using SetPtr = std::shared_ptr<const enliven::animation::ExpressionSet>;

enl_result Register(enl_context* context, SetPtr set, const enliven::animation::ExpressionError& e,
                    const char* fn, enl_expressions* out, enl_expression_error* out_error) {
  if (!set) {
    if (out_error) {
      out_error->index = e.index;
      out_error->position = e.position;
    }
    return Fail(ENL_ERROR_INVALID_DATA, "%s: %s", fn, e.ToString().c_str());
  }
  const uint32_t id = context->characters.AddExpressionSet(std::move(set));
  if (id == 0)
    return Fail(ENL_ERROR_CAPACITY, "%s: the context already holds %u expression sets", fn,
                enliven::runtime::CharacterPool::kMaxExpressionSets);
  out->id = id;
  return ENL_OK;
}

}  // namespace

extern "C" {

enl_result enl_expressions_create(enl_context* context, const enl_expression_desc* expressions,
                                  uint32_t count, enl_expressions* out_expressions,
                                  enl_expression_error* out_error) {
  return enliven::bridge::Guarded(context, "enl_expressions_create", [&]() -> enl_result {
    constexpr const char* fn = "enl_expressions_create";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(out_expressions, "out_expressions", fn));
    if (count > 0) ENL_TRY(CheckPointer(expressions, "expressions", fn));
    try {
      std::vector<enliven::animation::ExpressionDef> defs(count);
      for (uint32_t k = 0; k < count; ++k) {
        if (!expressions[k].output || !expressions[k].expression)
          return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: expressions[%u] has a NULL string", fn, k);
        defs[k].output = expressions[k].output;
        defs[k].expression = expressions[k].expression;
        if (expressions[k].has_limits) {
          defs[k].min = expressions[k].min;
          defs[k].max = expressions[k].max;
        }
      }
      enliven::animation::ExpressionError error;
      SetPtr set = enliven::animation::ExpressionSet::Compile(defs, enliven::runtime::ExpressionChannels(), &error);
      return Register(context, std::move(set), error, fn, out_expressions, out_error);
    } catch (const std::bad_alloc&) {
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
    }
  });
}

enl_result enl_expressions_create_from_json(enl_context* context, const char* json,
                                            enl_expressions* out_expressions,
                                            enl_expression_error* out_error) {
  return enliven::bridge::Guarded(context, "enl_expressions_create_from_json", [&]() -> enl_result {
    constexpr const char* fn = "enl_expressions_create_from_json";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(json, "json", fn));
    ENL_TRY(CheckPointer(out_expressions, "out_expressions", fn));
    try {
      enliven::animation::ExpressionError error;
      SetPtr set = enliven::animation::ExpressionSet::CompileJson(json, enliven::runtime::ExpressionChannels(), &error);
      return Register(context, std::move(set), error, fn, out_expressions, out_error);
    } catch (const std::bad_alloc&) {
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
    }
  });
}

enl_result enl_expressions_create_from_file(enl_context* context, const char* path,
                                            enl_expressions* out_expressions,
                                            enl_expression_error* out_error) {
  return enliven::bridge::Guarded(context, "enl_expressions_create_from_file", [&]() -> enl_result {
    constexpr const char* fn = "enl_expressions_create_from_file";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(path, "path", fn));
    ENL_TRY(CheckPointer(out_expressions, "out_expressions", fn));
    try {
      std::ifstream in(path, std::ios::binary);
      if (!in) return Fail(ENL_ERROR_IO, "%s: cannot open '%s'", fn, path);
      std::ostringstream text;
      text << in.rdbuf();
      enliven::animation::ExpressionError error;
      SetPtr set = enliven::animation::ExpressionSet::CompileJson(text.str(), enliven::runtime::ExpressionChannels(), &error);
      if (!set) {
        if (out_error) {
          out_error->index = error.index;
          out_error->position = error.position;
        }
        return Fail(ENL_ERROR_INVALID_DATA, "%s: '%s': %s", fn, path, error.ToString().c_str());
      }
      return Register(context, std::move(set), error, fn, out_expressions, out_error);
    } catch (const std::bad_alloc&) {
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
    }
  });
}

enl_result enl_expressions_destroy(enl_context* context, enl_expressions expressions) {
  return enliven::bridge::Guarded(context, "enl_expressions_destroy", [&]() -> enl_result {
    constexpr const char* fn = "enl_expressions_destroy";
    ENL_TRY(CheckContext(context, fn));
    if (!context->characters.RemoveExpressionSet(expressions.id))
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: expressions handle 0x%08x is not alive", fn,
                  expressions.id);
    return ENL_OK;
  });
}

enl_result enl_character_set_expressions(enl_context* context, enl_character character,
                                         enl_expressions expressions) {
  return enliven::bridge::Guarded(context, "enl_character_set_expressions", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_expressions";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    if (!context->characters.SetExpressions(i, expressions.id))
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: expressions handle 0x%08x is not alive", fn,
                  expressions.id);
    return ENL_OK;
  });
}

}  // extern "C"
