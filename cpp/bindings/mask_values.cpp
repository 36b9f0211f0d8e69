#include "openflipper/bindings/mask_values.h"

#include <cmath>

namespace of::py_bind {

NdArray mask_values(const py::handle& values, size_t n, const std::string& what) {
    py::array a = py::array::ensure(values);
    if (!a) throw py::type_error(what + " must be a bool mask of shape (" + std::to_string(n) + ",)");
    if (a.ndim() != 1 || size_t(a.shape(0)) != n)
        throw py::value_error(what + " mask must have shape (" + std::to_string(n) + ",), got " + std::string(py::str(a.attr("shape"))));
    const char kind = a.dtype().kind();
    if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f')
        throw py::type_error(what + " mask must be bool (or numbers 0 and 1), got dtype " + std::string(py::str(a.dtype())) +
                             ": strings and objects are not read as truth values");
    if (kind != 'b') {
        py::array_t<double, py::array::c_style | py::array::forcecast> d = a;
        const double* p = d.data();
        for (size_t i = 0; i < n; ++i)
            if (!(p[i] == 0 || p[i] == 1))
                throw py::value_error(what + " mask of dtype " + std::string(py::str(a.dtype())) + " must hold only 0 and 1; element " +
                                      std::to_string(i) + " is " + std::string(py::str(py::float_(p[i]))));
    }
    py::array_t<bool, py::array::c_style | py::array::forcecast> b = a;
    return to_array(b);
}

}  // namespace of::py_bind
