"""Line numbers of the values of a JSON text, for lint messages that name a line.

``LineScanner(text).at(path)`` is the 1-based line of the value at ``path`` (a tuple
of object keys and array indices) or of its closest ancestor; ``field_name(path)``
spells the path as ``a[0].b.c``. The text must be one that ``json.loads`` accepted
(Python's json also accepts ``NaN``, ``Infinity`` and ``-Infinity``; so does this).
"""

from __future__ import annotations

import bisect
import json
import re

_WS = re.compile(r"[ \t\n\r]*")
_NUMBER = re.compile(r"-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][-+]?\d+)?")
_DECODER = json.JSONDecoder()
_CONSTANTS = ("NaN", "Infinity", "-Infinity")


class LineScanner:
    """Line (1-based) of every value of a valid JSON text, keyed by path.

    A path is a tuple of object keys and array indices; an object member's line is
    its key's. Only run on text that ``json.loads`` accepted.
    """

    def __init__(self, text: str) -> None:
        self.text = text
        self.starts = [0] + [m.end() for m in re.finditer("\n", text)]
        self.lines: dict[tuple, int] = {}
        self.value(self.ws(0), ())

    def line(self, i: int) -> int:
        """Line (1-based) of character ``i``."""
        return bisect.bisect_right(self.starts, i)

    def ws(self, i: int) -> int:
        """Index of the first non-blank character at or after ``i``."""
        return _WS.match(self.text, i).end()

    def value(self, i: int, path: tuple, line: int | None = None) -> int:
        """Record the value starting at ``i`` (and its members); its end index."""
        self.lines[path] = self.line(i) if line is None else line
        c = self.text[i]
        if c == "{":
            return self.members(i + 1, path, "}")
        if c == "[":
            return self.members(i + 1, path, "]")
        if c == '"':
            return _DECODER.raw_decode(self.text, i)[1]
        for word in _CONSTANTS:  # NaN and +-Infinity: Python's json accepts them
            if self.text.startswith(word, i):
                return i + len(word)
        m = _NUMBER.match(self.text, i)
        if m and m.end() > i:
            return m.end()
        return i + (4 if c in "tn" else 5)  # true, null, false

    def members(self, i: int, path: tuple, close: str) -> int:
        """Record an object's or array's members from ``i``; the end index."""
        i, k = self.ws(i), 0
        if self.text[i] == close:
            return i + 1
        while True:
            if close == "}":
                key, j = _DECODER.raw_decode(self.text, i)
                key_line = self.line(i)
                j = self.ws(self.ws(j) + 1)  # past the colon
                j = self.ws(self.value(j, (*path, key), key_line))
            else:
                j = self.ws(self.value(i, (*path, k)))
            if self.text[j] == close:
                return j + 1
            i, k = self.ws(j + 1), k + 1

    def at(self, path: tuple) -> int:
        """Line of ``path`` or of its closest ancestor."""
        p = tuple(path)
        while p and p not in self.lines:
            p = p[:-1]
        return self.lines.get(p, 1)


def field_name(path: tuple) -> str:
    """A JSON path as text: ``("a", 0, "b")`` -> ``"a[0].b"``."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "<document>"
