#include "openflipper/bindings/color_values.h"

namespace of::py_bind {

py::array color_values(const py::handle& values, const std::string& what) {
    py::array a = py::array::ensure(values);
    if (!a) throw py::type_error(what + " must be an array of RGB or RGBA rows");
    const char kind = a.dtype().kind();
    if (kind == 'f') return py::array_t<float, py::array::c_style | py::array::forcecast>(a);
    if (kind == 'u' && a.itemsize() == 1) {
        py::array_t<float, py::array::c_style | py::array::forcecast> f(a);
        float* p = f.mutable_data();
        for (py::ssize_t i = 0; i < f.size(); ++i) p[i] /= 255.0f;
        return f;
    }
    throw py::type_error(what + " must be float (0..1) or uint8 (0..255, divided by 255), got dtype " + std::string(py::str(a.dtype())));
}

}  // namespace of::py_bind
