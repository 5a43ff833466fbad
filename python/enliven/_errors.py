# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
"""enl_result as a Python enum (its members read from the header's enum, not copied) and
the exception every failed call raises."""

import enum

from ._loaded import ffi, lib

# ENL_OK -> OK, ENL_ERROR_INVALID_HANDLE -> INVALID_HANDLE; ENL_RESULT_COUNT_ is no result.
Result = enum.IntEnum("Result", {
    name.removeprefix("ENL_ERROR_").removeprefix("ENL_"): value
    for name, value in sorted(ffi.typeof("enl_result").relements.items(), key=lambda kv: kv[1])
    if name != "ENL_RESULT_COUNT_"})


class EnlivenError(Exception):
    """A call returned something other than ENL_OK.

    code: the Result; function: the C function; message: enl_last_error() right after
    the call (it names the function and what was wrong)."""

    def __init__(self, code, function, message):
        self.code = Result(code)
        self.function = function
        self.message = message
        name = ffi.string(lib.enl_result_string(code)).decode()
        super().__init__(f"{function}: {name} ({self.code.name}): {message}")


def check(result, function):
    """Raises EnlivenError unless `result` is ENL_OK. enl_last_error() is per thread and
    valid until the next call, so it is read here, before anything else calls in."""
    if result != lib.ENL_OK:
        raise EnlivenError(result, function, ffi.string(lib.enl_last_error()).decode("utf-8",
                                                                                     "replace"))
