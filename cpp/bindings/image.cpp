// PNG reading and writing through libpng (of.write_png / of.read_png).
#include "openflipper/bindings/bindings.h"
#include "openflipper/render/png_io.h"

namespace of::py_bind {

void bind_image(py::module_& m) {
    m.def("write_png", [](const std::string& path, py::array img) {
        if (!py::isinstance<py::array_t<uint8_t>>(img) || img.dtype().kind() != 'u' || img.itemsize() != 1)
            throw py::type_error("write_png: img must be a uint8 array of shape (H, W), (H, W, 3) or (H, W, 4), got dtype " +
                                 std::string(py::str(img.dtype())));
        if (img.ndim() != 2 && !(img.ndim() == 3 && (img.shape(2) == 3 || img.shape(2) == 4 || img.shape(2) == 1)))
            throw InvalidInput("write_png: img must have shape (H, W), (H, W, 3) or (H, W, 4)");
        auto c = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(img);
        Image im;
        im.height = int(c.shape(0));
        im.width = int(c.shape(1));
        im.channels = c.ndim() == 2 ? 1 : int(c.shape(2));
        im.pixels.assign(c.data(), c.data() + c.size());
        py::gil_scoped_release release;
        write_png(path, im);
    }, py::arg("path"), py::arg("img"), "Writes an (H, W[, 3|4]) uint8 image as PNG (libpng), row 0 at the top.");
    m.def("read_png", [](const std::string& path) {
        Image im;
        {
            py::gil_scoped_release release;
            im = read_png(path);
        }
        std::vector<py::ssize_t> shape = {im.height, im.width};
        if (im.channels > 1) shape.push_back(im.channels);
        py::array_t<uint8_t> a(shape);
        std::copy(im.pixels.begin(), im.pixels.end(), a.mutable_data());
        return a;
    }, py::arg("path"), "Reads a PNG into an (H, W[, C]) uint8 array (a copy), row 0 at the top.");
}

}  // namespace of::py_bind
