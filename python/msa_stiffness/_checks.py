"""The argument checks of the package's Python functions, with the messages of the C++ bindings
(python/bindings_support.hpp): a wrong argument is a one-line TypeError (wrong type) or
ValueError (a value out of range) "NAME: expected WHAT, got VALUE (TYPE)", never an error from
deeper inside (KeyError, AttributeError, a str taken as a sequence of characters)."""
import json as _json
import math as _math
import numbers as _numbers
import os as _os
from collections.abc import Mapping as _Mapping
from collections.abc import Sequence as _Sequence

_ECHO = 60  # characters of a value echoed in a message, as the command line's


def given(value, with_type=True):
    """`value` as a message shows it: its repr, escaped and cut, and its type."""
    try:
        text = repr(value)
    except Exception:  # a __repr__ that raises must not hide the argument's error
        text = "an object"
    text = "".join(c if c.isprintable() else "\\x%02x" % (ord(c) & 0xFF) if ord(c) < 256
                   else "\\u%04x" % (ord(c) & 0xFFFF) for c in text)
    if len(text) > _ECHO:
        text = text[:_ECHO] + "...(%d characters)" % len(text)
    return text + (" (%s)" % type(value).__name__ if with_type else "")


def type_error(name, expected, value):
    return TypeError("%s: expected %s, got %s" % (name, expected, given(value)))


def value_error(name, expected, value):
    return ValueError("%s: expected %s, got %s" % (name, expected, given(value, False)))


def _is_bool(value):
    # numpy.bool_ is no subclass of bool (nor of int), but is one to the reader
    return isinstance(value, bool) or (type(value).__module__ == "numpy"
                                       and type(value).__name__ in ("bool_", "bool"))


def text(name, value, expected="a string"):
    if not isinstance(value, str):
        raise type_error(name, expected, value)
    return value


def texts(name, value, expected):
    """A sequence of str (not a str, which Python would split into characters)."""
    if isinstance(value, str):
        raise type_error(name, expected + " (one name as a tuple: ('name',))", value)
    # lists, tuples and arrays of one or more dimensions; not numpy's scalars
    sequence = isinstance(value, _Sequence) or getattr(value, "ndim", 0) >= 1
    items = list(value) if sequence and not isinstance(value, (bytes, bytearray)) else None
    if items is None or not all(isinstance(v, str) for v in items):
        raise type_error(name, expected, value)
    return items


def whole(name, value, low, high):
    """An int (or numpy integer; not a bool, nor 2.5) in [low, high]."""
    expected = "a whole number from %d to %d" % (low, high)
    if _is_bool(value) or not isinstance(value, _numbers.Integral):
        raise type_error(name, expected, value)
    if not low <= int(value) <= high:
        raise value_error(name, expected, value)
    return int(value)


def _finite(value):
    """Whether a real number is finite as a double (10**400 is not)."""
    try:
        return _math.isfinite(float(value))
    except OverflowError:
        return False


def positive(name, value, expected="a positive finite number"):
    """A finite number > 0 (not a bool nor a str), as a float."""
    if _is_bool(value) or not isinstance(value, _numbers.Real):
        raise type_error(name, expected, value)
    if not (_finite(value) and value > 0):
        raise value_error(name, expected, value)
    return float(value)


def flag_or_none(name, value):
    if value is not None and not _is_bool(value):
        raise type_error(name, "True, False or None", value)
    return value


def instance(name, value, types, expected):
    if not isinstance(value, types):
        raise type_error(name, expected, value)
    return value


def path(name, value):
    """A file name: a str or os.PathLike, not empty, without NUL (which would cut it)."""
    if not isinstance(value, (str, _os.PathLike)):
        raise type_error(name, "a file name (str or os.PathLike)", value)
    name_text = _os.fspath(value)
    if not isinstance(name_text, str):
        raise type_error(name, "a file name (str or os.PathLike of str)", value)
    try:
        encoded = _os.fsencode(name_text)
    except UnicodeError:  # a lone surrogate
        raise value_error(name, "a file name the file system can encode", value) from None
    # NAME_MAX: a longer component is an OSError of the file system, not of the argument
    if not encoded or b"\0" in encoded or max(len(part) for part in encoded.split(b"/")) > 255:
        raise value_error(name, "a file name, not empty, without NUL characters, at most 255 "
                          "bytes between slashes", value)
    return name_text


def _check_tree(name, node, where):
    """Raises naming the argument and the dotted key of the first value JSON cannot carry as a
    file's value."""
    at = "%s: key '%s'" % (name, where)
    if isinstance(node, _Mapping):
        for key, item in node.items():
            if not isinstance(key, str):
                raise type_error(at if where else name, "keys as strings", key)
            _check_tree(name, item, (where + "." if where else "") + key)
    elif isinstance(node, (list, tuple)):
        for k, item in enumerate(node):
            _check_tree(name, item, "%s[%d]" % (where, k))
    elif isinstance(node, _numbers.Real) and not _is_bool(node) and not _finite(node):
        raise value_error(at, "a finite number", node)
    elif not (node is None or isinstance(node, (str, _numbers.Real)) or _is_bool(node)):
        raise type_error(at, "a number, a string, a list or a dict", node)


def _plain(value):
    """numpy's scalars as the Python numbers json writes."""
    if _is_bool(value):
        return bool(value)
    return int(value) if isinstance(value, _numbers.Integral) else float(value)


def check_keys(name, tree):
    """`tree`, a dict of file keys (design or study) whose keys are str and values numbers,
    strings, lists or dicts of them, all finite; else an error naming the argument and the key."""
    if not isinstance(tree, _Mapping):
        raise type_error(name, "a dict of keys", tree)
    _check_tree(name, tree, "")
    return tree


def keys_text(name, tree):
    """The JSON text of check_keys(name, tree): an error names the key, not json's internals."""
    return _json.dumps(check_keys(name, tree), indent=1, default=_plain)


def instances(name, value, types, expected):
    """A non-empty sequence (not a str) of instances of `types`, as a list."""
    if isinstance(value, (str, bytes)) or not isinstance(value, _Sequence) or not value or \
            not all(isinstance(item, types) for item in value):
        raise type_error(name, expected, value)
    return list(value)
