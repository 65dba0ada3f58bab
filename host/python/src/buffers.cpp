#include "buffers.h"

#include <cstring>

namespace fd::python {

py::buffer_info Buffer::info() {
    return std::visit(
        [&](auto& data) {
            using T = typename std::decay_t<decltype(data)>::value_type;
            std::vector<py::ssize_t> strides(m_shape.size());
            py::ssize_t stride = sizeof(T);
            for (size_t d = m_shape.size(); d-- > 0;) strides[d] = stride, stride *= m_shape[d];
            return py::buffer_info(data.data(), sizeof(T), py::format_descriptor<T>::format(), static_cast<py::ssize_t>(m_shape.size()), m_shape, strides);
        },
        m_data);
}

void Buffer::bind(py::module_& m) {
    py::class_<Buffer>(m, "Buffer", py::buffer_protocol(), "Numbers owned by facedrive, lent through the buffer protocol (numpy.asarray views them)")
        .def_buffer(&Buffer::info);
}

namespace {

/// Reads element `offset` (bytes) of a float32 or float64 buffer.
double element(const py::buffer_info& info, py::ssize_t offset) {
    const char* at = static_cast<const char*>(info.ptr) + offset;
    if (info.itemsize == 8) {
        double v;
        std::memcpy(&v, at, 8);
        return v;
    }
    float v;
    std::memcpy(&v, at, 4);
    return v;
}

py::buffer_info numbers(const py::buffer& array, const std::string& what, py::ssize_t ndim) {
    py::buffer_info info = array.request();
    const std::string format = info.format;
    const bool isDouble = info.itemsize == 8 && (format == "d" || format == "<d" || format == "=d");
    const bool isFloat = info.itemsize == 4 && (format == "f" || format == "<f" || format == "=f");
    if (!isDouble && !isFloat) throw py::value_error(what + ": an array of float32 or float64 numbers is needed (this one's format is '" + format + "')");
    if (info.ndim != ndim || info.shape[ndim - 1] != 3)
        throw py::value_error(what + ": an array of shape " + (ndim == 2 ? "(n, 3)" : "(frames, n, 3)") + " is needed (this one has " +
                              std::to_string(info.ndim) + " dimensions)");
    return info;
}

}  // namespace

Eigen::MatrixX3d matrixFrom(const py::buffer& array, const std::string& what, py::ssize_t rows) {
    const py::buffer_info info = numbers(array, what, 2);
    if (rows >= 0 && info.shape[0] != rows)
        throw py::value_error(what + ": " + std::to_string(rows) + " rows are needed, this array has " + std::to_string(info.shape[0]));
    Eigen::MatrixX3d m(info.shape[0], 3);
    for (py::ssize_t i = 0; i < info.shape[0]; ++i)
        for (int c = 0; c < 3; ++c) m(i, c) = element(info, i * info.strides[0] + c * info.strides[1]);
    return m;
}

std::vector<double> valuesFrom(const py::buffer& array, const std::string& what, py::ssize_t& frames, py::ssize_t& n) {
    const py::buffer_info info = numbers(array, what, 3);
    frames = info.shape[0], n = info.shape[1];
    std::vector<double> values(static_cast<size_t>(frames * n * 3));
    for (py::ssize_t k = 0; k < frames; ++k)
        for (py::ssize_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) values[(k * n + i) * 3 + c] = element(info, k * info.strides[0] + i * info.strides[1] + c * info.strides[2]);
    return values;
}

std::vector<std::vector<float>> framesFrom(const py::buffer& array, const std::string& what, py::ssize_t n) {
    py::ssize_t frames = 0, points = 0;
    const std::vector<double> values = valuesFrom(array, what, frames, points);
    if (n >= 0 && points != n)
        throw py::value_error(what + ": " + std::to_string(n) + " vertices per frame are needed, this array has " + std::to_string(points));
    std::vector<std::vector<float>> packed(frames);
    for (py::ssize_t k = 0; k < frames; ++k) packed[k].assign(values.begin() + k * points * 3, values.begin() + (k + 1) * points * 3);
    return packed;
}

}  // namespace fd::python
