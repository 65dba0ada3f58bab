#pragma once
// Arrays across the module's boundary. Out: a Buffer owns its elements and lends them
// through the buffer protocol, so numpy.asarray views them without a copy and the
// compiled module needs no numpy headers. In: any object with the buffer protocol
// (numpy arrays, memoryviews) of float32 or float64, read through its strides.
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace fd::python {

namespace py = pybind11;

class Buffer {
public:
    template <class T>
    Buffer(std::vector<T> data, std::vector<py::ssize_t> shape) : m_data(std::move(data)), m_shape(std::move(shape)) {}
    py::buffer_info info();
    static void bind(py::module_& m);

private:
    std::variant<std::vector<float>, std::vector<double>, std::vector<int32_t>> m_data;
    std::vector<py::ssize_t> m_shape;
};

/// An (n, 3) array of numbers as a matrix; `what` names it in the error (ValueError).
/// `rows` >= 0: it must have that many rows.
Eigen::MatrixX3d matrixFrom(const py::buffer& array, const std::string& what, py::ssize_t rows = -1);

/// A (frames, n, 3) array's numbers, in C order.
std::vector<double> valuesFrom(const py::buffer& array, const std::string& what, py::ssize_t& frames, py::ssize_t& n);

/// A (frames, n, 3) array as float32 frames of n * 3, packed.
std::vector<std::vector<float>> framesFrom(const py::buffer& array, const std::string& what, py::ssize_t n = -1);

/// An (n, 3) matrix as a C-ordered (n, 3) Buffer of T.
template <class T, class Matrix>
Buffer bufferOf(const Matrix& matrix) {
    std::vector<T> data(static_cast<size_t>(matrix.rows()) * 3);
    for (Eigen::Index i = 0; i < matrix.rows(); ++i)
        for (int c = 0; c < 3; ++c) data[3 * i + c] = static_cast<T>(matrix(i, c));
    return Buffer(std::move(data), {static_cast<py::ssize_t>(matrix.rows()), 3});
}

}  // namespace fd::python
