// The argument conversions of python/bindings_support.hpp.
#include "bindings_support.hpp"

#include <optional>

#include "msa/sys/text.hpp"

namespace msa::python {
namespace {

bool is_numpy_bool(py::handle value) {
  // numpy.bool_ is no subclass of bool; numpy is loaded, the bindings return its arrays.
  return py::isinstance(value, py::module_::import("numpy").attr("bool_"));
}

bool is_bool(py::handle value) {
  return PyBool_Check(value.ptr()) || is_numpy_bool(value);
}

bool is_text_or_bytes(py::handle value) {
  PyObject* p = value.ptr();
  return PyUnicode_Check(p) || PyBytes_Check(p) || PyByteArray_Check(p);
}

// The real number `value` is, or nullopt for another type (float() would parse a str, and a
// bool is a mistake where a number is asked). An int too large for a double is a ValueError.
std::optional<double> as_number(const char* name, py::handle value, const std::string& expected) {
  if (is_bool(value) || is_text_or_bytes(value) || !PyNumber_Check(value.ptr())) {
    return std::nullopt;
  }
  PyObject* number = PyNumber_Float(value.ptr());
  if (number == nullptr) {
    const bool overflow = PyErr_ExceptionMatches(PyExc_OverflowError) != 0;
    PyErr_Clear();
    if (overflow) {
      throw InvalidInput(name, expected, given(value, false));
    }
    return std::nullopt;
  }
  const double result = PyFloat_AsDouble(number);
  Py_DECREF(number);
  return result;
}

// The items of a sequence that is not a str (nor bytes); TypeError otherwise.
py::sequence sequence_arg(const char* name, py::handle value, const std::string& expected) {
  if (is_text_or_bytes(value) || !PySequence_Check(value.ptr()) || PyDict_Check(value.ptr())) {
    throw_type_error(name, expected, value);
  }
  return py::reinterpret_borrow<py::sequence>(value);
}

std::size_t sequence_size(const char* name, const py::sequence& items,
                          const std::string& expected) {
  const Py_ssize_t size = PySequence_Size(items.ptr());
  if (size < 0) {  // a sequence type that refuses len(), a 0-d array
    PyErr_Clear();
    throw_type_error(name, expected, items);
  }
  return static_cast<std::size_t>(size);
}

}  // namespace

std::string given(py::handle value, bool with_type) {
  std::string text;
  PyObject* repr = PyObject_Repr(value.ptr());
  if (repr != nullptr) {
    Py_ssize_t size = 0;
    const char* data = PyUnicode_AsUTF8AndSize(repr, &size);
    text = data != nullptr ? std::string(data, static_cast<std::size_t>(size)) : "";
    Py_DECREF(repr);
  }
  if (text.empty()) {  // a __repr__ that raised
    PyErr_Clear();
    text = "an object";
  }
  text = sys::escaped(text);
  return with_type ? text + " (" + Py_TYPE(value.ptr())->tp_name + ")" : text;
}

void throw_type_error(const std::string& name, const std::string& expected, py::handle value) {
  throw py::type_error(name + ": expected " + expected + ", got " + given(value));
}

std::string text_arg(const char* name, py::handle value, const std::string& expected) {
  if (!PyUnicode_Check(value.ptr())) {
    throw_type_error(name, expected, value);
  }
  Py_ssize_t size = 0;
  const char* data = PyUnicode_AsUTF8AndSize(value.ptr(), &size);
  if (data == nullptr) {
    PyErr_Clear();
    throw InvalidInput(name, expected + " encodable as UTF-8", given(value, false));
  }
  return std::string(data, static_cast<std::size_t>(size));
}

std::string path_arg(const char* name, py::handle value) {
  const std::string expected = "a file name (str or os.PathLike)";
  py::object path = py::reinterpret_borrow<py::object>(value);
  if (!PyUnicode_Check(value.ptr()) && PyObject_HasAttrString(value.ptr(), "__fspath__") != 0) {
    path = py::reinterpret_steal<py::object>(PyOS_FSPath(value.ptr()));
    if (!path) {
      PyErr_Clear();
      throw_type_error(name, expected, value);
    }
  }
  const std::string text = text_arg(name, path, expected);
  if (text.empty() || text.find('\0') != std::string::npos) {
    throw InvalidInput(name, "a file name, not empty and without NUL characters",
                       given(value, false));
  }
  return text;
}

bool flag_arg(const char* name, py::handle value) {
  if (!is_bool(value)) {
    throw_type_error(name, "True or False", value);
  }
  return PyObject_IsTrue(value.ptr()) == 1;
}

double number_arg(const char* name, py::handle value, const std::string& expected) {
  const std::optional<double> number = as_number(name, value, expected);
  if (!number) {
    throw_type_error(name, expected, value);
  }
  return *number;
}

std::int64_t whole_arg(const char* name, py::handle value, std::int64_t low, std::int64_t high) {
  const std::string expected =
      "a whole number from " + std::to_string(low) + " to " + std::to_string(high);
  if (is_bool(value) || PyIndex_Check(value.ptr()) == 0) {  // 2.5 and "3" have no __index__
    throw_type_error(name, expected, value);
  }
  const auto whole = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!whole) {
    PyErr_Clear();
    throw_type_error(name, expected, value);
  }
  int overflow = 0;
  const long long result = PyLong_AsLongLongAndOverflow(whole.ptr(), &overflow);
  if (overflow != 0 || result < low || result > high) {
    throw InvalidInput(name, expected, given(value, false));
  }
  return result;
}

std::vector<double> numbers_arg(const char* name, py::handle value, std::size_t count,
                                const std::string& expected) {
  const py::sequence items = sequence_arg(name, value, expected);
  const std::size_t size = sequence_size(name, items, expected);
  if (count != 0 && size != count) {
    throw InvalidInput(
        name, expected,
        given(value, false) + " (" + std::to_string(size) + (size == 1 ? " value)" : " values)"));
  }
  std::vector<double> out;
  for (std::size_t k = 0; k < size; ++k) {
    const std::optional<double> number = as_number(name, items[k], expected);
    if (!number) {
      throw_type_error(name, expected, value);
    }
    out.push_back(*number);
  }
  return out;
}

std::vector<std::string> texts_arg(const char* name, py::handle value,
                                   const std::string& expected) {
  if (PyUnicode_Check(value.ptr())) {
    // A str would be a sequence of one-character names; say how to pass one name.
    throw_type_error(name, expected + " (one name as a tuple: ('name',))", value);
  }
  const py::sequence items = sequence_arg(name, value, expected);
  const std::size_t size = sequence_size(name, items, expected);
  std::vector<std::string> out;
  for (std::size_t k = 0; k < size; ++k) {
    const py::object item = items[k];
    if (!PyUnicode_Check(item.ptr())) {
      throw_type_error(name, expected, value);
    }
    out.push_back(text_arg(name, item, expected));
  }
  return out;
}

int threads_arg(py::handle value) {
  return static_cast<int>(whole_arg("threads", value, 0, 1024));
}

std::array<double, 3> three_numbers(const char* name, py::handle value,
                                    const std::string& expected) {
  const std::vector<double> v = numbers_arg(name, value, 3, expected);
  return {v[0], v[1], v[2]};
}

}  // namespace msa::python
