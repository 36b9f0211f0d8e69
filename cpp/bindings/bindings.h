#pragma once
// Shared declarations of the pybind11 module: one bind_<module> per C++ module.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "openflipper/core/data_object.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/value.h"

namespace of {
struct DeviceEvent;  // input_device.h
}

namespace of::py_bind {

namespace py = pybind11;

void bind_core(py::module_& m);
void bind_recorder(py::module_& m);     // recorder.cpp: commands, script log, replay, array codec
void bind_plugins(py::module_& m);
void bind_types(py::module_& m);
void bind_point_cloud(py::module_& m);
void bind_volume(py::module_& m);       // volume.cpp: VolumeMesh, TetrahedralMesh, HexahedralMesh
void bind_bspline(py::module_& m);      // bspline.cpp: B-spline curves and surfaces
void bind_primitives(py::module_& m);   // primitives.cpp: Plane, Sphere, Light, Camera, Coordsys
void bind_skeleton(py::module_& m);     // skeleton.cpp: skeletons, animations, skinning kernels
void bind_jobs(py::module_& m);         // jobs.cpp: jobs, progress, undo/redo
void bind_input(py::module_& m);        // input.cpp: input events, interceptors, navigation
void bind_input_device(py::module_& m); // input_device.cpp: C++ device kinds, DeviceEvent on the bus
void bind_scenegraph(py::module_& m);   // scenegraph.cpp: cameras, nodes (OF_HAVE_scenegraph)
void bind_render(py::module_& m);       // render.cpp: GL context, renderers, snapshots (OF_HAVE_render)
void bind_selection(py::module_& m);    // selection.cpp: picking, metaphors (OF_HAVE_selection)
void bind_type_hooks(py::module_& m);   // type_hooks.cpp: ArrayObject, types defined in Python, info(), encode/decode

// of::DeviceEvent as Python's openflipper.devices.DeviceEvent.
py::object device_event_to_python(const DeviceEvent& e);

// Value <-> Python object. Objects become ObjectRefs (their id) and back.
Value to_value(const py::handle& h);
py::object from_value(const Value& v, class Scene* scene);
// numpy <-> NdArray (copies into the NdArray; the numpy side of from_array is a read-only view of its bytes).
NdArray to_array(const py::array& a);
py::array from_array(const NdArray& a);

// Raises ObjectDeletedError for a handle whose object was removed.
template <class T>
T& alive(T& obj) {
    if (obj.deleted()) throw ObjectDeletedError("object '" + obj.name() + "' (id " + std::to_string(obj.id()) + ") was removed from its scene");
    return obj;
}

// A numpy array viewing `data` (no copy) that keeps `owner` alive.
template <class T>
py::array_t<T> view(T* data, std::vector<py::ssize_t> shape, py::handle owner, bool writable = true) {
    std::vector<py::ssize_t> strides(shape.size());
    py::ssize_t s = sizeof(T);
    for (size_t i = shape.size(); i-- > 0;) {
        strides[i] = s;
        s *= shape[i];
    }
    static T dummy{};
    py::array_t<T> a(shape, strides, data ? data : &dummy, owner);
    if (!writable) py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

// A (shape) array of dtype bool viewing uint8 storage.
py::array bool_view(uint8_t* data, py::ssize_t n, py::handle owner);

// A Python object (a callable) that C++ may copy and destroy from any
// thread: the last copy takes the GIL to release it (or leaks it once the
// interpreter is gone).
std::shared_ptr<py::object> hold(py::object fn);

// The owner of a writable view of one of obj's arrays (slot: its name in
// the type's `arrays` hook): keeps `storage` alive and, while obj is in a
// scene, holds a watch of its recorder, so writes through the view are
// recorded (recorder.h).
py::capsule watched_owner(const std::shared_ptr<DataObject>& obj, const std::string& slot, std::shared_ptr<const void> storage);

// Changes of objects from Python: through the scene (recorded) when the
// object is in one, else directly on the object.
void set_property(DataObject& obj, const std::string& name, const Value& value);
void set_array(DataObject& obj, const std::string& name, const NdArray& value);
void announce(DataObject& obj, UpdateType what);

// Paths: Python's filesystem encoding (str with surrogate escapes, bytes, PathLike) <-> the bytes C++ uses.
std::string fs_path(const py::handle& path);
py::str fs_str(const std::string& path);

}  // namespace of::py_bind
