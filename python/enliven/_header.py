# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""enliven.h as cffi reads it: the declarations and the macro constants, taken from the
header itself at import time so that the Python side cannot drift from it.

A small preprocessor for what enliven.h uses, and nothing more: comments, line
continuations, #include (dropped: cffi knows stdint.h's and stddef.h's types), the include
guard, #if/#ifdef/#ifndef/#elif/#else/#endif over `defined` tests, and #define. No
compiler's macro is defined, so ENL_API takes its last branch (empty) and the extern "C"
block goes. Anything else raises, so a change of the header's style shows here at once
rather than as a silently wrong binding."""

import ast
import operator
import re

_COMMENT = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)
_NUMBER = re.compile(r"\b(0[xX][0-9a-fA-F]+|\d+\.\d*|\d*\.\d+|\d+)([uUlLfF]*)\b")
_DEFINE = re.compile(r"#\s*define\s+([A-Za-z_]\w*)(\([^)]*\))?\s*(.*)$")


class HeaderError(ValueError):
    """The header uses something this reader does not understand."""


def _condition(text, macros):
    """Evaluates an #if condition made of defined(X), !, && and ||."""
    text = re.sub(r"defined\s*\(\s*(\w+)\s*\)|defined\s+(\w+)",
                  lambda m: "1" if (m.group(1) or m.group(2)) in macros else "0", text)
    text = text.replace("&&", " and ").replace("||", " or ")
    text = re.sub(r"!(?!=)", " not ", text)
    if re.sub(r"\b(?:and|or|not)\b|[\s01()]", "", text):
        raise HeaderError(f"unsupported #if condition: {text!r}")
    return bool(eval(text, {"__builtins__": {}}))  # only 0, 1, and, or, not, parentheses


def preprocess(text):
    """Returns (declarations, macros): the C text left for cffi's cdef, and the object-like
    macros as {name: body text}. Function-like macros are in macros with body None."""
    text = _COMMENT.sub(" ", text.replace("\\\n", " "))
    macros = {}
    stack = []  # per open #if: [this branch active, a branch was taken already]
    out = []
    for line in text.splitlines():
        active = all(s[0] for s in stack)
        stripped = line.strip()
        if not stripped.startswith("#"):
            if active:
                out.append(line)
            continue
        directive = re.match(r"#\s*(\w+)\s*(.*)$", stripped)
        word, rest = directive.group(1), directive.group(2).strip()
        if word in ("if", "ifdef", "ifndef"):
            if word == "ifdef":
                taken = rest in macros
            elif word == "ifndef":
                taken = rest not in macros
            else:
                taken = _condition(rest, macros)
            stack.append([taken, taken])
        elif word == "elif":
            taken = not stack[-1][1] and _condition(rest, macros)
            stack[-1] = [taken, stack[-1][1] or taken]
        elif word == "else":
            stack[-1] = [not stack[-1][1], True]
        elif word == "endif":
            stack.pop()
        elif not active:
            continue
        elif word == "include":
            continue
        elif word == "define":
            m = _DEFINE.match(stripped)
            macros[m.group(1)] = None if m.group(2) else m.group(3).strip()
        else:
            raise HeaderError(f"unsupported directive: {stripped}")
    if stack:
        raise HeaderError("unterminated #if")
    body = "\n".join(out)
    # Empty object-like macros (ENL_API, the include guard) are markers: they go. A macro
    # with a value used in a declaration would be a change cffi must be told about.
    for name, value in macros.items():
        if value == "":
            body = re.sub(rf"\b{name}\b", " ", body)
    return body, macros


_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
        ast.LShift: operator.lshift, ast.RShift: operator.rshift, ast.BitOr: operator.or_,
        ast.BitAnd: operator.and_, ast.USub: operator.neg, ast.Invert: operator.invert}


def _evaluate(node, names):
    if isinstance(node, ast.Expression):
        return _evaluate(node.body, names)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        return node.value
    if isinstance(node, ast.Name) and node.id in names:
        return names[node.id]
    if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
        return _OPS[type(node.op)](_evaluate(node.left, names), _evaluate(node.right, names))
    if isinstance(node, ast.UnaryOp) and type(node.op) in _OPS:
        return _OPS[type(node.op)](_evaluate(node.operand, names))
    raise HeaderError(f"not a constant expression: {ast.dump(node)}")


def constants(macros, known=None):
    """The macros whose bodies are C constant expressions (integers, floats, |, <<, +, *,
    other such macros and the names in `known`, e.g. enum values), as Python numbers; brace
    initializers (the *_DESC_DEFAULT macros) as tuples. A float literal (60.0f) becomes a
    Python float; u/U/l/L suffixes go."""
    names = dict(known or {})
    values = {}
    for name, body in macros.items():
        if not body:
            continue
        initializer = body.startswith("{") and body.endswith("}")
        expr = _NUMBER.sub(lambda m: m.group(1), body.strip("{} ") if initializer else body)
        try:
            tree = ast.parse(f"({expr},)" if initializer else expr, mode="eval")
            if initializer:
                value = tuple(_evaluate(e, names) for e in tree.body.elts)
            else:
                value = _evaluate(tree, names)
        except (SyntaxError, HeaderError):
            continue  # not a constant (none in enliven.h today: test_layout.py says so)
        names[name] = value
        values[name] = value
    return values
