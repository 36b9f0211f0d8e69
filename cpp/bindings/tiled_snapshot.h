#pragma once
// The (color, depth or None) arrays of a tiled render, as both View.render_tiled and the app's view return them.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>

namespace of::py_bind {

// render(color, depth) fills an h x w RGBA8 image and, when depth is asked for, an h x w float image (else null).
template <class Render>
pybind11::tuple tiled_snapshot(int w, int h, bool depth, Render&& render) {
    if (w <= 0 || h <= 0)
        throw pybind11::value_error("snapshot size must be positive, got " + std::to_string(w) + "x" + std::to_string(h));
    pybind11::array_t<uint8_t> color({h, w, 4});
    pybind11::object depth_out = pybind11::none();
    float* d = nullptr;
    if (depth) {
        pybind11::array_t<float> a({h, w});
        d = a.mutable_data();
        depth_out = a;
    }
    render(color.mutable_data(), d);
    return pybind11::make_tuple(color, depth_out);
}

}  // namespace of::py_bind
